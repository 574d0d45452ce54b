// The operator window at the small screens it must work on (1280x720, 1366x768) and by
// keyboard: the window fits with its status bar (progress, Cancel, the results) inside it;
// every dock, brought to the front, has a usable size; the problem editor shows at least
// kMinEditorLines lines, the camera picture is at least kMinCameraImageHeight px tall and a
// long goal reads whole. The 3D view's caption is painted over the scene on a box of its own;
// the camera's box tags never overlap. Each stage has its key (Ctrl+1 … Ctrl+7), shown in
// the menu and the tooltip, and pressing it triggers the stage wherever the focus is in the
// window; Enter in the goal field submits the goal and asks for the next stage; Tab walks
// the goal field, the action bar, then the docks in reading order.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QImage>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPainter>
#include <QPlainTextEdit>
#include <QProcess>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <algorithm>
#include <memory>
#include <string>

#include "gui/gui_fixture.h"
#include "pipeline/scene_perception.h"
#include "support/pipeline_test_helpers.h"
#include "widgets/action_bar.h"
#include "widgets/action_registry.h"
#include "widgets/captured_images.h"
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
#include "widgets/live_camera_feed.h"
#include "widgets/main_window.h"
#include "widgets/operator_status_bar.h"
#include "widgets/progress_panel.h"
#include "widgets/views/camera_frame_view.h"
#include "widgets/views/scene_view_3d.h"
#include "widgets/views/triangle_renderer.h"
#include "world/scene_file.h"

using nesy::test::activate;
using nesy::test::settle;
using nesy::widgets::ActionId;
using nesy::widgets::ActionRegistry;
using nesy::widgets::CameraFrameView;
using nesy::widgets::GoalDock;
using nesy::widgets::GoalEdit;
using nesy::widgets::MainWindow;
namespace pipeline = nesy::pipeline;
namespace world = nesy::world;

namespace {

// What "usable" means here, at 1280x720 and 1366x768.
constexpr int kMinDockWidth = 300;          // any dock, brought to the front
constexpr int kMinDockHeight = 110;         // any dock, title bar included
constexpr int kMinEditorLines = 12;         // the problem PDDL editor's whole lines
constexpr int kMinCameraImageHeight = 180;  // the captured picture, letterboxed in its view
constexpr int kMinSceneViewHeight = 300;    // the central 3D view's canvas
// The window's minimum height, in either arrangement: 720 less a window manager's title bar
// (a maximized window on a 1280x720 screen is about 1280x700).
constexpr int kMaxMinimumHeight = 690;

// The paper's longest demonstration goal (124 characters).
const char* const kLongGoal = nesy::test::kStackRedGreenBlue;

QRect inWindow(const QWidget* widget, const QWidget* window) {
  return QRect(widget->mapTo(window, QPoint(0, 0)), widget->size());
}

// The captured frame and boxes of a perception of `scene` (what Describe's perceive shows).
struct Captured {
  QImage frame;
  QList<CameraFrameView::Box> boxes;
};

Captured perceived(const std::string& scene) {
  const pipeline::ScenePerception seen =
      pipeline::perceive_world(nesy::test::shipped_scene(scene).world, pipeline::CameraSettings{});
  Captured c;
  c.frame = nesy::widgets::colourImage(seen.frame.colour);
  for (const auto& d : seen.detections) c.boxes.append(CameraFrameView::boxFromDetection(d));
  return c;
}

}  // namespace

class TestGuiLayout : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    nesy::test::GuiSuite suite;
    suite.application = QStringLiteral("tst_gui_layout");
    suite.robot_model = false;
    nesy::test::init_gui_suite(suite);
  }

  void smallScreens_data() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1280x720") << QSize(1280, 720);
    QTest::newRow("1366x768") << QSize(1366, 768);
  }

  // The window at the size, in the arrangement it takes there, with a captured frame, a
  // stage running (the progress panel and its Cancel shown) and long status fields.
  void smallScreens() {
    QFETCH(QSize, size);
    MainWindow window;
    window.operatorStatusBar()->setBackend(QStringLiteral("simulated (gpt-4o, seed 1)"));
    window.operatorStatusBar()->setTokens(123456);
    window.operatorStatusBar()->setLastCallSeconds(12.3);
    nesy::test::show_and_settle(window, size);
    window.operatorStatusBar()->progressPanel()->start(QStringLiteral("formulate"));
    window.operatorStatusBar()->progressPanel()->setProgress(0.4, QStringLiteral("asking the LLM for the problem"));
    const Captured rearrange = perceived("rearrange");
    window.cameraDock()->setCaptured(rearrange.frame, rearrange.boxes);
    window.goalDock()->lineEdit()->setText(QString::fromLatin1(kLongGoal));
    settle();

    QCOMPARE(window.arrangement(), MainWindow::Arrangement::Compact);
    // The window can be that small, and is.
    const QSize minimum = window.minimumSizeHint();
    QVERIFY2(minimum.width() <= size.width() && minimum.height() <= kMaxMinimumHeight,
             qPrintable(QStringLiteral("minimumSizeHint %1x%2").arg(minimum.width()).arg(minimum.height())));
    QCOMPARE(window.size(), size);

    // The status bar, the progress panel, its Cancel and every result field: inside.
    QStatusBar* bar = window.statusBar();
    QVERIFY(bar->isVisible());
    QVERIFY2(window.rect().contains(bar->geometry()), "status bar outside the window");
    for (QWidget* part : bar->findChildren<QWidget*>(Qt::FindDirectChildrenOnly)) {
      if (!part->isVisible()) continue;
      QVERIFY2(window.rect().contains(inWindow(part, &window)), qPrintable(part->objectName()));
    }
    QWidget* cancel =
        window.operatorStatusBar()->progressPanel()->findChild<QWidget*>(QStringLiteral("progressCancel"));
    QVERIFY(cancel != nullptr && cancel->isVisible());
    QVERIFY(window.rect().contains(inWindow(cancel, &window)));
    QVERIFY(!window.actionBar()->stopButton()->geometry().isEmpty());
    QVERIFY(window.actionBar()->rect().contains(window.actionBar()->stopButton()->geometry()));

    // Every dock, brought to the front of its tab group: visible, inside, usable.
    for (QDockWidget* dock : window.docks()) {
      dock->raise();
      settle();
      const QRect r = inWindow(dock, &window);
      const QString what = QStringLiteral("%1 %2x%3").arg(dock->objectName()).arg(r.width()).arg(r.height());
      QVERIFY2(dock->isVisible() && !dock->visibleRegion().isEmpty(), qPrintable(what));
      QVERIFY2(window.rect().contains(r), qPrintable(what));
      // (The goal dock is as tall as its field: its lines are checked below.)
      const int height = dock == window.goalDock() ? window.goalDock()->minimumSizeHint().height() : kMinDockHeight;
      QVERIFY2(r.width() >= kMinDockWidth && r.height() >= height, qPrintable(what));
    }
    window.problemPddlDock()->raise();
    settle();

    // The problem editor: whole lines of its font.
    QPlainTextEdit* editor = window.problemPddlDock()->editor();
    const int lines = editor->viewport()->height() / editor->fontMetrics().lineSpacing();
    QVERIFY2(lines >= kMinEditorLines, qPrintable(QStringLiteral("%1 lines").arg(lines)));

    // The camera picture, letterboxed in its view.
    CameraFrameView* frame = window.cameraDock()->frameView();
    QVERIFY(frame->isVisible());
    const QRectF picture = frame->imageToWidget().mapRect(QRectF(frame->frame().rect()));
    QVERIFY2(picture.height() >= kMinCameraImageHeight,
             qPrintable(QStringLiteral("picture %1x%2").arg(picture.width()).arg(picture.height())));
    // Its tags apart.
    const QList<QRectF> tags = frame->labelRects();
    for (qsizetype i = 0; i < tags.size(); ++i)
      for (qsizetype j = i + 1; j < tags.size(); ++j) QVERIFY2(!tags[i].intersects(tags[j]), "tags overlap");

    // The lists' headers stay one line high (the lists, not their headers, may be squeezed).
    for (QDockWidget* dock : window.docks())
      for (const QHeaderView* header : dock->findChildren<QHeaderView*>())
        if (header->isVisible())
          QVERIFY2(header->height() <= 2 * header->fontMetrics().lineSpacing(), qPrintable(dock->objectName()));

    // The 3D view keeps room.
    QVERIFY(window.sceneView()->canvas()->height() >= kMinSceneViewHeight);
    // What there is (printed, the floors are asserted).
    qInfo("minimum %dx%d; problem editor %d lines; camera picture %.0fx%.0f in a %dx%d view; 3D canvas %dx%d",
          minimum.width(), minimum.height(), lines, picture.width(), picture.height(), frame->width(), frame->height(),
          window.sceneView()->canvas()->width(), window.sceneView()->canvas()->height());

    // The long goal, whole: it wraps into the lines the field shows.
    auto* goal = window.goalDock()->goalEdit();
    QVERIFY(goal->isVisible());
    const int shownLines = goal->textArea().height() / goal->fontMetrics().lineSpacing();
    QCOMPARE(shownLines, GoalEdit::kLines);
    QVERIFY2(goal->lineCount() <= shownLines, qPrintable(QStringLiteral("%1 lines").arg(goal->lineCount())));
  }

  // At 1600x1000 the window keeps the §6 sketch; the arrangement changes below 1440x880.
  void fullArrangementAboveTheThreshold() {
    QCOMPARE(MainWindow::arrangementFor({1600, 1000}), MainWindow::Arrangement::Full);
    QCOMPARE(MainWindow::arrangementFor({1440, 880}), MainWindow::Arrangement::Full);
    QCOMPARE(MainWindow::arrangementFor({1439, 1000}), MainWindow::Arrangement::Compact);
    QCOMPARE(MainWindow::arrangementFor({1920, 879}), MainWindow::Arrangement::Compact);
    MainWindow window;
    nesy::test::show_and_settle(window);
    QCOMPARE(window.arrangement(), MainWindow::Arrangement::Full);
    QVERIFY(window.tabifiedDockWidgets(window.programDock()).isEmpty());
    // Even so, the window could be made as small as a 1280x720 screen less a title bar: the
    // docks' floors do not add up past it (a layout from a larger screen stays reachable).
    QVERIFY2(window.minimumSizeHint().width() <= 1280 && window.minimumSizeHint().height() <= kMaxMinimumHeight,
             qPrintable(
                 QStringLiteral("%1x%2").arg(window.minimumSizeHint().width()).arg(window.minimumSizeHint().height())));
    // Reset Layout arranges for the size the window has now.
    window.resize(1280, 720);
    settle();
    window.actionRegistry().action(ActionId::ResetLayout)->trigger();
    settle();
    QCOMPARE(window.arrangement(), MainWindow::Arrangement::Compact);
    QCOMPARE(window.size(), QSize(1280, 720));
    QVERIFY(window.tabifiedDockWidgets(window.problemPddlDock()).contains(window.programDock()));
    QVERIFY(window.rect().contains(window.statusBar()->geometry()));
  }

  // In the compact arrangement the editors share one place: the one whose text a stage
  // replaces comes to the front; typing in one does not bring another forward.
  void newArtifactComesToTheFront() {
    MainWindow window;
    nesy::test::show_and_settle(window, {1280, 720});
    QCOMPARE(window.arrangement(), MainWindow::Arrangement::Compact);
    QPlainTextEdit* description = window.sceneDescriptionDock()->editor();
    QPlainTextEdit* problem = window.problemPddlDock()->editor();
    description->setPlainText(QStringLiteral("- The blue block is on section t4."));
    settle();
    QVERIFY(!window.sceneDescriptionDock()->visibleRegion().isEmpty());
    QVERIFY(window.problemPddlDock()->visibleRegion().isEmpty());
    problem->setPlainText(QStringLiteral("(define (problem p) (:domain blocksworld))"));
    settle();
    QVERIFY(!window.problemPddlDock()->visibleRegion().isEmpty());
    // The operator types in the problem: the description stays behind.
    problem->setFocus();
    QTest::keyClicks(problem, QStringLiteral(" ;"));
    settle();
    QVERIFY(!window.problemPddlDock()->visibleRegion().isEmpty());
  }

  // The caption (what the view shows) is painted after the scene, on a box of its own: no
  // pixel under it is the scene's, and its rim is the box's colour whatever is behind.
  void captionIsPaintedOverTheScene() {
    nesy::widgets::SceneView3d view;
    view.setRobotModel(nesy::test::shared_robot_model());
    const world::World w = nesy::test::shipped_scene("stack").world;
    view.setWorld(w);
    view.showState(w, std::nullopt,
                   QStringLiteral("Dry run, step 4 of 16 — place_object: left arm put 'blue' on 't1', then went back "
                                  "to where it started"));
    const QSize size(640, 400);
    const QImage full = view.render(size).convertToFormat(QImage::Format_RGB32);
    const QRect box = view.captionRect(QRect(QPoint(0, 0), size));
    QVERIFY(!box.isEmpty());
    QVERIFY(QRect(QPoint(0, 0), size).contains(box));

    // The scene alone, from the same camera.
    nesy::widgets::TriangleRenderer renderer;
    renderer.setStyle(nesy::widgets::RenderStyle::forPalette(view.palette()));
    QImage scene(size, QImage::Format_RGB32);
    {
      QPainter painter(&scene);
      nesy::widgets::SceneCamera camera = view.camera();
      camera.setViewport(size);
      renderer.render(painter, scene.rect(), camera, view.frame());
    }
    // Something of the cell is behind the caption (else this proves nothing): an arm or the
    // camera, darker than the sky.
    int behind = 0, unchanged = 0, pixels = 0;
    for (int y = box.top(); y <= box.bottom(); ++y) {
      for (int x = box.left(); x <= box.right(); ++x) {
        const QColor c = scene.pixelColor(x, y);
        if (std::min({c.red(), c.green(), c.blue()}) < 160) ++behind;
        if (full.pixel(x, y) == scene.pixel(x, y)) ++unchanged;
        ++pixels;
      }
    }
    QVERIFY2(behind > 20, qPrintable(QStringLiteral("%1 scene pixels behind the caption").arg(behind)));
    QVERIFY2(unchanged * 100 < pixels,
             qPrintable(QStringLiteral("%1 of %2 pixels are the scene's").arg(unchanged).arg(pixels)));
    // The box's rim (between its edge and the text), inset past the rounded corners: the
    // box's colour over anything, a*box + (1 - a)*behind.
    const QColor fill = renderer.style().labelBackground;
    const double a = std::max(fill.alpha(), nesy::widgets::SceneView3d::kCaptionBoxAlpha) / 255.0;
    const auto inRange = [a](int channel, int value) {
      return value >= a * channel - 2 && value <= a * channel + (1 - a) * 255 + 2;
    };
    for (int y = box.top() + 1; y <= box.bottom() - 1; ++y) {
      for (const int x : {box.left() + 4, box.left() + 5, box.right() - 4, box.right() - 5}) {
        const QColor c = full.pixelColor(x, y);
        QVERIFY2(inRange(fill.red(), c.red()) && inRange(fill.green(), c.green()) && inRange(fill.blue(), c.blue()),
                 qPrintable(QStringLiteral("(%1,%2) is %3").arg(x).arg(y).arg(c.name())));
      }
    }
    // And the text is there: pixels of the caption's text colour inside the box.
    int ink = 0;
    const QColor text = renderer.style().labelText;
    for (int y = box.top(); y <= box.bottom(); ++y)
      for (int x = box.left(); x <= box.right(); ++x) {
        const QColor c = full.pixelColor(x, y);
        if (std::abs(c.red() - text.red()) + std::abs(c.green() - text.green()) + std::abs(c.blue() - text.blue()) < 60)
          ++ink;
      }
    QVERIFY2(ink > 100, qPrintable(QStringLiteral("%1 text pixels").arg(ink)));
  }

  // No two box tags overlap, on the shipped scenes' perceptions at the camera dock's sizes.
  void cameraTagsDoNotOverlap_data() {
    QTest::addColumn<QString>("scene");
    QTest::addColumn<QSize>("size");
    for (const QString& scene : {QStringLiteral("rearrange"), QStringLiteral("stack"), QStringLiteral("pickplace")})
      for (const QSize size : {QSize(372, 236), QSize(320, 180), QSize(640, 360), QSize(1280, 720)})
        QTest::newRow(qPrintable(QStringLiteral("%1 %2x%3").arg(scene).arg(size.width()).arg(size.height())))
            << scene << size;
  }

  void cameraTagsDoNotOverlap() {
    QFETCH(QString, scene);
    QFETCH(QSize, size);
    const Captured c = perceived(scene.toStdString());
    QVERIFY(c.boxes.size() >= 4);
    CameraFrameView view;
    view.resize(size);
    view.setFrame(c.frame, c.boxes);
    const QList<QRectF> tags = view.labelRects();
    QCOMPARE(tags.size(), c.boxes.size());
    const QFontMetrics metrics(view.font());
    for (qsizetype i = 0; i < tags.size(); ++i) {
      QVERIFY2(QRectF(view.rect()).contains(tags[i]), qPrintable(c.boxes[i].label));
      // The whole "label score" fits its tag.
      QVERIFY(tags[i].width() >= metrics.horizontalAdvance(CameraFrameView::labelText(c.boxes[i])));
      for (qsizetype j = i + 1; j < tags.size(); ++j)
        QVERIFY2(!tags[i].intersects(tags[j]),
                 qPrintable(QStringLiteral("'%1' and '%2'").arg(c.boxes[i].label, c.boxes[j].label)));
    }
  }

  // The placement on its own: boxes on top of each other still get tags apart, inside.
  void tagPlacementSeparatesAPile() {
    const QRectF bounds(0, 0, 400, 300);
    const QList<QRectF> boxes(6, QRectF(180, 120, 30, 30));
    const QList<QSizeF> sizes(6, QSizeF(110, 16));
    const QList<QRectF> tags = CameraFrameView::placeLabels(boxes, sizes, bounds);
    QCOMPARE(tags.size(), boxes.size());
    QCOMPARE(tags.first(), QRectF(180, 104, 110, 16));  // the first where it prefers: on the box, left
    for (qsizetype i = 0; i < tags.size(); ++i) {
      QVERIFY(bounds.contains(tags[i]));
      QCOMPARE(tags[i].size(), sizes[i]);
      for (qsizetype j = i + 1; j < tags.size(); ++j) QVERIFY(!tags[i].intersects(tags[j]));
    }
    // A box at the top edge: its tag stays inside (here: inside the box's top).
    const QList<QRectF> top = CameraFrameView::placeLabels({QRectF(10, 0, 40, 40)}, {QSizeF(80, 16)}, bounds);
    QCOMPARE(top.first().top(), 0.0);
    QVERIFY(bounds.contains(top.first()));
  }

  // Each stage has its key, shown in the Run menu (the action's shortcut) and the tooltip;
  // pressed on the window, or with the focus in an editor or the goal field, it triggers
  // the stage and types nothing.
  void stageShortcutsTrigger() {
    MainWindow window;
    nesy::test::show_and_settle(window, {1280, 720});
    activate(window);
    const QList<QAction*> stages = window.actionRegistry().stageActions();
    QCOMPARE(stages.size(), 7);
    auto* run = window.menuBar()->findChild<QMenu*>(QStringLiteral("runMenu"));
    QVERIFY(run != nullptr);
    QPlainTextEdit* editor = window.problemPddlDock()->editor();
    QLineEdit* goal = window.goalDock()->lineEdit();
    for (int i = 0; i < stages.size(); ++i) {
      QAction* stage = stages[i];
      const auto key = static_cast<Qt::Key>(Qt::Key_1 + i);
      const QKeySequence expected(Qt::CTRL | key);
      QCOMPARE(stage->shortcut(), expected);
      QCOMPARE(ActionRegistry::stageShortcut(ActionRegistry::kStageOrder.at(static_cast<std::size_t>(i))), expected);
      QVERIFY2(stage->toolTip().contains(expected.toString(QKeySequence::NativeText)), qPrintable(stage->toolTip()));
      QVERIFY(stage->statusTip().contains(expected.toString(QKeySequence::NativeText)));  // kept once wired
      QVERIFY(run->actions().contains(stage));

      stage->setEnabled(true);
      QSignalSpy triggered(stage, &QAction::triggered);
      QTest::keyClick(&window, key, Qt::ControlModifier);
      QCOMPARE(triggered.count(), 1);
      editor->setFocus();
      const QString before = editor->toPlainText();
      QTest::keyClick(editor, key, Qt::ControlModifier);
      QCOMPARE(triggered.count(), 2);
      QCOMPARE(editor->toPlainText(), before);
      goal->setFocus();
      QTest::keyClick(goal, key, Qt::ControlModifier);
      QCOMPARE(triggered.count(), 3);
      QVERIFY(goal->text().isEmpty());
      stage->setEnabled(false);
    }
    // Save As has its key on every platform (QKeySequence::SaveAs is empty on some).
    QAction* saveAs = window.actionRegistry().action(ActionId::SaveAs);
    QCOMPARE(saveAs->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    saveAs->setEnabled(true);
    QSignalSpy saved(saveAs, &QAction::triggered);
    QTest::keyClick(&window, Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(saved.count(), 1);
    // No two actions share a key.
    QList<QKeySequence> keys;
    for (QAction* action : window.actionRegistry().findChildren<QAction*>()) {
      if (action->shortcut().isEmpty()) continue;
      QVERIFY2(!keys.contains(action->shortcut()), qPrintable(action->objectName()));
      keys << action->shortcut();
    }
  }

  // Enter in the goal field: goalSubmitted, then nextStageRequested, with the goal; the
  // keypad's Enter too; Shift+Enter puts no newline in a goal; an empty field sends nothing.
  void enterSubmitsTheGoal() {
    MainWindow window;
    nesy::test::show_and_settle(window, {1280, 720});
    activate(window);
    GoalDock* dock = window.goalDock();
    QLineEdit* edit = dock->lineEdit();
    QCOMPARE(QApplication::focusWidget(), edit);  // the window opens with the goal field focused
    QStringList order;
    connect(dock, &GoalDock::goalSubmitted, this,
            [&order](const QString& g) { order << QStringLiteral("submit:") + g; });
    connect(dock, &GoalDock::nextStageRequested, this,
            [&order](const QString& g) { order << QStringLiteral("next:") + g; });
    QTest::keyClick(edit, Qt::Key_Return);
    QVERIFY(order.isEmpty());
    const QString goal = QString::fromLatin1(kLongGoal);
    QTest::keyClicks(edit, goal);
    QTest::keyClick(edit, Qt::Key_Return);
    QCOMPARE(order, QStringList({QStringLiteral("submit:") + goal, QStringLiteral("next:") + goal}));
    QCOMPARE(edit->text(), goal);  // it stays, to be edited or submitted again
    QTest::keyClick(edit, Qt::Key_Enter, Qt::KeypadModifier);
    QCOMPARE(order.size(), 4);
    QTest::keyClick(edit, Qt::Key_Return, Qt::ShiftModifier);
    QCOMPARE(order.size(), 6);
    QVERIFY(!edit->text().contains(QLatin1Char('\n')));
    QCOMPARE(dock->history(), QStringList({goal}));
  }

  // Up and Down move between a long goal's wrapped lines; from its first or last line they
  // walk the history.
  void upAndDownInALongGoal() {
    MainWindow window;
    nesy::test::show_and_settle(window, {1280, 720});
    GoalEdit* edit = window.goalDock()->goalEdit();
    edit->setText(QStringLiteral("put X on blue"));
    QTest::keyClick(edit, Qt::Key_Return);
    const QString goal = QString::fromLatin1(kLongGoal);
    edit->setText(goal);
    QVERIFY(edit->lineCount() >= 2);
    edit->setCursorPosition(static_cast<int>(goal.size()));
    const int last = edit->cursorLine();
    QCOMPARE(last, edit->lineCount() - 1);
    QTest::keyClick(edit, Qt::Key_Up);
    QCOMPARE(edit->text(), goal);  // moved up a line, not into the history
    QCOMPARE(edit->cursorLine(), last - 1);
    while (edit->cursorLine() > 0) QTest::keyClick(edit, Qt::Key_Up);
    QTest::keyClick(edit, Qt::Key_Up);
    QCOMPARE(edit->text(), QStringLiteral("put X on blue"));
    QTest::keyClick(edit, Qt::Key_Down);
    QCOMPARE(edit->text(), goal);  // the draft back
    // A click on the second line puts the cursor there.
    const QRect area = edit->textArea();
    QTest::mouseClick(edit, Qt::LeftButton, Qt::NoModifier,
                      QPoint(area.left() + 5, area.top() + edit->fontMetrics().lineSpacing() * 3 / 2));
    QCOMPARE(edit->cursorLine(), 1);
  }

  // Tab from the goal field goes to the action bar (its Examples button first when it has
  // examples), Shift+Tab back; the chain then walks the docks in reading order.
  void tabOrderFollowsReading() {
    MainWindow window;
    nesy::test::show_and_settle(window, {1280, 720});
    activate(window);
    QLineEdit* goal = window.goalDock()->lineEdit();
    goal->setFocus();
    QTest::keyClick(goal, Qt::Key_Tab);
    // No examples and no stage can run: the first stop on the bar that takes focus, STOP.
    QVERIFY(QApplication::focusWidget() != nullptr);
    QVERIFY2(window.actionBar()->isAncestorOf(QApplication::focusWidget()),
             qPrintable(QApplication::focusWidget()->objectName()));
    QCOMPARE(QApplication::focusWidget(), window.actionBar()->stopButton());

    window.goalDock()->setExamples({QStringLiteral("put X on blue")});
    window.actionRegistry().action(ActionId::Describe)->setEnabled(true);
    auto* describe = qobject_cast<QToolButton*>(
        window.actionBar()->widgetForAction(window.actionRegistry().action(ActionId::Describe)));
    goal->setFocus();
    QTest::keyClick(goal, Qt::Key_Tab);
    QCOMPARE(QApplication::focusWidget(), window.goalDock()->examplesButton());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QCOMPARE(QApplication::focusWidget(), describe);
    QTest::keyClick(describe, Qt::Key_Backtab, Qt::ShiftModifier);
    QCOMPARE(QApplication::focusWidget(), window.goalDock()->examplesButton());
    // Space on the focused stage button runs it.
    QSignalSpy described(window.actionRegistry().action(ActionId::Describe), &QAction::triggered);
    describe->setFocus();
    QTest::keyClick(describe, Qt::Key_Space);
    QCOMPARE(described.count(), 1);

    // The window's chain, from the goal field: the order tabOrder() gives, docks in reading
    // order.
    const QList<QWidget*> order = window.tabOrder();
    QVERIFY(order.size() > 20);
    QCOMPARE(order.first(), static_cast<QWidget*>(goal));
    QList<QWidget*> chain;
    for (QWidget* w = goal; chain.size() < order.size(); w = w->nextInFocusChain())
      if (order.contains(w) && !chain.contains(w)) chain << w;
    QCOMPARE(chain, order);
    const QList<QWidget*> reading = {
        window.goalDock(),    window.actionBar(),        window.cameraDock(),   window.sceneDescriptionDock(),
        window.sceneView(),   window.problemPddlDock(),  window.domainDock(),   window.diagnosticsDock(),
        window.programDock(), window.planTimelineDock(), window.attemptsDock(), window.sectionsDock()};
    int at = 0;
    for (QWidget* w : order) {
      int part = -1;
      for (int k = 0; k < reading.size(); ++k)
        if (reading[k]->isAncestorOf(w)) part = k;
      QVERIFY2(part >= at, qPrintable(w->objectName()));
      at = part;
    }
    QCOMPARE(at, static_cast<int>(reading.size()) - 1);
  }

  // --screenshot renders the real app at --screenshot-size, status bar included, or says
  // why it cannot.
  void screenshotAtSmallSizes() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    for (const QSize size : {QSize(1280, 720), QSize(1366, 768)}) {
      const QString png = dir.filePath(QStringLiteral("shot-%1.png").arg(size.width()));
      const QString scene = QStringLiteral(NESY_RESOURCE_DIR "/scenes/rearrange.scene.json");
      const QString error = runOperator(
          {QStringLiteral("--scene"), scene, QStringLiteral("--screenshot"), png, QStringLiteral("--screenshot-size"),
           QStringLiteral("%1x%2").arg(size.width()).arg(size.height())},
          dir.path());
      QVERIFY2(error.isNull(), qPrintable(error));
      const QImage image(png);
      QCOMPARE(image.size(), size);
    }
    // Smaller than the window can be: refused, saying its minimum.
    const QString error = runOperator({QStringLiteral("--screenshot"), dir.filePath(QStringLiteral("tiny.png")),
                                       QStringLiteral("--screenshot-size"), QStringLiteral("640x480")},
                                      dir.path());
    QVERIFY2(error.contains(QLatin1String("cannot be made 640x480")), qPrintable(error));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("tiny.png"))));
  }

 private:
  // Runs nesyplan-operator offscreen; a null string when it exits 0, else its exit code and
  // standard error.
  static QString runOperator(const QStringList& arguments, const QString& home) {
    QProcess process;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    environment.insert(QStringLiteral("XDG_CONFIG_HOME"), home);
    environment.insert(QStringLiteral("XDG_RUNTIME_DIR"), home);
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(NESY_OPERATOR_PATH), arguments);
    if (!process.waitForFinished(120000)) {
      process.kill();
      process.waitForFinished();
      return QStringLiteral("timed out");
    }
    if (process.exitStatus() == QProcess::NormalExit && process.exitCode() == 0) return {};
    return QStringLiteral("exit %1: %2")
        .arg(process.exitCode())
        .arg(QString::fromLocal8Bit(process.readAllStandardError()));
  }
};

QTEST_MAIN(TestGuiLayout)
#include "tst_gui_layout.moc"
