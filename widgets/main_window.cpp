#include "widgets/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>

#include "widgets/action_bar.h"
#include "widgets/action_registry.h"
#include "widgets/docks/attempts_dock.h"
#include "widgets/docks/camera_dock.h"
#include "widgets/docks/diagnostics_dock.h"
#include "widgets/docks/domain_dock.h"
#include "widgets/docks/goal_dock.h"
#include "widgets/docks/plan_timeline_dock.h"
#include "widgets/docks/problem_pddl_dock.h"
#include "widgets/docks/program_dock.h"
#include "widgets/docks/scene_description_dock.h"
#include "widgets/docks/sections_dock.h"
#include "widgets/operator_status_bar.h"
#include "widgets/views/scene_view_3d.h"

namespace nesy::widgets {

namespace {

const QString kSettingsGroup = QStringLiteral("operatorWindow");
const QString kGeometryKey = QStringLiteral("geometry");
const QString kStateKey = QStringLiteral("state");

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("operatorWindow"));
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);
  setDockNestingEnabled(true);
  // The bottom docks run the full width, under the left and right columns (§6 sketch).
  setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
  setTabPosition(Qt::RightDockWidgetArea, QTabWidget::North);

  registry_ = new ActionRegistry(this);
  actionBar_ = new ActionBar(*registry_, this);
  addToolBar(Qt::TopToolBarArea, actionBar_);

  sceneView_ = new SceneView3d(this);
  setCentralWidget(sceneView_);

  camera_ = new CameraDock(this);
  sceneDescription_ = new SceneDescriptionDock(this);
  goal_ = new GoalDock(this);
  problemPddl_ = new ProblemPddlDock(this);
  domain_ = new DomainDock(this);
  diagnostics_ = new DiagnosticsDock(this);
  program_ = new ProgramDock(this);
  planTimeline_ = new PlanTimelineDock(this);
  attempts_ = new AttemptsDock(this);
  sections_ = new SectionsDock(this);

  statusBar_ = new OperatorStatusBar(this);
  setStatusBar(statusBar_);

  createMenus();
  resetLayout();

  connect(registry_->action(ActionId::Quit), &QAction::triggered, this, &QWidget::close);
  connect(registry_->action(ActionId::ResetLayout), &QAction::triggered, this, &MainWindow::resetLayout);
  connect(registry_->action(ActionId::Stop), &QAction::triggered, this,
          [this] { statusBar_->showMessage(tr("Stop requested: no arms are connected.")); });

  updateTitle();
}

MainWindow::~MainWindow() = default;

QList<QDockWidget*> MainWindow::docks() const {
  return {camera_,      sceneDescription_, goal_,         problemPddl_, domain_,
          diagnostics_, program_,          planTimeline_, attempts_,    sections_};
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Unsaved work is the guard's to ask about (the session document); a refusal keeps the window.
  if (closeGuard_ && !closeGuard_()) {
    event->ignore();
    return;
  }
  QMainWindow::closeEvent(event);
}

void MainWindow::setSessionPath(const QString& path) {
  sessionPath_ = path;
  updateTitle();
}

void MainWindow::updateTitle() {
  const QString shown = sessionPath_.isEmpty() ? tr("untitled") : QFileInfo(sessionPath_).fileName();
  // "[*]" is where Qt puts the unsaved mark while isWindowModified().
  setWindowTitle(QStringLiteral("NeSyPlan — %1[*]").arg(shown));
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setObjectName(QStringLiteral("fileMenu"));
  file->addAction(registry_->action(ActionId::New));
  file->addAction(registry_->action(ActionId::Open));
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  recentMenu_->setObjectName(QStringLiteral("recentMenu"));
  recentMenu_->setEnabled(false);
  file->addSeparator();
  file->addAction(registry_->action(ActionId::Save));
  file->addAction(registry_->action(ActionId::SaveAs));
  file->addSeparator();
  file->addAction(registry_->action(ActionId::Quit));

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->setObjectName(QStringLiteral("editMenu"));
  edit->addAction(registry_->action(ActionId::Undo));
  edit->addAction(registry_->action(ActionId::Redo));
  edit->addSeparator();
  edit->addAction(registry_->action(ActionId::Edit));
  edit->addSeparator();
  edit->addAction(registry_->action(ActionId::Settings));

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->setObjectName(QStringLiteral("runMenu"));
  run->addActions(registry_->stageActions());
  run->addSeparator();
  run->addAction(registry_->action(ActionId::Replan));
  run->addSeparator();
  run->addAction(registry_->action(ActionId::Stop));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setObjectName(QStringLiteral("viewMenu"));
  for (QDockWidget* dock : docks()) view->addAction(dock->toggleViewAction());
  view->addSeparator();
  view->addAction(registry_->action(ActionId::ResetLayout));
}

QMenu* MainWindow::createPopupMenu() {
  // The default menu also lists toolbars; the action bar must not be hideable (STOP).
  auto* menu = new QMenu(this);
  for (QDockWidget* dock : docks()) menu->addAction(dock->toggleViewAction());
  return menu;
}

void MainWindow::resetLayout() {
  for (QDockWidget* dock : docks()) {
    dock->setFloating(false);
    removeDockWidget(dock);
  }
  // Left column: camera over scene description over goal.
  addDockWidget(Qt::LeftDockWidgetArea, camera_);
  splitDockWidget(camera_, sceneDescription_, Qt::Vertical);
  splitDockWidget(sceneDescription_, goal_, Qt::Vertical);
  // Right column: problem PDDL and domain as tabs, over diagnostics, over the program.
  // Split before tabifying: splitting a tabified dock would add to its tab group.
  addDockWidget(Qt::RightDockWidgetArea, problemPddl_);
  splitDockWidget(problemPddl_, diagnostics_, Qt::Vertical);
  splitDockWidget(diagnostics_, program_, Qt::Vertical);
  tabifyDockWidget(problemPddl_, domain_);
  // Bottom, full width: the plan timeline over the attempt history.
  addDockWidget(Qt::BottomDockWidgetArea, planTimeline_);
  splitDockWidget(planTimeline_, attempts_, Qt::Vertical);
  tabifyDockWidget(attempts_, sections_);

  for (QDockWidget* dock : docks()) dock->show();
  problemPddl_->raise();
  attempts_->raise();

  resizeDocks({camera_, sceneDescription_, goal_}, {300, 200, 60}, Qt::Vertical);
  resizeDocks({problemPddl_, diagnostics_, program_}, {300, 130, 160}, Qt::Vertical);
  resizeDocks({camera_, problemPddl_}, {400, 460}, Qt::Horizontal);
  resizeDocks({planTimeline_, attempts_}, {110, 110}, Qt::Vertical);
}

void MainWindow::saveLayout(QSettings& settings) const {
  settings.beginGroup(kSettingsGroup);
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState(kLayoutVersion));
  settings.endGroup();
}

bool MainWindow::restoreLayout(QSettings& settings) {
  settings.beginGroup(kSettingsGroup);
  const QByteArray geometry = settings.value(kGeometryKey).toByteArray();
  const QByteArray state = settings.value(kStateKey).toByteArray();
  settings.endGroup();
  if (state.isEmpty() || !restoreState(state, kLayoutVersion)) return false;
  if (!geometry.isEmpty()) restoreGeometry(geometry);
  return true;
}

}  // namespace nesy::widgets
