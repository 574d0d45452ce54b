#include "widgets/docks/program_dock.h"

#include <QPlainTextEdit>

#include "widgets/views/code_font.h"

namespace nesy::widgets {

ProgramDock::ProgramDock(QWidget* parent) : QDockWidget(tr("Program"), parent) {
  setObjectName(QStringLiteral("programDock"));
  editor_ = new QPlainTextEdit(this);
  editor_->setObjectName(QStringLiteral("programEditor"));
  editor_->setFont(codeFont());
  editor_->setLineWrapMode(QPlainTextEdit::NoWrap);
  editor_->setPlaceholderText(tr("The robot program appears here after Translate."));
  setWidget(editor_);
}

}  // namespace nesy::widgets
