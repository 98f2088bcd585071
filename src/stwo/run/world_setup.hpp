// From a scenario (a file, or one in memory) and the overrides a user gave to
// a compiled World: the overrides checked, the UAVs drawn or resolved, the
// memory estimate checked before anything large is built, every UAV checked
// to be plannable. The CLI's --scenario/--uavs/... and the Python module's
// keyword arguments are the same ScenarioOptions.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stwo/model/scenario.hpp"
#include "stwo/model/world.hpp"
#include "stwo/search/memory_estimate.hpp"

namespace stwo::run {

struct ScenarioOptions {
  std::string file;  // empty: the embedded paper scenario
  std::optional<int> uavs;
  std::optional<long long> seed;
  std::optional<double> rate_mbps;
  std::optional<double> agg_core_gbps;
  std::optional<double> bs_agg_gbps;
  std::optional<int> horizon;
  bool allow_wait = false;
  std::optional<double> handover_cost;  // cost.handover_cost
  bool own_traffic = false;             // cost.count_own_traffic
  bool strict = false;                  // warnings (unknown fields, ...) are errors
  std::optional<double> memory_mb;      // unset: 75 % of physical memory
  Workload workload;                    // what the caller will do, for the memory estimate
};

// The file's name, or "default scenario".
std::string source_name(const ScenarioOptions& o);

// Reads o.file (or takes the embedded scenario), then compile_world.
std::unique_ptr<World> load_world(const ScenarioOptions& o);
// The same for a scenario already in memory; InputErrors are prefixed with
// `source`, bad override values are UsageErrors. o.file is not read.
std::unique_ptr<World> compile_world(Scenario s, const ScenarioOptions& o, const std::string& source);

// Prints each warning as "stwo: warning: FILE: ..." on stderr, or with
// `strict` throws the first as an InputError.
void report_warnings(const std::string& file, const std::vector<std::string>& warnings, bool strict);
// Refuses (InputError) a scenario the memory estimate says will not fit.
void check_memory(const Scenario& s, const Workload& w, const std::optional<double>& memory_mb);

}  // namespace stwo::run
