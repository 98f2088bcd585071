// Template implementation of time_cost_to_go (heuristic.hpp).
#pragma once

#include <algorithm>
#include <limits>
#include <queue>

namespace stwo {

template <class NodeCostAtTime>
TimeCostToGo time_cost_to_go(const World& world, int goal, int t_first, int t_flat,
                             bool allow_wait, NodeCostAtTime&& node_cost) {
  const int n = world.node_count();
  const double inf = std::numeric_limits<double>::infinity();
  const double alpha = world.scenario().cost.alpha;
  TimeCostToGo out;
  out.goal = goal;
  out.node_count = n;
  out.t_first = t_first;
  out.t_flat = std::max(t_flat, t_first);

  std::vector<double> w(n);
  // Flat part: static Dijkstra with the time-independent w(., t_flat).
  node_cost(out.t_flat, w);
  out.flat.assign(n, inf);
  {
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    out.flat[goal] = 0.0;
    open.push({0.0, goal});
    while (!open.empty()) {
      auto [h, q] = open.top();
      open.pop();
      if (h > out.flat[q]) continue;
      const std::uint8_t mask = world.move_mask(q);
      for (int m = 0; m < kMoveCount; ++m) {
        if (!(mask & (1u << m))) continue;
        const int p = world.move_target(q, m);
        const double c = (alpha * world.move_length(m) + w[q]) + h;
        if (c < out.flat[p]) {
          out.flat[p] = c;
          open.push({c, p});
        }
      }
    }
  }

  const int layers = out.t_flat - out.t_first;
  out.layers.assign(static_cast<std::size_t>(layers) * n, inf);
  std::vector<double> next = out.flat;  // J(., t+1)
  double alen[9];
  for (int m = 0; m <= kMoveCount; ++m) alen[m] = alpha * world.move_length(m);
  for (int t = out.t_flat - 1; t >= out.t_first; --t) {
    node_cost(t + 1, w);
    double* cur = &out.layers[static_cast<std::size_t>(t - out.t_first) * n];
    for (int p = 0; p < n; ++p) {
      const std::uint8_t mask = world.move_mask(p);
      double best = allow_wait ? (alen[kWait] + w[p]) + next[p] : inf;
      for (int m = 0; m < kMoveCount; ++m) {
        if (!(mask & (1u << m))) continue;
        const int q = world.move_target(p, m);
        best = std::min(best, (alen[m] + w[q]) + next[q]);
      }
      cur[p] = best;
    }
    cur[goal] = 0.0;
    next.assign(cur, cur + n);
  }
  return out;
}

}  // namespace stwo
