#pragma once

#include <QDockWidget>
#include <QElapsedTimer>
#include <QImage>
#include <QList>
#include <QStringList>
#include <functional>

#include "widgets/views/camera_frame_view.h"

class QActionGroup;
class QLabel;
class QMenu;
class QSettings;
class QSplitter;
class QStackedWidget;
class QToolButton;

namespace nesy::perception {
struct PerceivedAtoms;
}
namespace nesy::pipeline {
struct ScenePerception;
}

namespace nesy::widgets {

struct CapturedImages;
class LiveCameraFeed;
class PerceivedAtomsView;
class PlaceholderView;

// The camera dock (docs/operator-window.md, issue 9): the pipeline's captured frame with its detection
// boxes, labels and scores (masks and depth on request), or the live feed; under it the
// atoms perception derived, each with the detections it rests on — selecting one lights up
// its boxes. Renaming or deleting a box is only asked for here (detectionRenamed,
// detectionDeleted): the owner changes the pipeline's detections and sets them again.
// The Source menu picks the live picture's source: the simulated camera, a /dev/video*
// device, a video file (it loops) or a typed device path; the choice is remembered in the
// settings given to restoreLiveSource and reopened at the next start.
class CameraDock : public QDockWidget {
  Q_OBJECT

 public:
  enum class Mode { Captured, Live };

  explicit CameraDock(QWidget* parent = nullptr);

  // The captured frame with its detections, and the hint shown before there is one.
  [[nodiscard]] CameraFrameView* frameView() const { return frame_; }
  [[nodiscard]] PlaceholderView* view() const { return view_; }
  // Whether there is a captured frame to show (else the placeholder, in Captured mode).
  void showFrame(bool shown);
  // frameView()->setFrame and showFrame(!frame.isNull()) in one.
  void setCaptured(QImage frame, QList<CameraFrameView::Box> boxes);
  // The captured frame's depth picture (depthImage in live_camera_feed.h); null = none.
  void setCapturedDepth(QImage depth);
  // `detectionLabels[i]` is detection i's label, for the Evidence column.
  void setAtoms(const perception::PerceivedAtoms& atoms, QStringList detectionLabels);
  // All of the above from images made already (off the UI thread: captured_images.h) and
  // the atoms perceived with them.
  void setCapturedImages(const CapturedImages& images, const perception::PerceivedAtoms& atoms);
  // The same from what the pipeline perceived, converting its images here: for a caller
  // without a worker; the operator window uses setCapturedImages.
  void setPerception(const pipeline::ScenePerception& perception);
  // No captured frame, no atoms (a new session).
  void clearCaptured();
  // The captured frame and its atoms show a cell that has changed since (a dispatch moved
  // it): `why` is said above them and the atoms are greyed out. Empty: they are current.
  void setStale(const QString& why);
  [[nodiscard]] bool isStale() const { return stale_; }
  [[nodiscard]] QLabel* staleBanner() const { return staleBanner_; }

  void setMode(Mode mode);
  [[nodiscard]] Mode mode() const { return mode_; }
  // The live picture: set its world (or a real source) and the dock runs it while Live is
  // shown and the dock is visible.
  [[nodiscard]] LiveCameraFeed* liveFeed() const { return feed_; }
  [[nodiscard]] CameraFrameView* liveView() const { return live_; }
  [[nodiscard]] PerceivedAtomsView* atomsView() const { return atoms_; }
  [[nodiscard]] QStackedWidget* pages() const { return pages_; }

  [[nodiscard]] QToolButton* liveButton() const { return liveButton_; }
  [[nodiscard]] QToolButton* capturedButton() const { return capturedButton_; }
  [[nodiscard]] QToolButton* masksButton() const { return masks_; }
  [[nodiscard]] QToolButton* depthButton() const { return depth_; }

  // The live source. `source` is a device ("/dev/video2", "2") or a video file, "" = the
  // simulated camera (needs a world on liveFeed()). On success it is what the live picture
  // shows and is remembered (restoreLiveSource's settings); on failure the feed keeps what
  // it had, the source label says why, and false.
  bool setLiveSource(const QString& source);
  // What the live picture was opened from ("" = the simulated camera or nothing yet).
  [[nodiscard]] QString liveSource() const { return liveSource_; }
  // Why the last source did not open or stopped ("" after one opened).
  [[nodiscard]] QString liveSourceError() const { return sourceError_; }
  // Remembers the chosen sources in `settings` from now on (it outlives the dock) and
  // reopens the one remembered there — now, or when liveFeed() gets its first world (the
  // scene's camera gives the image size); the simulated camera, with a message, when it no
  // longer opens (the setting stays, for a camera that is only unplugged).
  void restoreLiveSource(QSettings& settings);

  // Replace the Source menu's questions (tests; a kiosk with fixed paths): the chosen video
  // file or device text, "" for cancel.
  using SourceChooser = std::function<QString()>;
  void setVideoFileChooser(SourceChooser chooser) { fileChooser_ = std::move(chooser); }
  void setDevicePathChooser(SourceChooser chooser) { deviceChooser_ = std::move(chooser); }
  // Where the menu looks for videoN devices ("/dev"; tests use a folder of their own).
  void setDeviceDirectory(const QString& directory);

  [[nodiscard]] QToolButton* sourceButton() const { return sourceButton_; }
  // Rebuilt each time it opens (cameras come and go); actions named simulatedSourceAction,
  // videoDeviceAction (one per device, data = its path), noVideoDevicesAction,
  // videoFileSourceAction and devicePathSourceAction.
  [[nodiscard]] QMenu* sourceMenu() const { return sourceMenu_; }
  // The live source's description (LiveCameraFeed::sourceDescription) or why it failed.
  [[nodiscard]] QLabel* sourceLabel() const { return sourceLabel_; }

 signals:
  void detectionRenamed(int index, const QString& newLabel);
  void detectionDeleted(int index);

 protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

 private:
  // The page, the toggles' enabled state and tooltips, and whether the feed runs.
  void updateState();
  // The Source menu's entries for the devices and the source there are now.
  void fillSourceMenu();
  // A menu choice: opened, it is shown live.
  void chooseSource(const QString& source);
  // Opens `source` in the feed, nothing else ("" = the simulated camera).
  bool openSource(const QString& source, QString* error);
  void onSourceFailed(const QString& message);
  void reopenRemembered();
  void updateSourceLabel();

  PlaceholderView* view_ = nullptr;
  CameraFrameView* frame_ = nullptr;
  CameraFrameView* live_ = nullptr;
  PerceivedAtomsView* atoms_ = nullptr;
  LiveCameraFeed* feed_ = nullptr;
  QStackedWidget* pages_ = nullptr;
  QSplitter* splitter_ = nullptr;
  QToolButton* liveButton_ = nullptr;
  QToolButton* capturedButton_ = nullptr;
  QToolButton* masks_ = nullptr;
  QToolButton* depth_ = nullptr;
  QLabel* fpsLabel_ = nullptr;
  QToolButton* sourceButton_ = nullptr;
  QMenu* sourceMenu_ = nullptr;
  QActionGroup* sourceGroup_ = nullptr;  // the menu's entries of now, made anew with them
  QLabel* sourceLabel_ = nullptr;
  QString liveSource_;
  QString sourceError_;
  QString deviceDirectory_ = QStringLiteral("/dev");
  QString lastFile_;  // where the file dialog starts
  QSettings* settings_ = nullptr;
  bool restorePending_ = false;  // restoreLiveSource came before the first world
  SourceChooser fileChooser_;
  SourceChooser deviceChooser_;
  Mode mode_ = Mode::Captured;
  bool captured_ = false;
  bool stale_ = false;
  QLabel* staleBanner_ = nullptr;
  QElapsedTimer fpsShown_;  // the rate label changes twice a second, not per frame
};

}  // namespace nesy::widgets
