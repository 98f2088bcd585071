// The multi-UAV driver of Alg. 1 (sequential load feedback) over the methods'
// cost policies (policies.hpp) and one space-time search (search.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stwo/model/optical.hpp"
#include "stwo/model/plan.hpp"
#include "stwo/search/method_registry.hpp"
#include "stwo/search/order.hpp"
#include "stwo/search/policies.hpp"
#include "stwo/search/region_dp.hpp"
#include "stwo/search/search.hpp"
#include "stwo/model/world.hpp"

namespace stwo {

struct PlanResult {
  Method method = Method::Stwo;
  std::vector<UavPlan> uavs;
  std::int64_t expansions = 0;
  int table_builds = 0;               // exact cost-to-go tables built
  int table_updates = 0;              // incremental table updates
  bool table_fallback = false;        // some goal outgrew the table memory budget
  bool tables_truncated = false;      // some table kept fewer layers than its load spans (budget)
  int region_tables = 0;              // UAVs searched with a region table
  int stale_searches = 0;             // UAVs planned on a stale table, its update skipped
  std::int64_t stale_expansions = 0;  // expansions of stale-table tries that ran out
  double region_states = 0;           // their states, summed
  int table_searches = 0;             // UAVs searched on an up-to-date goal table
  int plain_searches = 0;             // UAVs searched with the plain bound alone
  int coarse_solves = 0;              // UAVs solved by the coarse-bounded DP
  int coarse_rounds = 0;              // its DP runs (U raised coarse_rounds - coarse_solves times)
  double coarse_states = 0;           // states of those runs, summed
  double coarse_beam_states = 0;      // states of the beams that found and lowered U, summed
  int coarse_tightenings = 0;         // times a beam on the way lowered U
  double coarse_probe_states = 0;     // states of the capped probes at U = the bound
  int coarse_probe_hits = 0;          // UAVs a probe solved (no beam, no round)
  int coarse_block = 0;               // its block size K (0: unused)
  double suboptimality = 0;           // the EPS the plan ran with (0: exact)
  double wall_ms = 0;
  // Scenario indices in the order they were planned (uavs stay in scenario order).
  std::vector<int> planning_order;
  // STWO-NC: round 0 (the STWO plan) and each re-planning round.
  struct Round {
    int round = 0;
    double peak_load = 0, congestion_ratio = 0, total_cost = 0, avg_length_m = 0;
    int makespan = 0;
    int replanned = 0;  // UAVs the round re-planned (PlanOptions::nc_replan)
    int changed = 0;    // of them, those whose path or serving BSs changed
  };
  std::vector<Round> rounds;
};

struct PlanOptions {
  // Called after each UAV with (planned, total); for progress display.
  std::function<void(int, int)> on_progress;
  // Load-aware methods keep an exact cost-to-go table per goal
  // (heuristic.hpp), brought up to date before each UAV; false uses the plain
  // bound alone. Either way every path is optimal: this only trades table
  // work against search effort (about 1 expansion per path step with tables,
  // thousands without on the paper's scenario).
  bool use_tables = true;
  // Memory the tables may take together; past it a goal falls back to the plain bound.
  double table_memory_mb = 3072;
  // Which exact bound raises the heuristic of the load-aware methods: the
  // per-goal tables, a per-UAV region table (region_table.hpp: work in
  // proportion to the states a path of cost <= U can visit), or, Auto,
  // whichever costs less work for this UAV. All three give optimal paths.
  // Coarse: coupled coarse tables prune an exact forward DP per UAV
  // (coarse_cache.hpp); work in proportion to the states a path of cost
  // <= U can visit, tables side^2/K^2 x T/K. Not with a handover cost.
  enum class CostToGo { Auto, Tables, Regions, Coarse };
  CostToGo cost_to_go = CostToGo::Auto;
  // Which UAV the sequential methods plan first (--order).
  PlanOrder order;
  // STWO-NC: most re-planning rounds (--rounds).
  int nc_rounds = 20;
  // STWO-NC: which UAVs a round re-plans (--nc-replan): those whose path uses
  // a link above the congestion threshold (U > 1) when the round starts, or
  // every UAV (negotiated.hpp).
  enum class NcReplan { Congested, All };
  NcReplan nc_replan = NcReplan::Congested;
  // STWO-NC: called as each round starts, with the round and how many UAVs it
  // re-plans (progress).
  std::function<void(int, int)> on_nc_round;
  // STWO-NC, for tests: called after each re-plan with the UAV's index, the
  // other UAVs' load, the present factor, the history [link][t] and the new
  // plan (whose cost is the search's cost under the negotiated step cost).
  std::function<void(int, const LoadState&, double, const std::vector<std::vector<double>>&, const UavPlan&)> on_replan;
  // 0: exact (the default). EPS > 0: every UAV's cost is at most (1 + EPS)
  // times its optimum under the load it saw (weighted A*, search.hpp). The
  // tables are kept as in the exact mode (updated, or tried stale first
  // under a cap): skipping updates without a cap made district-size runs
  // slower, the weakly guided searches costing more than the updates saved.
  double suboptimality = 0;
  // Table updates of at least this many cell-layers are first tried stale
  // (planners.cpp); tests lower it to reach that path on small grids.
  double stale_first_min_work = 5e7;
  // Block size of the coarse tables (0: by the grid's side, coarse_cache.hpp).
  int coarse_block = 0;
  // States per layer of the beam that finds the coarse DP's U (0: none; U
  // then starts at the bound and is raised; tests); the beams that lower it
  // on the way start 4 times as wide. 64: measured in docs/PERFORMANCE.md,
  // "Tuning constants".
  std::size_t coarse_beam = 64;
  // Threads for the table layers (0: every core); results do not depend on it.
  int threads = 0;
  // Grids with fewer padded cells compute their layers on one thread.
  std::size_t parallel_min_cells = CostToGoTable::kParallelMinCells;
  // The coarse DP expands layers of fewer states on one thread (by default
  // every layer: region_dp.hpp says why; the charges and tables still split).
  std::size_t parallel_min_layer = RegionDpQuery{}.parallel_min;
  // When > 0, plan() refuses (InputError, before any table is built) a plan
  // whose engine_memory_bytes() exceed this many MiB.
  double memory_budget_mb = 0;
};

// What the engine's large arrays need for planning the world's UAVs with
// `method` and `options` (bytes): the compiled World (sparse radio lists,
// masks), the load arrays, and for the load-aware methods one exact table per
// distinct goal (at most 8 kept) at its largest (every time step but the
// last) plus their shared SlotTerms. The search pages and open list grow with the search and are not
// counted. For a memory estimator and the --memory-mb refusal.
struct EngineMemory {
  double world = 0;
  double load = 0;
  double tables = 0;
  int table_goals = 0;
  double total() const { return world + load + tables; }
};
EngineMemory engine_memory_bytes(const World& world, Method method, const PlanOptions& options);
// Throws InputError "... needs about N GB ..., more than --memory-mb" when
// options.memory_budget_mb > 0 and engine_memory_bytes() exceed it.
void require_engine_memory(const World& world, Method method, const PlanOptions& options);

// Whether the load-aware methods plan through the coarse option
// (coarse_cache.hpp): always for CostToGo::Coarse; for Auto on grids whose
// goal tables would be large (planners.cpp), never with a handover cost.
bool coarse_serves(const World& world, const PlanOptions& options);

// Plans every UAV of the world's scenario with `method`. Sequential methods see
// the background plus the UAVs planned before (Alg. 1); the others plan each
// UAV alone. Throws InputError naming the UAV when a goal cannot be reached
// within the horizon.
PlanResult plan(const World& world, Method method, const PlanOptions& options = {});

// The checks plan() makes before searching: valid UAVs (validate_uavs) whose
// goals can be reached within the horizon. Throws InputError naming the UAV.
void check_plannable(const World& world);

// Steps the load arrays must cover: latest departure + horizon + 1.
int time_steps_needed(const World& world);

// The plan of one UAV from its search: path, serving BSs, arrival, length,
// cost, bound and expansions, with the spec's id, rate and departure.
UavPlan uav_plan(const World& world, const UavSpec& spec, SearchResult r);

// The heuristic a search of `method` uses under `load` (exposed for tests and
// tools): the static-plus-time bound and, for the load-aware methods when
// asked, the exact cost-to-go table.
struct HeuristicParts {
  StaticCostToGo to_go;
  std::vector<double> time_prefix;
  std::optional<CostToGoTable> table;
  Heuristic view() const { return {&to_go, &time_prefix, table ? &*table : nullptr}; }
};
HeuristicParts heuristic_parts(Method method, const World& world, const LoadState& load, int goal, bool with_table);

// The search a plan runs for UAV `index` alone under `load` (tests and tools):
// with use_table false, the plain bound only. It takes `load` as it is (the
// caller sets its own rate for cost.count_own_traffic) and, with a handover
// cost, searches without plan()'s stay bound (exact, with more effort).
SearchResult plan_one(const World& world, Method method, const LoadState& load, int index, bool use_table,
                      double suboptimality = 0);

// The node part of the step cost for `method` at (node, t) under `load`,
// through the same policy objects the search uses.
Serving serve_for(Method method, const World& world, const LoadState& load, int node, int t);

// With a handover cost: the node cost of serving (node, t) from `bs`, one of
// the choices the method's search may make there (for_each_choice), or
// nullopt when it may not serve from `bs` there.
std::optional<double> choice_cost(Method method, const World& world, const LoadState& load, int node, int t, int bs);

}  // namespace stwo
