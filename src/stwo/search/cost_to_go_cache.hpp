// The exact bounds plan() searches each UAV with, kept across UAVs, and the
// choice among them (docs/PERFORMANCE.md). Every option gives the UAV a
// minimum-cost path under the load it sees; they differ only in work:
//   - the static bound alone (StaticCostToGo + M(t), heuristic.hpp), always;
//   - one exact cost-to-go table per goal (CostToGoTable), at most kMaxTables
//     of them within the memory budget, brought up to date before a search,
//     or first tried stale under an expansion cap where the update is large
//     (a stale table is a consistent lower bound: load only grows);
//   - a region table for the UAV alone (region_table.hpp), where it is
//     cheaper than the goal's table;
//   - the coarse option (coarse_cache.hpp) on large grids.
// With a handover cost a stay bound per goal (stay_bound.hpp) joins them.
// Used by plan() for every method, and by STWO-NC's re-plans and the service's bookings (bound_for);
// the load-aware options need a LoadAwarePolicy.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "stwo/model/parallel.hpp"
#include "stwo/search/coarse_cache.hpp"
#include "stwo/search/planners.hpp"

namespace stwo {

namespace cost_to_go_detail {
// Work, in cell-layers, of a region table against a goal table: a region
// state costs kRegionWorkFactor table cells. These constants are tuned by
// measurement (docs/PERFORMANCE.md, "Tuning constants").
inline constexpr double kRegionWorkFactor = 24.0;
inline constexpr double kRegionMinTableWork = 5e7;
inline constexpr double kRegionStatesWithoutTable = 4e7;
// A stale-table search may expand at most one state per kStaleWorkFactor
// cell-layers of the update it would save (what an expansion costs in table
// cells), and at most kStaleExpansionsPerStep states per step of the UAV's
// shortest route.
inline constexpr double kStaleWorkFactor = 200.0;
inline constexpr double kStaleExpansionsPerStep = 40.0;
inline constexpr std::size_t kMaxTables = 8;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline int distinct_goals(const std::vector<UavNodes>& nodes) {
  std::set<int> goals;
  for (const auto& n : nodes) goals.insert(n.goal);
  return static_cast<int>(goals.size());
}
}  // namespace cost_to_go_detail

template <BoundedPolicy Policy>
class CostToGoCache {
 public:
  // `load` is the plan's load state; the cache reads it (and, with own
  // traffic, sets its own rate) and is told of each booking.
  CostToGoCache(const World& world, const Policy& policy, LoadState& load, const std::vector<UavNodes>& nodes,
                bool sequential, const PlanOptions& options);
  // The same for UAVs that are not known in advance (the planning service):
  // the memory budget is shared as if `goals` goals (at most kMaxTables) kept tables.
  CostToGoCache(const World& world, const Policy& policy, LoadState& load, int goals, bool sequential,
                const PlanOptions& options);

  // The static bound to `goal` (one backward Dijkstra per distinct goal).
  const StaticCostToGo& static_bound(int goal);
  // The UAV's search under the load as it is now, with the cheapest exact
  // option; counts what served it into `out`.
  SearchResult search(const UavNodes& n, const UavSpec& spec, PlanResult& out);
  // The load gained `p`'s traffic (Alg. 1, line 15).
  void after_booking(const UavPlan& p);

  // For a caller whose load also falls (STWO-NC's rip-ups, negotiated.hpp):
  // the static bound to `goal` and the goal's exact table under the load as it
  // is now, for a search from `start` departing at `departure`, within the
  // same memory budget and layer cap as search(). Every cell that search can
  // reach is made exact; the others (layers below the departure, cells out of
  // its reach), which it never reads, may stay as they were, and
  // CostToGoTable::update recomputes them before any later search reads them,
  // whichever way the load moved. No stale try, region or coarse option: each
  // rests on "load only grows". Valid until the next after_change. A goal
  // beyond the kMaxTables kept ones evicts the least recently used goal's
  // static bound and table (a caller that meets goals as they come).
  Heuristic bound_for(int goal, int start, int departure, PlanResult& out);
  // The load changed, in either direction, at steps up to `arrival` only.
  void after_change(int arrival);

 private:
  struct GoalTable {
    std::unique_ptr<CostToGoTable> table;
    int changed_until = 0;  // traffic added since the last update lies before this step
  };
  using GoalTables = std::map<int, GoalTable>;
  using Entry = typename GoalTables::iterator;

  Heuristic heuristic(const StaticCostToGo& h, const StayBound* stay, const CostToGoTable* t, const RegionTable* rt);
  const StayBound* stay_bound(int goal, const StaticCostToGo& h);
  void adopt_own_rate(double rate_mbps);
  double table_work(Entry entry, int goal) const;
  bool solve_coarse(const UavNodes& n, const UavSpec& spec, const StaticCostToGo& h, SearchResult& r, PlanResult& out);
  bool search_stale(const SearchQuery& query, const StaticCostToGo& h, const StayBound* stay, Entry entry, double work,
                    SearchResult& r, PlanResult& out);
  const RegionTable* build_region(const UavNodes& n, const UavSpec& spec, const StaticCostToGo& h, double work,
                                  PlanResult& out);
  Entry enforce_budget(Entry entry, int goal, PlanResult& out);
  const CostToGoTable* refresh_table(Entry entry, int goal, int departure, int start, PlanResult& out);

  const World& world_;
  const Policy& policy_;
  LoadState& load_;
  const PlanOptions& options_;
  const bool uses_tables_, own_traffic_, handover_, float_layers_;
  const int threads_;
  const double budget_;  // bytes the tables may take together
  const std::vector<double> static_part_;
  std::vector<double> prefix_;  // M(t) under the current load
  std::map<int, StaticCostToGo> to_goal_;
  std::shared_ptr<const SlotTerms> terms_;
  int layer_cap_ = std::numeric_limits<int>::max();
  GoalTables tables_;
  std::set<int> over_budget_;  // goals that fell back to the plain bound
  RegionTable region_;         // reused by every UAV
  CoarseCache coarse_;
  std::map<int, StayBound> stay_;
  std::vector<std::vector<double>> stay_time_;
  bool stay_time_stale_ = true;
  SearchArena arena_;
  std::map<int, std::uint64_t> last_use_;  // bound_for's goals, by their last use
  std::uint64_t uses_ = 0;
};

// ---- implementation ----

template <BoundedPolicy Policy>
CostToGoCache<Policy>::CostToGoCache(const World& world, const Policy& policy, LoadState& load,
                                     const std::vector<UavNodes>& nodes, bool sequential, const PlanOptions& options)
    : CostToGoCache(world, policy, load, cost_to_go_detail::distinct_goals(nodes), sequential, options) {}

template <BoundedPolicy Policy>
CostToGoCache<Policy>::CostToGoCache(const World& world, const Policy& policy, LoadState& load, int goals,
                                     bool sequential, const PlanOptions& options)
    : world_(world),
      policy_(policy),
      load_(load),
      options_(options),
      uses_tables_(sequential && options.use_tables),
      own_traffic_(sequential && world.scenario().cost.count_own_traffic),
      handover_(world.scenario().cost.handover_cost > 0),
      // The bounded mode keeps float table layers (heuristic.hpp): half the memory.
      float_layers_(options.suboptimality > 0),
      threads_(resolve_threads(options.threads)),
      budget_(options.table_memory_mb * 1024.0 * 1024.0),
      static_part_(static_lower_bounds(world, policy)),
      prefix_(time_prefix(policy, load.time_steps())),
      coarse_(options.coarse_block, options.coarse_beam, threads_, options.parallel_min_layer) {
  if constexpr (LoadAwarePolicy<Policy>)
    if (uses_tables_) terms_ = std::make_shared<const SlotTerms>(world, policy.term_scale());
  // Each table keeps at most layer_cap layers, so that the tables of all
  // goals fit the budget together (the flat part serves beyond: still exact).
  if (uses_tables_) {
    const double per_layer = CostToGoTable::bytes_for(world, 1, float_layers_);
    const double table_count =
        static_cast<double>(std::min(static_cast<std::size_t>(std::max(goals, 1)), cost_to_go_detail::kMaxTables));
    layer_cap_ = static_cast<int>(std::clamp(std::floor(budget_ / table_count / per_layer), 1.0, 1e9));
  }
}

template <BoundedPolicy Policy>
const StaticCostToGo& CostToGoCache<Policy>::static_bound(int goal) {
  auto it = to_goal_.find(goal);
  if (it == to_goal_.end())
    it = to_goal_.emplace(goal, static_cost_to_go(world_, goal, static_part_, world_.scenario().cost.alpha)).first;
  return it->second;
}

template <BoundedPolicy Policy>
const StayBound* CostToGoCache<Policy>::stay_bound(int goal, const StaticCostToGo& h) {
  if (!handover_) return nullptr;
  auto st = stay_.find(goal);
  if (st == stay_.end())
    st = stay_
             .emplace(goal, StayBound(world_, h, world_.scenario().cost.handover_cost,
                                      [&](int n, auto&& f) { policy_.for_each_static_choice(n, f); }))
             .first;
  return &st->second;
}

// Built when a search starts: own traffic may change the load until then.
template <BoundedPolicy Policy>
Heuristic CostToGoCache<Policy>::heuristic(const StaticCostToGo& h, const StayBound* stay, const CostToGoTable* t,
                                           const RegionTable* rt) {
  Heuristic bound{&h, &prefix_, t, rt};
  if (stay) {
    if (stay_time_stale_) {
      stay_time_ = stay_time_prefix(world_, policy_, load_.time_steps());
      stay_time_stale_ = false;
    }
    bound.stay = stay;
    bound.stay_time = &stay_time_;
  }
  return bound;
}

// docs/BEYOND.md count_own_traffic: the UAV plans against U with its own rate
// added. A new rate can lower costs, which the tables' "load only grows"
// (stale layers stay valid bounds) does not cover: they are rebuilt.
template <BoundedPolicy Policy>
void CostToGoCache<Policy>::adopt_own_rate(double rate_mbps) {
  if (!own_traffic_ || load_.own_rate() == rate_mbps) return;
  load_.set_own_rate(rate_mbps);
  tables_.clear();
  coarse_.reset();
  prefix_ = time_prefix(policy_, load_.time_steps());
  stay_time_stale_ = true;
}

// The work the goal's table needs before this search (cell-layers); +inf
// when it is cut short of the load (it would be weak there) or cannot be kept.
template <BoundedPolicy Policy>
double CostToGoCache<Policy>::table_work(Entry entry, int goal) const {
  if (CostToGoTable::layers_for(load_) > layer_cap_ || over_budget_.count(goal) ||
      (entry == tables_.end() && tables_.size() >= cost_to_go_detail::kMaxTables))
    return cost_to_go_detail::kInf;
  const int layers = std::min(CostToGoTable::layers_for(load_), layer_cap_);
  const double cells = (world_.width() + 2.0) * (world_.height() + 2.0);
  if (entry == tables_.end()) return cells * layers;
  return entry->second.changed_until > 0 ? cells * std::min(entry->second.changed_until, layers) : 0.0;
}

template <BoundedPolicy Policy>
bool CostToGoCache<Policy>::solve_coarse(const UavNodes& n, const UavSpec& spec, const StaticCostToGo& h,
                                         SearchResult& r, PlanResult& out) {
  if (!uses_tables_ || handover_ || !coarse_serves(world_, options_)) return false;
  const Heuristic plain{&h, &prefix_};
  CoarseSolve c = coarse_.solve(world_, policy_, load_, h, plain, n.start, spec.departure, world_.scenario().horizon());
  ++out.coarse_solves;
  out.coarse_rounds += c.rounds;
  out.coarse_states += static_cast<double>(c.states);
  out.coarse_beam_states += static_cast<double>(c.beam_states);
  out.coarse_tightenings += c.tightenings;
  out.coarse_probe_states += static_cast<double>(c.probe_states);
  out.coarse_probe_hits += c.probe_found;
  out.coarse_block = coarse_.block();
  r.found = c.found;
  r.cost = c.cost;
  r.bound = c.cost;
  r.expansions = static_cast<std::int64_t>(c.states + c.probe_states);
  r.nodes = std::move(c.nodes);
  r.serving = std::move(c.serving);
  return true;  // found, or proven pathless
}

// Stale first: where the update is large, search with the table as it is,
// allowed as many expansions as cost about the update's work; only when that
// runs out is the table brought up to date (or a region built) and the search
// redone. At worst about twice the work, and exact either way.
template <BoundedPolicy Policy>
bool CostToGoCache<Policy>::search_stale(const SearchQuery& query, const StaticCostToGo& h, const StayBound* stay,
                                         Entry entry, double work, SearchResult& r, PlanResult& out) {
  if (!uses_tables_ || entry == tables_.end() || entry->second.changed_until == 0 ||
      work < options_.stale_first_min_work || work == cost_to_go_detail::kInf ||
      options_.cost_to_go == PlanOptions::CostToGo::Regions)
    return false;
  SearchQuery capped = query;
  // Capped twice: by the update's work, and by a few dozen expansions per
  // step of the UAV's shortest route, since a stale table that needs more
  // rarely finishes within the first cap.
  capped.max_expansions = std::max<std::int64_t>(
      1,
      static_cast<std::int64_t>(std::min(work / cost_to_go_detail::kStaleWorkFactor,
                                         cost_to_go_detail::kStaleExpansionsPerStep * h.steps[query.start] + 1000.0)));
  r = plan_search(world_, policy_, heuristic(h, stay, entry->second.table.get(), nullptr), capped, arena_);
  if (!r.capped) {
    ++out.stale_searches;
    return true;
  }
  out.stale_expansions += r.expansions;
  return false;
}

// Auto tries a region only where the table's work is large, and gives up on
// it as soon as it grows past the table's work. A region's U is a path's cost
// without handovers, not an upper bound of the handover-aware optimum:
// regions need handover_cost = 0.
template <BoundedPolicy Policy>
const RegionTable* CostToGoCache<Policy>::build_region(const UavNodes& n, const UavSpec& spec, const StaticCostToGo& h,
                                                       double work, PlanResult& out) {
  const bool forced = options_.cost_to_go == PlanOptions::CostToGo::Regions;
  if (!uses_tables_ || handover_ ||
      !(forced ||
        (options_.cost_to_go == PlanOptions::CostToGo::Auto && work > cost_to_go_detail::kRegionMinTableWork)))
    return nullptr;
  const int horizon = world_.scenario().horizon();
  const double upper = static_path_cost(world_, policy_, h, static_part_, n.start, spec.departure, horizon);
  // Where the table cannot serve in full (cut to the budget), a region is
  // still worth a few seconds of work.
  const double against = work == cost_to_go_detail::kInf ? cost_to_go_detail::kRegionStatesWithoutTable
                                                         : work / cost_to_go_detail::kRegionWorkFactor;
  const double cap = std::min(budget_ / RegionTable::kBytesPerState, forced ? 1e18 : against);
  if (!region_.prepare(world_, h, static_part_, n.start, spec.departure, horizon, upper, static_cast<std::size_t>(cap)))
    return nullptr;
  region_.fill(world_, policy_);
  ++out.region_tables;
  out.region_states += static_cast<double>(region_.volume());
  return &region_;
}

// Past the memory budget the goal's table is dropped, and the goal falls
// back to the plain bound for good.
template <BoundedPolicy Policy>
typename CostToGoCache<Policy>::Entry CostToGoCache<Policy>::enforce_budget(Entry entry, int goal, PlanResult& out) {
  if (!uses_tables_) return entry;
  const int layers = std::min(CostToGoTable::layers_for(load_), layer_cap_);
  if (CostToGoTable::layers_for(load_) > layer_cap_) out.tables_truncated = true;
  const double table_bytes = CostToGoTable::bytes_for(world_, layers, float_layers_) *
                             static_cast<double>(tables_.size() + (entry == tables_.end()));
  if (table_bytes > budget_ && !over_budget_.count(goal)) {
    over_budget_.insert(goal);
    if (entry != tables_.end()) tables_.erase(entry);
    entry = tables_.end();
    out.table_fallback = true;
  }
  return entry;
}

// The goal's table before a full search: built, or brought up to date with
// the traffic added since its last update, on the cells a search from
// `start` can reach (CostToGoTable::update; the others may stay stale:
// lower bounds). table_work() still charges whole layers, an overestimate
// of such an update (speed only).
template <BoundedPolicy Policy>
const CostToGoTable* CostToGoCache<Policy>::refresh_table(Entry entry, int goal, int departure, int start,
                                                          PlanResult& out) {
  if (uses_tables_ && entry == tables_.end() && !over_budget_.count(goal) &&
      tables_.size() < cost_to_go_detail::kMaxTables) {
    entry = tables_.emplace(goal, GoalTable{}).first;
    entry->second.table = std::make_unique<CostToGoTable>(world_, goal, terms_, policy_.gamma(), load_, threads_,
                                                          options_.parallel_min_cells, layer_cap_, float_layers_);
    ++out.table_builds;
  } else if (entry != tables_.end()) {
    // Also without new traffic: the start's reach may leave the cells made
    // exact so far (CostToGoTable::update).
    out.table_updates += entry->second.changed_until > 0;
    entry->second.table->update(load_, entry->second.changed_until, departure, start);
    entry->second.changed_until = 0;
  }
  return entry != tables_.end() ? entry->second.table.get() : nullptr;
}

template <BoundedPolicy Policy>
SearchResult CostToGoCache<Policy>::search(const UavNodes& n, const UavSpec& spec, PlanResult& out) {
  const auto& s = world_.scenario();
  const StaticCostToGo& h = static_bound(n.goal);
  const StayBound* stay = stay_bound(n.goal, h);
  const SearchQuery query{
      n.start, n.goal, spec.departure, s.horizon(), s.motion.allow_wait, 1.0 + options_.suboptimality};
  const CostToGoTable* table = nullptr;
  const RegionTable* region = nullptr;
  SearchResult r;
  if constexpr (LoadAwarePolicy<Policy>) {
    adopt_own_rate(spec.rate_mbps);
    if (solve_coarse(n, spec, h, r, out)) return r;
    auto entry = tables_.find(n.goal);
    const double work = table_work(entry, n.goal);
    const bool stale_found = search_stale(query, h, stay, entry, work, r, out);
    if (!stale_found) region = build_region(n, spec, h, work, out);
    entry = enforce_budget(entry, n.goal, out);
    // A stale search or a region served: the goal's table stays as it is
    // (stale tables remain valid bounds).
    if (stale_found) return r;
    if (!region) table = refresh_table(entry, n.goal, spec.departure, n.start, out);
  }
  r = plan_search(world_, policy_, heuristic(h, stay, table, region), query, arena_);
  if (!region) ++(table ? out.table_searches : out.plain_searches);
  return r;
}

template <BoundedPolicy Policy>
void CostToGoCache<Policy>::after_booking(const UavPlan& p) {
  after_change(p.arrival);
  coarse_.after_booking(load_, p.departure, p.arrival);
}

template <BoundedPolicy Policy>
void CostToGoCache<Policy>::after_change(int arrival) {
  for (auto& [goal, entry] : tables_) entry.changed_until = std::max(entry.changed_until, arrival + 1);
  prefix_ = time_prefix(policy_, load_.time_steps());
  stay_time_stale_ = true;
}

template <BoundedPolicy Policy>
Heuristic CostToGoCache<Policy>::bound_for(int goal, int start, int departure, PlanResult& out) {
  // A new goal beyond kMaxTables evicts the least recently used one's bound and table.
  if (!last_use_.count(goal) && last_use_.size() >= cost_to_go_detail::kMaxTables) {
    auto oldest = last_use_.begin();
    for (auto it = last_use_.begin(); it != last_use_.end(); ++it)
      if (it->second < oldest->second) oldest = it;
    tables_.erase(oldest->first);
    to_goal_.erase(oldest->first);
    over_budget_.erase(oldest->first);
    last_use_.erase(oldest);
  }
  last_use_[goal] = ++uses_;
  const StaticCostToGo& h = static_bound(goal);
  const CostToGoTable* table = nullptr;
  if constexpr (LoadAwarePolicy<Policy>)
    table = refresh_table(enforce_budget(tables_.find(goal), goal, out), goal, departure, start, out);
  return heuristic(h, nullptr, table, nullptr);
}

}  // namespace stwo
