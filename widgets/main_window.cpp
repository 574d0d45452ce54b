#include "widgets/main_window.h"

#include <QAbstractScrollArea>
#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QHeaderView>
#include <QLayout>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QTextDocument>
#include <QToolButton>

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
constexpr int kSqueezedLines = 3;
constexpr int kCompactLeftWidth = 380;  // the camera and the goal

// The widgets inside `root` that Tab stops at, in the order of the window's focus chain
// (their creation order, for widgets nobody reordered).
QList<QWidget*> tabStopsIn(QWidget* root) {
  QList<QWidget*> stops;
  for (QWidget* w = root->nextInFocusChain(); w != root && w != nullptr; w = w->nextInFocusChain()) {
    if (root->isAncestorOf(w) && (w->focusPolicy() & Qt::TabFocus) && !stops.contains(w)) stops.append(w);
  }
  return stops;
}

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
  // A list or an editor in a dock may be squeezed to a few lines (Qt's default floor is
  // 70 px each): the columns' floors then add up to a window that fits 1280×720 in either
  // arrangement. What each dock shows by default is set by arrangeDocks, not by this.
  for (QDockWidget* dock : docks()) {
    for (QAbstractScrollArea* area : dock->findChildren<QAbstractScrollArea*>()) {
      // Not a view's header (a scroll area too), nor a combo box's popup list; nor one with
      // a floor of its own.
      if (qobject_cast<QHeaderView*>(area) != nullptr || area->window() != dock->window() || area->minimumHeight() > 0)
        continue;
      area->setMinimumHeight(kSqueezedLines * area->fontMetrics().lineSpacing() + 2 * area->frameWidth() + 4);
    }
  }
  arrangeDocks(Arrangement::Full);
  // Docks moved by anyone but arrangeDocks: the arrangement is theirs from then on.
  for (QDockWidget* dock : docks()) {
    connect(dock, &QDockWidget::dockLocationChanged, this, [this] { docksMoved_ = docksMoved_ || !arranging_; });
    connect(dock, &QDockWidget::topLevelChanged, this, [this] { docksMoved_ = docksMoved_ || !arranging_; });
  }
  setReadingTabOrder();
  raiseOnNewText(sceneDescription_, sceneDescription_->editor());
  raiseOnNewText(problemPddl_, problemPddl_->editor());
  raiseOnNewText(program_, program_->editor());
  // The operator's first words are the goal.
  goal_->lineEdit()->setFocus(Qt::OtherFocusReason);
  constructed_ = true;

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

void MainWindow::setVisible(bool visible) {
  // Shown for the first time at a size the constructor's arrangement is not for (a
  // 1280×720 screen): arranged for it, unless a layout was restored or the docks moved.
  // Here, before QMainWindow lays the window out (and grows it to the old arrangement's
  // minimum size).
  if (visible && !shownOnce_) {
    shownOnce_ = true;
    if (arrangementFor(size()) != arrangement_ && !docksMoved_) arrangeDocks(arrangementFor(size()));
  }
  QMainWindow::setVisible(visible);
}

MainWindow::Arrangement MainWindow::arrangementFor(QSize windowSize) {
  return windowSize.width() < kFullArrangementSize.width() || windowSize.height() < kFullArrangementSize.height()
             ? Arrangement::Compact
             : Arrangement::Full;
}

QList<QWidget*> MainWindow::tabOrder() const {
  return tabOrder_;
}

void MainWindow::setReadingTabOrder() {
  // Gathered first (each from the chain as it is), then chained in one pass.
  QList<QWidget*> order = tabStopsIn(goal_);
  for (QToolButton* button : actionBar_->buttons()) order.append(button);
  for (QWidget* part : std::initializer_list<QWidget*>{camera_, sceneDescription_, sceneView_, problemPddl_, domain_,
                                                       diagnostics_, program_, planTimeline_, attempts_, sections_})
    for (QWidget* w : tabStopsIn(part))
      if (!order.contains(w)) order.append(w);
  for (qsizetype i = 0; i + 1 < order.size(); ++i) setTabOrder(order[i], order[i + 1]);
  tabOrder_ = order;
}

void MainWindow::bringToFront(QDockWidget* dock) {
  if (!tabifiedDockWidgets(dock).isEmpty()) dock->raise();
}

void MainWindow::raiseOnNewText(QDockWidget* dock, QPlainTextEdit* text) {
  // contentsChange, not textChanged: a highlighter's or an underline's formats change no
  // characters.
  connect(text->document(), &QTextDocument::contentsChange, dock, [this, dock, text](int, int removed, int added) {
    if (removed + added == 0 || text->hasFocus() || text->document()->isEmpty()) return;
    if (!tabifiedDockWidgets(dock).isEmpty()) dock->raise();
  });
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
  // Before the first show without a size given, the screen's room is what it will get.
  QSize target = size();
  if (!isVisible() && !testAttribute(Qt::WA_Resized) && screen() != nullptr)
    target = screen()->availableGeometry().size();
  arrangeDocks(arrangementFor(target));
}

void MainWindow::arrangeFor(QSize windowSize) {
  resize(windowSize);
  arrangeDocks(arrangementFor(windowSize));  // sets the minimum size for it
  resize(windowSize);
  arrangeDocks(arrangementFor(windowSize));  // the dock sizes, for the size it has now
}

void MainWindow::arrangeDocks(Arrangement arrangement) {
  arrangement_ = arrangement;
  arranging_ = true;
  for (QDockWidget* dock : docks()) {
    dock->setFloating(false);
    removeDockWidget(dock);
  }
  if (arrangement == Arrangement::Full) {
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
  } else {
    // Left column: the camera (its picture as tall as the column allows) over the goal.
    addDockWidget(Qt::LeftDockWidgetArea, camera_);
    splitDockWidget(camera_, goal_, Qt::Vertical);
    // Right column: the editors as tabs — the problem, the program, the scene description,
    // the domain; the one whose text a stage just replaced comes to the front — over the
    // diagnostics.
    addDockWidget(Qt::RightDockWidgetArea, problemPddl_);
    splitDockWidget(problemPddl_, diagnostics_, Qt::Vertical);
    tabifyDockWidget(problemPddl_, program_);
    tabifyDockWidget(program_, sceneDescription_);
    tabifyDockWidget(sceneDescription_, domain_);
    // Bottom, full width (the plan's actions need it to be read): the plan timeline, the
    // attempt history and the sections as tabs.
    addDockWidget(Qt::BottomDockWidgetArea, planTimeline_);
    tabifyDockWidget(planTimeline_, attempts_);
    tabifyDockWidget(attempts_, sections_);
  }

  for (QDockWidget* dock : docks()) dock->show();
  problemPddl_->raise();
  attempts_->raise();
  if (arrangement == Arrangement::Compact) planTimeline_->raise();

  if (arrangement == Arrangement::Full) {
    resizeDocks({camera_, sceneDescription_, goal_}, {300, 200, 60}, Qt::Vertical);
    resizeDocks({problemPddl_, diagnostics_, program_}, {300, 130, 160}, Qt::Vertical);
    resizeDocks({camera_, problemPddl_}, {400, 460}, Qt::Horizontal);
    resizeDocks({planTimeline_, attempts_}, {110, 110}, Qt::Vertical);
  } else {
    resizeDocks({camera_, goal_}, {400, goal_->minimumSizeHint().height()}, Qt::Vertical);
    resizeDocks({problemPddl_, diagnostics_}, {330, 110}, Qt::Vertical);
    resizeDocks({camera_, problemPddl_}, {kCompactLeftWidth, 440}, Qt::Horizontal);
    resizeDocks({planTimeline_}, {165}, Qt::Vertical);
    // In the camera dock, the picture as tall as the column's width makes it (16:9) and the
    // perceived atoms the rest, rather than a letterbox over three rows of atoms.
    if (auto* split = camera_->findChild<QSplitter*>(QStringLiteral("cameraSplitter")); split && split->count() == 2)
      split->setSizes({(kCompactLeftWidth - 8) * 9 / 16 + 40, 130});
  }
  arranging_ = false;
  docksMoved_ = false;
  // The window's minimum size follows now, so a resize to a small screen is not held at the
  // previous arrangement's (not from the constructor: a window resized before it is shown
  // is not held at any).
  if (constructed_ && layout() != nullptr) layout()->activate();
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
  docksMoved_ = true;  // the operator's arrangement, kept at the first show
  if (!geometry.isEmpty()) restoreGeometry(geometry);
  return true;
}

}  // namespace nesy::widgets
