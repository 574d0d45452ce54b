#pragma once

#include <QList>
#include <QObject>
#include <array>

class QAction;
class QKeySequence;

namespace nesy::widgets {

// Every command of the operator window. Stage ids are in the order the action bar walks the
// operator through them (docs/operator-window.md).
enum class ActionId {
  Describe,
  Formulate,
  Plan,
  Translate,
  DryRun,
  Approve,
  Dispatch,
  Replan,
  Edit,
  Stop,
  New,
  Open,
  Save,
  SaveAs,
  Quit,
  Undo,
  Redo,
  Settings,
  ResetLayout,
};

// The one place that creates the window's QActions: text, shortcut, tooltip, enabled state.
// Menus and the action bar only place them; controllers (later issues) connect to them.
class ActionRegistry : public QObject {
  Q_OBJECT

 public:
  // Describe → Formulate → Plan → Translate → Dry-run → Approve → Dispatch.
  static constexpr std::array<ActionId, 7> kStageOrder = {ActionId::Describe,  ActionId::Formulate, ActionId::Plan,
                                                          ActionId::Translate, ActionId::DryRun,    ActionId::Approve,
                                                          ActionId::Dispatch};

  explicit ActionRegistry(QObject* parent = nullptr);

  [[nodiscard]] QAction* action(ActionId id) const;
  [[nodiscard]] QList<QAction*> stageActions() const;
  // A stage's key: Ctrl+1 (Describe) … Ctrl+7 (Dispatch); empty for the other actions.
  [[nodiscard]] static QKeySequence stageShortcut(ActionId id);

 private:
  QAction* create(ActionId id, const char* objectName, const QString& text, const QString& toolTip);

  std::array<QAction*, static_cast<std::size_t>(ActionId::ResetLayout) + 1> actions_{};
};

}  // namespace nesy::widgets
