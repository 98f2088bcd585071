#include "stwo/run/world_setup.hpp"

#include <cmath>
#include <iostream>

#include "stwo/io/json_file.hpp"
#include "stwo/io/known_fields.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/model/generator.hpp"
#include "stwo/model/validate.hpp"
#include "stwo/run/options.hpp"
#include "stwo/sweep/sweep.hpp"

namespace stwo::run {

void report_warnings(const std::string& file, const std::vector<std::string>& warnings, bool strict) {
  if (warnings.empty()) return;
  if (strict)
    throw InputError(file + ": " + warnings.front() +
                     (warnings.size() > 1 ? " (and " + std::to_string(warnings.size() - 1) + " more)" : "") +
                     " [--strict]");
  for (const auto& w : warnings) std::cerr << "stwo: warning: " << file << ": " << w << "\n";
}

void check_memory(const Scenario& s, const Workload& w, const std::optional<double>& memory_mb) {
  require_memory(estimate_memory(s, w), memory_mb ? *memory_mb : default_memory_limit_mb());
}

namespace {
// The scenario of o.file, its unknown fields reported (or refused).
Scenario read_scenario(const ScenarioOptions& o) {
  if (o.file.empty()) return default_scenario();
  const nlohmann::json j = read_json_file(o.file);
  Scenario s;
  try {
    s = scenario_from_json(j);
  } catch (const InputError& e) {
    throw InputError(o.file + ": " + e.what());
  }
  std::vector<std::string> warnings;
  for (const auto& u : unknown_scenario_fields(j)) warnings.push_back(u.message());
  const bool regenerates = o.uavs || o.seed;
  if (!regenerates && s.uav_generator && !s.uavs.empty() &&
      static_cast<std::size_t>(s.uav_generator->count) != s.uavs.size())
    warnings.push_back("uav_generator.count is " + std::to_string(s.uav_generator->count) + " but uavs lists " +
                       std::to_string(s.uavs.size()) +
                       " UAVs: the uavs list is planned (the generator draws only with --uavs or --seed, or "
                       "when \"uavs\" is absent)");
  report_warnings(o.file, warnings, o.strict);
  return s;
}

bool positive(const std::optional<double>& v) { return !v || (*v > 0 && std::isfinite(*v)); }

void check_overrides(const ScenarioOptions& o) {
  if (o.uavs && *o.uavs <= 0) throw UsageError("--uavs must be positive, got " + std::to_string(*o.uavs));
  if (o.seed && *o.seed < 0) throw UsageError("--seed must be >= 0");
  if (!positive(o.rate_mbps)) throw UsageError("--rate-mbps must be a positive number");
  if (!positive(o.agg_core_gbps)) throw UsageError("--agg-core-gbps must be a positive number");
  if (!positive(o.bs_agg_gbps)) throw UsageError("--bs-agg-gbps must be a positive number");
  if (o.horizon && *o.horizon <= 0) throw UsageError("--horizon must be positive");
  if (o.handover_cost && !(*o.handover_cost >= 0 && std::isfinite(*o.handover_cost)))
    throw UsageError("--handover-cost must be a number >= 0");
}
}  // namespace

std::string source_name(const ScenarioOptions& o) { return o.file.empty() ? std::string("default scenario") : o.file; }

std::unique_ptr<World> load_world(const ScenarioOptions& o) {
  return compile_world(read_scenario(o), o, source_name(o));
}

std::unique_ptr<World> compile_world(Scenario s, const ScenarioOptions& o, const std::string& source) {
  check_overrides(o);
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
    if (o.handover_cost) apply_sweep_param(s, "handover_cost", *o.handover_cost);
    if (o.own_traffic) s.cost.count_own_traffic = true;
    if (regenerate) s.uavs.clear();  // drawn below, after the memory check
    check_memory(s, o.workload, o.memory_mb);
    if (regenerate) regenerate_uavs(s);
    resolve_uavs(s);
    if (o.rate_mbps) apply_sweep_param(s, "rate_mbps", *o.rate_mbps);  // generator and every UAV
    auto world = std::make_unique<World>(s);
    check_plannable(*world);
    return world;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

}  // namespace stwo::run
