cmake_minimum_required(VERSION 3.25)
project(NeSyPlan VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Operator station for LLM-assisted neuro-symbolic robot task planning")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NESY_BUILD_GUI "Build the Qt operator window and its tests" ON)
option(NESY_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(NESY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(NesyWarnings)
include(NesyDependencies)
include(NesyPackaging)  # install rules and the .deb (docs/packaging.md); sets the prefix core compiles in

if(NESY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Record only the shared libraries a binary really uses: `nesyplan plan` must not load
# OpenCV, assimp and their dependencies at every start (docs/benchmarks.md).
add_link_options(-Wl,--as-needed)

enable_testing()
add_subdirectory(core)
add_subdirectory(app)
if(NESY_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(tests)
add_subdirectory(tools)  # after tests: it wires the generator into tst_robot_model
