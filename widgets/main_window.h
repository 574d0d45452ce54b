#pragma once

#include <QList>
#include <QMainWindow>
#include <QSize>
#include <QString>
#include <functional>

class QDockWidget;
class QPlainTextEdit;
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

// The operator window (docs/operator-window.md): a composition of docks around the central 3D view, the
// action bar, menus and the status bar. It owns no pipeline logic: controllers (later issues)
// connect to the registry's actions and fill the docks. Dialogs are raised by the app layer.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // Bumped whenever the set or arrangement of docks changes, so a layout saved by an older
  // build is ignored instead of restoring a wrong arrangement. 2: the compact arrangement
  // and smaller minimum sizes (a layout saved by 1 could hold a window taller than 720).
  static constexpr int kLayoutVersion = 2;

  // How the docks are arranged (docs/operator-window.md "Small screens"). Full: the §6
  // sketch, every dock in a place of its own. Compact, for windows smaller than
  // kFullArrangementSize (1280×720, 1366×768): the editors share one tabbed place on the
  // right over the diagnostics, the camera and the goal have the left column, the plan
  // timeline, the attempts and the sections share the bottom row as tabs.
  enum class Arrangement { Full, Compact };
  static constexpr QSize kFullArrangementSize{1440, 880};
  [[nodiscard]] static Arrangement arrangementFor(QSize windowSize);
  [[nodiscard]] Arrangement arrangement() const { return arrangement_; }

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
  // Every dock visible, docked where it starts: arrangeDocks(arrangementFor(the window's
  // size)). The window also arranges itself when first shown, for the size it is shown at,
  // unless a layout was restored or the docks were moved.
  void resetLayout();
  void arrangeDocks(Arrangement arrangement);
  // The window resized to `windowSize` and its docks arranged for that size (what the app
  // does at its first start and for --screenshot): the arrangement's minimum size applies
  // before the resize, so a window first laid out larger is not held there.
  void arrangeFor(QSize windowSize);
  // Brings `dock` to the front of its tab group, if it is in one (news only it shows: a
  // reply streaming into the attempts, a plan or a dry run on the timeline).
  void bringToFront(QDockWidget* dock);

  QMenu* createPopupMenu() override;
  // The widgets Tab walks, in order: the goal field and its Examples button, the action
  // bar's buttons, then each dock's in reading order (camera, scene description, the 3D
  // view, problem, domain, diagnostics, program, plan timeline, attempts, table sections).
  [[nodiscard]] QList<QWidget*> tabOrder() const;
  // File › Open Recent; the session document fills it.
  [[nodiscard]] QMenu* recentMenu() const { return recentMenu_; }
  // Asked before the window closes; false keeps it open (unsaved work the operator kept).
  void setCloseGuard(std::function<bool()> guard) { closeGuard_ = std::move(guard); }

  // The first show arranges the docks for the window's size (resetLayout's comment).
  void setVisible(bool visible) override;

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createMenus();
  void updateTitle();
  void setReadingTabOrder();
  // Brings an editor's dock to the front of its tab group when its text is replaced from
  // outside it (a stage's new artifact, an undo), not when the operator types in it.
  void raiseOnNewText(QDockWidget* dock, QPlainTextEdit* editor);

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
  Arrangement arrangement_ = Arrangement::Full;
  QList<QWidget*> tabOrder_;
  bool arranging_ = false;
  bool docksMoved_ = false;  // since the last arrangeDocks: by the operator or restoreLayout
  bool shownOnce_ = false;
  bool constructed_ = false;
};

}  // namespace nesy::widgets
