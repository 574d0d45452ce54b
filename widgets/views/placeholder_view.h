#pragma once

#include <QString>
#include <QWidget>

namespace nesy::widgets {

// A quiet panel that says what will appear in its place: a headline and a hint, centred.
// Painted with QPainter, so it renders under -platform offscreen.
class PlaceholderView : public QWidget {
  Q_OBJECT

 public:
  enum class Tone { Light, Dark };  // Dark for image panels (camera)

  PlaceholderView(const QString& headline, const QString& hint, Tone tone, QWidget* parent = nullptr);

  [[nodiscard]] QString headline() const { return headline_; }
  [[nodiscard]] QString hint() const { return hint_; }
  [[nodiscard]] QSize sizeHint() const override;
  [[nodiscard]] QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QString headline_;
  QString hint_;
  Tone tone_;
};

}  // namespace nesy::widgets
