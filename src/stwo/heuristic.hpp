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
