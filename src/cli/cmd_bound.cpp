// `stwo bound`: a certified lower bound on every plan's PeakLoad (docs/BEYOND.md).
#include <iostream>
#include <nlohmann/json.hpp>

#include "stwo/search/bound.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

int cmd_bound(const ScenarioOptions& so) {
  const auto world = load_world(so);
  PeakLoadBound b;
  try {
    b = peak_load_lower_bound(*world);
  } catch (const InputError& e) {
    throw InputError(source_name(so) + ": " + e.what());
  }
  const nlohmann::json j = {{"schema", "stwo.bound/1"},
                            {"peak_load_lower_bound", b.peak_load_lower_bound},
                            {"at_step", b.at_step},
                            {"uavs_flying", b.uavs_flying},
                            {"tree_backhaul", b.tree_backhaul},
                            {"how", b.how}};
  std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

void add_bound_command(CLI::App& app, Action& action) {
  auto* cmd =
      app.add_subcommand("bound", "Print a proven lower bound on the PeakLoad of every plan of the scenario's UAVs");
  auto so = std::make_shared<ScenarioOptions>();
  add_scenario_options(*cmd, *so);
  cmd->callback([&action, so] { action = [so] { return cmd_bound(*so); }; });
}

}  // namespace stwo::cli
