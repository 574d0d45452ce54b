#pragma once

// Scene files (`*.scene.json`, docs/world.md): the cell, the objects and where they stand,
// and the tasks an operator may ask for (phrasings + structured goal). Format in
// docs/world.md. Loading reports the first problem as "FILE: JSON-PATH: message".

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world/goal.h"
#include "world/world.h"

namespace nesy::world {

inline constexpr const char* kSceneFormat = "nesyplan-scene";
inline constexpr int kSceneVersion = 1;
// A robot cell's table holds tens of blocks; these bound what a file can make the reader,
// the camera and the planner do (a located error beyond them, never minutes of work).
inline constexpr std::size_t kMaxSceneBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxSceneObjects = 1000;

struct Scene {
  std::string name;
  std::string description;  // for people; the LLM gets the describe stage's text
  World world;
  std::vector<Task> tasks;
  friend bool operator==(const Scene&, const Scene&) = default;

  [[nodiscard]] const Task* task(std::string_view id) const;
};

struct SceneLoad {
  std::optional<Scene> scene;
  std::string error;  // "stack.scene.json: /objects/2/on: unknown support 'gren'"
  [[nodiscard]] bool ok() const { return scene.has_value(); }
};

// `file` is used in messages only.
[[nodiscard]] SceneLoad parse_scene(std::string_view text, const std::string& file);
[[nodiscard]] SceneLoad load_scene(const std::string& path);

// Two-space-indented JSON; block poses are written (computed by pose_of) for viewers, and
// checked against the placement when read back.
[[nodiscard]] std::string write_scene(const Scene& scene);
// Written atomically: a temporary file beside `path`, flushed, then renamed over it.
[[nodiscard]] bool save_scene(const Scene& scene, const std::string& path, std::string& error);

}  // namespace nesy::world
