#pragma once

// Frame sources that see rather than render (README "Layout" core/perception): still images
// with optional depth (what a RealSense recorder or `rs-save-to-disk` leaves on disk) and
// OpenCV video — a device or a file, colour only, optionally paired with recorded depth.
// The intrinsics and camera pose are the scene's world::Camera: files carry none, and the
// frame is only useful where the scene says the camera is.
//
// Errors are one-line std::runtime_errors naming the file or device; the constructors fail
// for what can be known early (missing files, a device that does not open), next() for the
// rest (an unreadable image, depth of another size).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perception/frame.h"
#include "perception/frame_files.h"
#include "world/cell.h"

namespace nesy::perception {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame, or nullopt when the source has no more (the end of a sequence or a
  // file). Throws std::runtime_error when a frame is there but cannot be used.
  [[nodiscard]] virtual std::optional<Frame> next() = 0;
  // One line for logs and the session: "images: 3 frames in shots/", "video: device 0".
  [[nodiscard]] virtual std::string describe() const = 0;
};

// A colour image and, optionally, its depth image of the same size.
struct ImagePair {
  std::filesystem::path colour;
  std::optional<std::filesystem::path> depth;
};

struct StillImageOptions {
  double depth_scale = kMillimetreDepthScale;  // metres per depth unit
  bool loop = false;                           // start over at the end, for a camera that never stops
  double frame_period_seconds = 1.0 / 30;      // frame n's timestamp is n × this
};

class StillImageSource final : public FrameSource {
 public:
  // Throws when `pairs` is empty or a named file does not exist.
  StillImageSource(std::vector<ImagePair> pairs, world::Camera camera, StillImageOptions options = {});

  // The numbered pairs in `directory`: each `NAME.png`/`.jpg`/`.jpeg` is a colour image,
  // `NAME_depth.png` its depth (optional, per frame), in the order of the last number in
  // NAME (frame_2 before frame_10). Throws for a missing or empty directory and for a
  // depth image without its colour image.
  [[nodiscard]] static StillImageSource from_directory(const std::filesystem::path& directory, world::Camera camera,
                                                       StillImageOptions options = {});

  [[nodiscard]] std::optional<Frame> next() override;
  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] const std::vector<ImagePair>& pairs() const { return pairs_; }

 private:
  std::vector<ImagePair> pairs_;
  world::Camera camera_;
  StillImageOptions options_;
  std::size_t next_ = 0;
  std::size_t produced_ = 0;
  std::string described_;
};

struct VideoOptions {
  // Numbered 16-bit depth PNGs (numbered_files order); the n-th pairs with the n-th video
  // frame. Running out of depth before the video ends is an error, not a silent stop.
  std::optional<std::filesystem::path> depth_directory;
  double depth_scale = kMillimetreDepthScale;
};

// Colour from cv::VideoCapture. A device is asked for the camera's image size; frames of
// another size are an error (the intrinsics would not fit them).
class VideoSource final : public FrameSource {
 public:
  VideoSource(int device, world::Camera camera, VideoOptions options = {});
  VideoSource(const std::filesystem::path& file, world::Camera camera, VideoOptions options = {});
  ~VideoSource() override;
  VideoSource(VideoSource&&) noexcept;
  VideoSource& operator=(VideoSource&&) noexcept;

  [[nodiscard]] std::optional<Frame> next() override;
  [[nodiscard]] std::string describe() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Frame-sized colour and depth images agree with the camera, or the one-line reason not.
[[nodiscard]] std::optional<std::string> frame_size_problem(const cv::Mat& colour, const std::string& colour_name,
                                                            const cv::Mat& depth, const std::string& depth_name,
                                                            const world::Camera& camera);

}  // namespace nesy::perception
