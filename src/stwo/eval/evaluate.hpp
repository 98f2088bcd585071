// Independent re-evaluation of a plan: legality of every path, the serving-BS
// rule, each UAV's cost under the load it saw, and the metrics. Used by
// `stwo check` and by the tests.
#pragma once

#include <string>
#include <vector>

#include "stwo/model/metrics.hpp"
#include "stwo/search/planners.hpp"

namespace stwo {

struct Evaluation {
  std::vector<double> costs;          // recomputed cost per UAV
  std::vector<double> lengths_m;      // recomputed length per UAV
  Metrics metrics;                    // recomputed metrics
  std::vector<std::string> problems;  // empty when every path is legal and rule-abiding
};

// `planning_order`: scenario indices in the order a sequential method planned
// them (empty: the scenario's order); each UAV's cost is checked under the
// load of the UAVs planned before it.
Evaluation evaluate_plans(const World& world, Method method, const std::vector<UavPlan>& uavs,
                          const std::vector<int>& planning_order = {});

}  // namespace stwo
