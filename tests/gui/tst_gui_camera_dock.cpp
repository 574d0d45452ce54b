// The camera dock (docs/operator-window.md, issue 9) on a real perception run of the stack scene: the
// boxes are where the letterbox puts them and a click finds the box under it; rename and
// delete are asked for through the context menu and the keyboard; masks toggle; an atom
// lights up exactly its detections' boxes; and the live feed renders the scene on its own
// thread — at whatever rate this machine manages — without blocking the UI thread, and
// stops when told. The Source menu opens a real source (a video file, written here as an
// uncompressed AVI, or a device), says why one does not open, remembers the choice in the
// settings for the next start, and a video file loops.
#include <QAction>
#include <QApplication>
#include <QContextMenuEvent>
#include <QDialog>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QSettings>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>

#include "gui/gui_fixture.h"
#include "perception/frame_sources.h"
#include "perception/sim_camera.h"
#include "pipeline/scene_perception.h"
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

// An uncompressed (BGR24) AVI of `colours.size()` single-coloured frames at 30 fps: what
// FFmpeg reads without any encoder here (the GUI tests do not link OpenCV's videoio).
bool writeAvi(const QString& path, int width, int height, const QList<QColor>& colours) {
  const auto frames = static_cast<std::uint32_t>(colours.size());
  const auto frameBytes = static_cast<std::uint32_t>(width * height * 3);  // width*3 % 4 == 0 here
  QByteArray out;
  auto u32 = [&out](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.append(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  auto u16 = [&out](std::uint32_t v) {
    out.append(static_cast<char>(v & 0xff));
    out.append(static_cast<char>((v >> 8) & 0xff));
  };
  auto tag = [&out](const char* fourcc) { out.append(fourcc, 4); };
  auto w = static_cast<std::uint32_t>(width), h = static_cast<std::uint32_t>(height);
  const std::uint32_t strl = 4 + (8 + 56) + (8 + 40), hdrl = 4 + (8 + 56) + (8 + strl);
  const std::uint32_t movi = 4 + frames * (8 + frameBytes), idx1 = 16 * frames;
  tag("RIFF");
  u32(4 + (8 + hdrl) + (8 + movi) + (8 + idx1));
  tag("AVI ");
  tag("LIST");
  u32(hdrl);
  tag("hdrl");
  tag("avih");
  u32(56);
  for (const std::uint32_t v :
       {33333u, 0u, 0u, 0x10u /* has index */, frames, 0u, 1u, frameBytes, w, h, 0u, 0u, 0u, 0u})
    u32(v);
  tag("LIST");
  u32(strl);
  tag("strl");
  tag("strh");
  u32(56);
  tag("vids");
  tag("DIB ");
  u32(0);
  u16(0);
  u16(0);
  for (const std::uint32_t v : {0u, 1u, 30u, 0u, frames, frameBytes, 0xffffffffu, 0u}) u32(v);
  for (const std::uint32_t v : {0u, 0u, w, h}) u16(v);
  tag("strf");
  u32(40);
  u32(40);
  u32(w);
  u32(h);  // positive: rows bottom-up, as a DIB has them
  u16(1);
  u16(24);
  for (const std::uint32_t v : {0u /* BI_RGB */, frameBytes, 0u, 0u, 0u, 0u}) u32(v);
  tag("LIST");
  u32(movi);
  tag("movi");
  for (const QColor& c : colours) {
    tag("00db");
    u32(frameBytes);
    QByteArray pixel;
    pixel.append(static_cast<char>(c.blue())).append(static_cast<char>(c.green())).append(static_cast<char>(c.red()));
    out.append(pixel.repeated(width * height));
  }
  tag("idx1");
  u32(idx1);
  for (std::uint32_t i = 0; i < frames; ++i) {
    tag("00db");
    u32(0x10);                      // a key frame
    u32(4 + i * (8 + frameBytes));  // from the "movi" tag
    u32(frameBytes);
  }
  QFile file(path);
  return file.open(QIODevice::WriteOnly) && file.write(out) == out.size();
}

// Rejects the modal dialog named `objectName` once it is up; `seen` says whether it came.
void rejectWhenUp(const QString& objectName, bool* seen) {
  auto* timer = new QTimer(qApp);
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, timer, [timer, objectName, seen] {
    auto* modal = qobject_cast<QDialog*>(QApplication::activeModalWidget());
    if (modal == nullptr || modal->objectName() != objectName) return;
    timer->stop();
    timer->deleteLater();
    *seen = true;
    modal->reject();
  });
  timer->start();
}

QAction* sourceAction(const CameraDock& dock, const char* name) {
  return dock.sourceMenu()->findChild<QAction*>(QString::fromLatin1(name));
}

QList<QAction*> deviceActions(const CameraDock& dock) {
  QList<QAction*> found;
  for (QAction* a : dock.sourceMenu()->actions())
    if (a->objectName() == QStringLiteral("videoDeviceAction")) found << a;
  return found;
}

}  // namespace

class TestCameraDock : public QObject {
  Q_OBJECT

 private:
  world::World world_;
  pipeline::ScenePerception seen_;
  QImage frame_;
  QList<CameraFrameView::Box> boxes_;
  // The stack scene seen by a 160×90 camera, and a 3-frame video of that size.
  world::World small_;
  QTemporaryDir videoDir_;
  QString video_;
  static constexpr int kVideoFrames = 3;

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

    small_ = world_;
    world::CameraIntrinsics& k = small_.cell.camera.intrinsics;
    k.width = 160;
    k.height = 90;
    k.fx = k.fy = 80;
    k.cx = 80;
    k.cy = 45;
    QVERIFY(videoDir_.isValid());
    video_ = videoDir_.filePath(QStringLiteral("clip.avi"));
    QVERIFY(writeAvi(video_, 160, 90, {Qt::red, Qt::green, Qt::blue}));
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
    nesy::test::spin(100);
    QCOMPARE(frames.count(), 0);  // no source yet: nothing
    feed.stop();
    feed.setWorld(world_);
    QVERIFY(feed.isSimulated());

    nesy::test::GapMeter meter;
    meter.start();
    QElapsedTimer clock;
    clock.start();
    feed.start(30);
    QVERIFY(nesy::test::spin_until([&] { return frames.count() >= 10; }, 60000));
    const qint64 elapsed = clock.elapsed();
    meter.stop();
    qInfo("live feed: %d frames in %lld ms, measured %.1f fps, %d ticks dropped; largest UI gap %lld ms",
          static_cast<int>(frames.count()), elapsed, feed.measuredFps(), feed.framesDropped(), meter.maxGap());
    // The gap is printed, not asserted: the responsiveness bar is tst_gui_pipeline's (a slow
    // LLM call, a long search), measured alone; here the machine's load would decide it.
    QVERIFY(meter.ticks() > 0);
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
    QVERIFY(nesy::test::spin_until([&] { return frames.count() >= before + 3; }, 30000));
    const QImage now = frames.last().at(0).value<QImage>();
    QVERIFY(meanDifference(now, emptyRender) < meanDifference(now, stackRender));

    feed.stop();
    QVERIFY(!feed.isRunning());
    const int stoppedAt = static_cast<int>(frames.count());
    nesy::test::spin(300);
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
    QVERIFY(nesy::test::spin_until([&] { return !dock.liveView()->frame().isNull(); }, 30000));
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
    QVERIFY(nesy::test::spin_until([&] { return failed.count() > 0; }, 30000));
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
    QVERIFY(nesy::test::spin_until([&] { return frames.count() >= 1; }, 30000));
    QCOMPARE(frames.at(0).at(0).value<QImage>().width(), LiveCameraFeed::kSimulatedWidth);
  }

  void theSourceMenuListsTheDevicesThereAre() {
    CameraDock dock;
    QVERIFY(!sourceAction(dock, "simulatedSourceAction")->isEnabled());  // no scene yet
    dock.liveFeed()->setWorld(small_);
    QTemporaryDir none, some;
    dock.setDeviceDirectory(none.path());
    QVERIFY(sourceAction(dock, "simulatedSourceAction")->isEnabled());
    QVERIFY(sourceAction(dock, "simulatedSourceAction")->isChecked());
    QAction* noDevices = sourceAction(dock, "noVideoDevicesAction");
    QVERIFY(noDevices != nullptr);
    QVERIFY(!noDevices->isEnabled());
    QVERIFY(deviceActions(dock).isEmpty());
    QVERIFY(sourceAction(dock, "videoFileSourceAction")->isEnabled());
    QVERIFY(sourceAction(dock, "devicePathSourceAction")->isEnabled());
    // Plain files stand in for device nodes: listed in number order, others left out.
    for (const char* name : {"video10", "video2", "video0", "vbi0", "videox"}) {
      QFile f(some.filePath(QString::fromLatin1(name)));
      QVERIFY(f.open(QIODevice::WriteOnly));
    }
    dock.setDeviceDirectory(some.path());
    QStringList listed;
    for (QAction* a : deviceActions(dock)) listed << a->data().toString();
    const QDir d(some.path());
    QCOMPARE(listed, QStringList({d.filePath(QStringLiteral("video0")), d.filePath(QStringLiteral("video2")),
                                  d.filePath(QStringLiteral("video10"))}));
    QVERIFY(sourceAction(dock, "noVideoDevicesAction") == nullptr);
    // Such a "device" does not open: the feed stays on the simulated camera and says why.
    deviceActions(dock).first()->trigger();
    QVERIFY(dock.liveFeed()->isSimulated());
    QVERIFY2(dock.liveSourceError().contains(listed.first()), qPrintable(dock.liveSourceError()));
    // The menu is made anew when it opens; the simulated camera is still the one checked.
    emit dock.sourceMenu()->aboutToShow();
    QVERIFY(sourceAction(dock, "simulatedSourceAction")->isChecked());
    QVERIFY(!deviceActions(dock).first()->isChecked());
  }

  void aChosenVideoFileIsShownLiveAndLoops() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    CameraDock dock;
    dock.resize(480, 600);
    dock.show();
    dock.liveFeed()->setWorld(small_);
    dock.restoreLiveSource(settings);  // nothing remembered: the simulated camera
    QVERIFY(dock.liveFeed()->isSimulated());
    QCOMPARE(dock.sourceLabel()->text(), dock.liveFeed()->sourceDescription());
    int asked = 0;
    dock.setVideoFileChooser([&] {
      ++asked;
      return video_;
    });
    sourceAction(dock, "videoFileSourceAction")->trigger();
    QCOMPARE(asked, 1);
    LiveCameraFeed* feed = dock.liveFeed();
    QVERIFY(!feed->isSimulated());
    QCOMPARE(dock.liveSource(), video_);
    QVERIFY(dock.liveSourceError().isEmpty());
    QVERIFY2(feed->sourceDescription().contains(video_), qPrintable(feed->sourceDescription()));
    QCOMPARE(dock.sourceLabel()->text(), feed->sourceDescription());
    QVERIFY(dock.sourceLabel()->toolTip().contains(video_));
    QVERIFY(dock.liveButton()->toolTip().contains(video_));
    QCOMPARE(settings.value(QStringLiteral("camera/liveSource")).toString(), video_);
    // Chosen to be watched: the dock shows it live, and the video has no depth.
    QCOMPARE(dock.mode(), CameraDock::Mode::Live);
    QVERIFY(feed->isRunning());
    QVERIFY(!dock.depthButton()->isEnabled());

    // Frames come past the file's end: it starts over instead of stopping the feed.
    QSignalSpy frames(feed, &LiveCameraFeed::frameReady);
    QSignalSpy failed(feed, &LiveCameraFeed::sourceFailed);
    QVERIFY(
        nesy::test::spin_until([&] { return frames.count() >= 3 * kVideoFrames + 1 || failed.count() > 0; }, 60000));
    QCOMPARE(failed.count(), 0);
    QVERIFY(frames.count() > 3 * kVideoFrames);
    QVERIFY(feed->isRunning());
    QVERIFY(!feed->isSimulated());
    QCOMPARE(dock.liveView()->frame().size(), QSize(160, 90));
    QCOMPARE(frames.last().at(0).value<QImage>().size(), QSize(160, 90));

    // The menu checks nothing but the file now; back to the simulated camera.
    emit dock.sourceMenu()->aboutToShow();
    QVERIFY(!sourceAction(dock, "simulatedSourceAction")->isChecked());
    sourceAction(dock, "simulatedSourceAction")->trigger();
    QVERIFY(feed->isSimulated());
    QVERIFY(dock.liveSource().isEmpty());
    QCOMPARE(settings.value(QStringLiteral("camera/liveSource")).toString(), QString());
    QCOMPARE(dock.sourceLabel()->text(), feed->sourceDescription());
    frames.clear();
    QVERIFY(nesy::test::spin_until([&] { return frames.count() >= 1; }, 30000));
    QCOMPARE(frames.last().at(0).value<QImage>().width(), LiveCameraFeed::kSimulatedWidth);
  }

  void aSourceThatDoesNotOpenLeavesTheFeedAsItWas() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    CameraDock dock;
    dock.liveFeed()->setWorld(small_);
    dock.restoreLiveSource(settings);
    const QString missing = dir.filePath(QStringLiteral("missing.avi"));
    QString answer = missing;
    dock.setVideoFileChooser([&] { return answer; });
    sourceAction(dock, "videoFileSourceAction")->trigger();
    QVERIFY(dock.liveFeed()->isSimulated());
    QVERIFY(dock.liveSource().isEmpty());
    QCOMPARE(dock.mode(), CameraDock::Mode::Captured);  // not switched to a picture that is not there
    QVERIFY2(dock.liveSourceError().contains(missing), qPrintable(dock.liveSourceError()));
    QVERIFY(dock.sourceLabel()->text().contains(missing));
    QVERIFY(dock.sourceLabel()->toolTip().contains(missing));
    QVERIFY(dock.sourceLabel()->toolTip().contains(dock.liveFeed()->sourceDescription()));
    QVERIFY(!settings.contains(QStringLiteral("camera/liveSource")));
    // A file of another size than the scene's camera is refused when chosen, too.
    answer = video_;
    CameraDock large;
    large.liveFeed()->setWorld(world_);  // 1280×720
    large.setVideoFileChooser([&] { return answer; });
    sourceAction(large, "videoFileSourceAction")->trigger();
    QVERIFY(large.liveFeed()->isSimulated());
    QVERIFY2(large.liveSourceError().contains(QStringLiteral("160x90")), qPrintable(large.liveSourceError()));

    // On a real source, a failed choice keeps the real one.
    QVERIFY(dock.setLiveSource(video_));
    QVERIFY(dock.liveSourceError().isEmpty());
    answer = missing;
    sourceAction(dock, "videoFileSourceAction")->trigger();
    QVERIFY(!dock.liveFeed()->isSimulated());
    QCOMPARE(dock.liveSource(), video_);
    QVERIFY(!dock.liveSourceError().isEmpty());
    QCOMPARE(settings.value(QStringLiteral("camera/liveSource")).toString(), video_);
    // A typed device: cancelled asks nothing; one that is not there says which.
    QString typed;
    dock.setDevicePathChooser([&] { return typed; });
    const QString before = dock.liveSourceError();
    sourceAction(dock, "devicePathSourceAction")->trigger();
    QCOMPARE(dock.liveSourceError(), before);
    typed = QStringLiteral("/dev/video987");
    sourceAction(dock, "devicePathSourceAction")->trigger();
    QVERIFY2(dock.liveSourceError().contains(QStringLiteral("987")), qPrintable(dock.liveSourceError()));
    QCOMPARE(dock.liveSource(), video_);
  }

  void withoutAChooserTheDialogsAskAndCancelChangesNothing() {
    CameraDock dock;
    dock.resize(480, 600);
    dock.show();
    dock.liveFeed()->setWorld(small_);
    bool fileAsked = false, deviceAsked = false;
    rejectWhenUp(QStringLiteral("videoFileDialog"), &fileAsked);
    sourceAction(dock, "videoFileSourceAction")->trigger();
    QVERIFY(fileAsked);
    rejectWhenUp(QStringLiteral("videoDeviceDialog"), &deviceAsked);
    sourceAction(dock, "devicePathSourceAction")->trigger();
    QVERIFY(deviceAsked);
    QVERIFY(dock.liveFeed()->isSimulated());
    QVERIFY(dock.liveSourceError().isEmpty());
    QCOMPARE(dock.mode(), CameraDock::Mode::Captured);
    // Alt+S opens the Source menu (closed here once it is up: it runs a loop of its own).
    dock.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&dock));
    bool menuShown = false;
    QTimer poll;
    poll.setInterval(10);
    connect(&poll, &QTimer::timeout, &dock, [&] {
      if (!dock.sourceMenu()->isVisible()) return;
      menuShown = true;
      dock.sourceMenu()->hide();
    });
    poll.start();
    QTest::keyClick(&dock, Qt::Key_S, Qt::AltModifier);
    QVERIFY(nesy::test::spin_until([&] { return menuShown; }, 5000));
  }

  void theRememberedSourceIsReopenedAtStart() {
    QTemporaryDir dir;
    const QString clip = dir.filePath(QStringLiteral("clip.avi"));
    QVERIFY(QFile::copy(video_, clip));
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    {
      CameraDock first;
      first.liveFeed()->setWorld(small_);
      first.restoreLiveSource(settings);
      QVERIFY(first.setLiveSource(clip));
    }
    QCOMPARE(settings.value(QStringLiteral("camera/liveSource")).toString(), clip);
    {
      // The window's order: the settings before the first scene; it opens with the scene's camera.
      CameraDock next;
      next.restoreLiveSource(settings);
      QVERIFY(!next.liveFeed()->hasSource());
      next.liveFeed()->setWorld(small_);
      QVERIFY(!next.liveFeed()->isSimulated());
      QCOMPARE(next.liveSource(), clip);
      QVERIFY(next.liveFeed()->sourceDescription().contains(clip));
      QVERIFY(next.liveSourceError().isEmpty());
    }
    {
      CameraDock withScene;
      withScene.liveFeed()->setWorld(small_);
      withScene.restoreLiveSource(settings);
      QVERIFY(!withScene.liveFeed()->isSimulated());
      QCOMPARE(withScene.liveSource(), clip);
    }
    // Gone since: the simulated camera, saying so; the setting stays for when it is back.
    QVERIFY(QFile::remove(clip));
    CameraDock gone;
    gone.liveFeed()->setWorld(small_);
    gone.restoreLiveSource(settings);
    QVERIFY(gone.liveFeed()->isSimulated());
    QVERIFY(gone.liveSource().isEmpty());
    QVERIFY2(gone.liveSourceError().contains(clip), qPrintable(gone.liveSourceError()));
    QVERIFY(gone.sourceLabel()->text().contains(clip));
    QCOMPARE(settings.value(QStringLiteral("camera/liveSource")).toString(), clip);
  }
};

QTEST_MAIN(TestCameraDock)
#include "tst_gui_camera_dock.moc"
