#include "perception/frame_sources.h"

#include <fmt/format.h>

#include <map>
#include <stdexcept>
#include <system_error>

namespace nesy::perception {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDepthSuffix = "_depth";

bool is_depth_name(const fs::path& file) {
  const std::string stem = file.stem().string();
  const std::string suffix = kDepthSuffix;
  return stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void require_exists(const fs::path& file, const char* what) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw std::runtime_error(fmt::format("{} {}: no such file", what, file.string()));
}

}  // namespace

std::optional<std::string> frame_size_problem(const cv::Mat& colour, const std::string& colour_name,
                                              const cv::Mat& depth, const std::string& depth_name,
                                              const world::Camera& camera) {
  const world::CameraIntrinsics& k = camera.intrinsics;
  if (colour.cols != k.width || colour.rows != k.height)
    return fmt::format("{} is {}x{}; camera '{}' is {}x{}", colour_name, colour.cols, colour.rows, camera.id, k.width,
                       k.height);
  if (!depth.empty() && depth.size() != colour.size())
    return fmt::format("{} is {}x{}; its colour image {} is {}x{}", depth_name, depth.cols, depth.rows, colour_name,
                       colour.cols, colour.rows);
  return std::nullopt;
}

StillImageSource::StillImageSource(std::vector<ImagePair> pairs, world::Camera camera, StillImageOptions options)
    : pairs_(std::move(pairs)), camera_(std::move(camera)), options_(options) {
  if (pairs_.empty()) throw std::runtime_error("still images: no images given");
  for (const ImagePair& p : pairs_) {
    require_exists(p.colour, "colour image");
    if (p.depth) require_exists(*p.depth, "depth image");
  }
  described_ = pairs_.size() == 1 ? fmt::format("images: {}", pairs_[0].colour.string())
                                  : fmt::format("images: {} frames from {}", pairs_.size(), pairs_[0].colour.string());
}

StillImageSource StillImageSource::from_directory(const fs::path& directory, world::Camera camera,
                                                  StillImageOptions options) {
  const std::vector<fs::path> files = numbered_files(directory, {".png", ".jpg", ".jpeg"});
  std::map<std::string, fs::path> depth_by_stem;  // "0001" → 0001_depth.png
  for (const fs::path& f : files) {
    if (!is_depth_name(f)) continue;
    const std::string stem = f.stem().string();
    depth_by_stem.emplace(stem.substr(0, stem.size() - std::char_traits<char>::length(kDepthSuffix)), f);
  }
  std::vector<ImagePair> pairs;
  for (const fs::path& f : files) {
    if (is_depth_name(f)) continue;
    ImagePair p{f, std::nullopt};
    if (const auto it = depth_by_stem.find(f.stem().string()); it != depth_by_stem.end()) {
      p.depth = it->second;
      depth_by_stem.erase(it);
    }
    pairs.push_back(std::move(p));
  }
  if (!depth_by_stem.empty()) {
    const auto& [stem, file] = *depth_by_stem.begin();
    throw std::runtime_error(
        fmt::format("depth image {} has no colour image {}.png or .jpg", file.string(), (directory / stem).string()));
  }
  if (pairs.empty())
    throw std::runtime_error(fmt::format("image directory {}: no colour images (.png, .jpg)", directory.string()));
  StillImageSource source(std::move(pairs), std::move(camera), options);
  source.described_ = fmt::format("images: {} frames in {}", source.pairs_.size(), directory.string());
  return source;
}

std::optional<Frame> StillImageSource::next() {
  if (next_ >= pairs_.size()) {
    if (!options_.loop) return std::nullopt;
    next_ = 0;
  }
  const ImagePair& p = pairs_[next_];
  Frame frame;
  frame.colour = read_colour_image(p.colour);
  if (p.depth) frame.depth = read_depth_image(*p.depth, options_.depth_scale);
  if (const auto problem = frame_size_problem(frame.colour, "colour image " + p.colour.string(), frame.depth,
                                              p.depth ? "depth image " + p.depth->string() : "", camera_))
    throw std::runtime_error(*problem);
  frame.intrinsics = camera_.intrinsics;
  frame.camera_pose = camera_.pose;
  frame.timestamp = static_cast<double>(produced_) * options_.frame_period_seconds;
  frame.simulated = false;
  frame.source = "images:" + p.colour.string();
  ++next_;
  ++produced_;
  return frame;
}

std::string StillImageSource::describe() const {
  return described_;
}

}  // namespace nesy::perception
