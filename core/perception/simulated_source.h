#pragma once

// The simulated camera behind the FrameSource interface (frame_sources.h), so the pipeline
// and the GUI's camera dock take frames the same way from a render, a recording or a device.
// Each next() renders the world as the provider says it is now (the scene's, or the
// simulated executor's while it runs) and never runs out.

#include <functional>
#include <optional>
#include <string>

#include "perception/frame_sources.h"
#include "perception/sim_camera.h"
#include "world/world.h"

namespace nesy::perception {

class SimulatedSource final : public FrameSource {
 public:
  using WorldProvider = std::function<world::World()>;
  // What else is in view now (the arms' links, held blocks); none by default.
  using RequestProvider = std::function<RenderRequest()>;

  SimulatedSource(WorldProvider world, SimulatedCameraOptions options = {}, RequestProvider request = {},
                  double frame_period_seconds = 1.0 / 30);

  [[nodiscard]] std::optional<Frame> next() override;
  [[nodiscard]] std::string describe() const override;  // "simulated: 640x360, noise on"
  // The ground truth of the last frame (instance ids, see RenderedFrame).
  [[nodiscard]] const cv::Mat& last_instances() const { return instances_; }

 private:
  WorldProvider world_;
  RequestProvider request_;
  SimulatedCamera camera_;
  double period_;
  long frames_ = 0;
  cv::Mat instances_;
};

}  // namespace nesy::perception
