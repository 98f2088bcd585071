#include "stwo/search/planners.hpp"

#include <cassert>

#include "stwo/search/cost_to_go_cache.hpp"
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

void require_reachable(const StaticCostToGo& to_goal, const UavNodes& nodes, int horizon, const UavSpec& spec,
                       std::size_t k) {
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
HeuristicParts parts_for(const World& world, const Policy& policy, int steps, int goal, bool with_table) {
  HeuristicParts parts;
  parts.to_go = static_cost_to_go(world, goal, static_lower_bounds(world, policy), world.scenario().cost.alpha);
  parts.time_prefix = time_prefix(policy, steps);
  if constexpr (LoadAwarePolicy<Policy>)
    if (with_table)
      parts.table.emplace(world, goal, std::make_shared<const SlotTerms>(world, policy.term_scale()), policy.gamma(),
                          policy.load());
  return parts;
}

// Auto takes the coarse option for every UAV of a plan whose goal table
// would span at least this many cell-layers (padded cells x time steps);
// where the threshold comes from: docs/PERFORMANCE.md, "Tuning constants".
constexpr double kCoarseMinTableWork = 2e7;

// Alg. 1: every UAV in planning order, each searched against the load of
// those before it (sequential) or alone, with the cheapest exact bound the
// cost-to-go cache has for it.
template <class Policy>
void plan_all(const World& world, const Policy& policy, LoadState& load, bool sequential, PlanResult& out,
              const PlanOptions& options) {
  const auto& scenario = world.scenario();
  const auto nodes = validate_uavs(world);
  CostToGoCache<Policy> cache(world, policy, load, nodes, sequential, options);
  const int total = static_cast<int>(scenario.uavs.size());
  out.planning_order = planning_order(world, options.order);
  out.uavs.assign(total, UavPlan{});
  for (int planned = 0; planned < total; ++planned) {
    const int k = out.planning_order[planned];
    const auto& spec = scenario.uavs[k];
    require_reachable(cache.static_bound(nodes[k].goal), nodes[k], scenario.horizon(), spec, k);
    SearchResult r = cache.search(nodes[k], spec, out);
    if (!r.found)
      throw InputError(where(spec, k) +
                       ": no path reaches the goal within motion.horizon = " + std::to_string(scenario.horizon()));
    UavPlan p = uav_plan(world, spec, std::move(r));
    out.expansions += p.expansions;
    if (sequential) {
      // Load only grows: what keeps every cached table a consistent lower bound.
      assert(p.rate_mbps > 0);
      load.add_traffic(p.departure, p.serving, p.rate_mbps);  // Alg. 1, line 15
      cache.after_booking(p);
    }
    out.uavs[k] = std::move(p);
    if (options.on_progress) options.on_progress(planned + 1, total);
  }
}

}  // namespace

UavPlan uav_plan(const World& world, const UavSpec& spec, SearchResult r) {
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
  return p;
}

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
  with_policy(method, world, load,
              [&](const auto& policy) { plan_all(world, policy, load, uses_load_feedback(method), out, options); });
  out.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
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

HeuristicParts heuristic_parts(Method method, const World& world, const LoadState& load, int goal, bool with_table) {
  const int steps = load.time_steps();
  return with_policy(method, world, load,
                     [&](const auto& policy) { return parts_for(world, policy, steps, goal, with_table); });
}

namespace {
template <class Policy>
SearchResult plan_one_with(const World& world, const Policy& policy, const LoadState& load, int index, bool use_table,
                           double suboptimality) {
  const auto nodes = validate_uavs(world);
  const auto& spec = world.scenario().uavs.at(index);
  const HeuristicParts parts = parts_for(world, policy, load.time_steps(), nodes[index].goal, use_table);
  SearchArena arena;
  return plan_search(world, policy, parts.view(),
                     SearchQuery{nodes[index].start, nodes[index].goal, spec.departure, world.scenario().horizon(),
                                 world.scenario().motion.allow_wait, 1.0 + suboptimality},
                     arena);
}
}  // namespace

SearchResult plan_one(const World& world, Method method, const LoadState& load, int index, bool use_table,
                      double suboptimality) {
  return with_policy(method, world, load, [&](const auto& policy) {
    return plan_one_with(world, policy, load, index, use_table, suboptimality);
  });
}

Serving serve_for(Method method, const World& world, const LoadState& load, int node, int t) {
  return with_policy(method, world, load, [&](const auto& policy) { return policy.serve(node, t); });
}

std::optional<double> choice_cost(Method method, const World& world, const LoadState& load, int node, int t, int bs) {
  std::optional<double> cost;
  with_policy(method, world, load, [&](const auto& policy) {
    policy.for_each_choice(node, t, [&](int, int b, double c) {
      if (b == bs) cost = c;
    });
  });
  return cost;
}

}  // namespace stwo
