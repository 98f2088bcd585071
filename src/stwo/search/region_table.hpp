// The exact cost to go of one UAV, computed only in the space-time region
// that a path of cost <= U can visit (U: the cost of a real path). Its work is
// the region's volume, not side^2 x T, so it scales to city grids.
//
// The region. S(p) is the static cost from the start to p and H(p) from p to
// the goal, under the per-node lower bounds s(q) of every step's node cost
// (heuristic.hpp). A path of cost <= U visits (p, t = t0 + tau) only if
//   S(p) + H(p) <= U                           (its cost through p),
//   tau >= cheb(start, p)                      (one cell per step at most),
//   tau + d(p) <= horizon                      (it must still arrive),
//   S_l(p) + l*tau + H(p) <= U                 (without waits every move costs
//                                               >= l = alpha*res; S_l is S with
//                                               l taken off every step).
// The bounded Dijkstra that finds S relaxes only nodes inside the first test,
// which leaves every such path's prefix intact, so its S is a valid (tighter) one.
//
// Why the search stays exact. J_R(p, t) = min over moves into the region of
// (alpha*len + w(q, t+1)) + J_R(q, t+1), +inf outside it, is the cost to go
// of paths that stay in the region, so J_R >= J. Every state of an optimal
// path P* lies in the region (its prefix and remainder cost <= C* <= U) and so
// does P*'s remainder, hence J_R = J on P*. A* (with reopening, search.hpp)
// keeps some state s of P* open with its optimal g until the goal is popped,
// with f(s) = g*(s) + J(s) = C*: the goal is popped with cost <= C*. States
// outside the region get key +inf and are never expanded before the goal.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "stwo/model/world.hpp"
#include "stwo/search/heuristic.hpp"

namespace stwo {

class RegionTable {
 public:
  // Prepares the region of a UAV from `start` (departing at `departure`)
  // to to_goal.goal for paths costing at most `upper` (see above): the
  // bounded Dijkstra and the windows, not yet the values. Returns false
  // (and leaves the table empty) when the region would exceed `max_states`.
  bool prepare(const World& world, const StaticCostToGo& to_goal, const std::vector<double>& static_cost, int start,
               int departure, int horizon, double upper, std::size_t max_states);

  // Fills J_R from the node costs w(q, t) = policy.serve(q, t).cost, the
  // values the search itself adds, summed as the search sums them.
  template <class Policy>
  void fill(const World& world, const Policy& policy);

  std::size_t volume() const { return volume_; }

  double at(int node, int t) const {
    const std::int32_t c = compact_[static_cast<std::size_t>(node)];
    if (c < 0) return kInf;
    const int tau = t - departure_;
    if (tau < lo_[c] || tau > hi_[c]) return kInf;
    return j_[offset_[c] + static_cast<std::size_t>(tau - lo_[c])];
  }

  // Bytes the region's arrays take per state and per cell (memory estimate).
  static constexpr double kBytesPerState = sizeof(double) + sizeof(std::uint32_t);

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  void clear();

  int departure_ = 0;
  int goal_ = -1;
  std::size_t volume_ = 0;
  std::vector<std::int32_t> compact_;       // node -> region cell, -1 outside (node_count)
  std::vector<double> s_;                   // S per node during prepare (node_count)
  std::vector<int> nodes_;                  // region cell -> node
  std::vector<int> lo_, hi_;                // window of tau per cell
  std::vector<std::size_t> offset_;         // start of the cell's values in j_
  std::vector<std::int32_t> next_;          // [cell][move 0..8]: neighbour cell or -1
  std::vector<std::uint32_t> layer_start_;  // cells active at tau: by_layer_[layer_start_[tau] ..]
  std::vector<std::uint32_t> by_layer_;
  std::vector<double> j_;                                 // J_R per (cell, tau in window)
  std::vector<double> a_straight_, a_diagonal_, a_wait_;  // step sums into the next layer
};

template <class Policy>
void RegionTable::fill(const World& world, const Policy& policy) {
  const std::size_t n_cells = nodes_.size();
  const double alpha = world.scenario().cost.alpha;
  const double alen_straight = alpha * world.move_length(0);
  const double alen_diagonal = alpha * world.move_length(4);
  a_straight_.assign(n_cells, kInf);
  a_diagonal_.assign(n_cells, kInf);
  a_wait_.assign(n_cells, kInf);
  j_.assign(volume_, kInf);
  // layer_start_ covers tau = 0 .. top + 1 (the last one empty) and an end.
  const int top = static_cast<int>(layer_start_.size()) - 3;
  for (int tau = top; tau >= 0; --tau) {
    // a_*[q] hold (alpha*len + w(q, t0 + tau + 1)) + J_R(q, tau + 1), +inf
    // where q is not in the region at tau + 1.
    for (std::uint32_t k = layer_start_[tau]; k < layer_start_[tau + 1]; ++k) {
      const std::uint32_t c = by_layer_[k];
      double& out = j_[offset_[c] + static_cast<std::size_t>(tau - lo_[c])];
      if (nodes_[c] == goal_) {
        out = 0.0;
        continue;
      }
      const std::int32_t* nb = &next_[static_cast<std::size_t>(c) * 9];
      double best = kInf;
      for (int m = 0; m < 4; ++m)
        if (nb[m] >= 0) best = a_straight_[nb[m]] < best ? a_straight_[nb[m]] : best;
      for (int m = 4; m < kMoveCount; ++m)
        if (nb[m] >= 0) best = a_diagonal_[nb[m]] < best ? a_diagonal_[nb[m]] : best;
      if (nb[kWait] >= 0) best = a_wait_[nb[kWait]] < best ? a_wait_[nb[kWait]] : best;
      out = best;
    }
    // Move the step sums down one layer: clear those of tau + 1, set tau's.
    for (std::uint32_t k = layer_start_[tau + 1]; k < layer_start_[tau + 2]; ++k) {
      const std::uint32_t c = by_layer_[k];
      a_straight_[c] = a_diagonal_[c] = a_wait_[c] = kInf;
    }
    for (std::uint32_t k = layer_start_[tau]; k < layer_start_[tau + 1]; ++k) {
      const std::uint32_t c = by_layer_[k];
      const double j = j_[offset_[c] + static_cast<std::size_t>(tau - lo_[c])];
      if (j == kInf) continue;
      const double w = policy.serve(nodes_[c], departure_ + tau).cost;
      a_straight_[c] = (alen_straight + w) + j;
      a_diagonal_[c] = (alen_diagonal + w) + j;
      a_wait_[c] = (0.0 + w) + j;
    }
  }
}

// U for a region table: the cost, under the current load, of the path that
// descends the static cost to go H from the start (a real path, so >= C*);
// +inf when it does not arrive within the horizon.
template <class Policy>
double static_path_cost(const World& world, const Policy& policy, const StaticCostToGo& h,
                        const std::vector<double>& static_part, int start, int departure, int horizon) {
  const double alpha = world.scenario().cost.alpha;
  double cost = 0.0;
  int p = start;
  for (int tau = 1; p != h.goal; ++tau) {
    if (tau > horizon) return std::numeric_limits<double>::infinity();
    int best = -1;
    double best_c = std::numeric_limits<double>::infinity();
    const std::uint8_t mask = world.move_mask(p);
    for (int m = 0; m < kMoveCount; ++m) {
      if (!(mask & (1u << m))) continue;
      const int q = world.move_target(p, m);
      // Fewer steps to go breaks ties, so the descent never circles on a plateau.
      const double c = (alpha * world.move_length(m) + static_part[q]) + h.cost[q];
      if (h.steps[q] < h.steps[p] ? c <= best_c : c < best_c) best = q, best_c = c;
    }
    if (best < 0 || best_c == std::numeric_limits<double>::infinity()) return std::numeric_limits<double>::infinity();
    cost += alpha * world.move_length(world.move_between(p, best)) + policy.serve(best, departure + tau).cost;
    p = best;
  }
  return cost;
}

}  // namespace stwo
