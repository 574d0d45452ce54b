#include "perception/simulated_source.h"

#include <fmt/format.h>

#include <stdexcept>

namespace nesy::perception {

SimulatedSource::SimulatedSource(WorldProvider world, SimulatedCameraOptions options, RequestProvider request,
                                 double frame_period_seconds)
    : world_(std::move(world)), request_(std::move(request)), camera_(options), period_(frame_period_seconds) {
  if (!world_) throw std::invalid_argument("a simulated camera needs a world to look at");
  if (!(period_ > 0)) throw std::invalid_argument("the frame period must be positive");
}

std::optional<Frame> SimulatedSource::next() {
  RenderRequest request = request_ ? request_() : RenderRequest{};
  request.timestamp = static_cast<double>(frames_++) * period_;
  RenderedFrame rendered = camera_.render(world_(), request);
  instances_ = rendered.instances;
  return std::move(rendered.frame);
}

std::string SimulatedSource::describe() const {
  const SimulatedCameraOptions& o = camera_.options();
  const std::string size = o.width > 0 ? fmt::format("{}x{}", o.width, o.height) : "the scene camera's size";
  return fmt::format("simulated: {}, noise {}", size, o.noise.any() ? "on" : "off");
}

}  // namespace nesy::perception
