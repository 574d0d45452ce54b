// VideoSource (frame_sources.h): the only translation unit that needs opencv_videoio, so the
// rest of perception builds against the slim OpenCV subset.

#include <fmt/format.h>

#include <chrono>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <system_error>

#include "perception/frame_sources.h"

namespace nesy::perception {

struct VideoSource::Impl {
  cv::VideoCapture capture;
  world::Camera camera;
  VideoOptions options;
  bool is_device = false;
  std::string name;  // "video device 0", "video file clip.avi"
  std::string source;
  std::vector<std::filesystem::path> depth_files;
  std::size_t index = 0;
  std::chrono::steady_clock::time_point opened = std::chrono::steady_clock::now();

  void load_depth_list() {
    if (options.depth_directory) depth_files = numbered_files(*options.depth_directory, {".png"});
  }
};

VideoSource::VideoSource(int device, world::Camera camera, VideoOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& v = *impl_;
  v.camera = std::move(camera);
  v.options = std::move(options);
  v.is_device = true;
  v.name = fmt::format("video device {}", device);
  v.source = fmt::format("video:{}", device);
  v.load_depth_list();
  // Asked for before the first frame: most drivers pick their size when streaming starts.
  const std::vector<int> params{cv::CAP_PROP_FRAME_WIDTH, v.camera.intrinsics.width, cv::CAP_PROP_FRAME_HEIGHT,
                                v.camera.intrinsics.height};
  bool opened = false;
  try {
    // V4L2 only: a cell's cameras (UVC webcams, a RealSense's colour stream) are V4L2
    // devices on Linux, and probing every backend (GStreamer, FireWire through libusb) is
    // slow and leaks inside those libraries.
    opened = v.capture.open(device, cv::CAP_V4L2, params);
  } catch (const cv::Exception&) {
    opened = false;
  }
  if (!opened) throw std::runtime_error(fmt::format("{} does not open", v.name));
}

VideoSource::VideoSource(const std::filesystem::path& file, world::Camera camera, VideoOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& v = *impl_;
  v.camera = std::move(camera);
  v.options = std::move(options);
  v.name = "video file " + file.string();
  v.source = "video:" + file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw std::runtime_error(v.name + ": no such file");
  v.load_depth_list();
  bool opened = false;
  try {
    // FFmpeg reads every container a cell records (AVI, MP4, MKV); probing every backend
    // would load GStreamer's plugins, which open FireWire cameras through libusb for a file.
    opened = v.capture.open(file.string(), cv::CAP_FFMPEG);
  } catch (const cv::Exception&) {
    opened = false;
  }
  if (!opened) throw std::runtime_error(v.name + ": cannot be opened (no video backend reads it)");
}

VideoSource::~VideoSource() = default;
VideoSource::VideoSource(VideoSource&&) noexcept = default;
VideoSource& VideoSource::operator=(VideoSource&&) noexcept = default;

std::optional<Frame> VideoSource::next() {
  Impl& v = *impl_;
  cv::Mat image;
  bool got = false;
  try {
    got = v.capture.read(image);
  } catch (const cv::Exception&) {
    throw std::runtime_error(fmt::format("{}: frame {} cannot be read", v.name, v.index));
  }
  if (!got || image.empty()) {
    if (v.is_device) throw std::runtime_error(fmt::format("{} delivered no frame (disconnected?)", v.name));
    return std::nullopt;  // the end of the file
  }
  Frame frame;
  if (image.type() == CV_8UC1)
    cv::cvtColor(image, frame.colour, cv::COLOR_GRAY2BGR);
  else if (image.type() == CV_8UC4)
    cv::cvtColor(image, frame.colour, cv::COLOR_BGRA2BGR);
  else if (image.type() == CV_8UC3)
    frame.colour = image;
  else
    throw std::runtime_error(fmt::format("{}: frame {} is not 8-bit colour", v.name, v.index));

  std::string depth_name;
  if (v.options.depth_directory) {
    if (v.index >= v.depth_files.size())
      throw std::runtime_error(fmt::format("{}: frame {} has no depth image; {} holds {}", v.name, v.index,
                                           v.options.depth_directory->string(), v.depth_files.size()));
    depth_name = "depth image " + v.depth_files[v.index].string();
    frame.depth = read_depth_image(v.depth_files[v.index], v.options.depth_scale);
  }
  if (const auto problem = frame_size_problem(frame.colour, fmt::format("{} frame {}", v.name, v.index), frame.depth,
                                              depth_name, v.camera))
    throw std::runtime_error(*problem);
  frame.intrinsics = v.camera.intrinsics;
  frame.camera_pose = v.camera.pose;
  frame.timestamp = v.is_device ? std::chrono::duration<double>(std::chrono::steady_clock::now() - v.opened).count()
                                : v.capture.get(cv::CAP_PROP_POS_MSEC) / 1000.0;
  frame.simulated = false;
  frame.source = v.source;
  ++v.index;
  return frame;
}

std::string VideoSource::describe() const {
  const Impl& v = *impl_;
  std::string text = "video: " + v.name.substr(6);  // "device 0" / "file clip.avi"
  if (v.options.depth_directory) text += ", depth from " + v.options.depth_directory->string();
  return text;
}

}  // namespace nesy::perception
