// SpecPlanner and plan_spec (spec_planner.hpp): plan()'s search for one UAV
// that is not in the world's scenario (stwo serve).
#include "stwo/search/spec_planner.hpp"

#include <algorithm>
#include <cmath>

#include "stwo/model/parallel.hpp"

namespace stwo {

struct SpecPlanner::Goal {
  StaticCostToGo to_go;
  std::unique_ptr<CostToGoTable> table;
  int changed_until = 0;  // load changed below this step since the table's last update
  int time_steps = 0;     // of the load the table was built for
  double own_rate = 0;
};

SpecPlanner::SpecPlanner(const World& world, Method method, double table_memory_mb)
    : world_(world), method_(method), table_memory_mb_(table_memory_mb) {}
SpecPlanner::~SpecPlanner() = default;

void SpecPlanner::load_changed(int until) {
  for (auto& [goal, g] : goals_) g->changed_until = std::max(g->changed_until, until);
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
    if constexpr (LoadAwarePolicy<Policy>) {
      // plan()'s table for one goal, its layers capped by the memory budget;
      // rebuilt where the load arrays or the own rate changed under it.
      if (!g.table || g.time_steps != load.time_steps() || g.own_rate != load.own_rate()) {
        const double per_layer = CostToGoTable::bytes_for(world_, 1, false);
        const int layer_cap =
            static_cast<int>(std::clamp(std::floor(table_memory_mb_ * 1024.0 * 1024.0 / per_layer), 1.0, 1e9));
        g.table = std::make_unique<CostToGoTable>(
            world_, goal, std::make_shared<const SlotTerms>(world_, policy.term_scale()), policy.gamma(), load,
            resolve_threads(0), CostToGoTable::kParallelMinCells, layer_cap, false);
        g.time_steps = load.time_steps();
        g.own_rate = load.own_rate();
      } else {
        // As plan(): every cell this search can reach is made exact, whichever
        // way the load moved; the others wait for a search that reaches them
        // (CostToGoTable::update).
        g.table->update(load, g.changed_until, spec.departure, start);
      }
      g.changed_until = 0;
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
