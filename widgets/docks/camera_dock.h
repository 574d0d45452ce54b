#pragma once

#include <QDockWidget>

class QToolButton;

namespace nesy::widgets {

class CameraFrameView;
class PlaceholderView;

// The camera feed with detection boxes and labels (DESIGN.md §6), with the masks and depth
// toggles. A placeholder until perception is wired: the toggles exist but are disabled.
class CameraDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit CameraDock(QWidget* parent = nullptr);

  [[nodiscard]] PlaceholderView* view() const { return view_; }
  // The captured frame with its detections; shown in place of the placeholder once set.
  [[nodiscard]] CameraFrameView* frameView() const { return frame_; }
  void showFrame(bool shown);
  [[nodiscard]] QToolButton* masksButton() const { return masks_; }
  [[nodiscard]] QToolButton* depthButton() const { return depth_; }

 private:
  PlaceholderView* view_ = nullptr;
  CameraFrameView* frame_ = nullptr;
  QToolButton* masks_ = nullptr;
  QToolButton* depth_ = nullptr;
};

}  // namespace nesy::widgets
