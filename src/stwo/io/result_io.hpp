// Result files (docs/FORMATS.md): self-contained JSON that can be re-evaluated
// without the scenario file.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "stwo/model/metrics.hpp"
#include "stwo/search/planners.hpp"

namespace stwo {

inline constexpr const char* kResultSchema = "stwo.result/1";

nlohmann::json metrics_to_json(const Metrics& m);
// STWO-NC's stats.rounds: each round's metrics.
nlohmann::json rounds_to_json(const PlanResult& result);

// With include_timing false, stats.wall_ms is left out so that two runs give
// byte-identical files.
nlohmann::json result_to_json(const World& world, const PlanResult& result, const Metrics& metrics,
                              bool include_timing);

struct LoadedResult {
  Scenario scenario;
  Method method = Method::Stwo;
  std::vector<UavPlan> uavs;
  std::vector<std::vector<double>> reported_rsrp;        // per UAV, per step
  std::vector<std::vector<double>> reported_link_loads;  // per link, per step (Gbps)
  nlohmann::json reported_metrics;
  std::vector<int> planning_order;  // empty: the scenario's order
};

// Parses a result file's content; errors name the field. Path nodes are
// converted back to node indices with the scenario's grid.
LoadedResult result_from_json(const nlohmann::json& j);

}  // namespace stwo
