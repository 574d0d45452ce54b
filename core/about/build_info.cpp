#include "about/build_info.h"

#include <assimp/version.h>
#include <curl/curl.h>
#include <fcl/config.h>
#include <ompl/config.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/core/version.hpp>

namespace nesy::about {

std::string version() {
  return "0.1.0";
}

std::vector<std::pair<std::string, std::string>> library_versions() {
  const auto dotted = [](auto a, auto b, auto c) {
    return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
  };
  return {
      {"Eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"OMPL", dotted(OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION)},
      {"FCL", FCL_VERSION},
      {"assimp", dotted(aiGetVersionMajor(), aiGetVersionMinor(), aiGetVersionPatch())},
      {"libcurl", curl_version_info(CURLVERSION_NOW)->version},
      {"OpenCV", cv::getVersionString()},
      {"nlohmann_json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)},
  };
}

}  // namespace nesy::about
