#include "widgets/docks/problem_pddl_dock.h"

#include <QPlainTextEdit>

#include "widgets/views/code_font.h"

namespace nesy::widgets {

ProblemPddlDock::ProblemPddlDock(QWidget* parent) : QDockWidget(tr("Problem PDDL"), parent) {
  setObjectName(QStringLiteral("problemPddlDock"));
  editor_ = new QPlainTextEdit(this);
  editor_->setObjectName(QStringLiteral("problemPddlEditor"));
  editor_->setFont(codeFont());
  editor_->setLineWrapMode(QPlainTextEdit::NoWrap);
  editor_->setPlaceholderText(tr("The problem PDDL appears here after Formulate. You can also type or paste one."));
  setWidget(editor_);
}

}  // namespace nesy::widgets
