// `stwo scenario`: write the resolved scenario (docs/CLI.md).
#include <iostream>
#include "stwo/io/files.hpp"
#include "stwo/io/scenario_io.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;

int cmd_scenario(const ScenarioOptions& so, const std::string& out) {
  refuse_directory_output(out, "scenario.json");
  refuse_same_file(out, so.file, "--scenario file");
  ScenarioOptions with_workload = so;
  with_workload.workload.searches = false;  // it checks reachability only
  with_workload.workload.writes_result = false;
  const auto world = load_world(with_workload);
  const Scenario& s = world->scenario();
  write_file_atomic(out, scenario_to_json(s).dump(2) + "\n");
  std::cerr << "stwo: wrote " << out << " (" << s.uavs.size() << " UAVs)\n";
  return 0;
}

}  // namespace

void add_scenario_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("scenario", "Write the resolved scenario (start of a scenario of your own)");
  auto so = std::make_shared<ScenarioOptions>();
  auto out = std::make_shared<std::string>();
  add_scenario_options(*cmd, *so);
  cmd->add_option("--out", *out, "Output scenario JSON")->required();
  cmd->callback([&action, so, out] { action = [so, out] { return cmd_scenario(*so, *out); }; });
}

}  // namespace stwo::cli
