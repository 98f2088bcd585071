// Planning one UAV that is not in the world's scenario, against a load state
// the caller keeps (the planning service, stwo serve).
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "stwo/search/planners.hpp"

namespace stwo {

// The search plan() runs for a UAV of the scenario whose goal's exact table is
// up to date, for `spec` under `load`: the same policy, the same cost-to-go
// table (load-aware methods; at most table_memory_mb of layers per goal) and
// the same search, so the same path and cost bit for bit where plan()
// searches that way (cost.handover_cost = 0, no stale-table or region
// search). `spec` must be valid (on the grid, passable, rate > 0); `load`
// must cover its departure + horizon + 1 steps. Not found: no path within the
// horizon. Keeps each goal's static bound and table between calls (at most 8
// goals), brought up to date the way plan() does; tell it where the load
// changed.
class SpecPlanner {
 public:
  SpecPlanner(const World& world, Method method, double table_memory_mb = 3072);
  ~SpecPlanner();
  // Traffic was added or released at steps < until.
  void load_changed(int until);
  SearchResult plan(const LoadState& load, const UavSpec& spec);

 private:
  struct Goal;
  const World& world_;
  Method method_;
  double table_memory_mb_;
  std::map<int, std::unique_ptr<Goal>> goals_;
  std::vector<int> goal_order_;  // least recently used first
  SearchArena arena_;
};

// The same, once, without keeping anything.
SearchResult plan_spec(const World& world, Method method, const LoadState& load, const UavSpec& spec,
                       double table_memory_mb = 3072);

}  // namespace stwo
