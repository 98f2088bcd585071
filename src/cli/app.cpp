// The `stwo` command line (SPEC §7): registers one command per cli/cmd_*.cpp,
// parses, runs it and maps errors to exit statuses.
#include <iostream>
#include <new>

#include "commands.hpp"
#include "common.hpp"

namespace stwo::cli {

int run(int argc, char** argv, GeoCommands geo) {
  CLI::App app{"stwo: backhaul-aware multi-UAV path planning (STWO and its baselines)"};
  app.set_version_flag("--version", std::string("stwo ") + STWO_VERSION);
  app.require_subcommand(1);
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("stwo: error: ") + e.what() + " (see --help)\n";
  });
  Action action;
  add_scenario_command(app, action);
  add_plan_command(app, action);
  add_compare_command(app, action);
  add_check_command(app, action);
  add_generate_command(app, action);
  add_sweep_command(app, action);
  add_merge_command(app, action);
  add_reproduce_command(app, action);
  add_bound_command(app, action);
  add_serve_command(app, action);
  geo(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (!action) return 2;
  try {
    return action();
  } catch (const UsageError& e) {
    std::cerr << "stwo: error: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "stwo: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "stwo: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {  // file-system and other unexpected failures
    std::cerr << "stwo: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace stwo::cli
