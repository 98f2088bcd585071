// One space-time A* over states (node, t) (Eq. 1), parameterised by a cost
// policy that supplies each state's serving BS and node cost (the contract:
// cost_policy.hpp; the methods' policies: policies.hpp). Dense paged state tables with
// generation stamps are reused across UAVs, so no per-UAV clearing and no hash
// maps in the inner loop.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "stwo/search/coarse_bound.hpp"
#include "stwo/search/cost_policy.hpp"
#include "stwo/search/heuristic.hpp"
#include "stwo/search/region_table.hpp"
#include "stwo/search/stay_bound.hpp"
#include "stwo/model/world.hpp"

namespace stwo {

// g, parent move and closed flag per state (node, tau[, slot]), stored in lazily
// allocated pages so that only touched regions cost memory. A page is a
// space-time tile of 8 x 8 nodes x 4 steps: a path crosses about one page per
// few steps, where rows of consecutive node ids cost a page or more per step
// on wide grids (first-touch page faults and cache misses dominated the
// load-blind searches on 400 x 400 grids). With a handover cost a state also
// names its serving BS (a slot of the node's eligible list): `slots` entries
// per (node, tau), side by side.
class StateTable {
 public:
  struct Entry {
    double g;
    std::uint32_t stamp;  // valid for the current search iff == stamp_
    std::uint8_t move;    // move that reached this state
    std::uint8_t closed;
    std::uint8_t parent_slot = 0;  // serving slot of the state it was reached from
  };

  void reset(const World& world, int layers, int slots = 1) {
    if (world.width() != width_ || world.height() != height_ || slots != slots_) {
      slots_ = slots;
      width_ = world.width();
      height_ = world.height();
      const int tiles_x = (width_ + kTile - 1) / kTile;
      tiles_per_layer_ =
          static_cast<std::uint64_t>(tiles_x) * static_cast<std::uint64_t>((height_ + kTile - 1) / kTile);
      tile_of_.resize(static_cast<std::size_t>(world.node_count()));
      in_tile_.resize(tile_of_.size());
      for (int n = 0; n < world.node_count(); ++n) {
        const int i = world.node_i(n), j = world.node_j(n);
        tile_of_[n] = static_cast<std::uint32_t>((j / kTile) * tiles_x + i / kTile);
        in_tile_[n] = static_cast<std::uint8_t>((j % kTile) * kTile + i % kTile);
      }
      pages_.clear();
    }
    const std::size_t pages =
        static_cast<std::size_t>((static_cast<std::uint64_t>(layers) / kSteps + 1) * tiles_per_layer_);
    if (pages_.size() < pages) pages_.resize(pages);
    ++stamp_;
  }
  std::uint32_t stamp() const { return stamp_; }
  Entry& at(int node, int tau, int slot = 0) {
    const std::uint64_t t = static_cast<std::uint64_t>(tau);
    auto& page = pages_[(t / kSteps) * tiles_per_layer_ + tile_of_[static_cast<std::size_t>(node)]];
    const std::uint64_t slots = static_cast<std::uint64_t>(slots_);
    if (!page) page.reset(new Entry[kPageSize * slots]());  // zeroed: stamp 0 is never current
    return page[((t % kSteps) * kTile * kTile + in_tile_[static_cast<std::size_t>(node)]) * slots +
                static_cast<std::uint64_t>(slot)];
  }

 private:
  static constexpr int kTile = 8;                                     // nodes along x and y
  static constexpr std::uint64_t kSteps = 4;                          // time steps
  static constexpr std::uint64_t kPageSize = kTile * kTile * kSteps;  // 256 entries, 4 KiB
  int width_ = -1, height_ = -1;
  int slots_ = 1;
  std::uint64_t tiles_per_layer_ = 0;
  std::vector<std::uint32_t> tile_of_;
  std::vector<std::uint8_t> in_tile_;
  std::vector<std::unique_ptr<Entry[]>> pages_;
  std::uint32_t stamp_ = 0;
};

// Binary min-heap on f, ties to larger g (deeper first), then smaller state id,
// so the search order, and hence the returned path, is deterministic. f is
// ordered by an integer key, f quantised to a quantum set per search (1e-11 of
// h(start)): along an optimal path g + h is the same number up to rounding
// noise of the two sums, and without the quantum that noise, not g, would
// break the ties and the search would wander across plateaus of equally good
// states. Entries for one state within one bucket could then close it with a
// g up to a quantum too high, so a closed state whose g improves is reopened
// (see the search); the goal is then popped with f <= C* + quantum (1e-11
// relative), far below what the rounding of the sums themselves allows.
class OpenList {
 public:
  struct Item {
    double key;  // an integral number of quanta (a double: no overflow, +inf sorts last)
    double g;
    std::uint64_t state;
  };
  void clear() { heap_.clear(); }
  template <class F>
  void for_each(F&& f) const {
    for (const Item& item : heap_) f(item);
  }
  bool empty() const { return heap_.empty(); }
  void push(const Item& item) {
    heap_.push_back(item);
    std::size_t i = heap_.size() - 1;
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (!before(heap_[i], heap_[parent])) break;
      std::swap(heap_[i], heap_[parent]);
      i = parent;
    }
  }
  Item pop() {
    const Item top = heap_.front();
    heap_.front() = heap_.back();
    heap_.pop_back();
    std::size_t i = 0;
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t l = 2 * i + 1, r = l + 1;
      std::size_t best = i;
      if (l < n && before(heap_[l], heap_[best])) best = l;
      if (r < n && before(heap_[r], heap_[best])) best = r;
      if (best == i) break;
      std::swap(heap_[i], heap_[best]);
      i = best;
    }
    return top;
  }

 private:
  static bool before(const Item& a, const Item& b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.g != b.g) return a.g > b.g;
    return a.state < b.state;
  }
  std::vector<Item> heap_;
};

struct SearchArena {
  StateTable table;
  OpenList open;
};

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
  // The coupled coarse bounds of one goal (coarse_bound.hpp), admissible:
  // the block bound and H_bg plus the load-increment bound.
  const CoarseCostToGo* coarse = nullptr;
  const CoarseCostToGo* increment = nullptr;
  // With a handover cost: the stay bound of the UAV's goal and M_b per BS.
  const StayBound* stay = nullptr;
  const std::vector<std::vector<double>>* stay_time = nullptr;

  int steps(int node) const { return to_go->steps[node]; }
  // h(p, t, b) from h0 = (*this)(p, t) (stay_bound.hpp); h0 without a stay bound.
  double serving(double h0, int node, int t, int bs) const {
    return stay ? stay->raise(h0, node, t, bs, *stay_time) : h0;
  }
  double operator()(int node, int t) const {
    const double simple = to_go->cost[node] + ((*time_prefix)[t + to_go->steps[node]] - (*time_prefix)[t]);
    if (region) return std::max(simple, region->at(node, t));
    if (coarse) return std::max({simple, coarse->at(node, t), increment->at(node, t)});
    return table ? std::max(simple, table->at(node, t)) : simple;
  }
};

// Exact A*: with a consistent heuristic the first goal state popped is a
// minimum-cost path (Alg. 1, lines 3-14). The heuristic's M(t) must cover
// departure + horizon.
//
// Handover (docs/BEYOND.md, cost.handover_cost = H > 0): the state is (node, tau,
// serving BS) and the policy's for_each_choice lists the BSs the method may
// serve from at (p, t) with their node costs (every eligible BS for the
// load-aware methods, the strongest for the others); a step whose BS differs
// from the state's pays H more. The start state's BS is the method's rule
// (serve()). h stays consistent: it is a lower bound of the cost without H
// under the cheapest choice at every step, and H >= 0 only adds.
template <SearchPolicy Policy, bool kHandover = false>
SearchResult space_time_astar(const World& world, const Policy& policy, const Heuristic& h, const SearchQuery& q,
                              SearchArena& arena) {
  SearchResult result;
  const std::uint64_t n_nodes = static_cast<std::uint64_t>(world.node_count());
  const double alpha = world.scenario().cost.alpha;
  const double handover = world.scenario().cost.handover_cost;
  // States are ((tau * nodes) + node) * slots + slot; one slot without handover.
  const int slots = kHandover ? std::max(1, world.max_eligible()) : 1;
  const std::uint64_t n_slots = static_cast<std::uint64_t>(slots);
  if (h.steps(q.start) > q.horizon) return result;
  auto heuristic = [&](int node, int tau) { return h(node, q.departure + tau); };
  auto slot_of = [&](int node, int bs) {
    const auto list = world.eligible(node);
    return static_cast<int>(std::find(list.begin(), list.end(), bs) - list.begin());
  };
  // h of a state; with handover its serving BS's stay bound raises it.
  auto state_h = [&](int node, int tau, int slot) {
    const double h0 = heuristic(node, tau);
    if constexpr (kHandover)
      return h.serving(h0, node, q.departure + tau, world.eligible(node)[static_cast<std::size_t>(slot)]);
    return h0;
  };
  const int start_slot = kHandover ? slot_of(q.start, policy.serve(q.start, q.departure).bs) : 0;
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
  struct Choice {
    int slot, bs;
    double g;
  };
  std::vector<Choice> choices(kHandover ? static_cast<std::size_t>(slots) : 0);
  while (!arena.open.empty()) {
    const auto item = arena.open.pop();
    const int slot = static_cast<int>(item.state % n_slots);
    const int node = static_cast<int>(item.state / n_slots % n_nodes);
    const int tau = static_cast<int>(item.state / n_slots / n_nodes);
    auto& cur = arena.table.at(node, tau, slot);
    if (cur.closed || item.g > cur.g) continue;  // stale heap entry
    cur.closed = 1;
    if constexpr (kHandover) {
      // Dominated since it was pushed (see the push below): not expanded.
      bool dominated = false;
      for (int c = 0; c < slots && !dominated; ++c) {
        const auto& e = arena.table.at(node, tau, c);
        // Differences, not sums: an H below an ulp of g must not vanish in g + H.
        dominated = c != slot && e.stamp == stamp && item.g - e.g >= handover;
      }
      if (dominated) continue;
    }
    if (node == q.goal) {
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
    const int serving_bs = kHandover ? world.eligible(node)[static_cast<std::size_t>(slot)] : -1;
    // A closed state is reopened if a better g turns up. With a consistent
    // heuristic that happens only through the quantised ties of OpenList, and it
    // keeps the result within one quantum of the optimum.
    auto relax = [&](int next, int next_slot, double g, int m, double h_next) {
      auto& e = arena.table.at(next, tau + 1, next_slot);
      if (e.stamp == stamp && e.g <= g) return;
      e = {g, stamp, static_cast<std::uint8_t>(m), 0, static_cast<std::uint8_t>(slot)};
      arena.open.push({key(g + w * h_next), g,
                       (layer + static_cast<std::uint64_t>(next)) * n_slots + static_cast<std::uint64_t>(next_slot)});
    };
    for (int m = 0; m <= last_move; ++m) {
      if (m < kMoveCount && !(mask & (1u << m))) continue;
      const int next = world.move_target(node, m);
      if (tau + 1 + h.steps(next) > q.horizon) continue;  // cannot arrive in time
      // +inf: no path of cost <= U passes there (a region table), never needed.
      const double h_next = heuristic(next, tau + 1);
      if (h_next == std::numeric_limits<double>::infinity()) continue;
      if constexpr (kHandover) {
        // Dominance, exact: a state (p, t, b) with g_b >= g_c + H for another
        // slot c at (p, t) is never needed. Any continuation from it pays at
        // most H less on its first step than the same continuation from c
        // (e(c, b'') <= e(b, b'') + H, the steps after are the same), so c's
        // best completion costs no more than b's.
        int count = 0;
        double least = std::numeric_limits<double>::infinity();
        for (int c = 0; c < slots; ++c) {
          const auto& e = arena.table.at(next, tau + 1, c);
          if (e.stamp == stamp) least = std::min(least, e.g);
        }
        policy.for_each_choice(next, t_next, [&](int next_slot, int bs, double node_cost) {
          const double extra = bs == serving_bs ? 0.0 : handover;
          const double g = item.g + (alpha * world.move_length(m) + (node_cost + extra));
          choices[static_cast<std::size_t>(count++)] = {next_slot, bs, g};
          least = std::min(least, g);
        });
        for (int c = 0; c < count; ++c) {
          const Choice& choice = choices[static_cast<std::size_t>(c)];
          if (choice.g - least < handover)
            relax(next, choice.slot, choice.g, m, h.serving(h_next, next, t_next, choice.bs));
        }
      } else {
        const Serving s = policy.serve(next, t_next);
        relax(next, 0, item.g + (alpha * world.move_length(m) + s.cost), m, h_next);
      }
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
    if constexpr (kHandover) result.serving[tau] = world.eligible(node)[static_cast<std::size_t>(slot)];
    if (tau == 0) break;
    const auto& e = arena.table.at(node, tau, slot);
    node = node - (world.move_target(node, e.move) - node);
    slot = e.parent_slot;
  }
  if constexpr (!kHandover)
    for (std::size_t tau = 0; tau < result.nodes.size(); ++tau)
      result.serving[tau] = policy.serve(result.nodes[tau], q.departure + static_cast<int>(tau)).bs;
  return result;
}

// The search a scenario asks for: with cost.handover_cost > 0 the serving BS
// is part of the state (at most 256 eligible BSs per node, the width of a
// parent slot), else the plain (node, t) search.
template <SearchPolicy Policy>
SearchResult plan_search(const World& world, const Policy& policy, const Heuristic& h, const SearchQuery& q,
                         SearchArena& arena) {
  if (world.scenario().cost.handover_cost > 0) {
    if (world.max_eligible() > 256)
      throw InputError("cost.handover_cost: a node has " + std::to_string(world.max_eligible()) +
                       " eligible BSs, more than the 256 a handover-aware search can tell apart; "
                       "raise radio.rsrp_min_dbm");
    return space_time_astar<Policy, true>(world, policy, h, q, arena);
  }
  return space_time_astar(world, policy, h, q, arena);
}

}  // namespace stwo
