// The camera dock (DESIGN.md §6, issue 9) on a real perception run of the stack scene: the
// boxes are where the letterbox puts them and a click finds the box under it; rename and
// delete are asked for through the context menu and the keyboard; masks toggle; an atom
// lights up exactly its detections' boxes; and the live feed renders the scene on its own
// thread — at whatever rate this machine manages — without blocking the UI thread, and
// stops when told.
#include <QAction>
#include <QContextMenuEvent>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QLineEdit>
#include <QMenu>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

#include "perception/frame_sources.h"
#include "perception/sim_camera.h"
#include "pipeline/scene_perception.h"
#include "support/gui_test_helpers.h"
#include "widgets/docks/camera_dock.h"
#include "widgets/live_camera_feed.h"
#include "widgets/views/camera_frame_view.h"
#include "widgets/views/perceived_atoms_view.h"
#include "widgets/views/placeholder_view.h"
#include "world/scene_file.h"

using nesy::widgets::CameraDock;
using nesy::widgets::CameraFrameView;
using nesy::widgets::LiveCameraFeed;
using nesy::widgets::PerceivedAtomsView;
namespace perception = nesy::perception;
namespace pipeline = nesy::pipeline;
namespace world = nesy::world;

namespace {

// Runs the event loop (no sleeps between batches) until `done` or `ms` passed.
template <typename Done>
bool spinUntil(Done done, int ms) {
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < ms) {
    QEventLoop loop;
    QTimer::singleShot(5, &loop, &QEventLoop::quit);
    loop.exec();
  }
  return done();
}

void spin(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

// Mean absolute difference per channel of two same-sized images.
double meanDifference(const QImage& a, const QImage& b) {
  const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
  if (x.size() != y.size()) return 1e9;
  double sum = 0;
  for (int row = 0; row < x.height(); ++row) {
    const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
    const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
    for (int col = 0; col < x.width(); ++col)
      sum += std::abs(qRed(p[col]) - qRed(q[col])) + std::abs(qGreen(p[col]) - qGreen(q[col])) +
             std::abs(qBlue(p[col]) - qBlue(q[col]));
  }
  return sum / (3.0 * x.width() * x.height());
}

QImage render(const world::World& w, int width, int height) {
  perception::SimulatedCameraOptions options;
  options.width = width;
  options.height = height;
  return nesy::widgets::colourImage(perception::SimulatedCamera(options).render(w).frame.colour);
}

// The offscreen platform warns that it cannot raise, grab the keyboard for a popup or
// propagate size hints; that is the platform, not the code under test.
void sendContextMenu(QWidget* widget, QPoint at) {
  QContextMenuEvent event(QContextMenuEvent::Mouse, at, widget->mapToGlobal(at));
  QCoreApplication::sendEvent(widget, &event);
}

}  // namespace

class TestCameraDock : public QObject {
  Q_OBJECT

 private:
  world::World world_;
  pipeline::ScenePerception seen_;
  QImage frame_;
  QList<CameraFrameView::Box> boxes_;

  // A view of 640×480 showing the 1280×720 frame: scale 0.5, a 60-pixel band above and below.
  std::unique_ptr<CameraFrameView> makeView() {
    auto view = std::make_unique<CameraFrameView>();
    view->resize(640, 480);
    view->setFrame(frame_, boxes_);
    view->show();
    return view;
  }
  // Where the test expects a box's centre on that view, computed here and not by the view.
  static QPoint expectedCentre(const CameraFrameView::Box& b) {
    const QPointF c = b.rect.center();
    return QPointF(c.x() * 0.5, c.y() * 0.5 + 60).toPoint();
  }
  // The box index a click at image point `p` should find: the smallest box containing it.
  int expectedBoxAt(QPointF p) const {
    int best = -1;
    for (int i = 0; i < boxes_.size(); ++i)
      if (boxes_[i].rect.contains(p) && (best < 0 || boxes_[i].rect.width() * boxes_[i].rect.height() <
                                                         boxes_[best].rect.width() * boxes_[best].rect.height()))
        best = i;
    return best;
  }

 private slots:
  void initTestCase() {
    nesy::test::quiet_offscreen_warnings();
    const world::SceneLoad load = world::load_scene(NESY_RESOURCE_DIR "/scenes/stack.scene.json");
    QVERIFY2(load.ok(), load.error.c_str());
    world_ = load.scene->world;
    // What the pipeline's perceive stage does: render at the D455's size, detect, derive.
    seen_ = pipeline::perceive_world(world_, pipeline::CameraSettings{});
    QVERIFY(seen_.detections.size() >= 4);  // three blocks and the basket
    QVERIFY(!seen_.atoms.atoms.empty());
    frame_ = nesy::widgets::colourImage(seen_.frame.colour);
    QCOMPARE(frame_.size(), QSize(1280, 720));
    for (const perception::Detection& d : seen_.detections) boxes_.push_back(CameraFrameView::boxFromDetection(d));
  }

  void boxesAreWhereTheLetterboxPutsThem() {
    auto view = makeView();
    for (int i = 0; i < boxes_.size(); ++i) {
      const QRectF& r = boxes_[i].rect;
      const QRectF expected(r.x() * 0.5, r.y() * 0.5 + 60, r.width() * 0.5, r.height() * 0.5);
      const QRectF mapped = view->boxInWidget(i);
      QVERIFY2(std::abs(mapped.x() - expected.x()) < 0.01 && std::abs(mapped.y() - expected.y()) < 0.01 &&
                   std::abs(mapped.width() - expected.width()) < 0.01,
               qPrintable(QStringLiteral("box %1").arg(i)));
    }
  }

  void clickOnABoxEmitsItsIndexAndElsewhereNothing() {
    auto view = makeView();
    QSignalSpy clicked(view.get(), &CameraFrameView::boxClicked);
    int tried = 0;
    for (int i = 0; i < boxes_.size(); ++i) {
      if (expectedBoxAt(boxes_[i].rect.center()) != i) continue;  // a smaller box covers its centre
      clicked.clear();
      QTest::mouseClick(view.get(), Qt::LeftButton, {}, expectedCentre(boxes_[i]));
      QCOMPARE(clicked.count(), 1);
      QCOMPARE(clicked.at(0).at(0).toInt(), i);
      QCOMPARE(view->highlighted(), QList<int>{i});
      ++tried;
    }
    QVERIFY(tried >= 3);
    // The letterbox band above the picture, and the picture's top-left corner (the floor).
    QCOMPARE(expectedBoxAt(QPointF(2, 2)), -1);
    clicked.clear();
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, QPoint(320, 20));
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, QPoint(1, 61));
    QCOMPARE(clicked.count(), 0);
    QVERIFY(view->highlighted().isEmpty());
  }

  void renameThroughTheContextMenuAndTheInlineEditor() {
    auto view = makeView();
    QSignalSpy renamed(view.get(), &CameraFrameView::renameRequested);
    const int index = expectedBoxAt(boxes_[0].rect.center());
    QVERIFY(index >= 0);
    sendContextMenu(view.get(), expectedCentre(boxes_[index]));
    QTRY_VERIFY(view->boxMenu()->isVisible());
    // As QMenu does when an item is chosen: close, then trigger.
    view->boxMenu()->hide();
    view->renameAction()->trigger();
    QLineEdit* editor = view->renameEditor();
    QVERIFY(editor->isVisible());
    QCOMPARE(editor->text(), boxes_[index].label);
    QVERIFY(view->rect().contains(editor->geometry()));
    QTest::keyClicks(editor, QStringLiteral("block Q"));  // replaces the selected label
    QTest::keyClick(editor, Qt::Key_Return);
    QCOMPARE(renamed.count(), 1);
    QCOMPARE(renamed.at(0).at(0).toInt(), index);
    QCOMPARE(renamed.at(0).at(1).toString(), QStringLiteral("block Q"));
    QVERIFY(!editor->isVisible());
    // Escape cancels; F2 on the selected box opens the editor too.
    view->setHighlighted(index);
    QTest::keyClick(view.get(), Qt::Key_F2);
    QVERIFY(editor->isVisible());
    QTest::keyClicks(editor, QStringLiteral("nothing"));
    QTest::keyClick(editor, Qt::Key_Escape);
    QVERIFY(!editor->isVisible());
    // Enter on the unchanged label asks for nothing.
    view->beginRename(index);
    QTest::keyClick(editor, Qt::Key_Return);
    QCOMPARE(renamed.count(), 1);
  }

  void deleteThroughTheContextMenuAndTheKeyboard() {
    auto view = makeView();
    QSignalSpy deleted(view.get(), &CameraFrameView::deleteRequested);
    const int last = static_cast<int>(boxes_.size()) - 1;
    const int index = expectedBoxAt(boxes_[last].rect.center());
    QVERIFY(index >= 0);
    sendContextMenu(view.get(), expectedCentre(boxes_[index]));
    QTRY_VERIFY(view->boxMenu()->isVisible());
    view->boxMenu()->hide();
    view->deleteAction()->trigger();
    QCOMPARE(deleted.count(), 1);
    QCOMPARE(deleted.at(0).at(0).toInt(), index);
    // No menu outside a box.
    view->boxMenu()->hide();
    sendContextMenu(view.get(), QPoint(320, 20));
    QVERIFY(!view->boxMenu()->isVisible());
    // Click a box, press Delete.
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, expectedCentre(boxes_[index]));
    QTest::keyClick(view.get(), Qt::Key_Delete);
    QCOMPARE(deleted.count(), 2);
    QCOMPARE(deleted.at(1).at(0).toInt(), index);
  }

  void masksToggleWhenThereAreMasks() {
    CameraDock dock;
    dock.resize(480, 600);
    dock.show();
    QToolButton* masks = dock.masksButton();
    QVERIFY(!masks->isEnabled());  // nothing captured yet
    QCOMPARE(dock.pages()->currentWidget(), static_cast<QWidget*>(dock.view()));
    dock.setPerception(seen_);
    QCOMPARE(dock.pages()->currentWidget(), static_cast<QWidget*>(dock.frameView()));
    QVERIFY(dock.frameView()->hasMasks());  // the colour detector segments what it finds
    QVERIFY(masks->isEnabled());
    QVERIFY(!dock.frameView()->masksShown());
    masks->click();
    QVERIFY(dock.frameView()->masksShown());
    masks->click();
    QVERIFY(!dock.frameView()->masksShown());
    // The simulated frame has depth: the toggle shows it.
    QVERIFY(dock.depthButton()->isEnabled());
    dock.depthButton()->click();
    QVERIFY(dock.frameView()->depthShown());
    // Boxes without masks (what the operator window sets from a reopened session): disabled.
    QList<CameraFrameView::Box> plain = boxes_;
    for (CameraFrameView::Box& b : plain) b.mask = QImage();
    dock.setCaptured(frame_, plain);
    dock.setCapturedDepth(QImage());
    QVERIFY(!masks->isEnabled());
    QVERIFY(!dock.depthButton()->isEnabled());
  }

  void anAtomLightsUpExactlyItsBoxes() {
    CameraDock dock;
    dock.resize(480, 700);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    dock.setPerception(seen_);
    PerceivedAtomsView* atoms = dock.atomsView();
    const auto& perceived = seen_.atoms.atoms;
    QCOMPARE(atoms->atomCount(), static_cast<int>(perceived.size()));
    QCOMPARE(atoms->topLevelItemCount(), static_cast<int>(perceived.size() + seen_.atoms.notes.size()));
    bool sawTwo = false;
    for (int i = 0; i < static_cast<int>(perceived.size()); ++i) {
      QTreeWidgetItem* item = atoms->atomItem(i);
      QCOMPARE(item->text(PerceivedAtomsView::AtomColumn), QString::fromStdString(perceived[i].text));
      QList<int> expected(perceived[i].detections.begin(), perceived[i].detections.end());
      std::sort(expected.begin(), expected.end());
      QStringList labels;
      for (const int d : perceived[i].detections) labels << QString::fromStdString(seen_.detections[d].label);
      if (!labels.isEmpty())
        QCOMPARE(item->text(PerceivedAtomsView::EvidenceColumn), labels.join(QStringLiteral(", ")));
      // A click on the row, as the operator does.
      atoms->scrollToItem(item);
      QTest::mouseClick(atoms->viewport(), Qt::LeftButton, {}, atoms->visualItemRect(item).center());
      QCOMPARE(atoms->selectedItems(), QList<QTreeWidgetItem*>{item});
      QCOMPARE(dock.frameView()->highlighted(), expected);
      sawTwo = sawTwo || expected.size() == 2;
    }
    QVERIFY2(sawTwo, "the stack has an (on a b) atom resting on two boxes");
    // For looking at it: NESY_GUI_SCREENSHOT=/tmp/camera.png writes the dock, masks on.
    if (const QByteArray out = qgetenv("NESY_GUI_SCREENSHOT"); !out.isEmpty()) {
      dock.masksButton()->setChecked(true);
      QVERIFY(dock.grab().save(QString::fromLocal8Bit(out)));
      dock.masksButton()->setChecked(false);
    }
    // Notes are greyed and select nothing.
    for (int i = atoms->atomCount(); i < atoms->topLevelItemCount(); ++i)
      QVERIFY(!(atoms->topLevelItem(i)->flags() & Qt::ItemIsSelectable));
    // Clearing the selection clears the highlight.
    atoms->clearSelection();
    QVERIFY(dock.frameView()->highlighted().isEmpty());
    // A box clicked selects the atoms resting on it.
    const int box = expectedBoxAt(boxes_[0].rect.center());
    dock.frameView()->setHighlighted(box);
    emit dock.frameView()->boxClicked(box);
    for (int i = 0; i < atoms->atomCount(); ++i)
      QCOMPARE(atoms->atomItem(i)->isSelected(),
               std::find(perceived[i].detections.begin(), perceived[i].detections.end(), box) !=
                   perceived[i].detections.end());
    // The same atoms set again (every refresh does) keep the selection.
    const int selected = static_cast<int>(atoms->selectedItems().size());
    QVERIFY(selected > 0);
    QStringList labels;
    for (const auto& b : boxes_) labels << b.label;
    dock.setAtoms(seen_.atoms, labels);
    QCOMPARE(static_cast<int>(atoms->selectedItems().size()), selected);
  }

  void renameAndDeleteAreReEmittedByTheDock() {
    CameraDock dock;
    dock.setPerception(seen_);
    QSignalSpy renamed(&dock, &CameraDock::detectionRenamed);
    QSignalSpy deleted(&dock, &CameraDock::detectionDeleted);
    emit dock.frameView()->renameRequested(1, QStringLiteral("block Z"));
    emit dock.frameView()->deleteRequested(2);
    QCOMPARE(renamed.count(), 1);
    QCOMPARE(renamed.at(0).at(1).toString(), QStringLiteral("block Z"));
    QCOMPARE(deleted.count(), 1);
    QCOMPARE(deleted.at(0).at(0).toInt(), 2);
  }

  void liveFeedRendersTheSceneOffTheUiThread() {
    LiveCameraFeed feed;
    QSignalSpy frames(&feed, &LiveCameraFeed::frameReady);
    feed.start(30);
    spin(100);
    QCOMPARE(frames.count(), 0);  // no source yet: nothing
    feed.stop();
    feed.setWorld(world_);
    QVERIFY(feed.isSimulated());

    nesy::test::GapMeter meter;
    meter.start();
    QElapsedTimer clock;
    clock.start();
    feed.start(30);
    QVERIFY(spinUntil([&] { return frames.count() >= 10; }, 60000));
    const qint64 elapsed = clock.elapsed();
    meter.stop();
    qInfo("live feed: %d frames in %lld ms, measured %.1f fps, %d ticks dropped; largest UI gap %lld ms",
          static_cast<int>(frames.count()), elapsed, feed.measuredFps(), feed.framesDropped(), meter.maxGap());
    QVERIFY2(meter.maxGap() < 100, qPrintable(QStringLiteral("max gap %1 ms").arg(meter.maxGap())));
    QVERIFY(feed.measuredFps() > 0);
    // What the render alone manages here, for choosing the live size (informative).
    qInfo("render alone, D455 noise: %.0f fps at 640x360, %.0f fps at 1280x720",
          perception::measure_render_fps(world_, 640, 360, 20, perception::CameraNoise::d455(1)),
          perception::measure_render_fps(world_, 1280, 720, 10, perception::CameraNoise::d455(1)));

    // The frames are the stack scene: nearer a clean render of it than of the empty table.
    const QImage last = frames.last().at(0).value<QImage>();
    QCOMPARE(last.size(), QSize(LiveCameraFeed::kSimulatedWidth, LiveCameraFeed::kSimulatedHeight));
    world::World empty = world_;
    empty.blocks.clear();
    const QImage stackRender = render(world_, last.width(), last.height());
    const QImage emptyRender = render(empty, last.width(), last.height());
    const double toStack = meanDifference(last, stackRender), toEmpty = meanDifference(last, emptyRender);
    QVERIFY2(toStack < 5 && toStack < toEmpty, qPrintable(QStringLiteral("%1 vs %2").arg(toStack).arg(toEmpty)));

    // A new world while running: later frames show it.
    feed.setWorld(empty);
    const int before = static_cast<int>(frames.count());
    QVERIFY(spinUntil([&] { return frames.count() >= before + 3; }, 30000));
    const QImage now = frames.last().at(0).value<QImage>();
    QVERIFY(meanDifference(now, emptyRender) < meanDifference(now, stackRender));

    feed.stop();
    QVERIFY(!feed.isRunning());
    const int stoppedAt = static_cast<int>(frames.count());
    spin(300);
    QCOMPARE(static_cast<int>(frames.count()), stoppedAt);
  }

  void theDockRunsTheFeedOnlyInLiveModeWhileVisible() {
    CameraDock dock;
    dock.resize(480, 600);
    dock.show();
    QVERIFY(!dock.liveButton()->isEnabled());  // nothing to show live yet
    dock.liveFeed()->setWorld(world_);
    QVERIFY(dock.liveButton()->isEnabled());
    QVERIFY(!dock.liveFeed()->isRunning());
    dock.liveButton()->click();
    QCOMPARE(dock.mode(), CameraDock::Mode::Live);
    QVERIFY(dock.liveFeed()->isRunning());
    QCOMPARE(dock.pages()->currentWidget(), static_cast<QWidget*>(dock.liveView()));
    QVERIFY(spinUntil([&] { return !dock.liveView()->frame().isNull(); }, 30000));
    dock.hide();
    QVERIFY(!dock.liveFeed()->isRunning());
    dock.show();
    QVERIFY(dock.liveFeed()->isRunning());
    dock.capturedButton()->click();
    QCOMPARE(dock.mode(), CameraDock::Mode::Captured);
    QVERIFY(!dock.liveFeed()->isRunning());
    // An atom selected in Live mode goes back to the captured frame, where the boxes are.
    dock.setPerception(seen_);
    dock.setMode(CameraDock::Mode::Live);
    dock.atomsView()->atomItem(0)->setSelected(true);
    QCOMPARE(dock.mode(), CameraDock::Mode::Captured);
  }

  void aRecordedSourceThatEndsStopsTheFeed() {
    // Two still images on disk (what a recorder leaves), read through core's StillImageSource.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string png = pipeline::encode_png(seen_.frame);
    for (const char* name : {"frame_1.png", "frame_2.png"}) {
      std::ofstream out(dir.filePath(QString::fromLatin1(name)).toStdString(), std::ios::binary);
      out.write(png.data(), static_cast<std::streamsize>(png.size()));
    }
    LiveCameraFeed feed;
    feed.setSource(std::make_unique<perception::StillImageSource>(
        perception::StillImageSource::from_directory(dir.path().toStdString(), world_.cell.camera)));
    QVERIFY(!feed.isSimulated());
    QSignalSpy frames(&feed, &LiveCameraFeed::frameReady);
    QSignalSpy failed(&feed, &LiveCameraFeed::sourceFailed);
    feed.start(30);
    QVERIFY(spinUntil([&] { return failed.count() > 0; }, 30000));
    QCOMPARE(frames.count(), 2);
    QCOMPARE(frames.at(0).at(0).value<QImage>().size(), QSize(1280, 720));
    QVERIFY(!feed.isRunning());
    // A video that does not exist does not open, and says which.
    QString error;
    QVERIFY(!feed.openVideo(dir.filePath(QStringLiteral("missing.avi")), world_.cell.camera, &error));
    QVERIFY2(error.contains(QStringLiteral("missing.avi")), qPrintable(error));
    // A new world keeps the recorded source; useSimulated goes back to rendering it.
    feed.setWorld(world_);
    QVERIFY(!feed.isSimulated());
    feed.useSimulated();
    QVERIFY(feed.isSimulated());
    frames.clear();
    feed.start(30);
    QVERIFY(spinUntil([&] { return frames.count() >= 1; }, 30000));
    QCOMPARE(frames.at(0).at(0).value<QImage>().width(), LiveCameraFeed::kSimulatedWidth);
  }
};

QTEST_MAIN(TestCameraDock)
#include "tst_gui_camera_dock.moc"
