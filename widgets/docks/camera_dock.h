#pragma once

#include <QDockWidget>
#include <QElapsedTimer>
#include <QImage>
#include <QList>
#include <QStringList>

#include "widgets/views/camera_frame_view.h"

class QLabel;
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

// The camera dock (DESIGN.md §6, issue 9): the pipeline's captured frame with its detection
// boxes, labels and scores (masks and depth on request), or the live feed; under it the
// atoms perception derived, each with the detections it rests on — selecting one lights up
// its boxes. Renaming or deleting a box is only asked for here (detectionRenamed,
// detectionDeleted): the owner changes the pipeline's detections and sets them again.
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

 signals:
  void detectionRenamed(int index, const QString& newLabel);
  void detectionDeleted(int index);

 protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

 private:
  // The page, the toggles' enabled state and tooltips, and whether the feed runs.
  void updateState();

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
  Mode mode_ = Mode::Captured;
  bool captured_ = false;
  QElapsedTimer fpsShown_;  // the rate label changes twice a second, not per frame
};

}  // namespace nesy::widgets
