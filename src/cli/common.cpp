#include "common.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "progress.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/sweep/sweep.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/generator.hpp"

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
}

std::string source_name(const ScenarioOptions& o) {
  return o.file.empty() ? std::string("default scenario") : o.file;
}

std::unique_ptr<World> load_world(const ScenarioOptions& o) {
  Scenario s = o.file.empty() ? default_scenario() : load_scenario_file(o.file);
  if (o.uavs && *o.uavs <= 0) throw UsageError("--uavs must be positive, got " + std::to_string(*o.uavs));
  if (o.seed && *o.seed < 0) throw UsageError("--seed must be >= 0");
  if (o.rate_mbps && !(*o.rate_mbps > 0 && std::isfinite(*o.rate_mbps)))
    throw UsageError("--rate-mbps must be a positive number");
  if (o.agg_core_gbps && !(*o.agg_core_gbps > 0 && std::isfinite(*o.agg_core_gbps)))
    throw UsageError("--agg-core-gbps must be a positive number");
  if (o.bs_agg_gbps && !(*o.bs_agg_gbps > 0 && std::isfinite(*o.bs_agg_gbps)))
    throw UsageError("--bs-agg-gbps must be a positive number");
  if (o.horizon && *o.horizon <= 0) throw UsageError("--horizon must be positive");
  try {
    const bool regenerate = o.uavs || o.seed;
    if (regenerate && !s.uav_generator)
      throw InputError("uav_generator: --uavs and --seed need a uav_generator in the scenario");
    // The same setters as sweep parameters, so an override and a --vary of
    // one name change a scenario the same way.
    if (o.uavs) apply_sweep_param(s, "uavs", *o.uavs);
    if (o.seed) s.uav_generator->seed = static_cast<std::uint64_t>(*o.seed);
    if (o.horizon) apply_sweep_param(s, "horizon", *o.horizon);
    if (o.agg_core_gbps) apply_sweep_param(s, "agg_core_gbps", *o.agg_core_gbps);
    if (o.bs_agg_gbps) apply_sweep_param(s, "bs_agg_gbps", *o.bs_agg_gbps);
    if (o.allow_wait) s.motion.allow_wait = true;
    if (regenerate) regenerate_uavs(s);
    resolve_uavs(s);
    if (o.rate_mbps) apply_sweep_param(s, "rate_mbps", *o.rate_mbps);  // generator and every UAV
    auto world = std::make_unique<World>(s);
    check_plannable(*world);
    return world;
  } catch (const InputError& e) {
    throw InputError(source_name(o) + ": " + e.what());
  }
}

std::vector<Method> parse_methods(const std::vector<std::string>& names, const std::string& option) {
  std::vector<Method> out;
  for (const auto& n : names) {
    auto m = parse_method(n);
    if (!m)
      throw UsageError(option + ": unknown method \"" + n +
                       "\" (expected vanilla, signal, optical or stwo)");
    out.push_back(*m);
  }
  if (out.empty()) throw UsageError(option + ": give at least one method");
  return out;
}

void add_search_options(CLI::App& cmd, SearchArgs& a) {
  cmd.add_option("--table-memory-mb", a.table_memory_mb,
                 "Memory for the exact cost-to-go tables; past it the plain heuristic serves")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_option("--suboptimality", a.suboptimality,
                 "EPS >= 0: every UAV's cost within (1 + EPS) of its optimum given the load it saw "
                 "(0: exact); the result records uavs[k].bound")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd.add_flag("--no-tables", a.no_tables, "Plain heuristic only: still optimal, far slower (ties may pick other equal-cost paths)");
}

PlanResult plan_with_progress(const World& world, Method method, const std::string& source,
                              const SearchArgs& search) {
  Progress progress("stwo: " + method_name(method));
  PlanOptions options;
  options.table_memory_mb = search.table_memory_mb;
  options.use_tables = !search.no_tables;
  options.suboptimality = search.suboptimality;
  options.on_progress = [&](int done, int total) { progress.update(done, total); };
  try {
    PlanResult r = plan(world, method, options);
    progress.finish();
    if (r.tables_truncated && !r.table_fallback)
      std::cerr << "stwo: note: " << method_name(method)
                << ": the cost-to-go tables were cut to fit --table-memory-mb; later steps use the "
                   "flat bound (same optimality, slower)\n";
    if (r.table_fallback)
      std::cerr << "stwo: note: " << method_name(method)
                << ": the exact cost-to-go tables outgrew --table-memory-mb; the plain heuristic "
                   "served instead (same optimality, much slower)\n";
    return r;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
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
