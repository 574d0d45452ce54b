// Fuzz target for the scene reader (core/world/scene_file): the text of a `*.scene.json`,
// through parse_scene and every check it makes (names, ports, controllers, supports,
// check_world, stored poses, tasks and check_goal).
//
// Beyond "no crash, no sanitizer report, no leak, no hang", a broken invariant is
// __builtin_trap() (libFuzzer saves the input):
//  - a refused file has an error that names the file ("fuzz.scene.json:…");
//  - a loaded scene writes (write_scene does not throw), and what it writes loads again;
//    the writer rounds positions to 1e-6 m, so the second load is compared by what rounding
//    leaves alone (names, supports, tasks, controllers) and must write the same text again;
//  - its world's atoms read back as the same atoms (from_atoms ∘ to_atoms), as the
//    pipeline's perception check relies on;
//  - each task's goal becomes a PDDL problem (problem_pddl) that core/pddl parses without
//    error: the scene's names are the problem's objects.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "pddl/diagnostic.h"
#include "pddl/parse.h"
#include "world/atoms.h"
#include "world/problem.h"
#include "world/scene_file.h"

namespace {

using namespace nesy;

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_scene: invariant broken: %s\n%s\n", what, detail.c_str());
  __builtin_trap();
}

// What write_scene's rounding leaves alone.
bool same_but_rounding(const world::Scene& a, const world::Scene& b) {
  if (a.name != b.name || a.description != b.description || a.tasks != b.tasks) return false;
  if (a.world.blocks.size() != b.world.blocks.size()) return false;
  for (std::size_t i = 0; i < a.world.blocks.size(); ++i) {
    const world::Block &x = a.world.blocks[i], &y = b.world.blocks[i];
    if (x.id != y.id || x.colour != y.colour || x.letter != y.letter || !(x.on == y.on)) return false;
  }
  const world::Cell &p = a.world.cell, &q = b.world.cell;
  if (p.sections.size() != q.sections.size() || p.arms.size() != q.arms.size()) return false;
  for (std::size_t i = 0; i < p.sections.size(); ++i)
    if (p.sections[i].id != q.sections[i].id || p.sections[i].label != q.sections[i].label) return false;
  for (std::size_t i = 0; i < p.arms.size(); ++i)
    if (p.arms[i].id != q.arms[i].id || p.arms[i].urdf != q.arms[i].urdf ||
        p.arms[i].controller != q.arms[i].controller)
      return false;
  return p.basket.id == q.basket.id && p.camera.id == q.camera.id && p.camera.model == q.camera.model &&
         p.camera.intrinsics.width == q.camera.intrinsics.width &&
         p.camera.intrinsics.height == q.camera.intrinsics.height;
}

void check_atoms(const world::World& w) {
  const std::vector<pddl::Atom> atoms = world::to_atoms(w);
  const world::AtomsToWorld back = world::from_atoms(w, atoms);
  if (!back.ok())
    fail("from_atoms refuses the atoms of a world the scene reader accepted",
         back.issues.empty() ? std::string() : back.issues.front().message);
  const world::AtomDiff diff = world::diff_atoms(atoms, world::to_atoms(*back.world));
  if (!diff.empty()) fail("from_atoms(to_atoms(w)) has other atoms");
}

void check_tasks(const world::Scene& scene) {
  for (const world::Task& task : scene.tasks) {
    const std::string text = world::problem_pddl(scene.world, task.goal);
    pddl::Diagnostics diags;
    const auto problem = pddl::parse_problem(text, "scene-task.pddl", diags);
    if (!problem || diags.has_errors()) fail("a task's problem_pddl does not parse", text);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const world::SceneLoad load = world::parse_scene(text, "fuzz.scene.json");
  if (!load.ok()) {
    if (!load.error.starts_with("fuzz.scene.json:")) fail("an error that does not name the file", load.error);
    return 0;
  }
  if (!load.error.empty()) fail("a loaded scene with an error", load.error);
  const world::Scene& scene = *load.scene;

  std::string written;
  try {
    written = world::write_scene(scene);
  } catch (const std::exception& e) {
    fail("write_scene throws on a scene parse_scene accepted", e.what());
  }
  const world::SceneLoad again = world::parse_scene(written, "written.scene.json");
  if (!again.ok()) fail("write_scene output does not load", again.error + "\n" + written);
  if (!same_but_rounding(scene, *again.scene)) fail("the written scene loads as another scene", written);
  if (world::write_scene(*again.scene) != written) fail("write_scene is not a fixpoint after one round trip", written);

  check_atoms(scene.world);
  check_tasks(scene);
  return 0;
}
