#include "stwo/model/metrics.hpp"

#include <algorithm>
#include <limits>

#include "stwo/model/optical.hpp"

namespace stwo {

namespace {
int latest_arrival(const std::vector<UavPlan>& uavs) {
  int t_end = 0;
  for (const auto& u : uavs) t_end = std::max(t_end, u.arrival);
  return t_end;
}
}  // namespace

std::vector<std::vector<double>> link_loads_gbps(const World& world, const std::vector<UavPlan>& uavs) {
  const auto& links = world.scenario().links;
  const int steps = latest_arrival(uavs) + 1;
  // Summed in Mbps, then converted once, so integer rates add up exactly.
  std::vector<std::vector<double>> mbps(links.size());
  for (std::size_t l = 0; l < links.size(); ++l) mbps[l].assign(steps, links[l].background_gbps * 1000.0);
  for (const auto& u : uavs)
    for (std::size_t s = 0; s < u.serving.size(); ++s)
      for (int l : world.backhaul(u.serving[s])) mbps[l][u.departure + s] += u.rate_mbps;
  for (auto& series : mbps)
    for (double& v : series) v /= 1000.0;
  return mbps;
}

Metrics compute_metrics(const World& world, const std::vector<UavPlan>& uavs) {
  const auto& scenario = world.scenario();
  Metrics m;
  m.makespan = latest_arrival(uavs);
  const auto loads = link_loads_gbps(world, uavs);
  long long samples = 0, congested = 0, hot = 0;
  for (std::size_t l = 0; l < loads.size(); ++l) {
    const auto& link = scenario.links[l];
    double& kind_peak = m.peak_load_by_kind.try_emplace(link.kind, 0.0).first->second;
    for (double load : loads[l]) {
      const double u = offered_load_ratio(load, link.capacity_gbps);  // Eq. (2)
      m.peak_load = std::max(m.peak_load, u);
      kind_peak = std::max(kind_peak, u);
      congested += u > scenario.metrics.congestion_threshold;
      hot += u > scenario.metrics.hotspot_threshold;
      ++samples;
    }
  }
  if (samples > 0) {
    m.congestion_ratio = static_cast<double>(congested) / static_cast<double>(samples);
    m.hotspot_ratio = static_cast<double>(hot) / static_cast<double>(samples);
  }

  double rsrp_sum = 0, length_sum = 0, flight_sum = 0;
  long long steps = 0, below = 0;
  m.min_rsrp_dbm = std::numeric_limits<double>::infinity();
  for (const auto& u : uavs) {
    length_sum += u.length_m;
    flight_sum += u.arrival - u.departure;
    for (std::size_t s = 0; s < u.nodes.size(); ++s) {
      const double r = world.rsrp(u.nodes[s], u.serving[s]);
      rsrp_sum += r;
      m.min_rsrp_dbm = std::min(m.min_rsrp_dbm, r);
      below += r < scenario.radio.rsrp_target_dbm;
      ++steps;
      if (s > 0 && u.serving[s] != u.serving[s - 1]) ++m.handovers;
    }
  }
  if (steps > 0) {
    m.avg_rsrp_dbm = rsrp_sum / static_cast<double>(steps);
    m.below_target_ratio = static_cast<double>(below) / static_cast<double>(steps);
  } else {
    m.min_rsrp_dbm = 0;
  }
  if (!uavs.empty()) {
    m.avg_length_m = length_sum / static_cast<double>(uavs.size());
    m.mean_flight_steps = flight_sum / static_cast<double>(uavs.size());
  }
  return m;
}

}  // namespace stwo
