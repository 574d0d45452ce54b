#pragma once

// The simulated RGB-D camera (README "Layout" core/perception, issue 7): renders a world from
// its cell's camera into a Frame, with the rendered ground truth a benchmark scores against.
// A small z-buffered rasteriser of flat-shaded convex faces — the scene is boxes seen from
// above, so nothing heavier is needed, and it runs without a GPU or Qt. docs/perception.md
// ("Simulated camera") describes the picture: colours, markings, shading, noise.

#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "perception/frame.h"
#include "world/geometry.h"
#include "world/world.h"

namespace nesy::perception {

// Something else in view, in world coordinates: the executor passes the arms' links this
// way, so perception needs nothing from core/robot.
struct RenderShape {
  enum class Kind { Box, Cylinder };
  Kind kind = Kind::Box;
  world::Pose pose;  // centre; a cylinder's axis is its local z
  world::Vec3 size;  // box: edge lengths along its own axes; cylinder: x = diameter, z = length
  cv::Scalar bgr{128, 128, 128};
};

// Sensor imperfections; all off by default, so a plain render is exact ground truth.
struct CameraNoise {
  double depth_sigma = 0;    // metres, Gaussian, added to every valid reading (a D455: ~1–2 mm at 1 m)
  double depth_dropout = 0;  // fraction of readings set to 0 ("no reading"), 0…1
  double colour_sigma = 0;   // 8-bit levels, Gaussian per pixel and channel
  int blur_kernel = 0;       // Gaussian blur of the colour image, odd kernel size; < 3 = off
  std::uint64_t seed = 0;    // the same seed gives the same sequence of frames
  [[nodiscard]] bool any() const {
    return depth_sigma > 0 || depth_dropout > 0 || colour_sigma > 0 || blur_kernel >= 3;
  }
  // A RealSense D455 at about 1 m: what the perception benchmark and the pipeline simulate.
  [[nodiscard]] static CameraNoise d455(std::uint64_t seed = 0) noexcept {
    CameraNoise n;
    n.depth_sigma = 0.0015;
    n.depth_dropout = 0.005;
    n.colour_sigma = 2;
    n.blur_kernel = 3;
    n.seed = seed;
    return n;
  }
};

struct SimulatedCameraOptions {
  int width = 0;  // output size; 0 = the cell camera's (1280×720). Intrinsics scale with it.
  int height = 0;
  CameraNoise noise;
  bool section_ids = true;      // write "t1" … beside each section's outline
  bool instance_sides = false;  // instance image: also a block's visible sides, not only its top
};

// What one render shows besides the world's own blocks and basket.
struct RenderRequest {
  std::vector<RenderShape> shapes;
  // Where held blocks are (their centre pose); a held block not listed is not drawn.
  std::map<std::string, world::Pose, std::less<>> held;
  double timestamp = 0;  // copied into the frame
};

// Instance values other than blocks (block i of world.blocks is i + 1).
inline constexpr std::uint16_t kBasketInstance = 0xFFFF;
inline constexpr std::uint16_t kShapeInstance = 0xFFFE;

struct RenderedFrame {
  Frame frame;
  // CV_16UC1, frame-sized, noise-free: 0 = table, floor or nothing; i + 1 = the visible top
  // face of world.blocks[i] (and its sides with instance_sides); kBasketInstance; kShapeInstance.
  cv::Mat instances;
};

// Not thread-safe (it owns the noise generator); use one per thread.
class SimulatedCamera {
 public:
  explicit SimulatedCamera(SimulatedCameraOptions options = {});

  [[nodiscard]] RenderedFrame render(const world::World& world, const RenderRequest& request = {});
  [[nodiscard]] const SimulatedCameraOptions& options() const { return options_; }
  // Restart the noise sequence (a benchmark run that must repeat frame for frame).
  void reseed(std::uint64_t seed);

 private:
  SimulatedCameraOptions options_;
  cv::RNG rng_;
  // Image buffers kept between frames: fresh ones cost more in page faults than the render
  // itself at 1280×720. One is reused only once no caller holds the previous frame's.
  cv::Mat colour_, depth_, surface_, instances_;
};

// Renders `frames` frames of `world` at width×height (after one warm-up) and returns
// frames per second; the lead's benchmark reports it. Timing only — nothing is checked.
[[nodiscard]] double measure_render_fps(const world::World& world, int width, int height, int frames,
                                        const CameraNoise& noise = {});

// The colour table: block colour word → the BGR of a top face on the table, lit straight on.
struct ColourEntry {
  std::string_view word;
  cv::Scalar bgr;
};
[[nodiscard]] std::span<const ColourEntry> block_colour_table();
// Case-insensitive lookup ("Red" = "red"); nullopt for a word not in the table.
[[nodiscard]] std::optional<cv::Scalar> block_colour_bgr(std::string_view word);
// What a block of `word` is drawn in: the table's entry, or kUnknownBlockColour.
[[nodiscard]] cv::Scalar render_colour(std::string_view word);

inline const cv::Scalar kUnknownBlockColour{190, 190, 190};
inline const cv::Scalar kLetterColour{25, 25, 25};
inline const cv::Scalar kTableColour{120, 128, 134};
inline const cv::Scalar kMarkingColour{70, 72, 74};
inline const cv::Scalar kBasketColour{70, 80, 92};
inline const cv::Scalar kFloorColour{60, 60, 60};

}  // namespace nesy::perception
