// `nesyplan script check PROGRAM` and `nesyplan script run PROGRAM [--scene F] [--plan F]`
// (README "Command line"): a robot program through the sandbox, its errors printed exactly as the
// LLM receives them in the replanning loop.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "about/resource_path.h"
#include "commands.h"
#include "pddl/diagnostic_format.h"
#include "pddl/parse.h"
#include "pddl/source_text.h"
#include "script/effect_check.h"
#include "script/program.h"
#include "script/symbolic_backend.h"
#include "world/scene_file.h"

namespace nesy::cli {
namespace {

struct ScriptOptions {
  std::string program;
  std::string scene;
  std::string plan;
};

std::optional<pddl::SourceText> read_text(const std::string& path) {
  pddl::Diagnostics diags;
  auto source = pddl::read_source(path, diags);
  for (const pddl::Diagnostic& d : diags.items()) std::cerr << pddl::format_diagnostic(d, {});
  return source;
}

std::string shown_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

// The program, read no further than one byte past the sandbox's size budget: a file over it
// (even a 5 GB one) is the script error the check would give, found by its size, never loaded.
// A missing or unreadable file is the same report as for any other input file.
std::optional<pddl::SourceText> read_program(const std::string& path) {
  const script::Budgets budgets;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status) || std::filesystem::is_directory(status)) return read_text(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) return read_text(path);
  const auto too_large = [&](std::uintmax_t bytes) -> std::optional<pddl::SourceText> {
    std::cout << script::format_error(script::program_too_large(bytes, budgets), "", shown_name(path));
    return std::nullopt;
  };
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > budgets.max_source_bytes) return too_large(size);
  }
  pddl::SourceText source{path, std::string(budgets.max_source_bytes + 1, '\0')};
  in.read(source.text.data(), static_cast<std::streamsize>(source.text.size()));
  source.text.resize(static_cast<std::size_t>(in.gcount()));
  // A pipe (or a file that grew): only a lower bound is known.
  if (source.text.size() > budgets.max_source_bytes) return too_large(source.text.size());
  return source;
}

// Prints the static check's findings; true when there were any.
bool print_check(const pddl::SourceText& program, const world::Cell& cell) {
  const auto errors = script::check_robot_program(program.text, cell);
  for (const script::ScriptError& e : errors)
    std::cout << script::format_error(e, program.text, shown_name(program.path));
  return !errors.empty();
}

int run_check(const ScriptOptions& o) {
  const auto program = read_program(o.program);
  if (!program) return kExitErrors;
  if (print_check(*program, world::default_cell())) return kExitErrors;
  std::cout << o.program << ": ok\n";
  return kExitOk;
}

std::optional<world::World> load_world(const std::string& scene_path) {
  if (scene_path.empty()) return world::World{world::default_cell(), {}};
  const world::SceneLoad load = world::load_scene(scene_path);
  if (!load.ok()) {
    std::cerr << load.error << "\n";
    return std::nullopt;
  }
  return load.scene->world;
}

std::optional<pddl::Plan> load_plan(const std::string& path) {
  const auto source = read_text(path);
  if (!source) return std::nullopt;
  pddl::Diagnostics diags;
  auto plan = pddl::parse_plan(source->text, source->path, diags);
  for (const pddl::Diagnostic& d : diags.items()) std::cerr << pddl::format_diagnostic(d, source->text);
  if (!plan || diags.has_errors()) return std::nullopt;
  return plan;
}

std::optional<pddl::Domain> load_domain() {
  const auto source = read_text(about::resource_path("domains/blocksworld.pddl"));
  if (!source) return std::nullopt;
  pddl::Diagnostics diags;
  auto domain = pddl::parse_domain(source->text, source->path, diags);
  if (!domain || diags.has_errors()) {
    for (const pddl::Diagnostic& d : diags.items()) std::cerr << pddl::format_diagnostic(d, source->text);
    return std::nullopt;
  }
  return domain;
}

int run_run(const ScriptOptions& o) {
  const auto program = read_program(o.program);
  if (!program) return kExitErrors;
  const auto world = load_world(o.scene);
  if (!world) return kExitErrors;
  if (print_check(*program, world->cell)) return kExitErrors;
  const std::string name = shown_name(program->path);

  if (o.plan.empty()) {
    script::SymbolicBackend tracker(*world);
    const script::RunResult run = script::run_robot_program(program->text, tracker, world->cell);
    std::cout << run.output;
    if (!run.ok()) {
      std::cout << script::format_error(*run.error, program->text, name);
      return kExitErrors;
    }
    std::cout << o.program << ": ran to the end (" << run.steps << " steps, " << tracker.log().size() << " moves)\n";
    return kExitOk;
  }

  const auto plan = load_plan(o.plan);
  const auto domain = load_domain();
  if (!plan || !domain) return kExitErrors;
  const script::EffectCheck check = script::check_effect(program->text, *world, *domain, *plan);
  std::cout << check.output;
  if (!check.plan_error.empty()) {
    std::cout << o.plan << ": the plan does not apply to the scene: " << check.plan_error << "\n";
    return kExitErrors;
  }
  if (check.error) {
    std::cout << script::format_error(*check.error, program->text, name);
    return kExitErrors;
  }
  if (!check.mismatches.empty()) {
    std::cout << check.mismatch_text();
    return kExitErrors;
  }
  std::cout << o.program << ": ran to the end; the effect matches the plan (" << plan->steps.size() << " steps)\n";
  return kExitOk;
}

}  // namespace

Command add_script_command(CLI::App& app) {
  auto options = std::make_shared<ScriptOptions>();
  auto mode = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("script", "Check or run a robot program (Python subset) in the sandbox");
  sub->require_subcommand(1);
  CLI::App* check = sub->add_subcommand("check", "Static check: syntax, names, rw primitives, argument counts");
  check->add_option("PROGRAM", options->program, "robot program (.py)")->required();
  check->callback([mode] { *mode = "check"; });
  CLI::App* run = sub->add_subcommand("run", "Check, then run against the symbolic robot (and check its effect)");
  run->add_option("PROGRAM", options->program, "robot program (.py)")->required();
  run->add_option("--scene", options->scene, "scene file (*.scene.json); default: the empty default cell");
  run->add_option("--plan", options->plan, "plan file: compare the program's end state with the plan's");
  run->callback([mode] { *mode = "run"; });
  sub->footer("Exit status: 0 clean / ran (and matched the plan), 1 errors, 2 usage.");
  return [options, mode] { return *mode == "check" ? run_check(*options) : run_run(*options); };
}

}  // namespace nesy::cli
