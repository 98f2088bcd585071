#include "stwo/run/plan_run.hpp"

#include <iostream>
#include <memory>

#include "stwo/run/options.hpp"
#include "stwo/search/memory_estimate.hpp"

namespace stwo::run {

SearchArgs resolve_table_memory(SearchArgs search, const ScenarioOptions& so) {
  if (!search.table_memory_mb)
    search.table_memory_mb = 0.5 * (so.memory_mb ? *so.memory_mb : default_memory_limit_mb());
  return search;
}

namespace {
PlanOptions::CostToGo parse_cost_to_go(const std::string& name) {
  if (name == "auto") return PlanOptions::CostToGo::Auto;
  if (name == "tables") return PlanOptions::CostToGo::Tables;
  if (name == "regions") return PlanOptions::CostToGo::Regions;
  if (name == "coarse") return PlanOptions::CostToGo::Coarse;
  throw UsageError(unknown_item("--cost-to-go", "option", name, {"auto", "tables", "regions", "coarse"}));
}

std::string goals(long long n) { return std::to_string(n) + (n == 1 ? " goal" : " goals"); }

// Handover costs put the serving BS in the state: regions fall back to the
// goal tables (a note), coarse is refused; coarse needs tables.
void check_cost_to_go(const World& world, Method method, const SearchArgs& search, PlanOptions& options) {
  const bool handover = world.scenario().cost.handover_cost > 0;
  if (handover && options.cost_to_go == PlanOptions::CostToGo::Regions && uses_load_feedback(method) &&
      options.use_tables) {
    std::cerr << "stwo: note: method " << method_name(method)
              << ": --cost-to-go regions is not used with cost.handover_cost > 0 (a region's bound ignores "
                 "handovers); the goal tables serve instead\n";
    options.cost_to_go = PlanOptions::CostToGo::Tables;
  }
  if (handover && options.cost_to_go == PlanOptions::CostToGo::Coarse && uses_load_feedback(method))
    throw UsageError(
        "--cost-to-go coarse: not available with cost.handover_cost > 0 (its DP keeps no serving BS "
        "in the state); use --cost-to-go auto or tables");
  if (options.cost_to_go == PlanOptions::CostToGo::Coarse && search.no_tables)
    throw UsageError("--cost-to-go coarse: not available with --no-tables (it is a cost-to-go table option)");
}

// Said before the work, not after it: a cut table can make a run hours long.
void note_table_memory(const World& world, Method method, const PlanOptions& options) {
  if (!uses_load_feedback(method) || !options.use_tables || options.cost_to_go == PlanOptions::CostToGo::Regions ||
      coarse_serves(world, options))
    return;
  const EngineMemory need = engine_memory_bytes(world, method, options);
  if (need.tables > options.table_memory_mb * 1024.0 * 1024.0)
    std::cerr << "stwo: note: method " << method_name(method) << ": the exact cost-to-go tables of "
              << goals(need.table_goals) << " may need up to " << human_bytes(need.tables)
              << " (every step of the horizon), more than --table-memory-mb ("
              << human_bytes(options.table_memory_mb * 1024.0 * 1024.0)
              << "); past it they are cut and later steps use the flat bound (still optimal, much slower)\n";
}

void note_table_outcome(Method method, const PlanResult& r) {
  if (r.tables_truncated && !r.table_fallback)
    std::cerr << "stwo: note: method " << method_name(method)
              << ": the cost-to-go tables were cut to fit --table-memory-mb; later steps use the "
                 "flat bound (same optimality, slower)\n";
  if (r.table_fallback)
    std::cerr << "stwo: note: method " << method_name(method)
              << ": the exact cost-to-go tables outgrew --table-memory-mb; the plain heuristic "
                 "served instead (same optimality, much slower)\n";
}

// Round 0 is the STWO plan (on_progress); each later round re-plans the UAVs
// it chose, in the planning order (on_nc_round, then on_replan per UAV).
void report_nc_rounds(int rounds, const PlanProgress& progress, PlanOptions& options) {
  const std::string of = "/" + std::to_string(rounds);
  if (progress.label) progress.label("stwo: nc round 0" + of);
  auto state = std::make_shared<std::pair<int, int>>(0, 1);  // done, total in this round
  options.on_nc_round = [progress, state, of](int round, int replans) {
    *state = {0, std::max(1, replans)};
    if (progress.label) progress.label("stwo: nc round " + std::to_string(round) + of);
  };
  options.on_replan = [progress, state](int, const LoadState&, double, const std::vector<std::vector<double>>&,
                                        const UavPlan&) {
    if (progress.update) progress.update(++state->first, state->second);
  };
}
}  // namespace

PlanOptions plan_options(const World& world, Method method, const SearchArgs& search) {
  PlanOptions options;
  options.table_memory_mb = search.table_memory_mb.value_or(PlanOptions{}.table_memory_mb);
  options.use_tables = !search.no_tables;
  options.cost_to_go = parse_cost_to_go(search.cost_to_go);
  options.coarse_block = search.coarse_block;
  const auto order = parse_order(search.order);
  if (!order)
    throw UsageError("--order: expected given, longest-first, shortest-first or random:S, got \"" + search.order +
                     "\"");
  options.order = *order;
  options.nc_rounds = search.rounds;
  if (search.nc_replan != "congested" && search.nc_replan != "all")
    throw UsageError("--nc-replan: expected congested or all, got \"" + search.nc_replan + "\"");
  options.nc_replan = search.nc_replan == "all" ? PlanOptions::NcReplan::All : PlanOptions::NcReplan::Congested;
  options.suboptimality = search.suboptimality;
  check_cost_to_go(world, method, search, options);
  note_table_memory(world, method, options);
  return options;
}

PlanResult run_plan(const World& world, Method method, const std::string& source, const SearchArgs& search,
                    const PlanProgress& progress) {
  PlanOptions options = plan_options(world, method, search);
  if (progress.update) options.on_progress = progress.update;
  if (method == Method::Nc) report_nc_rounds(search.rounds, progress, options);
  try {
    PlanResult r = plan(world, method, options);
    if (progress.finish) progress.finish();
    note_table_outcome(method, r);
    return r;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

}  // namespace stwo::run
