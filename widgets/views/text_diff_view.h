#pragma once

#include <QPlainTextEdit>
#include <QString>

namespace nesy::widgets {

// A read-only unified line diff of two texts (problem PDDL versions, programs of two
// attempts): common lines prefixed "  ", removed "- " on a red-ish background, added "+ " on a
// green-ish one, tinted from the palette so it reads in light and dark themes. Identical texts
// show a "no changes" note instead.
class TextDiffView : public QPlainTextEdit {
  Q_OBJECT

 public:
  explicit TextDiffView(QWidget* parent = nullptr);

  void setTexts(const QString& before, const QString& after);

  [[nodiscard]] int addedLines() const { return added_; }
  [[nodiscard]] int removedLines() const { return removed_; }
  [[nodiscard]] bool hasChanges() const { return added_ + removed_ > 0; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void render();

  QString before_;
  QString after_;
  int added_ = 0;
  int removed_ = 0;
};

}  // namespace nesy::widgets
