#include "widgets/docks/scene_description_dock.h"

#include <QPlainTextEdit>

namespace nesy::widgets {

SceneDescriptionDock::SceneDescriptionDock(QWidget* parent) : QDockWidget(tr("Scene description"), parent) {
  setObjectName(QStringLiteral("sceneDescriptionDock"));
  editor_ = new QPlainTextEdit(this);
  editor_->setObjectName(QStringLiteral("sceneDescriptionEditor"));
  editor_->setPlaceholderText(
      tr("The LLM's description of the scene appears here after Describe. You can edit it before Formulate."));
  setWidget(editor_);
}

}  // namespace nesy::widgets
