#pragma once

#include <QDockWidget>

class QPlainTextEdit;

namespace nesy::widgets {

// The scene description: the LLM's free-text account of the camera image, editable by the
// operator before it goes into Formulate.
class SceneDescriptionDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit SceneDescriptionDock(QWidget* parent = nullptr);

  [[nodiscard]] QPlainTextEdit* editor() const { return editor_; }

 private:
  QPlainTextEdit* editor_ = nullptr;
};

}  // namespace nesy::widgets
