#include "about/build_info.h"

#include <Eigen/Core>
#include <curl/curlver.h>
#include <fcl/config.h>
#include <nlohmann/json.hpp>
#include <ompl/config.h>
#include <opencv2/core/version.hpp>

namespace nesy::about {

std::string version() { return "0.1.0"; }

std::vector<std::pair<std::string, std::string>> library_versions() {
  const auto dotted = [](auto a, auto b, auto c) {
    return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
  };
  // Header (compile-time) versions only: calling into a library here would make every
  // `nesyplan` process load it, and loading OpenCV, assimp and libcurl with their own
  // dependencies (GL, TLS, TBB: 59 libraries) cost 30 ms per `nesyplan plan`.
  return {
      {"Eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"OMPL", dotted(OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION)},
      {"FCL", FCL_VERSION},
      {"assimp", NESY_ASSIMP_VERSION},
      {"libcurl", LIBCURL_VERSION},
      {"OpenCV", CV_VERSION},
      {"nlohmann_json",
       dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)},
  };
}

}  // namespace nesy::about
