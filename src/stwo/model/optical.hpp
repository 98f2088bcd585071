// Optical backhaul: offered-load ratio (Eq. 2), U_max (Eq. 5), C_opt (Eq. 6)
// and the time-indexed link load that sequential planning updates (Alg. 1).
#pragma once

#include <cstddef>
#include <vector>

namespace stwo {

// Eq. (2): U_l(t) = Load_l(t) / Capacity_l (both in the same unit).
inline double offered_load_ratio(double load, double capacity) { return load / capacity; }

// Eq. (6): C_opt = U_max + k * max(0, U_max - theta)^2.
double optical_cost(double u_max, double theta, double k);

class World;

// Load_l(t) in Mbps on dense [link][t] arrays, with the per-(t, BS) tables the
// planners read: U_max(b, t) (Eq. 5), C_opt(b, t) (Eq. 6) and min_b C_opt(b, t).
// Tables are refreshed only at the steps where a UAV's traffic changed them.
class LoadState {
 public:
  LoadState(const World& world, int time_steps);

  int time_steps() const { return time_steps_; }
  double load_mbps(int link, int t) const { return load_[idx(link, t)]; }
  double utilization(int link, int t) const;  // Eq. (2)
  double u_max(int bs, int t) const { return umax_[static_cast<std::size_t>(t) * bs_count_ + bs]; }
  double c_opt(int bs, int t) const { return copt_[static_cast<std::size_t>(t) * bs_count_ + bs]; }
  const double* c_opt_row(int t) const { return &copt_[static_cast<std::size_t>(t) * bs_count_]; }
  double min_c_opt(int t) const { return min_copt_[t]; }
  // C_opt(b) under background load alone.
  const std::vector<double>& background_c_opt() const { return background_copt_; }
  // First step from which no UAV traffic has been added: C_opt is constant after it.
  int quiet_from() const { return quiet_from_; }

  // docs/BEYOND.md cost.count_own_traffic: the per-(t, BS) tables (U_max, C_opt,
  // min C_opt, background C_opt) as if `rate_mbps` more flowed on every link
  // of each BS's path, i.e. the cost the planned UAV itself adds. load_mbps()
  // and utilization() stay the traffic alone. 0 (the default) is the paper's
  // model, bit for bit (x + 0.0 == x).
  void set_own_rate(double rate_mbps);
  double own_rate() const { return own_rate_mbps_; }

  // Adds `rate_mbps` of traffic on the backhaul path of `serving_bs[s]` at
  // step `departure + s`, for every step s of a path (Alg. 1, line 15).
  void add_traffic(int departure, const std::vector<int>& serving_bs, double rate_mbps);

 private:
  std::size_t idx(int link, int t) const { return static_cast<std::size_t>(link) * time_steps_ + t; }
  void refresh(int t);
  // Eq. (5) for BS b over the link loads load_of(l), plus the own rate.
  template <class F>
  double u_max_over(int b, F&& load_of) const;

  const World& world_;
  int time_steps_;
  int bs_count_;
  std::vector<double> capacity_mbps_;
  std::vector<double> load_;
  std::vector<double> background_mbps_;
  double own_rate_mbps_ = 0.0;
  std::vector<double> umax_;
  std::vector<double> copt_;
  std::vector<double> min_copt_;
  std::vector<double> background_copt_;
  int quiet_from_ = 0;
};

}  // namespace stwo
