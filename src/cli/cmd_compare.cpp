// `stwo compare`: several methods on one scenario, one row each (docs/CLI.md).
#include <algorithm>
#include <iomanip>
#include <iostream>
#include "stwo/model/metrics.hpp"
#include "stwo/io/result_io.hpp"
#include "stwo/search/bound.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;

int cmd_compare(const ScenarioOptions& so, const SearchArgs& given, const std::vector<std::string>& method_names,
                const std::string& format, bool with_bound) {
  const auto methods = parse_methods(method_names, "--methods");
  const SearchArgs search = resolve_table_memory(given, so);
  ScenarioOptions with_workload = so;
  with_workload.workload.load_aware =
      std::any_of(methods.begin(), methods.end(), [](Method m) { return method_info(m).reads_load; });
  with_workload.workload.use_tables = !search.no_tables;
  with_workload.workload.table_memory_mb = *search.table_memory_mb;
  with_workload.workload.results_kept = static_cast<int>(methods.size());
  with_workload.workload.writes_result = false;
  const auto loaded = load_world(with_workload);
  const World& world = *loaded;
  const Scenario& s = world.scenario();
  struct Row {
    Method method;
    Metrics metrics;
    PlanResult result;
  };
  std::vector<Row> rows;
  // --bound: the certified lower bound of every plan's PeakLoad (search/bound.hpp).
  std::optional<PeakLoadBound> bound;
  if (with_bound) bound = peak_load_lower_bound(world);
  auto gap = [&](const Metrics& m) { return m.peak_load - bound->peak_load_lower_bound; };
  for (Method m : methods) {
    PlanResult r = plan_with_progress(world, m, source_name(so), search);
    Metrics metrics = compute_metrics(world, r.uavs);
    rows.push_back({m, std::move(metrics), std::move(r)});
  }
  if (format == "json") {
    json results = json::array();
    for (const auto& row : rows) {
      results.push_back({{"method", method_name(row.method)},
                         {"metrics", metrics_to_json(row.metrics)},
                         {"stats", {{"wall_ms", row.result.wall_ms}, {"expansions", row.result.expansions}}}});
      if (bound) results.back()["gap_to_bound"] = gap(row.metrics);
      if (!row.result.rounds.empty()) results.back()["stats"]["rounds"] = rounds_to_json(row.result);
    }
    json j = {
        {"schema", "stwo.compare/1"}, {"scenario", s.name}, {"uavs", s.uavs.size()}, {"results", std::move(results)}};
    if (bound)
      j["bound"] = {
          {"peak_load_lower_bound", bound->peak_load_lower_bound}, {"at_step", bound->at_step}, {"how", bound->how}};
    std::cout << j.dump(2) << "\n";
  } else if (format == "csv") {
    std::cout << "method,peak_load,congestion_ratio,hotspot_ratio,peak_load_bs_agg,peak_load_agg_core,"
                 "avg_rsrp_dbm,avg_length_m,makespan,handovers,min_rsrp_dbm,below_target_ratio,"
                 "mean_flight_steps,wall_ms,expansions"
              << (bound ? ",peak_load_lower_bound,gap_to_bound" : "") << "\n";
    for (const auto& row : rows) {
      const auto& m = row.metrics;
      auto kind = [&](const char* k) {
        auto it = m.peak_load_by_kind.find(k);
        return it == m.peak_load_by_kind.end() ? std::string() : json(it->second).dump();
      };
      std::cout << method_name(row.method) << ',' << json(m.peak_load).dump() << ',' << json(m.congestion_ratio).dump()
                << ',' << json(m.hotspot_ratio).dump() << ',' << kind("bs_agg") << ',' << kind("agg_core") << ','
                << json(m.avg_rsrp_dbm).dump() << ',' << json(m.avg_length_m).dump() << ',' << m.makespan << ','
                << m.handovers << ',' << json(m.min_rsrp_dbm).dump() << ',' << json(m.below_target_ratio).dump() << ','
                << json(m.mean_flight_steps).dump() << ',' << fixed(row.result.wall_ms, 3) << ','
                << row.result.expansions;
      if (bound) std::cout << ',' << json(bound->peak_load_lower_bound).dump() << ',' << json(gap(row.metrics)).dump();
      std::cout << "\n";
    }
  } else {
    std::cout << s.name << ": " << s.uavs.size() << " UAVs, grid " << s.grid.width << " x " << s.grid.height << ", "
              << s.base_stations.size() << " BSs, " << s.links.size() << " links\n";
    std::cout << std::left << std::setw(28) << "Method" << std::right << std::setw(12) << "PeakLoad(%)" << std::setw(9)
              << "Cong(%)" << std::setw(12) << "Hotspot(%)" << std::setw(14) << "AvgRSRP(dBm)" << std::setw(11)
              << "AvgLen(m)" << std::setw(10) << "Makespan" << std::setw(11) << "Handovers" << std::setw(11)
              << "Time(ms)" << (bound ? "    Gap(pt)" : "") << "\n";
    for (const auto& row : rows) {
      const auto& m = row.metrics;
      std::cout << std::left << std::setw(28) << method_label(row.method) << std::right << std::setw(12)
                << fixed(100 * m.peak_load, 2) << std::setw(9) << fixed(100 * m.congestion_ratio, 2) << std::setw(12)
                << fixed(100 * m.hotspot_ratio, 2) << std::setw(14) << fixed(m.avg_rsrp_dbm, 2) << std::setw(11)
                << fixed(m.avg_length_m, 1) << std::setw(10) << m.makespan << std::setw(11) << m.handovers
                << std::setw(11) << fixed(row.result.wall_ms, 1);
      if (bound) std::cout << std::setw(11) << fixed(100 * gap(m), 2);
      std::cout << "\n";
    }
    if (bound)
      std::cout << "PeakLoad lower bound (no plan goes below): " << fixed(100 * bound->peak_load_lower_bound, 2)
                << " % (step " << bound->at_step << "; stwo bound explains)\n";
  }
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, Action& action) {
  struct Args {
    ScenarioOptions scenario;
    SearchArgs search;
    std::vector<std::string> methods = paper_method_names();
    std::string format = "table";
    bool bound = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("compare", "Run several methods on one scenario, one row each");
  add_scenario_options(*cmd, a->scenario);
  cmd->add_option("--methods", a->methods,
                  "Comma-separated methods: " + method_names(", ") + " (default: the paper's " +
                      method_names(", ", [](const MethodInfo& i) { return i.paper; }) + ")");
  cmd->add_option("--format", a->format, "table | json | csv")->check(CLI::IsMember({"table", "json", "csv"}));
  cmd->add_flag("--bound", a->bound, "Also print the certified PeakLoad lower bound and each method's gap to it");
  add_search_options(*cmd, a->search);
  cmd->callback(
      [&action, a] { action = [a] { return cmd_compare(a->scenario, a->search, a->methods, a->format, a->bound); }; });
}

}  // namespace stwo::cli
