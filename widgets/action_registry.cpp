#include "widgets/action_registry.h"

#include <QAction>
#include <QIcon>
#include <QKeySequence>
#include <QPainter>
#include <QPixmap>

namespace nesy::widgets {

namespace {

// The STOP glyph: a white square, drawn rather than loaded so it exists on every platform.
QIcon stopIcon() {
  QIcon icon;
  for (const int size : {16, 24, 32}) {
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(Qt::NoPen);
    painter.setBrush(Qt::white);
    const qreal inset = size * 0.2;
    painter.drawRoundedRect(QRectF(inset, inset, size - 2 * inset, size - 2 * inset), size * 0.08, size * 0.08);
    painter.end();
    icon.addPixmap(pixmap);
  }
  return icon;
}

QString withShortcut(const QString& text, const QKeySequence& key) {
  return QStringLiteral("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText));
}

}  // namespace

QKeySequence ActionRegistry::stageShortcut(ActionId id) {
  // Ctrl+1 … Ctrl+7 in the order the bar walks: no text editor or line edit uses Ctrl+digit,
  // so they work wherever the focus is in the window (docs/operator-window.md "Keyboard").
  for (std::size_t i = 0; i < kStageOrder.size(); ++i)
    if (kStageOrder.at(i) == id) return QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + static_cast<int>(i)));
  return {};
}

ActionRegistry::ActionRegistry(QObject* parent) : QObject(parent) {
  const QString notYet = tr("Not available yet: arrives with the pipeline.");
  const auto stage = [&](ActionId id, const char* name, const QString& text, const QString& what) {
    // The stage's shortcut is said on the tooltip's first line, which is also the status
    // tip (the operator controller keeps that line as the tooltip once the stage is wired).
    const QKeySequence key = stageShortcut(id);
    const QString said = key.isEmpty() ? what : withShortcut(what, key);
    QAction* a = create(id, name, text, said + QStringLiteral("\n") + notYet);
    if (!key.isEmpty()) a->setShortcut(key);
    a->setEnabled(false);
    return a;
  };

  stage(ActionId::Describe, "describeAction", tr("Describe"),
        tr("Describe the scene: the LLM writes what it sees in the camera image."));
  stage(ActionId::Formulate, "formulateAction", tr("Formulate"),
        tr("Formulate the problem: the LLM writes problem PDDL from the description and the goal."));
  stage(ActionId::Plan, "planAction", tr("Plan"), tr("Plan: the symbolic planner solves the problem."));
  stage(ActionId::Translate, "translateAction", tr("Translate"), tr("Translate the plan into a robot program."));
  stage(ActionId::DryRun, "dryRunAction", tr("Dry-run"), tr("Dry-run the program in simulation."));
  stage(ActionId::Approve, "approveAction", tr("Approve"),
        tr("Approve the plan, the program and the dry-run result for dispatch."));
  stage(ActionId::Dispatch, "dispatchAction", tr("Dispatch"), tr("Dispatch the approved program to the arms."));
  stage(ActionId::Replan, "replanAction", tr("Replan"),
        tr("Replan: send the last failure back to the LLM and repeat the failed stage."));

  stage(ActionId::Edit, "editAction", tr("Edit"),
        tr("Apply your edits of the scene description, the problem or the program as the current artifacts, "
           "without running anything (Ctrl+E)."))
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));

  QAction* stop = create(ActionId::Stop, "stopAction", tr("STOP"), tr("Stop both arms now (Esc). Always available."));
  stop->setIcon(stopIcon());
  stop->setShortcut(QKeySequence(Qt::Key_Escape));
  stop->setShortcutContext(Qt::ApplicationShortcut);
  stop->setPriority(QAction::HighPriority);

  create(ActionId::New, "newAction", tr("&New Session"), tr("Start a new session on the same scene"))
      ->setShortcut(QKeySequence::New);
  create(ActionId::Open, "openAction", tr("&Open Session…"), tr("Open a saved session file (.nesy)"))
      ->setShortcut(QKeySequence::Open);
  create(ActionId::Save, "saveAction", tr("&Save Session"), tr("Save the session: every artifact and attempt"))
      ->setShortcut(QKeySequence::Save);
  // Spelt out: QKeySequence::SaveAs is empty on platforms without a desktop theme (plain X11,
  // offscreen), which left Save As without a key.
  create(ActionId::SaveAs, "saveAsAction", tr("Save Session &As…"), tr("Save the session under a new name"))
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  for (const ActionId id : {ActionId::New, ActionId::Open, ActionId::Save, ActionId::SaveAs})
    action(id)->setEnabled(false);  // until a session is loaded into the window

  QAction* quit = create(ActionId::Quit, "quitAction", tr("&Quit"), tr("Quit NeSyPlan"));
  // Spelt out: the platform's standard Quit key is empty outside KDE and GNOME (openbox, the
  // offscreen platform), as Save As's is.
  quit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));
  quit->setMenuRole(QAction::QuitRole);

  create(ActionId::Undo, "undoAction", tr("&Undo"), tr("Undo your last edit"))->setShortcut(QKeySequence::Undo);
  create(ActionId::Redo, "redoAction", tr("&Redo"), tr("Redo the edit you undid"))->setShortcut(QKeySequence::Redo);
  for (const ActionId id : {ActionId::Undo, ActionId::Redo}) action(id)->setEnabled(false);
  create(ActionId::Settings, "settingsAction", tr("&Settings…"),
         tr("LLM backend, planner, replanning, detector, executor and the arm controllers"))
      ->setMenuRole(QAction::PreferencesRole);

  create(ActionId::ResetLayout, "resetLayoutAction", tr("&Reset Layout"), tr("Put every dock back where it starts"));
}

QAction* ActionRegistry::action(ActionId id) const {
  return actions_.at(static_cast<std::size_t>(id));
}

QList<QAction*> ActionRegistry::stageActions() const {
  QList<QAction*> result;
  for (const ActionId id : kStageOrder) result.append(action(id));
  return result;
}

QAction* ActionRegistry::create(ActionId id, const char* objectName, const QString& text, const QString& toolTip) {
  auto* a = new QAction(text, this);
  a->setObjectName(QString::fromLatin1(objectName));
  a->setToolTip(toolTip);
  a->setStatusTip(toolTip.section(QLatin1Char('\n'), 0, 0));
  actions_.at(static_cast<std::size_t>(id)) = a;
  return a;
}

}  // namespace nesy::widgets
