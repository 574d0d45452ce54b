// libFuzzer target for the robot-program sandbox: lexer, parser, static check and the
// interpreter with the rw API bound to the symbolic tracker (a generated stacking cell).
// The input is the program text. Small budgets keep every input fast; a run must end in
// a clean ScriptError or normally — any other exception, a crash, a hang past libFuzzer's
// -timeout, or a leak is a finding. Each error is formatted as the LLM would receive it.
// check_robot_program is the lexer, the parser and the static checker (script/static_check);
// run_robot_program parses again and interprets.
//
//   cmake --preset fuzz && cmake --build --preset fuzz --target fuzz_script
//   tests/fuzz/run_fuzz.sh script 600       (seeds: tests/data/script)

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "script/error.h"
#include "script/program.h"
#include "script/symbolic_backend.h"
#include "world/scenario.h"

namespace {

using namespace nesy;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_script: invariant broken: %s\n", what);
  __builtin_trap();
}

const world::World& cell_world() {
  static const world::World* w = new world::World(world::generate_scenario(world::TaskKind::Stack, 7).scene.world);
  return *w;
}

void check_error(const script::ScriptError& e, std::string_view source) {
  const std::string text = script::format_error(e, source);
  const std::string headline = e.headline();
  if (e.type().empty() || text.size() < headline.size() ||
      text.compare(text.size() - headline.size() - 1, headline.size(), headline) != 0) {
    fail("format_error does not end with the headline");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view source(reinterpret_cast<const char*>(data), size);
  script::Budgets budgets;
  budgets.max_steps = 20'000;
  budgets.max_collection = 10'000;
  budgets.max_string = 100'000;
  budgets.max_memory_cells = 200'000;
  budgets.max_seconds = 2;
  const world::World& w = cell_world();
  for (const script::ScriptError& e : script::check_robot_program(source, w.cell, budgets)) check_error(e, source);
  script::SymbolicBackend tracker(w);
  const script::RunResult r = script::run_robot_program(source, tracker, w.cell, budgets);
  if (r.error) check_error(*r.error, source);
  if (r.output.size() > budgets.max_output) fail("output over its budget");
  return 0;
}
