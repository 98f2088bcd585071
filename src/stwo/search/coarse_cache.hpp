// The coarse cost-to-go option of the sequential planners: the block charges
// and one coarse table per goal (coarse_bound.hpp), kept up to date lazily
// across bookings, and the exact per-UAV solve by the forward region DP
// (region_dp.hpp) under an upper bound U raised until a path is found.
//
// Exactness rests on two facts proven where they are used: the bound
// max(h^, H_bg, plain) is admissible under the current load (coarse_bound.hpp,
// heuristic.hpp; a maximum of admissible bounds is admissible), and the DP
// returns the optimum whenever it finds a goal, and proves C* > U otherwise
// (region_dp.hpp). So every U schedule is exact; the schedule only sets the
// work: U starts a little above the bound at the start and grows to at least
// the least failed g + h, which C* is known to reach.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "stwo/model/optical.hpp"
#include "stwo/search/coarse_bound.hpp"
#include "stwo/search/heuristic.hpp"
#include "stwo/search/region_dp.hpp"
#include "stwo/search/search.hpp"

namespace stwo {

struct CoarseSolve {
  bool found = false;
  double cost = 0.0;
  double bound = 0.0;  // the bound at the start, <= cost
  std::vector<int> nodes;
  std::vector<int> serving;
  int rounds = 0;                     // DP runs (U raised rounds - 1 times)
  std::size_t states = 0;             // states of the DP runs, summed
  std::int64_t guide_expansions = 0;  // of the weighted A* that finds U
};

class CoarseCache {
 public:
  // The weighted A* that finds U: its weight, and its default expansion cap
  // per step of the UAV's shortest route (0: no guide, U from the bound).
  static constexpr double kGuideWeight = 1.25;
  static constexpr double kGuideExpansionsPerStep = 50.0;

  // Block size K for a grid: about 60-120 blocks a side (see docs/PERFORMANCE.md).
  static int default_block(const World& world);

  explicit CoarseCache(int block = 0, double guide_per_step = kGuideExpansionsPerStep)
      : block_(block), guide_per_step_(guide_per_step) {}

  // Drops every table (after the load went down: cost.count_own_traffic with a new rate).
  void reset() {
    charges_.reset();
    increments_.reset();
    goals_.clear();
  }

  // Solves one UAV exactly. `plain(n, t)` is the static-plus-time bound of
  // search.hpp (admissible), combined with the coarse one.
  template <class Policy>
  CoarseSolve solve(const World& world, const Policy& policy, const LoadState& load, const StaticCostToGo& to_goal,
                    const Heuristic& plain, int start, int departure, int horizon, SearchArena& arena);

  // After a booking whose steps are [departure, arrival] added traffic.
  void after_booking(const LoadState& load, int departure, int arrival) {
    if (!charges_) return;
    charges_->update(load, departure, arrival + 1);
    increments_->update(load, departure, arrival + 1);
    for (auto& [goal, entry] : goals_) entry.changed_until = std::max(entry.changed_until, arrival + 1);
  }

  double bytes() const;
  int block() const { return block_; }
  // Goal tables kept at once (least recently used ones are rebuilt when needed).
  static constexpr std::size_t kMaxGoals = 16;
  // Bytes for planning `world` with `goals` distinct goals over `time_steps`.
  static double bytes_for(const World& world, int block, int goals, int time_steps);

 private:
  struct GoalEntry {
    std::unique_ptr<CoarseCostToGo> table;      // the block bound
    std::unique_ptr<CoarseCostToGo> increment;  // H_bg + the load-increment bound
    int changed_until = 0;
    std::uint64_t used = 0;
  };
  std::uint64_t uses_ = 0;
  template <class Policy>
  std::vector<double> background_costs(const World& world, const Policy& policy, const LoadState& load) const;

  int block_;
  double guide_per_step_;
  std::unique_ptr<CoarseCharges> charges_, increments_;
  std::vector<double> background_;  // w_bg per node
  std::map<int, GoalEntry> goals_;
  RegionDp dp_;
};

template <class Policy>
std::vector<double> CoarseCache::background_costs(const World& world, const Policy& policy,
                                                  const LoadState& load) const {
  const std::vector<double>& copt = load.background_c_opt();
  const double scale = policy.term_scale(), gamma = policy.gamma();
  std::vector<double> w(static_cast<std::size_t>(world.node_count()), std::numeric_limits<double>::infinity());
  for (int n = 0; n < world.node_count(); ++n) {
    const auto list = world.eligible(n);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < list.size(); ++k)
      best = std::min(best, scale * world.eligible_csig(n, k) + gamma * copt[list[k]]);
    w[static_cast<std::size_t>(n)] = best;
  }
  return w;
}

template <class Policy>
CoarseSolve CoarseCache::solve(const World& world, const Policy& policy, const LoadState& load,
                               const StaticCostToGo& to_goal, const Heuristic& plain, int start, int departure,
                               int horizon, SearchArena& arena) {
  if (block_ <= 0) block_ = default_block(world);
  if (!charges_) {
    background_ = background_costs(world, policy, load);
    charges_ = std::make_unique<CoarseCharges>(world, block_, policy.term_scale(), policy.gamma(), load);
    increments_ =
        std::make_unique<CoarseCharges>(world, block_, policy.term_scale(), policy.gamma(), load, &background_);
  }
  if (!goals_.count(to_goal.goal) && goals_.size() >= kMaxGoals) {
    auto oldest = goals_.begin();  // least recently used goal table goes
    for (auto it = goals_.begin(); it != goals_.end(); ++it)
      if (it->second.used < oldest->second.used) oldest = it;
    goals_.erase(oldest);
  }
  GoalEntry& entry = goals_[to_goal.goal];
  entry.used = ++uses_;
  if (!entry.table) {
    entry.table = std::make_unique<CoarseCostToGo>(world, to_goal.goal, *charges_, background_, load);
    entry.increment = std::make_unique<CoarseCostToGo>(world, to_goal.goal, *increments_, background_, load);
  } else if (entry.changed_until > 0) {
    entry.table->update(*charges_, load, departure, entry.changed_until);
    entry.increment->update(*increments_, load, departure, entry.changed_until);
  }
  entry.changed_until = 0;
  Heuristic guide = plain;
  guide.coarse = entry.table.get();
  guide.increment = entry.increment.get();
  auto bound = [&](int n, int t) { return guide(n, t); };

  CoarseSolve out;
  out.bound = bound(start, departure);
  RegionDpQuery q{start, to_goal.goal, departure, horizon, world.scenario().motion.allow_wait};
  // U: the cost of a real path, from a weighted A* on the same bound (a few
  // expansions per step; its path lies in the region of its own cost, so the
  // DP then needs one round). Where it gives up, U starts 2 % above the
  // bound and grows to at least the least failed g + h, geometrically.
  double raise = 0.02;
  q.upper = out.bound * (1.0 + raise);
  if (guide_per_step_ > 0) {
    SearchQuery guess{start, to_goal.goal, departure, horizon, world.scenario().motion.allow_wait, kGuideWeight};
    guess.max_expansions = static_cast<std::int64_t>(guide_per_step_ * std::max(1, to_goal.steps[start]));
    const SearchResult w =
        space_time_astar(world, policy, NodeTimeSpace(world.scenario().cost.alpha), guide, guess, arena);
    out.guide_expansions = w.expansions;
    if (w.found) q.upper = w.cost;
  }
  for (;;) {
    RegionDpResult r = dp_.run(world, policy, bound, to_goal, q);
    ++out.rounds;
    out.states += r.states;
    if (r.found) {
      out.found = true;
      out.cost = r.cost;
      out.nodes = std::move(r.nodes);
      break;
    }
    if (!(r.next_upper < std::numeric_limits<double>::infinity())) break;  // no path within the horizon
    raise *= 2.0;
    q.upper = std::max(r.next_upper, q.upper * (1.0 + raise));
  }
  if (out.found) {
    out.serving.resize(out.nodes.size());
    for (std::size_t s = 0; s < out.nodes.size(); ++s)
      out.serving[s] = policy.serve(out.nodes[s], departure + static_cast<int>(s)).bs;
  }
  return out;
}

}  // namespace stwo
