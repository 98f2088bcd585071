#include "common.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <thread>

#include "progress.hpp"

namespace stwo::cli {

void add_scenario_options(CLI::App& cmd, ScenarioOptions& o) {
  cmd.add_option("--scenario", o.file, "Scenario JSON file (default: the embedded paper scenario)");
  cmd.add_option("--uavs", o.uavs, "Regenerate N UAVs from the scenario's uav_generator");
  cmd.add_option("--seed", o.seed, "Seed of the UAV generator (regenerates the UAVs)");
  cmd.add_option("--rate-mbps", o.rate_mbps, "Traffic rate of every UAV, Mbps");
  cmd.add_option("--agg-core-gbps", o.agg_core_gbps, "Capacity of every agg_core link, Gbps");
  cmd.add_option("--bs-agg-gbps", o.bs_agg_gbps, "Capacity of every bs_agg link, Gbps");
  cmd.add_option("--horizon", o.horizon, "Most steps a UAV may take (motion.horizon)");
  cmd.add_flag("--allow-wait", o.allow_wait, "Let UAVs wait in place (motion.allow_wait)");
  cmd.add_option("--handover-cost", o.handover_cost,
                 "Cost added per change of serving BS (cost.handover_cost; the serving BS becomes a choice)");
  cmd.add_flag("--own-traffic", o.own_traffic,
               "Count each UAV's own rate in the load it plans against (cost.count_own_traffic)");
  cmd.add_flag("--strict", o.strict, "Treat warnings (unknown fields, an unused uav_generator.count) as errors");
  cmd.add_option("--memory-mb", o.memory_mb, "Refuse runs estimated to need more memory (default: 75 % of physical)")
      ->check(positive_mb());
}

CLI::Validator positive_mb() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (end == v.c_str() || *end != '\0' || !(x > 0) || !std::isfinite(x))
          return "must be a positive number of MB, got " + v;
        return "";
      },
      "MB > 0");
}

void add_search_options(CLI::App& cmd, SearchArgs& a) {
  cmd.add_option("--table-memory-mb", a.table_memory_mb,
                 "Memory for the exact cost-to-go tables; past it the plain heuristic serves "
                 "(default: half of --memory-mb)")
      ->check(positive_mb());
  cmd.add_option("--order", a.order,
                 "Sequential planning order: given | longest-first | shortest-first | random:S "
                 "(longest = static shortest flight distance; results keep the scenario's order)")
      ->capture_default_str();
  cmd.add_option("--rounds", a.rounds, "nc: most negotiated-congestion rounds")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--nc-replan", a.nc_replan,
                 "nc: which UAVs a round re-plans: congested (those using a link above the congestion threshold "
                 "as the round starts) or all")
      ->capture_default_str()
      ->check(CLI::IsMember({"congested", "all"}));
  cmd.add_option("--suboptimality", a.suboptimality,
                 "EPS >= 0: every UAV's cost within (1 + EPS) of its optimum given the load it saw "
                 "(0: exact); the result records uavs[k].bound")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd.add_flag("--no-tables", a.no_tables,
               "Plain heuristic only: still optimal, far slower (ties may pick other equal-cost paths)");
  cmd.add_option("--cost-to-go", a.cost_to_go,
                 "Exact bound of the load-aware searches: auto (per UAV, the cheapest), tables (one per goal), "
                 "regions (one per UAV, over the states a path of at most the static path's cost can visit) or "
                 "coarse (coupled block tables pruning an exact DP; for large grids); all optimal")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "tables", "regions", "coarse"}));
  cmd.add_option("--coarse-block", a.coarse_block,
                 "Block side K (nodes) of the coarse tables; 0 picks it from the grid's side")
      ->capture_default_str()
      ->check(CLI::Range(0, 64));
}

PlanResult plan_with_progress(const World& world, Method method, const std::string& source, const SearchArgs& search) {
  Progress progress("stwo: " + method_name(method));
  run::PlanProgress hooks;
  hooks.label = [&](const std::string& label) { progress.set_label(label); };
  hooks.update = [&](int done, int total) { progress.update(done, total); };
  hooks.finish = [&] { progress.finish(); };
  return run::run_plan(world, method, source, search, hooks);
}

std::string count(long long n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many.empty() ? one + "s" : many);
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

int default_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

}  // namespace stwo::cli
