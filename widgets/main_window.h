#pragma once

#include <QList>
#include <QMainWindow>
#include <QString>
#include <functional>

class QDockWidget;
class QSettings;

namespace nesy::widgets {

class ActionBar;
class ActionRegistry;
class AttemptsDock;
class CameraDock;
class DiagnosticsDock;
class DomainDock;
class GoalDock;
class OperatorStatusBar;
class PlanTimelineDock;
class ProblemPddlDock;
class ProgramDock;
class SceneDescriptionDock;
class SectionsDock;
class SceneView3d;

// The operator window (DESIGN.md §6): a composition of docks around the central 3D view, the
// action bar, menus and the status bar. It owns no pipeline logic: controllers (later issues)
// connect to the registry's actions and fill the docks. Dialogs are raised by the app layer.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // Bumped whenever the set or arrangement of docks changes, so a layout saved by an older
  // build is ignored instead of restoring a wrong arrangement.
  static constexpr int kLayoutVersion = 1;

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] ActionRegistry& actionRegistry() const { return *registry_; }
  [[nodiscard]] ActionBar* actionBar() const { return actionBar_; }
  [[nodiscard]] OperatorStatusBar* operatorStatusBar() const { return statusBar_; }
  [[nodiscard]] SceneView3d* sceneView() const { return sceneView_; }

  [[nodiscard]] CameraDock* cameraDock() const { return camera_; }
  [[nodiscard]] SceneDescriptionDock* sceneDescriptionDock() const { return sceneDescription_; }
  [[nodiscard]] GoalDock* goalDock() const { return goal_; }
  [[nodiscard]] ProblemPddlDock* problemPddlDock() const { return problemPddl_; }
  [[nodiscard]] DomainDock* domainDock() const { return domain_; }
  [[nodiscard]] DiagnosticsDock* diagnosticsDock() const { return diagnostics_; }
  [[nodiscard]] ProgramDock* programDock() const { return program_; }
  [[nodiscard]] PlanTimelineDock* planTimelineDock() const { return planTimeline_; }
  [[nodiscard]] AttemptsDock* attemptsDock() const { return attempts_; }
  [[nodiscard]] SectionsDock* sectionsDock() const { return sections_; }
  // Every dock, in the order the View menu lists them.
  [[nodiscard]] QList<QDockWidget*> docks() const;

  // The session file shown in the title ("NeSyPlan — stack.nesy"); empty means untitled.
  void setSessionPath(const QString& path);
  [[nodiscard]] QString sessionPath() const { return sessionPath_; }
  // The scene file the window was started with (--scene); used by later issues.
  void setScenePath(const QString& path) { scenePath_ = path; }
  [[nodiscard]] QString scenePath() const { return scenePath_; }

  // Window geometry and dock arrangement, under the "operatorWindow" group of `settings`.
  void saveLayout(QSettings& settings) const;
  // False (and the current layout kept) when `settings` holds no layout or one of another
  // kLayoutVersion.
  bool restoreLayout(QSettings& settings);
  // The arrangement of the DESIGN.md §6 sketch: every dock visible, docked where it starts.
  void resetLayout();

  QMenu* createPopupMenu() override;
  // File › Open Recent; the session document fills it.
  [[nodiscard]] QMenu* recentMenu() const { return recentMenu_; }
  // Asked before the window closes; false keeps it open (unsaved work the operator kept).
  void setCloseGuard(std::function<bool()> guard) { closeGuard_ = std::move(guard); }

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createMenus();
  void updateTitle();

  ActionRegistry* registry_ = nullptr;
  ActionBar* actionBar_ = nullptr;
  OperatorStatusBar* statusBar_ = nullptr;
  SceneView3d* sceneView_ = nullptr;
  CameraDock* camera_ = nullptr;
  SceneDescriptionDock* sceneDescription_ = nullptr;
  GoalDock* goal_ = nullptr;
  ProblemPddlDock* problemPddl_ = nullptr;
  DomainDock* domain_ = nullptr;
  DiagnosticsDock* diagnostics_ = nullptr;
  ProgramDock* program_ = nullptr;
  PlanTimelineDock* planTimeline_ = nullptr;
  AttemptsDock* attempts_ = nullptr;
  SectionsDock* sections_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  std::function<bool()> closeGuard_;
  QString sessionPath_;
  QString scenePath_;
};

}  // namespace nesy::widgets
