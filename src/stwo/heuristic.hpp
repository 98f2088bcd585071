// Lower bounds on the cost to go, used as the A* heuristic h(n) of Eq. (9).
//
// Why h is consistent. Every step into (p', t+1) costs
//   alpha*C_dist + [static node part at p'] + [time part at t+1]
// and each method's step cost is bounded below by
//   alpha*C_dist + s(p') + m(t+1),
// with s(p) = beta*min_b C_sig(p, b) (0 for the distance-only and optical-only
// methods) and m(t) = gamma*min_b C_opt(b, t) (0 for the load-blind methods):
// min_b (x_b + y_b) >= min_b x_b + min_b y_b. We use
//   h(p, t) = H(p) + M(t + d(p)) - M(t),   M(t) = sum_{tau=1..t} m(tau),
// where H is the exact static cost to go (backward Dijkstra with entry cost
// alpha*C_dist + s) and d(p) the fewest steps to the goal (BFS).
// Consistency, h(p,t) <= c((p,t),(p',t+1)) + h(p',t+1):
//   H(p) <= alpha*C_dist + s(p') + H(p')          (H is a shortest-path distance)
//   M(t+d(p)) - M(t) <= m(t+1) + M(t+1+d(p')) - M(t+1)
//                     = M(t+1+d(p')) - M(t)         (d(p) <= d(p')+1, m >= 0)
// and h = 0 at the goal. A wait step is the case p' = p. States with
// t + d(p) beyond the horizon cannot reach the goal in time and are pruned.
#pragma once

#include <limits>
#include <vector>

#include "stwo/world.hpp"

namespace stwo {

inline constexpr int kUnreachable = std::numeric_limits<int>::max() / 4;

struct StaticCostToGo {
  int goal = -1;
  std::vector<double> cost;  // H(p); +inf where the goal cannot be reached
  std::vector<int> steps;    // d(p); kUnreachable where the goal cannot be reached
};

// Backward Dijkstra from the goal over the legal moves, entering node q costs
// alpha * C_dist + node_cost[q]; and BFS for the fewest steps.
StaticCostToGo static_cost_to_go(const World& world, int goal, const std::vector<double>& node_cost,
                                 double alpha);

// M(t) for t = 0..T-1 from the per-step lower bound m(t), m(0) unused.
std::vector<double> prefix_sums(const std::vector<double>& per_step);

}  // namespace stwo

namespace stwo {

// The exact cost to go J(p, t) of a time-dependent node cost w(p, t), by a
// backward dynamic programme over time layers (no deadline):
//   J(goal, t) = 0,  J(p, t) = min_m [(alpha*len_m + w(q, t+1)) + J(q, t+1)],
// and for t >= t_flat, where w no longer depends on t, J(p, t) = H_flat(p).
// Because sequential planning only ever adds load, C_opt and hence w never
// decrease, so a table built under an earlier load state stays a lower bound
// of every later step cost and keeps h consistent: J_old(p,t) <= c_old + J_old(p',t+1)
// <= c_new + J_old(p',t+1). The search takes max(h, J_old), itself consistent.
class TimeCostToGo {
 public:
  int goal = -1;
  int t_first = 0;  // first layer held
  int t_flat = 0;   // from here on J = flat
  std::vector<double> flat;    // H_flat(p)
  std::vector<double> layers;  // J(p, t) for t_first <= t < t_flat, [t - t_first][p]
  int node_count = 0;

  double at(int node, int t) const {
    if (t >= t_flat) return flat[node];
    return layers[static_cast<std::size_t>(t - t_first) * node_count + node];
  }
};

// `node_cost(t, out)` fills w(., t) for every node (+inf where impassable);
// w must not depend on t for t >= t_flat.
template <class NodeCostAtTime>
TimeCostToGo time_cost_to_go(const World& world, int goal, int t_first, int t_flat,
                             bool allow_wait, NodeCostAtTime&& node_cost);

}  // namespace stwo

#include "stwo/heuristic_impl.hpp"
