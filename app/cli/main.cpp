#include <iostream>
#include <map>

#include "about/build_info.h"
#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"NeSyPlan: neuro-symbolic task planning for a dual-arm robot cell"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    std::string text = "nesyplan " + nesy::about::version();
    for (const auto& [name, version] : nesy::about::library_versions()) text += "\n  " + name + " " + version;
    return text;
  });

  std::map<const CLI::App*, nesy::cli::Command> commands;
  const auto add = [&](nesy::cli::Command command) { commands[app.get_subcommands({}).back()] = std::move(command); };
  add(nesy::cli::add_check_command(app));
  add(nesy::cli::add_validate_command(app));
  add(nesy::cli::add_plan_command(app));
  add(nesy::cli::add_bench_command(app));
  add(nesy::cli::add_llm_command(app));
  add(nesy::cli::add_script_command(app));
  add(nesy::cli::add_run_command(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return nesy::cli::kExitUsage;
  }
  for (const auto& [sub, command] : commands) {
    if (sub->parsed()) return command();
  }
  return nesy::cli::kExitUsage;
}
