#include "widgets/captured_images.h"

#include "perception/detection.h"
#include "pipeline/scene_perception.h"
#include "widgets/live_camera_feed.h"

namespace nesy::widgets {

QStringList CapturedImages::labels() const {
  QStringList out;
  for (const CameraFrameView::Box& b : boxes) out << b.label;
  return out;
}

CapturedImages capturedImages(const pipeline::ScenePerception& perception, int perceiveAttempt) {
  CapturedImages images;
  images.colour = colourImage(perception.frame.colour);
  images.depth = depthImage(perception.frame.depth);
  return withDetections(std::move(images), perception.detections, perceiveAttempt);
}

CapturedImages withDetections(CapturedImages images, const std::vector<perception::Detection>& detections,
                              int perceiveAttempt) {
  images.perceiveAttempt = perceiveAttempt;
  images.boxes.clear();
  for (const perception::Detection& d : detections) images.boxes.push_back(CameraFrameView::boxFromDetection(d));
  images.maskOverlay = CameraFrameView::maskOverlay(images.colour.size(), images.boxes);
  return images;
}

}  // namespace nesy::widgets
