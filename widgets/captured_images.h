#pragma once

#include <QImage>
#include <QList>
#include <QStringList>
#include <vector>

#include "widgets/views/camera_frame_view.h"

namespace nesy::perception {
struct Detection;
}
namespace nesy::pipeline {
struct ScenePerception;
}

namespace nesy::widgets {

// What the camera dock draws of one perception, as Qt images. Converting a 1280×720 frame,
// its depth and every detection's mask takes 20–30 ms, too long for the UI thread at the
// end of a stage: PipelineController makes these on its worker, and the dock only assigns
// them. Pure functions of their arguments, so any thread may call them.
struct CapturedImages {
  int perceiveAttempt = 0;  // the session's perceive attempt they show; 0 = none
  QImage colour;            // RGB32
  QImage depth;             // Grayscale8, or null
  QList<CameraFrameView::Box> boxes;
  QImage maskOverlay;  // CameraFrameView::maskOverlay of the boxes

  [[nodiscard]] QStringList labels() const;
};

[[nodiscard]] CapturedImages capturedImages(const pipeline::ScenePerception& perception, int perceiveAttempt);

// The same frame with other detections (an operator's rename or delete): the colour and
// depth images are kept, the boxes and their overlay made again.
[[nodiscard]] CapturedImages withDetections(CapturedImages images, const std::vector<perception::Detection>& detections,
                                            int perceiveAttempt);

}  // namespace nesy::widgets
