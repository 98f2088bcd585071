// With a handover cost H (docs/BEYOND.md) the state carries its serving BS b, and
// the plain heuristic h0(p, t), blind to handovers, leaves every state within
// k*H of the optimum in the search's band. The stay bound raises it:
//
//   h(p, t, b) = min( max(h0(p, t), S_b(p, t)),  h0(p, t) + H )
//
// where S_b is a lower bound on the cost to go of a UAV that keeps b to the
// goal: any path either never leaves b (cost >= S_b, and >= h0) or hands
// over at least once (cost >= h0 + H). S_b has the form of the plain bound,
// on the nodes where b is one of the method's choices:
//   S_b(p, t) = D_b(p) + M_b(t + d(p)) - M_b(t),
// D_b the static cost to go (backward Dijkstra entering q at
// alpha*C_dist + static_b(q), +inf where b is no choice), d the fewest steps
// (of any path: fewer than a stay-on-b path needs) and M_b the prefix sum of
// the time part time_b(t) >= 0 (gamma * C_opt(b, t), or 0).
//
// Consistency, h(s) <= c(s, s') + h(s') for s = (p, t, b), s' = (p', t+1, b'):
// g_b = max(h0, S_b) is consistent along stay-on-b steps (both are: S_b by
// heuristic.hpp's proof with node cost static_b + time_b, h0 because the step
// costs at least its min over BSs). If b' = b the step costs c = base_b and
//   h(s) <= g_b(p,t) <= c + g_b(p',t+1),  h(s) <= h0(p,t) + H <= c + h0(p',t+1) + H,
// so h(s) <= c + h(s'). If b' != b, c >= min_b base + H and
//   h(s) <= h0(p,t) + H <= c + h0(p',t+1) <= c + h(s')   (h >= h0).
// At the goal h0 = S_b = 0, so h = 0.
#pragma once

#include <vector>

#include "stwo/search/cost_policy.hpp"
#include "stwo/search/heuristic.hpp"

namespace stwo {

class StayBound {
 public:
  // static_of(node, f) calls f(bs, static_b(node)) for each of the method's
  // choices at node; `to_goal` gives d(p).
  template <class StaticOf>
  StayBound(const World& world, const StaticCostToGo& to_goal, double handover, StaticOf&& static_of)
      : to_goal_(&to_goal), handover_(handover) {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<std::vector<double>> node_cost(static_cast<std::size_t>(world.bs_count()));
    for (int n = 0; n < world.node_count(); ++n) {
      if (!world.passable(n)) continue;
      static_of(n, [&](int bs, double c) {
        auto& v = node_cost[static_cast<std::size_t>(bs)];
        if (v.empty()) v.assign(static_cast<std::size_t>(world.node_count()), inf);
        v[static_cast<std::size_t>(n)] = c;
      });
    }
    const double alpha = world.scenario().cost.alpha;
    cost_.resize(node_cost.size());
    for (std::size_t b = 0; b < node_cost.size(); ++b)
      if (!node_cost[b].empty() && node_cost[b][static_cast<std::size_t>(to_goal.goal)] < inf)
        cost_[b] = static_cost_to_go(world, to_goal.goal, node_cost[b], alpha).cost;
  }

  // h(p, t, b) of the header from h0 = h0(p, t); `time_prefix[b]` is M_b.
  double raise(double h0, int node, int t, int bs, const std::vector<std::vector<double>>& time_prefix) const {
    const auto& d = cost_[static_cast<std::size_t>(bs)];
    const double with_handover = h0 + handover_;
    if (d.empty()) return with_handover;  // b does not serve the goal: a handover is certain
    const auto& m = time_prefix[static_cast<std::size_t>(bs)];
    const std::size_t now = static_cast<std::size_t>(t);
    const double stay =
        d[static_cast<std::size_t>(node)] + (m[now + static_cast<std::size_t>(to_goal_->steps[node])] - m[now]);
    return std::min(std::max(h0, stay), with_handover);
  }

 private:
  const StaticCostToGo* to_goal_;
  double handover_;
  std::vector<std::vector<double>> cost_;  // D_b per node; empty: b is no choice at the goal
};

// M_b(t) per BS: prefix sums of the choices' time parts time_b(t).
template <BoundedPolicy Policy>
std::vector<std::vector<double>> stay_time_prefix(const World& world, const Policy& policy, int steps) {
  std::vector<std::vector<double>> out(static_cast<std::size_t>(world.bs_count()));
  std::vector<double> per_step(static_cast<std::size_t>(steps));
  for (int b = 0; b < world.bs_count(); ++b) {
    for (int t = 0; t < steps; ++t) per_step[static_cast<std::size_t>(t)] = policy.choice_time(b, t);
    out[static_cast<std::size_t>(b)] = prefix_sums(per_step);
  }
  return out;
}

}  // namespace stwo
