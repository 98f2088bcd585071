#include "stwo/model/optical.hpp"

#include <algorithm>
#include <limits>

#include "stwo/model/world.hpp"

namespace stwo {

// Eq. (6)
double optical_cost(double u_max, double theta, double k) {
  const double excess = std::max(0.0, u_max - theta);
  return u_max + k * excess * excess;
}

LoadState::LoadState(const World& world, int time_steps)
    : world_(world), time_steps_(time_steps), bs_count_(world.bs_count()) {
  const auto& links = world.scenario().links;
  capacity_mbps_.resize(links.size());
  load_.resize(links.size() * static_cast<std::size_t>(time_steps_));
  for (std::size_t l = 0; l < links.size(); ++l) {
    capacity_mbps_[l] = links[l].capacity_gbps * 1000.0;
    std::fill_n(&load_[l * time_steps_], time_steps_, links[l].background_gbps * 1000.0);
    background_mbps_.push_back(links[l].background_gbps * 1000.0);
  }
  umax_.resize(static_cast<std::size_t>(time_steps_) * bs_count_);
  copt_.resize(umax_.size());
  min_copt_.resize(time_steps_);
  for (int t = 0; t < time_steps_; ++t) refresh(t);
  background_copt_.assign(copt_.begin(), copt_.begin() + bs_count_);
}

double LoadState::utilization(int link, int t) const {
  return offered_load_ratio(load_[idx(link, t)], capacity_mbps_[link]);
}

template <class F>
double LoadState::u_max_over(int b, F&& load_of) const {
  // Eq. (5): U_max(b, t) = max over l in P_b of U_l(t).
  double u = 0.0;
  for (int l : world_.backhaul(b)) u = std::max(u, offered_load_ratio(load_of(l) + own_rate_mbps_, capacity_mbps_[l]));
  return u;
}

void LoadState::set_own_rate(double rate_mbps) {
  if (rate_mbps == own_rate_mbps_) return;
  own_rate_mbps_ = rate_mbps;
  for (int t = 0; t < time_steps_; ++t) refresh(t);
  const auto& cost = world_.scenario().cost;
  for (int b = 0; b < bs_count_; ++b)
    background_copt_[b] = optical_cost(u_max_over(b, [&](int l) { return background_mbps_[l]; }), cost.theta, cost.k);
}

void LoadState::refresh(int t) {
  const auto& cost = world_.scenario().cost;
  double best = std::numeric_limits<double>::infinity();
  for (int b = 0; b < bs_count_; ++b) {
    const double u = u_max_over(b, [&](int l) { return load_[idx(l, t)]; });
    const std::size_t i = static_cast<std::size_t>(t) * bs_count_ + b;
    umax_[i] = u;
    copt_[i] = optical_cost(u, cost.theta, cost.k);
    best = std::min(best, copt_[i]);
  }
  min_copt_[t] = best;
}

void LoadState::add_traffic(int departure, const std::vector<int>& serving_bs, double rate_mbps) {
  for (std::size_t s = 0; s < serving_bs.size(); ++s) {
    const int t = departure + static_cast<int>(s);
    if (t >= time_steps_) break;
    for (int l : world_.backhaul(serving_bs[s])) load_[idx(l, t)] += rate_mbps;
    refresh(t);
    quiet_from_ = std::max(quiet_from_, t + 1);
  }
}

}  // namespace stwo
