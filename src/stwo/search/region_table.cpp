#include "stwo/search/region_table.hpp"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <queue>
#include <utility>

namespace stwo {

void RegionTable::clear() {
  for (int n : nodes_) compact_[static_cast<std::size_t>(n)] = -1;
  nodes_.clear();
  lo_.clear();
  hi_.clear();
  offset_.clear();
  next_.clear();
  layer_start_.clear();
  by_layer_.clear();
  j_.clear();
  volume_ = 0;
}

bool RegionTable::prepare(const World& world, const StaticCostToGo& to_goal, const std::vector<double>& static_cost,
                          int start, int departure, int horizon, double upper, std::size_t max_states) {
  const std::size_t n_nodes = static_cast<std::size_t>(world.node_count());
  if (compact_.size() != n_nodes) {
    compact_.assign(n_nodes, -1);
    s_.assign(n_nodes, kInf);
    nodes_.clear();
  }
  clear();
  departure_ = departure;
  goal_ = to_goal.goal;
  if (!(upper < kInf)) return false;
  // Slack against rounding: a state left out by a hair would make J_R too high.
  const double limit = upper * (1.0 + 1e-9) + 1e-9;
  const double alpha = world.scenario().cost.alpha;
  const bool allow_wait = world.scenario().motion.allow_wait;
  const double per_move = allow_wait ? 0.0 : alpha * world.move_length(0);

  // Bounded Dijkstra from the start: S(p), only over nodes with S + H <= U.
  // It gives up as soon as the region is sure to hold more than max_states
  // states: each settled node's window (below) holds at least
  // min(horizon - d, (U - H - S) / per_move) - lo + 1 steps, since
  // S_lambda <= S. The answer is the same as the full count's, only sooner.
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::vector<int> seen;
  s_[static_cast<std::size_t>(start)] = 0.0;
  seen.push_back(start);
  open.push({0.0, start});
  const int si = world.node_i(start), sj = world.node_j(start);
  // Node p's window of tau, [lo, hi] (hi = lo - 1 when empty), for a lower
  // bound `forward` on the cost of reaching it (the tests of the header).
  auto window = [&](int p, double forward) {
    const int lo = std::max(std::abs(world.node_i(p) - si), std::abs(world.node_j(p) - sj));
    int hi = horizon - to_goal.steps[static_cast<std::size_t>(p)];
    if (per_move > 0) {
      const double by_cost = std::floor((limit - to_goal.cost[static_cast<std::size_t>(p)] - forward) / per_move);
      if (by_cost < hi) hi = static_cast<int>(std::max(-1.0, by_cost));
    }
    return std::pair{lo, std::max(hi, lo - 1)};
  };
  std::size_t least_volume = 0;
  while (!open.empty()) {
    const auto [s, p] = open.top();
    open.pop();
    if (s > s_[static_cast<std::size_t>(p)] || compact_[static_cast<std::size_t>(p)] >= 0) continue;
    compact_[static_cast<std::size_t>(p)] = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back(p);
    {
      const auto [lo, hi] = window(p, s);
      least_volume += static_cast<std::size_t>(hi - lo + 1);
      if (least_volume > max_states) {
        for (int q : seen) s_[static_cast<std::size_t>(q)] = kInf;
        clear();
        return false;
      }
    }
    if (p == goal_) continue;  // paths end at the goal
    const std::uint8_t mask = world.move_mask(p);
    for (int m = 0; m < kMoveCount; ++m) {
      if (!(mask & (1u << m))) continue;
      const int q = world.move_target(p, m);
      const double c = s + (alpha * world.move_length(m) + static_cost[static_cast<std::size_t>(q)]);
      if (!(c + to_goal.cost[static_cast<std::size_t>(q)] <= limit) || c >= s_[static_cast<std::size_t>(q)]) continue;
      if (s_[static_cast<std::size_t>(q)] == kInf) seen.push_back(q);
      s_[static_cast<std::size_t>(q)] = c;
      open.push({c, q});
    }
  }
  for (int p : seen) s_[static_cast<std::size_t>(p)] = kInf;

  // S_lambda: the same static costs less lambda = per_move a step (>= 0, as
  // every move costs >= per_move), over the region's nodes. A tau-step path
  // to p costs >= S_lambda(p) + lambda * tau, which bounds tau from above.
  const std::size_t n_cells = nodes_.size();
  std::vector<double> s_lambda(n_cells, kInf);
  s_lambda[0] = 0.0;  // the start is the first node settled
  open.push({0.0, 0});
  while (!open.empty()) {
    const auto [s, c] = open.top();
    open.pop();
    if (s > s_lambda[static_cast<std::size_t>(c)]) continue;
    const int p = nodes_[static_cast<std::size_t>(c)];
    if (p == goal_) continue;
    const std::uint8_t mask = world.move_mask(p);
    for (int m = 0; m < kMoveCount; ++m) {
      if (!(mask & (1u << m))) continue;
      const int q = world.move_target(p, m);
      const std::int32_t cq = compact_[static_cast<std::size_t>(q)];
      if (cq < 0) continue;
      const double step = (alpha * world.move_length(m) + static_cost[static_cast<std::size_t>(q)]) - per_move;
      const double v = s + std::max(0.0, step);
      if (v < s_lambda[static_cast<std::size_t>(cq)]) {
        s_lambda[static_cast<std::size_t>(cq)] = v;
        open.push({v, cq});
      }
    }
  }

  // Windows of tau per cell, then the volume.
  lo_.resize(n_cells);
  hi_.resize(n_cells);
  offset_.resize(n_cells);
  int top = -1;
  for (std::size_t c = 0; c < n_cells; ++c) {
    const auto [lo, hi] = window(nodes_[c], s_lambda[c]);
    lo_[c] = lo;
    hi_[c] = hi;
    offset_[c] = volume_;
    volume_ += static_cast<std::size_t>(hi - lo + 1);
    top = std::max(top, hi);
    if (volume_ > max_states) {
      clear();
      return false;
    }
  }
  if (top < 0) {
    clear();
    return false;
  }

  // Cells by layer (counting sort), and each cell's neighbours in the region.
  layer_start_.assign(static_cast<std::size_t>(top) + 3, 0);
  for (std::size_t c = 0; c < n_cells; ++c)
    for (int tau = lo_[c]; tau <= hi_[c]; ++tau) ++layer_start_[static_cast<std::size_t>(tau) + 1];
  for (std::size_t k = 1; k < layer_start_.size(); ++k) layer_start_[k] += layer_start_[k - 1];
  by_layer_.resize(volume_);
  std::vector<std::uint32_t> fill_at(layer_start_.begin(), layer_start_.end() - 1);
  for (std::size_t c = 0; c < n_cells; ++c)
    for (int tau = lo_[c]; tau <= hi_[c]; ++tau)
      by_layer_[fill_at[static_cast<std::size_t>(tau)]++] = static_cast<std::uint32_t>(c);
  next_.assign(n_cells * 9, -1);
  for (std::size_t c = 0; c < n_cells; ++c) {
    const int p = nodes_[c];
    const std::uint8_t mask = world.move_mask(p);
    for (int m = 0; m < kMoveCount; ++m)
      if (mask & (1u << m))
        next_[c * 9 + static_cast<std::size_t>(m)] = compact_[static_cast<std::size_t>(world.move_target(p, m))];
    if (allow_wait) next_[c * 9 + kWait] = static_cast<std::int32_t>(c);
  }
  return true;
}

}  // namespace stwo
