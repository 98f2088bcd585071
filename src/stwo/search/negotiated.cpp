#include "stwo/search/negotiated.hpp"

#include <chrono>
#include <cmath>
#include <tuple>

#include "stwo/model/metrics.hpp"
#include "stwo/search/cost_to_go_cache.hpp"

namespace stwo {
namespace {

constexpr double kInitialPresent = 0.5;  // pres_1
constexpr double kPresentGrowth = 1.6;   // pres_{r+1} = 1.6 * pres_r
constexpr double kHistoryGain = 0.5;     // history added per round per unit of overuse

double capacity_mbps(const World& world, int link) { return world.scenario().links[link].capacity_gbps * 1000.0; }

// U_max^own(b, t): Eq. (5) with `rate_mbps` added on every link of P_b.
double own_u_max(const World& world, const LoadState& load, double rate_mbps, int bs, int t) {
  double u = 0.0;
  for (int l : world.backhaul(bs))
    u = std::max(u, offered_load_ratio(load.load_mbps(l, t) + rate_mbps, capacity_mbps(world, l)));
  return u;
}

class NegotiatedPolicy {
 public:
  NegotiatedPolicy(const World& w, const LoadState& others, double rate, double present,
                   const std::vector<std::vector<double>>& history)
      : world_(w), others_(others), rate_(rate), present_(present), history_(history) {}
  Serving serve(int node, int t) const { return negotiated_serve(world_, others_, rate_, present_, history_, node, t); }
  // With a handover cost (search.hpp): every eligible BS.
  template <class F>
  void for_each_choice(int node, int t, F&& f) const {
    const auto list = world_.eligible(node);
    for (std::size_t k = 0; k < list.size(); ++k)
      f(static_cast<int>(k), static_cast<int>(list[k]),
        negotiated_choice_cost(world_, others_, rate_, present_, history_, node, list[k], t));
  }

 private:
  const World& world_;
  const LoadState& others_;
  double rate_, present_;
  const std::vector<std::vector<double>>& history_;
};
static_assert(SearchPolicy<NegotiatedPolicy> && !BoundedPolicy<NegotiatedPolicy>);  // plain bound only

struct Candidate {
  std::vector<UavPlan> uavs;
  Metrics metrics;
  double total_cost = 0;
};

// Reported costs (own-traffic STWO cost under the plan's final load) and metrics.
Candidate assess(const World& world, std::vector<UavPlan> uavs) {
  LoadState all(world, time_steps_needed(world));
  for (const auto& u : uavs) all.add_traffic(u.departure, u.serving, u.rate_mbps);
  Candidate c;
  const double alpha = world.scenario().cost.alpha;
  const double handover = world.scenario().cost.handover_cost;
  for (auto& u : uavs) {
    u.cost = 0;
    for (std::size_t s = 1; s < u.nodes.size(); ++s)
      u.cost += alpha * world.move_length(world.move_between(u.nodes[s - 1], u.nodes[s])) +
                (own_traffic_cost(world, all, u.nodes[s], u.serving[s], u.departure + static_cast<int>(s)) +
                 (u.serving[s] != u.serving[s - 1] ? handover : 0.0));
    c.total_cost += u.cost;
  }
  c.metrics = compute_metrics(world, uavs);
  c.uavs = std::move(uavs);
  return c;
}

// Whether some step of u is served by a BS whose backhaul path has a link
// above the congestion threshold (U > 1, where over() and the history charge).
bool uses_overused_link(const World& world, const LoadState& load, const UavPlan& u) {
  for (std::size_t s = 0; s < u.serving.size(); ++s)
    for (int l : world.backhaul(u.serving[s]))
      if (load.utilization(l, u.departure + static_cast<int>(s)) > 1.0) return true;
  return false;
}

// The UAVs a round re-plans, in planning order, under the load at its start.
std::vector<int> replan_set(const World& world, const LoadState& load, const std::vector<UavPlan>& current,
                            const std::vector<int>& order, PlanOptions::NcReplan which) {
  std::vector<int> chosen;
  for (int k : order)
    if (which == PlanOptions::NcReplan::All || uses_overused_link(world, load, current[k])) chosen.push_back(k);
  return chosen;
}

auto rank(const Candidate& c) { return std::make_tuple(c.metrics.peak_load, c.metrics.congestion_ratio, c.total_cost); }

}  // namespace

double negotiated_choice_cost(const World& world, const LoadState& others, double rate_mbps, double present_factor,
                              const std::vector<std::vector<double>>& history, int node, int b, int t) {
  const auto& cost = world.scenario().cost;
  const double u = own_u_max(world, others, rate_mbps, b, t);
  double hist = 0.0;
  if (!history.empty())
    for (int l : world.backhaul(b)) hist = std::max(hist, history[l][t]);
  return cost.beta * world.csig(node, b) +
         cost.gamma * (optical_cost(u, cost.theta, cost.k) + present_factor * std::max(0.0, u - 1.0) + hist);
}

Serving negotiated_serve(const World& world, const LoadState& others, double rate_mbps, double present_factor,
                         const std::vector<std::vector<double>>& history, int node, int t) {
  int best = -1;
  double best_c = 0.0;
  for (int b : world.eligible(node)) {
    const double c = negotiated_choice_cost(world, others, rate_mbps, present_factor, history, node, b, t);
    if (best < 0 || c < best_c) best = b, best_c = c;
  }
  return {best, best_c};
}

double own_traffic_cost(const World& world, const LoadState& all, int node, int bs, int t) {
  const auto& cost = world.scenario().cost;
  // `all` already carries the UAV's own traffic on P_bs.
  double u = 0.0;
  for (int l : world.backhaul(bs)) u = std::max(u, all.utilization(l, t));
  return cost.beta * world.csig(node, bs) + cost.gamma * optical_cost(u, cost.theta, cost.k);
}

PlanResult plan_negotiated(const World& world, const PlanOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario& s = world.scenario();
  PlanResult out = plan(world, Method::Stwo, options);  // round 0
  out.method = Method::Nc;
  const auto nodes = validate_uavs(world);
  const int steps = time_steps_needed(world);
  LoadState load(world, steps);
  for (const auto& u : out.uavs) load.add_traffic(u.departure, u.serving, u.rate_mbps);

  Candidate best = assess(world, out.uavs);
  out.rounds.push_back({0, best.metrics.peak_load, best.metrics.congestion_ratio, best.total_cost,
                        best.metrics.avg_length_m, best.metrics.makespan, 0, 0});
  std::vector<UavPlan> current = out.uavs;
  std::vector<std::vector<double>> history(world.link_count(), std::vector<double>(steps, 0.0));
  auto add_history = [&] {
    for (int l = 0; l < world.link_count(); ++l)
      for (int t = 0; t < steps; ++t) history[l][t] += kHistoryGain * std::max(0.0, load.utilization(l, t) - 1.0);
  };
  add_history();

  // The heuristic's parts: STWO's static bound and, per goal, a cost-to-go
  // table kept exact for the load of the other UAVs (see negotiated.hpp) plus
  // the smallest rate of any UAV on every link of each BS's path (LoadState's
  // own rate, just below it, so that rounding cannot lift it above a UAV's
  // own-traffic U): every re-planned UAV counts at least that much own traffic
  // wherever it flies, so the table stays a lower bound of the negotiated cost
  // and is far tighter than one without own traffic (every airborne step then
  // costs its marginal load).
  double min_rate = std::numeric_limits<double>::infinity();
  for (const auto& u : s.uavs) min_rate = std::min(min_rate, u.rate_mbps);
  LoadState table_load(world, steps);
  table_load.set_own_rate(min_rate * (1 - 1e-9));  // on every link of a BS's path, as own traffic
  for (const auto& u : out.uavs) table_load.add_traffic(u.departure, u.serving, u.rate_mbps);
  const StwoPolicy stwo(world, table_load);
  // The same cache as plan()'s (cost_to_go_cache.hpp), with its budget, layer
  // cap and threads; exact double layers whatever --suboptimality says (the
  // re-plans are exact searches).
  PlanOptions table_options = options;
  table_options.suboptimality = 0;
  CostToGoCache<StwoPolicy> tables(world, stwo, table_load, nodes, true, table_options);
  SearchArena arena;

  for (int round = 1; round <= options.nc_rounds; ++round) {
    const std::vector<int> chosen = replan_set(world, load, current, out.planning_order, options.nc_replan);
    if (chosen.empty()) break;  // nothing above the threshold: nothing left to negotiate
    if (options.on_nc_round) options.on_nc_round(round, static_cast<int>(chosen.size()));
    const double present = kInitialPresent * std::pow(kPresentGrowth, round - 1);
    int changed = 0;
    for (int k : chosen) {
      const UavPlan old = current[k];
      load.add_traffic(old.departure, old.serving, -old.rate_mbps);  // rip up
      table_load.add_traffic(old.departure, old.serving, -old.rate_mbps);
      tables.after_change(old.arrival);
      const int goal = nodes[k].goal;
      const NegotiatedPolicy policy(world, load, old.rate_mbps, present, history);
      const SearchQuery query{nodes[k].start, goal, old.departure, s.horizon(), s.motion.allow_wait};
      SearchResult r =
          plan_search(world, policy, tables.bound_for(goal, nodes[k].start, old.departure, out), query, arena);
      if (!r.found) throw InputError("nc: a re-plan found no path (internal error)");
      UavPlan p = uav_plan(world, s.uavs[k], std::move(r));
      p.bound = old.bound;  // as kept from round 0 (NC reports re-evaluated costs)
      out.expansions += p.expansions;
      if (options.on_replan) options.on_replan(k, load, present, history, p);
      changed += p.nodes != old.nodes || p.serving != old.serving;
      load.add_traffic(p.departure, p.serving, p.rate_mbps);
      table_load.add_traffic(p.departure, p.serving, p.rate_mbps);
      tables.after_change(p.arrival);
      current[k] = std::move(p);
    }
    Candidate c = assess(world, current);
    out.rounds.push_back({round, c.metrics.peak_load, c.metrics.congestion_ratio, c.total_cost, c.metrics.avg_length_m,
                          c.metrics.makespan, static_cast<int>(chosen.size()), changed});
    if (rank(c) < rank(best)) best = std::move(c);
    if (changed == 0) break;
    add_history();
  }
  out.uavs = std::move(best.uavs);
  out.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace stwo
