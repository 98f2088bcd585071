#include "stwo/search/planners.hpp"

#include "stwo/search/coarse_cache.hpp"
#include "stwo/search/negotiated.hpp"
#include "stwo/model/parallel.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <memory>
#include <sstream>

namespace stwo {

int time_steps_needed(const World& world) {
  int latest = 0;
  for (const auto& u : world.scenario().uavs) latest = std::max(latest, u.departure);
  return latest + world.scenario().horizon() + 1;
}

namespace {

std::string where(const UavSpec& u, std::size_t k) {
  std::ostringstream s;
  s << "uavs[" << k << "] (id " << u.id << ")";
  return s.str();
}

// Calls f with the cost policy of `method`: the one place that maps methods to policies.
template <class F>
decltype(auto) with_policy(Method method, const World& world, const LoadState& load, F&& f) {
  switch (method) {
    case Method::Vanilla: return f(VanillaPolicy(world));
    case Method::Signal: return f(SignalPolicy(world));
    case Method::Optical: return f(OpticalPolicy(world, load));
    case Method::Stwo: return f(StwoPolicy(world, load));
    // NC's searches run in negotiated.cpp; elsewhere (tools, tests) its base cost is STWO's.
    case Method::Nc: return f(StwoPolicy(world, load));
  }
  throw std::logic_error("unknown method");
}

template <class Policy>
constexpr bool kLoadAware = requires(const Policy& p) { p.load(); };

void require_reachable(const StaticCostToGo& to_goal, const UavNodes& nodes, int horizon,
                       const UavSpec& spec, std::size_t k) {
  const int need = to_goal.steps[nodes.start];
  if (need == kUnreachable)
    throw InputError(where(spec, k) +
                     ": no flyable path joins its start and goal (buildings or coverage holes "
                     "cut them apart)");
  if (need > horizon)
    throw InputError(where(spec, k) + ": its goal needs at least " + std::to_string(need) +
                     " steps, more than motion.horizon = " + std::to_string(horizon));
}

template <class Policy>
std::vector<double> static_lower_bounds(const World& world, const Policy& policy) {
  std::vector<double> s(world.node_count());
  for (int n = 0; n < world.node_count(); ++n) s[n] = policy.static_lower_bound(n);
  return s;
}

template <class Policy>
std::vector<double> time_prefix(const Policy& policy, int steps) {
  std::vector<double> per_step(steps);
  for (int t = 0; t < steps; ++t) per_step[t] = policy.time_lower_bound(t);
  return prefix_sums(per_step);
}

// M_b(t) per BS: prefix sums of the choices' time parts (stay_bound.hpp).
template <class Policy>
std::vector<std::vector<double>> stay_time_prefix(const World& world, const Policy& policy, int steps) {
  std::vector<std::vector<double>> out(static_cast<std::size_t>(world.bs_count()));
  std::vector<double> per_step(static_cast<std::size_t>(steps));
  for (int b = 0; b < world.bs_count(); ++b) {
    for (int t = 0; t < steps; ++t) per_step[static_cast<std::size_t>(t)] = policy.choice_time(b, t);
    out[static_cast<std::size_t>(b)] = prefix_sums(per_step);
  }
  return out;
}

template <class Policy>
HeuristicParts parts_for(const World& world, const Policy& policy, int steps, int goal,
                         bool with_table) {
  HeuristicParts parts;
  parts.to_go = static_cost_to_go(world, goal, static_lower_bounds(world, policy),
                                  world.scenario().cost.alpha);
  parts.time_prefix = time_prefix(policy, steps);
  if constexpr (kLoadAware<Policy>)
    if (with_table)
      parts.table.emplace(world, goal, std::make_shared<const SlotTerms>(world, policy.term_scale()),
                          policy.gamma(), policy.load());
  return parts;
}

// Work, in cell-layers, of a region table against a goal table (per state a
// region state cost about 24 branch-free table cells, measured on the default).
constexpr double kRegionWorkFactor = 24.0;
constexpr double kRegionMinTableWork = 5e7;
constexpr double kRegionStatesWithoutTable = 4e7;
// A stale-table search may expand at most one state per this many cell-layers
// of the update it would save (an expansion of a large search, with its cache
// misses, costs about as much as 200 table cells on the district), and at most
// this many states per step of the UAV's shortest route.
constexpr double kStaleWorkFactor = 200.0;
constexpr double kStaleExpansionsPerStep = 40.0;

// Auto takes the coarse option for every UAV of a plan whose goal table
// would span at least this many cell-layers (padded cells x time steps):
// measured on the district preset (402^2 x 1400 = 2.3e8), the tables take
// 8.4 GB and the coarse option under 1 GB; on the default scenario (102^2 x
// 800 = 8e6) the tables are the faster (docs/PERFORMANCE.md).
constexpr double kCoarseMinTableWork = 5e7;

template <class Policy>
void plan_all(const World& world, const Policy& policy, LoadState& load, bool sequential,
              PlanResult& out, const PlanOptions& options) {
  const auto& scenario = world.scenario();
  const auto nodes = validate_uavs(world);
  const int horizon = scenario.horizon();

  const std::vector<double> static_part = static_lower_bounds(world, policy);
  std::vector<double> prefix = time_prefix(policy, load.time_steps());

  std::map<int, StaticCostToGo> cost_to_go;  // one backward Dijkstra per distinct goal
  SearchArena arena;
  // Exact cost-to-go tables, for load-aware policies only (see heuristic.hpp).
  // One table per distinct goal, at most kMaxTables of them, within the
  // memory budget; a goal whose table would outgrow it falls back to the
  // plain bound (still exact, only slower).
  constexpr std::size_t kMaxTables = 8;
  const double budget = options.table_memory_mb * 1024.0 * 1024.0;
  const bool uses_tables = sequential && options.use_tables;
  std::set<int> over_budget;  // goals that fell back to the plain bound
  const int threads = resolve_threads(options.threads);
  const double weight = 1.0 + options.suboptimality;
  // The bounded mode keeps float table layers (heuristic.hpp): half the memory.
  const bool float_layers = options.suboptimality > 0;
  const bool own_traffic = sequential && scenario.cost.count_own_traffic;
  std::shared_ptr<const SlotTerms> terms;
  if constexpr (kLoadAware<Policy>)
    if (uses_tables) terms = std::make_shared<const SlotTerms>(world, policy.term_scale());
  // Each table keeps at most layer_cap layers, so that the tables of all
  // goals fit the budget together (the flat part serves beyond: still exact).
  int layer_cap = std::numeric_limits<int>::max();
  if (uses_tables) {
    std::set<int> goals;
    for (const auto& n : nodes) goals.insert(n.goal);
    const double per_layer = CostToGoTable::bytes_for(world, 1, float_layers);
    const double table_count = static_cast<double>(std::min(goals.size(), kMaxTables));
    layer_cap = static_cast<int>(std::clamp(std::floor(budget / table_count / per_layer), 1.0, 1e9));
  }
  struct TableSlot {
    std::unique_ptr<CostToGoTable> table;
    int changed_until = 0;  // traffic added since the last update lies before this step
  };
  std::map<int, TableSlot> tables;
  RegionTable region;  // reused by every UAV
  CoarseCache coarse(options.coarse_block, options.coarse_guide_per_step);
  // Handover: a stay bound per goal (stay_bound.hpp) and M_b per BS, redone
  // whenever the load changes.
  const bool handover = scenario.cost.handover_cost > 0;
  std::map<int, StayBound> stay;
  std::vector<std::vector<double>> stay_time;
  bool stay_time_stale = true;
  const int total = static_cast<int>(scenario.uavs.size());
  out.planning_order = planning_order(world, options.order);
  out.uavs.assign(total, UavPlan{});
  for (int planned = 0; planned < total; ++planned) {
    const int k = out.planning_order[planned];
    const auto& spec = scenario.uavs[k];
    auto it = cost_to_go.find(nodes[k].goal);
    if (it == cost_to_go.end())
      it = cost_to_go
               .emplace(nodes[k].goal, static_cost_to_go(world, nodes[k].goal, static_part,
                                                         scenario.cost.alpha))
               .first;
    const StaticCostToGo& h = it->second;
    require_reachable(h, nodes[k], horizon, spec, k);

    const SearchQuery query{nodes[k].start, nodes[k].goal, spec.departure, horizon,
                            scenario.motion.allow_wait, weight};
    const StayBound* stay_bound = nullptr;
    if (handover) {
      auto st = stay.find(nodes[k].goal);
      if (st == stay.end())
        st = stay.emplace(nodes[k].goal, StayBound(world, h, scenario.cost.handover_cost, [&](int n, auto&& f) {
                                                     policy.for_each_static_choice(n, f);
                                                   })).first;
      stay_bound = &st->second;
    }
    // Built when a search starts: own traffic may change the load until then.
    auto heuristic_with = [&](const CostToGoTable* t, const RegionTable* rt) {
      Heuristic out{&h, &prefix, t, rt};
      if (stay_bound) {
        if (stay_time_stale) {
          stay_time = stay_time_prefix(world, policy, load.time_steps());
          stay_time_stale = false;
        }
        out.stay = stay_bound;
        out.stay_time = &stay_time;
      }
      return out;
    };
    const CostToGoTable* table = nullptr;
    const RegionTable* region_view = nullptr;
    SearchResult r;
    bool stale_found = false;
    bool coarse_found = false;  // solved by the coarse DP (found or proven pathless)
    if constexpr (kLoadAware<Policy>) {
      // docs/BEYOND.md count_own_traffic: this UAV plans against U with its own rate
      // added. A new rate can lower costs, which the tables' "load only grows"
      // (stale layers stay valid bounds) does not cover: they are rebuilt.
      if (own_traffic && load.own_rate() != spec.rate_mbps) {
        load.set_own_rate(spec.rate_mbps);
        tables.clear();
        coarse.reset();
        prefix = time_prefix(policy, load.time_steps());
        stay_time_stale = true;
      }
      const int goal = nodes[k].goal;
      auto slot = tables.find(goal);
      const int layers = std::min(CostToGoTable::layers_for(load), layer_cap);
      const double cells = (world.width() + 2.0) * (world.height() + 2.0);
      // The work the goal's table needs before this search (cell-layers);
      // +inf when it is cut short of the load (it would be weak there).
      double table_work = slot == tables.end()             ? cells * layers
                          : slot->second.changed_until > 0 ? cells * std::min(slot->second.changed_until, layers)
                                                           : 0.0;
      if (CostToGoTable::layers_for(load) > layer_cap || over_budget.count(goal) ||
          (slot == tables.end() && tables.size() >= kMaxTables))
        table_work = std::numeric_limits<double>::infinity();
      if (uses_tables && scenario.cost.handover_cost == 0 &&
          coarse_serves(world, options)) {
        const Heuristic plain{&h, &prefix};
        CoarseSolve c = coarse.solve(world, policy, load, h, plain, nodes[k].start, spec.departure, horizon, arena);
        ++out.coarse_solves;
        out.coarse_rounds += c.rounds;
        out.coarse_states += static_cast<double>(c.states);
        out.coarse_block = coarse.block();
        coarse_found = true;
        r.found = c.found;
        r.cost = c.cost;
        r.bound = c.cost;
        r.expansions = static_cast<std::int64_t>(c.states);
        r.nodes = std::move(c.nodes);
        r.serving = std::move(c.serving);
      }
      // Stale first: where the update is large, search with the table as it
      // is (a stale table is still a consistent lower bound, heuristic.hpp),
      // allowed as many expansions as cost about the update's work; only when
      // that runs out is the table brought up to date (or a region built) and
      // the search redone. At worst about twice the work, and exact either way.
      if (!coarse_found && uses_tables && slot != tables.end() && slot->second.changed_until > 0 &&
          table_work >= options.stale_first_min_work && table_work < std::numeric_limits<double>::infinity() &&
          options.cost_to_go != PlanOptions::CostToGo::Regions) {
        SearchQuery capped = query;
        // Capped twice: by the update's work, and by a few dozen expansions per
        // step of the UAV's shortest route, since a stale table that needs more
        // rarely finishes within the first cap (measured on the district).
        capped.max_expansions = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::min(
            table_work / kStaleWorkFactor, kStaleExpansionsPerStep * h.steps[nodes[k].start] + 1000.0)));
        r = plan_search(world, policy, heuristic_with(slot->second.table.get(), nullptr), capped, arena);
        stale_found = !r.capped;
        if (stale_found) ++out.stale_searches;
        else out.stale_expansions += r.expansions;
      }
      // Auto tries a region only where the table's work is large, and gives
      // up on it as soon as it grows past the table's work.
      const bool forced = options.cost_to_go == PlanOptions::CostToGo::Regions;
      // A region's U is a path's cost without handovers, not an upper bound
      // of the handover-aware optimum: regions need handover_cost = 0.
      if (!stale_found && !coarse_found && uses_tables && scenario.cost.handover_cost == 0 && (forced || (options.cost_to_go == PlanOptions::CostToGo::Auto &&
                                     table_work > kRegionMinTableWork))) {
        const double upper = static_path_cost(world, policy, h, static_part, nodes[k].start, spec.departure, horizon);
        // Where the table cannot serve in full (cut to the budget), a region
        // is still worth a few seconds of work.
        const double against = table_work == std::numeric_limits<double>::infinity()
                                   ? kRegionStatesWithoutTable
                                   : table_work / kRegionWorkFactor;
        const double cap = std::min(budget / RegionTable::kBytesPerState, forced ? 1e18 : against);
        if (region.prepare(world, h, static_part, nodes[k].start, spec.departure, horizon, upper,
                           static_cast<std::size_t>(cap))) {
          region.fill(world, policy);
          region_view = &region;
          ++out.region_tables;
          out.region_states += static_cast<double>(region.volume());
        }
      }
      if (!coarse_found && uses_tables && CostToGoTable::layers_for(load) > layer_cap) out.tables_truncated = true;
      const double table_bytes = CostToGoTable::bytes_for(world, layers, float_layers) *
                                 static_cast<double>(tables.size() + (slot == tables.end()));
      if (!coarse_found && uses_tables && table_bytes > budget && !over_budget.count(goal)) {
        over_budget.insert(goal);
        if (slot != tables.end()) tables.erase(slot);
        slot = tables.end();
        out.table_fallback = true;
      }
      if (region_view || stale_found || coarse_found) {
        // The goal's table stays as it is (stale tables remain valid bounds).
      } else if (uses_tables && slot == tables.end() && !over_budget.count(goal) && tables.size() < kMaxTables) {
        slot = tables.emplace(goal, TableSlot{}).first;
        slot->second.table = std::make_unique<CostToGoTable>(world, goal, terms, policy.gamma(),
                                                             load, threads, options.parallel_min_cells, layer_cap,
                                                             float_layers);
        ++out.table_builds;
      } else if (slot != tables.end() && slot->second.changed_until > 0) {
        slot->second.table->update(load, slot->second.changed_until, spec.departure);
        slot->second.changed_until = 0;
        ++out.table_updates;
      }
      if (slot != tables.end()) table = slot->second.table.get();
    }
    if (!stale_found && !coarse_found) {
      r = plan_search(world, policy, heuristic_with(table, region_view), query, arena);
      if (!region_view) ++(table ? out.table_searches : out.plain_searches);
    }
    if (!r.found)
      throw InputError(where(spec, k) + ": no path reaches the goal within motion.horizon = " +
                       std::to_string(horizon));

    UavPlan p;
    p.id = spec.id;
    p.rate_mbps = spec.rate_mbps;
    p.departure = spec.departure;
    p.arrival = spec.departure + static_cast<int>(r.nodes.size()) - 1;
    for (std::size_t s = 1; s < r.nodes.size(); ++s)
      p.length_m += world.move_length(world.move_between(r.nodes[s - 1], r.nodes[s]));
    p.cost = r.cost;
    p.bound = r.bound;
    p.expansions = r.expansions;
    p.nodes = std::move(r.nodes);
    p.serving = std::move(r.serving);
    out.expansions += p.expansions;
    if (sequential) {
      load.add_traffic(p.departure, p.serving, p.rate_mbps);  // Alg. 1, line 15
      for (auto& [goal, slot] : tables) slot.changed_until = std::max(slot.changed_until, p.arrival + 1);
      coarse.after_booking(load, p.departure, p.arrival);
      prefix = time_prefix(policy, load.time_steps());
      stay_time_stale = true;
    }
    out.uavs[k] = std::move(p);
    if (options.on_progress) options.on_progress(planned + 1, total);
  }
}

}  // namespace

bool coarse_serves(const World& world, const PlanOptions& options) {
  if (options.cost_to_go == PlanOptions::CostToGo::Coarse) return true;
  const double cells = (world.width() + 2.0) * (world.height() + 2.0);
  return options.cost_to_go == PlanOptions::CostToGo::Auto && world.scenario().cost.handover_cost == 0 &&
         cells * time_steps_needed(world) >= kCoarseMinTableWork;
}

PlanResult plan(const World& world, Method method, const PlanOptions& options) {
  if (method == Method::Nc) return plan_negotiated(world, options);
  const auto t0 = std::chrono::steady_clock::now();
  if (!(options.suboptimality >= 0) || !std::isfinite(options.suboptimality))
    throw InputError("--suboptimality must be a number >= 0");
  require_engine_memory(world, method, options);
  PlanResult out;
  out.method = method;
  out.suboptimality = options.suboptimality;
  LoadState load(world, time_steps_needed(world));
  with_policy(method, world, load, [&](const auto& policy) {
    plan_all(world, policy, load, uses_load_feedback(method), out, options);
  });
  out.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void check_plannable(const World& world) {
  const auto nodes = validate_uavs(world);
  const std::vector<double> zero(world.node_count(), 0.0);
  std::map<int, StaticCostToGo> to_goal;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    auto it = to_goal.find(nodes[k].goal);
    if (it == to_goal.end())
      it = to_goal.emplace(nodes[k].goal, static_cost_to_go(world, nodes[k].goal, zero, 0.0)).first;
    require_reachable(it->second, nodes[k], world.scenario().horizon(), world.scenario().uavs[k], k);
  }
}

HeuristicParts heuristic_parts(Method method, const World& world, const LoadState& load, int goal,
                               bool with_table) {
  const int steps = load.time_steps();
  return with_policy(method, world, load, [&](const auto& policy) {
    return parts_for(world, policy, steps, goal, with_table);
  });
}

namespace {
template <class Policy>
SearchResult plan_one_with(const World& world, const Policy& policy, const LoadState& load,
                           int index, bool use_table, double suboptimality) {
  const auto nodes = validate_uavs(world);
  const auto& spec = world.scenario().uavs.at(index);
  const HeuristicParts parts = parts_for(world, policy, load.time_steps(), nodes[index].goal, use_table);
  SearchArena arena;
  return plan_search(world, policy, parts.view(),
                          SearchQuery{nodes[index].start, nodes[index].goal, spec.departure,
                                      world.scenario().horizon(), world.scenario().motion.allow_wait,
                                      1.0 + suboptimality},
                          arena);
}
}  // namespace

SearchResult plan_one(const World& world, Method method, const LoadState& load, int index,
                      bool use_table, double suboptimality) {
  return with_policy(method, world, load, [&](const auto& policy) {
    return plan_one_with(world, policy, load, index, use_table, suboptimality);
  });
}

Serving serve_for(Method method, const World& world, const LoadState& load, int node, int t) {
  return with_policy(method, world, load, [&](const auto& policy) { return policy.serve(node, t); });
}

std::optional<double> choice_cost(Method method, const World& world, const LoadState& load, int node, int t,
                                  int bs) {
  std::optional<double> cost;
  with_policy(method, world, load, [&](const auto& policy) {
    policy.for_each_choice(node, t, [&](int, int b, double c) {
      if (b == bs) cost = c;
    });
  });
  return cost;
}

}  // namespace stwo

// ---- Planning one UAV that is not in the world's scenario (stwo serve) ----
namespace stwo {

struct SpecPlanner::Goal {
  StaticCostToGo to_go;
  std::unique_ptr<CostToGoTable> table;
  int changed_until = 0;     // load changed below this step since the table's last update
  bool released = false;     // ... and some of it was released
  int time_steps = 0;        // of the load the table was built for
  double own_rate = 0;
};

SpecPlanner::SpecPlanner(const World& world, Method method, double table_memory_mb)
    : world_(world), method_(method), table_memory_mb_(table_memory_mb) {}
SpecPlanner::~SpecPlanner() = default;

void SpecPlanner::load_changed(int until, bool released) {
  for (auto& [goal, g] : goals_) {
    g->changed_until = std::max(g->changed_until, until);
    g->released = g->released || released;
  }
}

SearchResult SpecPlanner::plan(const LoadState& load, const UavSpec& spec) {
  const int start = world_.snap(spec.start), goal = world_.snap(spec.goal);
  if (start < 0 || goal < 0 || !world_.passable(start) || !world_.passable(goal))
    throw InputError("plan_spec: start or goal is off the grid or not passable");
  const auto& s = world_.scenario();
  return with_policy(method_, world_, load, [&](const auto& policy) {
    using Policy = std::decay_t<decltype(policy)>;
    auto it = goals_.find(goal);
    if (it == goals_.end()) {
      constexpr std::size_t kMaxGoals = 8;  // as plan()'s tables
      if (goals_.size() >= kMaxGoals) {
        goals_.erase(goal_order_.front());
        goal_order_.erase(goal_order_.begin());
      }
      auto g = std::make_unique<Goal>();
      g->to_go = static_cost_to_go(world_, goal, static_lower_bounds(world_, policy), s.cost.alpha);
      it = goals_.emplace(goal, std::move(g)).first;
    } else {
      goal_order_.erase(std::find(goal_order_.begin(), goal_order_.end(), goal));
    }
    goal_order_.push_back(goal);
    Goal& g = *it->second;
    const std::vector<double> prefix = time_prefix(policy, load.time_steps());
    const CostToGoTable* table = nullptr;
    if constexpr (kLoadAware<Policy>) {
      // plan()'s table for one goal, its layers capped by the memory budget;
      // rebuilt where the load arrays or the own rate changed under it.
      if (!g.table || g.time_steps != load.time_steps() || g.own_rate != load.own_rate()) {
        const double per_layer = CostToGoTable::bytes_for(world_, 1, false);
        const int layer_cap = static_cast<int>(
            std::clamp(std::floor(table_memory_mb_ * 1024.0 * 1024.0 / per_layer), 1.0, 1e9));
        g.table = std::make_unique<CostToGoTable>(
            world_, goal, std::make_shared<const SlotTerms>(world_, policy.term_scale()), policy.gamma(), load,
            resolve_threads(0), CostToGoTable::kParallelMinCells, layer_cap, false);
        g.time_steps = load.time_steps();
        g.own_rate = load.own_rate();
      } else if (g.changed_until > 0) {
        // As plan() after added traffic: layers below the departure may stay
        // stale (lower bounds); after a release every layer is redone.
        g.table->update(load, g.changed_until, g.released ? 0 : spec.departure);
      }
      g.changed_until = 0;
      g.released = false;
      table = g.table.get();
    }
    return plan_search(world_, policy, Heuristic{&g.to_go, &prefix, table, nullptr},
                       SearchQuery{start, goal, spec.departure, s.horizon(), s.motion.allow_wait, 1.0}, arena_);
  });
}

SearchResult plan_spec(const World& world, Method method, const LoadState& load, const UavSpec& spec,
                       double table_memory_mb) {
  return SpecPlanner(world, method, table_memory_mb).plan(load, spec);
}

}  // namespace stwo
