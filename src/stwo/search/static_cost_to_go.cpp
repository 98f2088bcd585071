// The static parts of the heuristic (heuristic.hpp): H and d by a backward
// Dijkstra and BFS from the goal, and the prefix sums M(t).
#include "stwo/search/heuristic.hpp"

#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace stwo {

StaticCostToGo static_cost_to_go(const World& world, int goal, const std::vector<double>& node_cost, double alpha) {
  const int n_nodes = world.node_count();
  StaticCostToGo out;
  out.goal = goal;
  out.cost.assign(n_nodes, std::numeric_limits<double>::infinity());
  out.steps.assign(n_nodes, kUnreachable);

  // Moves are symmetric (passability and the corner rule do not depend on the
  // direction), so the predecessors of q are the targets of q's own moves.
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  out.cost[goal] = 0.0;
  open.push({0.0, goal});
  while (!open.empty()) {
    auto [h, q] = open.top();
    open.pop();
    if (h > out.cost[q]) continue;
    const std::uint8_t mask = world.move_mask(q);
    for (int m = 0; m < kMoveCount; ++m) {
      if (!(mask & (1u << m))) continue;
      const int p = world.move_target(q, m);
      // Summed as the search sums: (alpha*len + node cost) + cost to go.
      const double c = (alpha * world.move_length(m) + node_cost[q]) + h;
      if (c < out.cost[p]) {
        out.cost[p] = c;
        open.push({c, p});
      }
    }
  }

  std::deque<int> frontier{goal};
  out.steps[goal] = 0;
  while (!frontier.empty()) {
    const int q = frontier.front();
    frontier.pop_front();
    const std::uint8_t mask = world.move_mask(q);
    for (int m = 0; m < kMoveCount; ++m) {
      if (!(mask & (1u << m))) continue;
      const int p = world.move_target(q, m);
      if (out.steps[p] == kUnreachable) {
        out.steps[p] = out.steps[q] + 1;
        frontier.push_back(p);
      }
    }
  }
  return out;
}

std::vector<double> prefix_sums(const std::vector<double>& per_step) {
  std::vector<double> prefix(per_step.size(), 0.0);
  for (std::size_t t = 1; t < per_step.size(); ++t) prefix[t] = prefix[t - 1] + per_step[t];
  return prefix;
}

}  // namespace stwo
