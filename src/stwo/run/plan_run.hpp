// One method's plan of a compiled World as a front end asks for it: the search
// settings a user gives (they change effort, never results, except --order)
// turned into PlanOptions and checked, notes on stderr where the settings
// cannot be honoured as given, and progress reported through callbacks.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "stwo/run/world_setup.hpp"
#include "stwo/search/planners.hpp"

namespace stwo::run {

struct SearchArgs {
  // Memory for the exact cost-to-go tables; unset: half of the memory limit
  // (resolve_table_memory).
  std::optional<double> table_memory_mb;
  bool no_tables = false;
  std::string cost_to_go = "auto";  // auto | tables | regions | coarse
  int coarse_block = 0;             // 0: by the grid's side
  // The sequential methods' planning order (this one changes results).
  std::string order = "given";
  int rounds = PlanOptions{}.nc_rounds;  // nc
  std::string nc_replan = "congested";   // nc: congested | all
  double suboptimality = 0;
};

// The search settings with table_memory_mb filled in: half of the memory
// limit (so.memory_mb, or 75 % of physical memory) when not given.
SearchArgs resolve_table_memory(SearchArgs search, const ScenarioOptions& so);

// Where a long plan says how far it is (all optional).
struct PlanProgress {
  std::function<void(const std::string&)> label;  // "stwo: nc round 2/10"
  std::function<void(int, int)> update;           // done, total
  std::function<void()> finish;                   // before the closing notes
};

// The PlanOptions of `search` for `method` on `world`: a UsageError where
// they cannot go together; a note on stderr where they are adjusted or may
// not fit their memory.
PlanOptions plan_options(const World& world, Method method, const SearchArgs& search);

// plan() with those options and progress; InputErrors prefixed with `source`.
PlanResult run_plan(const World& world, Method method, const std::string& source, const SearchArgs& search,
                    const PlanProgress& progress = {});

}  // namespace stwo::run
