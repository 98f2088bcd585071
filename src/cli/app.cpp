// The `stwo` command line (docs/CLI.md): registers one command per cli/cmd_*.cpp,
// parses, runs it and maps errors to exit statuses.
#include <iostream>
#include <new>

#include "commands.hpp"
#include "common.hpp"
#include "stwo/model/validate.hpp"

namespace stwo::cli {

namespace {

std::string did_you_mean_quoted(const std::string& word, const std::vector<std::string>& known) {
  const std::string near = nearest_name(word, known);
  return near.empty() ? std::string() : "; did you mean '" + near + "'?";
}

// The first word a failed parse left over (CLI11 keeps them in remaining()),
// named with the nearest known command or option; empty when none was left.
// It is said before CLI11's own error, which may be only the "--method is
// required" that the typo caused.
std::string unknown_word_message(CLI::App& app) {
  std::vector<CLI::App*> chain = {&app};
  for (CLI::App* sub : app.get_subcommands()) chain.push_back(sub);  // the parsed ones
  for (CLI::App* cmd : chain) {
    const std::vector<std::string> left = cmd->remaining(false);
    if (left.empty()) continue;
    const std::string& word = left.front();
    const std::string where = cmd == &app ? std::string("stwo") : "stwo " + cmd->get_name();
    const std::string see = " (see " + where + " --help)";
    if (word.size() > 1 && word[0] == '-') {
      const std::string name = word.substr(0, word.find('='));
      std::vector<std::string> known;
      for (const CLI::Option* o : cmd->get_options()) {
        for (const std::string& l : o->get_lnames()) known.push_back("--" + l);
        for (const std::string& n : o->get_snames()) known.push_back("-" + n);
      }
      // "-uavs": one dash short of "--uavs".
      const bool one_dash_long = name.size() > 2 && name[1] != '-';
      return where + ": unknown option '" + name + "'" + did_you_mean_quoted(one_dash_long ? "-" + name : name, known) +
             see;
    }
    if (cmd == &app && app.get_subcommands().empty()) {
      std::vector<std::string> known;
      for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) known.push_back(sub->get_name());
      return "stwo: unknown command '" + word + "'" + did_you_mean_quoted(word, known) + see;
    }
    return where + ": unexpected argument '" + word + "'" + see;
  }
  return "";
}

}  // namespace

int run(int argc, char** argv, GeoCommands geo) {
  CLI::App app{"stwo: backhaul-aware multi-UAV path planning (STWO and its baselines)"};
  app.set_version_flag("--version", std::string("stwo ") + STWO_VERSION);
  app.require_subcommand(1);
  app.failure_message(
      [](const CLI::App*, const CLI::Error& e) { return std::string("stwo: error: ") + e.what() + " (see --help)\n"; });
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
  add_methods_command(app, action);
  add_serve_command(app, action);
  geo(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0) {  // not --help or --version
      const std::string unknown = unknown_word_message(app);
      if (!unknown.empty()) {
        std::cerr << unknown << "\n";
        return 2;
      }
    }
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
