// Planning one UAV that is not in the world's scenario, against a load state
// the caller keeps (the planning service, stwo serve).
#pragma once

#include <memory>

#include "stwo/search/planners.hpp"

namespace stwo {

// The search plan() runs for a UAV of the scenario whose goal's exact table is
// up to date, for `spec` under `load`: the same policy, the same cost-to-go
// cache (cost_to_go_cache.hpp, bound_for: load-aware methods; at most
// table_memory_mb of layers per goal) and the same search, so the same path
// and cost bit for bit where plan() searches that way (cost.handover_cost =
// 0, no stale-table, region or coarse search). `spec` must be valid (on the
// grid, passable, rate > 0); `load` must cover its departure + horizon + 1
// steps. Not found: no path within the horizon. Keeps the bounds of the 8
// most recently used goals between calls, made exact before each search
// wherever it can reach, whichever way the load moved; tell it where the load
// changed. A new LoadState, a new step count or a new own rate starts afresh.
class SpecPlanner {
 public:
  SpecPlanner(const World& world, Method method, double table_memory_mb = 3072);
  ~SpecPlanner();
  // Traffic was added or released at steps < until.
  void load_changed(int until);
  SearchResult plan(LoadState& load, const UavSpec& spec);
  struct Bounds;  // spec_planner.cpp

 private:
  const World& world_;
  Method method_;
  double table_memory_mb_;
  std::unique_ptr<Bounds> bounds_;
  SearchArena arena_;
};

// The same, once, without keeping anything.
SearchResult plan_spec(const World& world, Method method, LoadState& load, const UavSpec& spec,
                       double table_memory_mb = 3072);

}  // namespace stwo
