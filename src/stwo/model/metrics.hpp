// docs/MODEL.md metrics, computed the same way for every method from the final
// paths and serving BSs.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "stwo/model/plan.hpp"
#include "stwo/model/world.hpp"

namespace stwo {

struct Metrics {
  double peak_load = 0;         // max_{l,t} U_l(t)
  double congestion_ratio = 0;  // share of (l, t) samples with U > congestion threshold
  double hotspot_ratio = 0;     // share of (l, t) samples with U > hotspot threshold
  std::map<std::string, double> peak_load_by_kind;
  double avg_rsrp_dbm = 0;  // mean over all UAV-steps
  double avg_length_m = 0;  // mean over UAVs
  int makespan = 0;         // T_end, the latest arrival
  long long handovers = 0;  // steps whose serving BS differs from the step before
  // Beyond the paper:
  double min_rsrp_dbm = 0;        // worst UAV-step
  double below_target_ratio = 0;  // share of UAV-steps with RSRP < RSRP_tar
  double mean_flight_steps = 0;   // mean of arrival - departure
};

// Load_l(t) in Gbps for t = 0..T_end, background included: [link][t].
std::vector<std::vector<double>> link_loads_gbps(const World& world, const std::vector<UavPlan>& uavs);

Metrics compute_metrics(const World& world, const std::vector<UavPlan>& uavs);

}  // namespace stwo
