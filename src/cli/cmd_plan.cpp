// `stwo plan`: plan every UAV with one method, write a result file (docs/FORMATS.md, §7).
#include <iostream>
#include "stwo/model/metrics.hpp"
#include "stwo/io/files.hpp"
#include "stwo/io/result_io.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;

int cmd_plan(const ScenarioOptions& so, const SearchArgs& given, const std::string& method_text, const std::string& out,
             bool no_timing) {
  const Method method = parse_methods({method_text}, "--method").front();
  refuse_directory_output(out, "result.json");
  refuse_same_file(out, so.file, "--scenario file");
  const SearchArgs search = resolve_table_memory(given, so);
  ScenarioOptions with_workload = so;
  with_workload.workload.load_aware = method_info(method).reads_load;
  with_workload.workload.use_tables = !search.no_tables;
  with_workload.workload.table_memory_mb = *search.table_memory_mb;
  const auto loaded = load_world(with_workload);
  const World& world = *loaded;
  const PlanResult r = plan_with_progress(world, method, source_name(so), search);
  const Metrics m = compute_metrics(world, r.uavs);
  write_file_atomic(out, result_to_json(world, r, m, !no_timing).dump() + "\n");
  std::cerr << "stwo plan: " << method_name(method) << ", " << r.uavs.size() << " UAVs in " << fixed(r.wall_ms, 1)
            << " ms, peak load " << fixed(100 * m.peak_load, 2) << " %, wrote " << out << "\n";
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& app, Action& action) {
  struct Args {
    ScenarioOptions scenario;
    SearchArgs search;
    std::string method = "stwo", out;
    bool no_timing = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("plan", "Plan every UAV with one method and write a result file");
  add_scenario_options(*cmd, a->scenario);
  cmd->add_option("--method", a->method, method_names(" | ") + " (`stwo methods` lists what each is)")->required();
  cmd->add_option("--out", a->out, "Output result JSON")->required();
  cmd->add_flag("--no-timing", a->no_timing, "Leave stats.wall_ms out (byte-identical reruns)");
  add_search_options(*cmd, a->search);
  cmd->callback(
      [&action, a] { action = [a] { return cmd_plan(a->scenario, a->search, a->method, a->out, a->no_timing); }; });
}

}  // namespace stwo::cli
