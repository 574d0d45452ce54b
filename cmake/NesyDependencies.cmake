# Every dependency of the design card, found once here so later work does not fight the build.
# All come from Debian 12 packages installed by packaging/install-deps.sh.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # Eigen3::Eigen
find_package(nlohmann_json 3 REQUIRED)       # nlohmann_json::nlohmann_json
find_package(fmt REQUIRED)                   # fmt::fmt
find_package(CLI11 REQUIRED)                 # CLI11::CLI11
find_package(absl REQUIRED)                  # absl::flat_hash_map, absl::flat_hash_set
find_package(CURL REQUIRED)                  # headers; libcurl.so.4 is loaded at run time
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # headers; libcrypto.so.3 at run time (cassette SHA-256)
find_package(ompl REQUIRED)                  # OMPL_INCLUDE_DIRS, OMPL_LIBRARIES (no target in 1.5.2)
find_package(fcl 0.7 REQUIRED)               # fcl
find_package(assimp 5 REQUIRED)              # assimp::assimp
find_package(urdfdom REQUIRED)               # urdfdom::urdfdom_model
find_package(PNG 1.6.29 REQUIRED)            # PNG::PNG: platform/png_encoder (without GDAL's network stack)

# cpp-httplib: the tests' HTTP server on 127.0.0.1. Debian builds it as a library whose
# ABI depends on the CPPHTTPLIB_*_SUPPORT macros; its pkg-config file carries them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)  # PkgConfig::httplib

# dtl (header-only): the line diffs between attempts' artifacts in the operator window.
find_path(DTL_INCLUDE_DIR dtl/dtl.hpp REQUIRED)
add_library(nesy_dtl INTERFACE)
target_include_directories(nesy_dtl SYSTEM INTERFACE ${DTL_INCLUDE_DIR})

# The slim Debian OpenCV subset (core, imgproc, imgcodecs, videoio) ships no CMake config.
# videoio is for perception's VideoSource; it comes without highgui (never link highgui).
find_package(OpenCV 4 QUIET COMPONENTS core imgproc imgcodecs videoio)
if(NOT OpenCV_FOUND)
  find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  foreach(m core imgproc imgcodecs videoio)
    find_library(OpenCV_${m}_LIB opencv_${m} REQUIRED)
    add_library(opencv_${m} SHARED IMPORTED)
    set_target_properties(opencv_${m} PROPERTIES IMPORTED_LOCATION ${OpenCV_${m}_LIB}
                                                 INTERFACE_INCLUDE_DIRECTORIES ${OpenCV_INCLUDE_DIR})
  endforeach()
endif()

if(NESY_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Test Concurrent Svg LinguistTools)
else()
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)  # Qt Test drives the core suites too
endif()
