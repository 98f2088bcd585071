// SpecPlanner and plan_spec (spec_planner.hpp): plan()'s search for one UAV
// that is not in the world's scenario (stwo serve), its bounds kept by the
// cost-to-go cache plan() and STWO-NC use (cost_to_go_cache.hpp).
#include "stwo/search/spec_planner.hpp"

#include <algorithm>

#include "stwo/search/cost_to_go_cache.hpp"

namespace stwo {

// One method's policy and its cache, both bound to one LoadState. Load
// changes are only noted until the next search: by then the caller may have
// replaced the LoadState (a longer one), and the cache must not read the old.
struct SpecPlanner::Bounds {
  virtual ~Bounds() = default;
  virtual SearchResult plan(int start, int goal, int departure, SearchArena& arena) = 0;
  const LoadState* load = nullptr;  // the load it was built on, with
  int time_steps = 0;               // its step count
  double own_rate = 0;              // and own rate
  int changed_until = 0;            // the load changed at steps below this since the last search
};

namespace {

template <class Policy>
class CachedBounds final : public SpecPlanner::Bounds {
 public:
  CachedBounds(const World& world, const Policy& policy, LoadState& on, const PlanOptions& options)
      : world_(world),
        policy_(policy),
        options_(options),
        cache_(world, policy_, on, static_cast<int>(cost_to_go_detail::kMaxTables), true, options_) {}
  SearchResult plan(int start, int goal, int departure, SearchArena& arena) override {
    if (changed_until > 0) cache_.after_change(changed_until - 1);  // marks the steps below arrival + 1
    changed_until = 0;
    const auto& s = world_.scenario();
    PlanResult counts;  // the cache's counters; a booking reports none
    return plan_search(world_, policy_, cache_.bound_for(goal, start, departure, counts),
                       SearchQuery{start, goal, departure, s.horizon(), s.motion.allow_wait, 1.0}, arena);
  }

 private:
  const World& world_;
  const Policy policy_;
  const PlanOptions options_;
  CostToGoCache<Policy> cache_;
};

}  // namespace

SpecPlanner::SpecPlanner(const World& world, Method method, double table_memory_mb)
    : world_(world), method_(method), table_memory_mb_(table_memory_mb) {}
SpecPlanner::~SpecPlanner() = default;

void SpecPlanner::load_changed(int until) {
  if (bounds_) bounds_->changed_until = std::max(bounds_->changed_until, until);
}

SearchResult SpecPlanner::plan(LoadState& load, const UavSpec& spec) {
  const int start = world_.snap(spec.start), goal = world_.snap(spec.goal);
  if (start < 0 || goal < 0 || !world_.passable(start) || !world_.passable(goal))
    throw InputError("plan_spec: start or goal is off the grid or not passable");
  // Rebuilt where the load arrays or the own rate changed under it: a lower
  // own rate lowers costs, which kept tables do not follow.
  if (!bounds_ || bounds_->load != &load || bounds_->time_steps != load.time_steps() ||
      bounds_->own_rate != load.own_rate()) {
    PlanOptions options;
    options.table_memory_mb = table_memory_mb_ * static_cast<double>(cost_to_go_detail::kMaxTables);
    bounds_ = with_policy(method_, world_, load, [&](const auto& policy) -> std::unique_ptr<Bounds> {
      return std::make_unique<CachedBounds<std::decay_t<decltype(policy)>>>(world_, policy, load, options);
    });
    bounds_->load = &load;
    bounds_->time_steps = load.time_steps();
    bounds_->own_rate = load.own_rate();
  }
  return bounds_->plan(start, goal, spec.departure, arena_);
}

SearchResult plan_spec(const World& world, Method method, LoadState& load, const UavSpec& spec,
                       double table_memory_mb) {
  return SpecPlanner(world, method, table_memory_mb).plan(load, spec);
}

}  // namespace stwo
