// One space-time A* over states (node, t) (Eq. 1), parameterised by a cost
// policy that supplies each state's serving BS and node cost (the contract:
// cost_policy.hpp; the methods' policies: policies.hpp). Dense paged state tables with
// generation stamps are reused across UAVs, so no per-UAV clearing and no hash
// maps in the inner loop.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "stwo/search/cost_policy.hpp"
#include "stwo/search/heuristic.hpp"
#include "stwo/search/region_table.hpp"
#include "stwo/search/stay_bound.hpp"
#include "stwo/search/state_space.hpp"
#include "stwo/search/state_table.hpp"
#include "stwo/model/world.hpp"

namespace stwo {

struct SearchQuery {
  int start = -1;
  int goal = -1;
  int departure = 0;
  int horizon = 0;
  bool allow_wait = false;
  // f = g + weight * h. 1: exact A*. w > 1 (the --suboptimality mode, w = 1 +
  // EPS): weighted A*, whose path costs at most w times the optimum. Proof:
  // until the goal is popped, some state s of an optimal path is open with
  // its optimal g*(s) (closed states whose g improves are reopened), so the
  // goal's g = f_w(goal) <= f_w(s) = g*(s) + w h(s) <= w (g*(s) + h(s)) <= w C*
  // (h admissible), up to the quantum of OpenList.
  double weight = 1.0;
  // Gives up (capped, not found) after this many expansions: planners try a
  // stale table first and fall back to fresh bounds when it guides badly.
  std::int64_t max_expansions = std::numeric_limits<std::int64_t>::max();
};

struct SearchResult {
  bool found = false;
  bool capped = false;       // stopped at SearchQuery::max_expansions
  std::vector<int> nodes;    // one per step, departure .. arrival
  std::vector<int> serving;  // serving BS per step
  double cost = 0.0;
  // A proven lower bound on the optimum: min(cost, min over the open list of
  // g + h). The optimal-path state s above is open with g*(s), and
  // g*(s) + h(s) <= C*, so the minimum is <= C*. With weight 1 it is the
  // cost (up to the quantum).
  double bound = 0.0;
  std::int64_t expansions = 0;
};

// h(p, t) of heuristic.hpp: the static-plus-time bound, raised to the exact
// cost-to-go table where one is given (max of consistent bounds is consistent),
// or to the UAV's region table (region_table.hpp: exact on an optimal path,
// +inf where no path of cost <= U goes).
struct Heuristic {
  const StaticCostToGo* to_go = nullptr;
  const std::vector<double>* time_prefix = nullptr;  // M(t), absolute time
  const CostToGoTable* table = nullptr;
  const RegionTable* region = nullptr;
  // With a handover cost: the stay bound of the UAV's goal and M_b per BS.
  const StayBound* stay = nullptr;
  const std::vector<std::vector<double>>* stay_time = nullptr;

  int steps(int node) const { return to_go->steps[node]; }
  // h(p, t, b) from h0 = (*this)(p, t) (stay_bound.hpp); h0 without a stay bound.
  double serving(double h0, int node, int t, int bs) const {
    return stay ? stay->raise(h0, node, t, bs, *stay_time) : h0;
  }
  // The static-plus-time bound alone.
  double simple(int node, int t) const {
    return to_go->cost[node] + ((*time_prefix)[t + to_go->steps[node]] - (*time_prefix)[t]);
  }
  double operator()(int node, int t) const {
    const double simple = this->simple(node, t);
    if (region) return std::max(simple, region->at(node, t));
    return table ? std::max(simple, table->at(node, t)) : simple;
  }
};

// Exact A*: with a consistent heuristic the first goal state popped is a
// minimum-cost path (Alg. 1, lines 3-14), over the states and step costs of
// `space` (state_space.hpp). The heuristic's M(t) must cover departure + horizon.
template <SearchPolicy Policy, StateSpace Space>
SearchResult space_time_astar(const World& world, const Policy& policy, const Space& space, const Heuristic& h,
                              const SearchQuery& q, SearchArena& arena) {
  SearchResult result;
  const std::uint64_t n_nodes = static_cast<std::uint64_t>(world.node_count());
  // States are ((tau * nodes) + node) * slots + slot.
  const int slots = space.slots();
  const std::uint64_t n_slots = static_cast<std::uint64_t>(slots);
  if (h.steps(q.start) > q.horizon) return result;
  auto heuristic = [&](int node, int tau) { return h(node, q.departure + tau); };
  auto state_h = [&](int node, int tau, int slot) {
    return space.state_h(h, heuristic(node, tau), node, q.departure + tau, slot);
  };
  const int start_slot = space.start_slot(policy, q.start, q.departure);
  // f(start) sits mid-bucket, so the rounding noise of an exact heuristic
  // never carries an optimal path's f across a bucket boundary.
  const double w = q.weight;
  const double f_start = w * state_h(q.start, 0, start_slot);
  const double quantum = 1e-11 * std::max(1.0, f_start);
  auto key = [&](double f) { return std::nearbyint((f - f_start) / quantum); };

  arena.table.reset(world, q.horizon + 1, slots);
  arena.open.clear();
  const std::uint32_t stamp = arena.table.stamp();
  {
    auto& e = arena.table.at(q.start, 0, start_slot);
    e = {0.0, stamp, static_cast<std::uint8_t>(kWait), 0};
    arena.open.push(
        {key(f_start), 0.0, static_cast<std::uint64_t>(q.start) * n_slots + static_cast<std::uint64_t>(start_slot)});
  }
  const int last_move = q.allow_wait ? kWait : kMoveCount - 1;
  std::uint64_t goal_state = 0;
  while (!arena.open.empty()) {
    const auto item = arena.open.pop();
    const int slot = static_cast<int>(item.state % n_slots);
    const int node = static_cast<int>(item.state / n_slots % n_nodes);
    const int tau = static_cast<int>(item.state / n_slots / n_nodes);
    auto& cur = arena.table.at(node, tau, slot);
    if (cur.closed || item.g > cur.g) continue;  // stale heap entry
    cur.closed = 1;
    if (space.dominated(arena.table, stamp, node, tau, slot, item.g)) continue;
    if (node == q.goal) {
      // An admissible h never promises more than a path costs (relative 1e-9: rounding).
      assert(w > 1.0 || item.g >= f_start - 1e-9 * std::max(1.0, f_start));
      result.found = true;
      result.cost = item.g;
      goal_state = item.state;
      break;
    }
    if (result.expansions == q.max_expansions) {
      result.capped = true;
      return result;
    }
    ++result.expansions;
    if (tau >= q.horizon) continue;
    const int t_next = q.departure + tau + 1;
    const std::uint8_t mask = world.move_mask(node);
    const std::uint64_t layer = static_cast<std::uint64_t>(tau + 1) * n_nodes;
    for (int m = 0; m <= last_move; ++m) {
      if (m < kMoveCount && !(mask & (1u << m))) continue;
      const int next = world.move_target(node, m);
      if (tau + 1 + h.steps(next) > q.horizon) continue;  // cannot arrive in time
      // +inf: no path of cost <= U passes there (a region table), never needed.
      const double h_next = heuristic(next, tau + 1);
      if (h_next == std::numeric_limits<double>::infinity()) continue;
      // A closed state is reopened if a better g turns up. With a consistent
      // heuristic that happens only through the quantised ties of OpenList, and it
      // keeps the result within one quantum of the optimum.
      auto relax = [&](int next_slot, double g, double h_state) {
        auto& e = arena.table.at(next, tau + 1, next_slot);
        if (e.stamp == stamp && e.g <= g) return;
        e = {g, stamp, static_cast<std::uint8_t>(m), 0, static_cast<std::uint8_t>(slot)};
        arena.open.push({key(g + w * h_state), g,
                         (layer + static_cast<std::uint64_t>(next)) * n_slots + static_cast<std::uint64_t>(next_slot)});
      };
      space.expand(policy, arena.table, stamp, node, slot, item.g, world.move_length(m), next, tau + 1, t_next, h,
                   h_next, relax);
    }
  }
  if (!result.found) return result;
  result.bound = result.cost;
  arena.open.for_each([&](const OpenList::Item& item) {
    const int node = static_cast<int>(item.state / n_slots % n_nodes);
    const int tau = static_cast<int>(item.state / n_slots / n_nodes);
    result.bound = std::min(result.bound, item.g + state_h(node, tau, static_cast<int>(item.state % n_slots)));
  });

  // Walk the parent moves (and slots) back to the start, then name the serving BSs.
  const int arrival_tau = static_cast<int>(goal_state / n_slots / n_nodes);
  result.nodes.resize(arrival_tau + 1);
  result.serving.resize(result.nodes.size());
  int node = static_cast<int>(goal_state / n_slots % n_nodes);
  int slot = static_cast<int>(goal_state % n_slots);
  for (int tau = arrival_tau; tau >= 0; --tau) {
    result.nodes[tau] = node;
    if constexpr (Space::kServingInState) result.serving[tau] = space.bs_of(node, slot);
    if (tau == 0) break;
    const auto& e = arena.table.at(node, tau, slot);
    node = node - (world.move_target(node, e.move) - node);
    slot = e.parent_slot;
  }
  if constexpr (!Space::kServingInState)
    for (std::size_t tau = 0; tau < result.nodes.size(); ++tau)
      result.serving[tau] = policy.serve(result.nodes[tau], q.departure + static_cast<int>(tau)).bs;
  return result;
}

// The search a scenario asks for, the one place that reads its cost fields:
// with cost.handover_cost > 0 the serving BS is part of the state (at most 256
// eligible BSs per node, the width of a parent slot), else the plain (node, t)
// search.
template <SearchPolicy Policy>
SearchResult plan_search(const World& world, const Policy& policy, const Heuristic& h, const SearchQuery& q,
                         SearchArena& arena) {
  const CostParams& cost = world.scenario().cost;
  if (cost.handover_cost > 0) {
    if (world.max_eligible() > 256)
      throw InputError("cost.handover_cost: a node has " + std::to_string(world.max_eligible()) +
                       " eligible BSs, more than the 256 a handover-aware search can tell apart; "
                       "raise radio.rsrp_min_dbm");
    return space_time_astar(world, policy, HandoverSpace(world, cost.alpha, cost.handover_cost), h, q, arena);
  }
  return space_time_astar(world, policy, NodeTimeSpace(cost.alpha), h, q, arena);
}

}  // namespace stwo
