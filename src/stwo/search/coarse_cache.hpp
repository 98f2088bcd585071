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
// work. U is the cost of a real path found by a beam over the same layers
// (region_dp.hpp: the exact round at that U then needs one round); without
// a beam U starts a little above the bound at the start and grows to at
// least the least failed g + h, which C* is known to reach.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "stwo/model/optical.hpp"
#include "stwo/model/parallel.hpp"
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
  int rounds = 0;                // exact DP runs (U raised rounds - 1 times)
  std::size_t states = 0;        // states of the exact DP runs, summed
  std::size_t beam_states = 0;   // of the beams that find U and lower it on the way
  int tightenings = 0;           // times a beam on the way lowered U (region_dp.hpp)
  std::size_t probe_states = 0;  // of the capped probe at U = the bound
  bool probe_found = false;      // the probe found the optimum: no beam, no round
};

class CoarseCache {
 public:
  // Block size K for a grid: about 60-120 blocks a side (see docs/PERFORMANCE.md).
  static int default_block(const World& world);

  // `beam`: states per layer of the beam that finds U (0: none, U from the bound).
  // `threads` (1 or more): with 2, the charges and tables are brought up to
  // date in two halves, and the DP's layers of at least `parallel_min` states
  // (by default none: region_dp.hpp) split in two, all on one kept second
  // thread, which otherwise runs the DP's beams on the way beside it.
  CoarseCache(int block, std::size_t beam, int threads = 1, std::size_t parallel_min = RegionDpQuery{}.parallel_min)
      : block_(block),
        beam_(beam),
        threads_(std::min(threads, 2)),
        parallel_min_(parallel_min),
        // Table layers split from 4 x the DP's threshold in blocks, at most 4 096 (the default; tests force splits).
        table_split_(static_cast<int>(4 * std::min<std::size_t>(parallel_min, CoarseCostToGo::kSplitBlocks / 4))) {}

  // Drops every table (after the load went down: cost.count_own_traffic with a new rate).
  void reset() {
    charges_.reset();
    goals_.clear();
  }

  // Solves one UAV exactly. `plain(n, t)` is the static-plus-time bound of
  // search.hpp (admissible), combined with the coarse one.
  template <class Policy>
  CoarseSolve solve(const World& world, const Policy& policy, const LoadState& load, const StaticCostToGo& to_goal,
                    const Heuristic& plain, int start, int departure, int horizon);

  // After a booking whose steps are [departure, arrival] added traffic.
  void after_booking(const LoadState& load, int departure, int arrival) {
    if (!charges_) return;
    charges_->update(load, departure, arrival + 1, worker());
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
    StaticCostToGo background_to_go;        // H_bg
    std::unique_ptr<CoarseCostToGo> table;  // the block bound
    int changed_until = 0;
    std::uint64_t used = 0;
  };
  std::uint64_t uses_ = 0;
  // h of the DP: max(plain, h^), two admissible bounds (h^ includes H_bg),
  // with each uniform block's part of h^ kept per calling part for the step
  // in hand (a block's 16-100 nodes share it, so it is summed once instead
  // of once per node; coarse_bound.hpp).
  struct Memo {
    int t;
    double table;
  };
  class Guide {
   public:
    Guide(const Heuristic& plain, const CoarseCostToGo& table, int blocks, std::vector<Memo> (&memo)[2])
        : plain_(plain), table_(table), memo_(memo) {
      for (auto& m : memo_) m.assign(static_cast<std::size_t>(blocks), Memo{std::numeric_limits<int>::min(), 0});
    }
    double operator()(int node, int t, int part) const {
      const double simple = plain_.simple(node, t);
      const int b = table_.block_of(node);
      if (!table_.uniform(b)) return std::max(simple, table_.at(node, t));
      Memo& m = memo_[part][static_cast<std::size_t>(b)];
      if (m.t != t) m = {t, table_.block_part(b, t)};
      return std::max(simple, CoarseCostToGo::with_background(m.table, table_.background_to_go(node)));
    }

   private:
    const Heuristic& plain_;
    const CoarseCostToGo& table_;
    std::vector<Memo> (&memo_)[2];
  };
  std::vector<Memo> memo_[2];

  // The probe's cap in states per step (docs/PERFORMANCE.md, "Tuning constants").
  static constexpr std::size_t kProbeStatesPerStep = 16;
  // The first beam on the way against the first beam's width (same place).
  static constexpr std::size_t kTightenWidth = 4;
  template <class Policy, class Bound>
  bool probe(const World& world, const Policy& policy, const Bound& bound, const StaticCostToGo& to_goal,
             const RegionDpQuery& q, CoarseSolve& out);
  template <class Policy>
  static void set_serving(const Policy& policy, int departure, CoarseSolve& out);
  template <class Policy>
  std::vector<double> background_costs(const World& world, const Policy& policy, const LoadState& load) const;

  // The kept second thread (nullptr with one thread), shared with the DP.
  PairWorker* worker() {
    if (threads_ < 2) return nullptr;
    if (!worker_) {
      worker_ = std::make_unique<PairWorker>();
      dp_.share_worker(worker_.get());
    }
    return worker_.get();
  }

  int block_;
  std::size_t beam_;
  int threads_;
  std::size_t parallel_min_;
  int table_split_;  // blocks from which a table layer is split over the worker
  std::unique_ptr<CoarseCharges> charges_;
  std::vector<double> background_;  // w_bg per node
  std::map<int, GoalEntry> goals_;
  std::unique_ptr<PairWorker> worker_;  // declared before dp_: it outlives the DP's use of it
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
                               int horizon) {
  if (block_ <= 0) block_ = default_block(world);
  worker();  // the DP shares it from the first UAV on
  if (!charges_) {
    background_ = background_costs(world, policy, load);
    charges_ = std::make_unique<CoarseCharges>(world, block_, policy.term_scale(), policy.gamma(), load, worker());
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
    entry.background_to_go = static_cost_to_go(world, to_goal.goal, background_, world.scenario().cost.alpha);
    entry.table = std::make_unique<CoarseCostToGo>(world, to_goal.goal, *charges_, entry.background_to_go, load,
                                                   worker(), table_split_);
  } else if (entry.changed_until > 0) {
    entry.table->update(load, departure, entry.changed_until, worker(), table_split_);
  }
  entry.changed_until = 0;
  const Guide bound(plain, *entry.table, charges_->block_count(), memo_);

  CoarseSolve out;
  out.bound = bound(start, departure, 0);
  RegionDpQuery q{start, to_goal.goal, departure, horizon, world.scenario().motion.allow_wait};
  q.threads = threads_;
  q.parallel_min = parallel_min_;
  // U: a real path's cost, from the beam. Without it U starts 2 % above the
  // bound and grows to at least the least failed g + h, geometrically.
  double raise = 0.02;
  q.upper = out.bound * (1.0 + raise);
  if (beam_ > 0 && probe(world, policy, bound, to_goal, q, out)) return out;
  if (beam_ > 0) {
    RegionDpQuery beam = q;
    beam.upper = std::numeric_limits<double>::infinity();
    beam.beam = beam_;
    const RegionDpResult b = dp_.run(world, policy, bound, to_goal, beam);
    out.beam_states = b.states;
    if (b.found) q.upper = b.cost;
    // The beams on the way start kTightenWidth times as wide (and as dear).
    q.tighten_width = kTightenWidth * beam_;
    q.tighten_cost = kTightenWidth * b.states;
  }
  for (;;) {
    RegionDpResult r = dp_.run(world, policy, bound, to_goal, q);
    ++out.rounds;
    out.states += r.states;
    out.beam_states += r.tighten_states;
    out.tightenings += r.tightenings;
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
  if (out.found) set_serving(policy, departure, out);
  return out;
}

template <class Policy>
void CoarseCache::set_serving(const Policy& policy, int departure, CoarseSolve& out) {
  out.serving.resize(out.nodes.size());
  for (std::size_t s = 0; s < out.nodes.size(); ++s)
    out.serving[s] = policy.serve(out.nodes[s], departure + static_cast<int>(s)).bs;
}

// The probe: the exact programme at U = the bound at the start, capped at a
// few states per step. Any goal it finds is the optimum, whatever U
// (region_dp.hpp), so where the bound is exact at the start (the first UAVs,
// light load) it solves the UAV for about one state per step, where the
// beam alone costs its width per step. A capped or failed probe proves
// nothing and costs at most its cap; the beam and the exact round follow.
// (With U 2 % above the bound no district UAV stayed under the cap: the
// volume grows that fast with U, which is why the beam, not a raise, sets U.)
template <class Policy, class Bound>
bool CoarseCache::probe(const World& world, const Policy& policy, const Bound& bound, const StaticCostToGo& to_goal,
                        const RegionDpQuery& q, CoarseSolve& out) {
  RegionDpQuery p = q;
  p.upper = out.bound;
  p.max_states = kProbeStatesPerStep * static_cast<std::size_t>(to_goal.steps[static_cast<std::size_t>(q.start)] + 1);
  RegionDpResult r = dp_.run(world, policy, bound, to_goal, p);
  out.probe_states = r.states;
  if (!r.found) return false;
  out.found = out.probe_found = true;
  out.cost = r.cost;
  out.nodes = std::move(r.nodes);
  set_serving(policy, q.departure, out);
  return true;
}

}  // namespace stwo
