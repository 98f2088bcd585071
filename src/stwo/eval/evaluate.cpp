#include "stwo/eval/evaluate.hpp"

#include "stwo/search/negotiated.hpp"

#include <algorithm>
#include <cstdlib>

namespace stwo {

namespace {
// "\"BS2\"" or, for an unnamed BS, "base_stations[1]".
std::string bs_label(const World& world, int b) {
  const auto& name = world.scenario().base_stations[b].name;
  return name.empty() ? "base_stations[" + std::to_string(b) + "]" : "\"" + name + "\"";
}
// Appends instead of `"(" + std::to_string(...)`: GCC 12 warns -Wrestrict
// falsely on a literal + temporary string.
std::string node_label(const World& world, int n) {
  std::string s = "(";
  s += std::to_string(world.node_i(n));
  s += ", ";
  s += std::to_string(world.node_j(n));
  s += ")";
  return s;
}
}  // namespace

Evaluation evaluate_plans(const World& world, Method method, const std::vector<UavPlan>& uavs,
                          const std::vector<int>& planning_order) {
  const auto& scenario = world.scenario();
  Evaluation ev;
  LoadState load(world, time_steps_needed(world));
  const double alpha = scenario.cost.alpha;
  std::vector<UavNodes> nodes;
  try {
    nodes = validate_uavs(world);
  } catch (const InputError& e) {
    ev.problems.push_back(e.what());
    return ev;
  }
  if (uavs.size() != scenario.uavs.size()) {
    ev.problems.push_back("the plan has " + std::to_string(uavs.size()) + " UAVs, the scenario " +
                          std::to_string(scenario.uavs.size()));
    return ev;
  }
  bool all_shaped = true;
  std::vector<char> listed(uavs.size(), 0);
  for (int k : planning_order)
    if (k >= 0 && k < static_cast<int>(uavs.size())) listed[k] = 1;
  if (!planning_order.empty() && (planning_order.size() != uavs.size() ||
                                  std::count(listed.begin(), listed.end(), 1) != static_cast<long>(uavs.size()))) {
    ev.problems.push_back("planning_order does not list every UAV");
    return ev;
  }
  // STWO-NC's serving BSs come from a negotiation whose state a result does not
  // hold: its BSs must be eligible, and its costs are the own-traffic STWO cost
  // under the plan's final load (negotiated.hpp).
  const bool negotiated = method == Method::Nc;
  LoadState final_load(world, time_steps_needed(world));
  if (negotiated)
    for (const auto& u : uavs) {
      bool in_range = u.departure >= 0;
      for (int b : u.serving) in_range = in_range && b >= 0 && b < world.bs_count();
      if (in_range) final_load.add_traffic(u.departure, u.serving, u.rate_mbps);
    }
  // Beyond the paper (docs/BEYOND.md): with a handover cost the serving BS is a
  // choice (any the method's search may pick, the rule's at the start), and
  // each change of BS costs H; with own traffic each UAV's U includes its rate.
  const double handover = scenario.cost.handover_cost;
  const bool own_traffic = scenario.cost.count_own_traffic && uses_load_feedback(method) && !negotiated;
  ev.costs.assign(uavs.size(), 0.0);
  ev.lengths_m.assign(uavs.size(), 0.0);
  for (std::size_t pos = 0; pos < uavs.size(); ++pos) {
    const std::size_t k = planning_order.empty() ? pos : static_cast<std::size_t>(planning_order[pos]);
    const UavPlan& u = uavs[k];
    const auto& spec = scenario.uavs[k];
    const std::string who = "uavs[" + std::to_string(k) + "] (id " + std::to_string(u.id) + ")";
    auto problem = [&](const std::string& what) { ev.problems.push_back(who + ": " + what); };
    double cost = 0.0, length = 0.0;
    bool shaped = !u.nodes.empty() && u.nodes.size() == u.serving.size() && u.id == spec.id &&
                  u.departure == spec.departure && u.rate_mbps == spec.rate_mbps &&
                  u.arrival == u.departure + static_cast<int>(u.nodes.size()) - 1;
    if (!shaped) problem("id, rate, departure, arrival, path and serving_bs do not agree with the scenario");
    if (shaped && u.arrival - u.departure > scenario.horizon()) {
      problem("arrives after the horizon");
      shaped = false;
    }
    for (std::size_t s = 0; shaped && s < u.nodes.size(); ++s)
      if (u.nodes[s] < 0 || u.nodes[s] >= world.node_count() || u.serving[s] < 0 || u.serving[s] >= world.bs_count()) {
        problem("step " + std::to_string(s) + ": node or serving BS index out of range (serving_bs " +
                std::to_string(u.serving[s]) + ", " + std::to_string(world.bs_count()) + " BSs)");
        shaped = false;
      }
    all_shaped = all_shaped && shaped;
    if (own_traffic) load.set_own_rate(u.rate_mbps);
    if (shaped) {
      if (u.nodes.front() != nodes[k].start) problem("path does not begin at the start node");
      if (u.nodes.back() != nodes[k].goal) problem("path does not end at the goal node");
      for (std::size_t s = 0; s < u.nodes.size(); ++s) {
        const int t = u.departure + static_cast<int>(s);
        if (s + 1 < u.nodes.size() && u.nodes[s] == nodes[k].goal)
          problem("path passes the goal before its arrival (step " + std::to_string(s) + ")");
        const std::string step = "step " + std::to_string(s) + " (t=" + std::to_string(t) + ")";
        if (!world.passable(u.nodes[s])) {  // no BS serves there: say why, not "choice -1"
          problem(step + ": node " + node_label(world, u.nodes[s]) +
                  (world.no_fly(u.nodes[s]) ? " is inside a building taller than the flight altitude"
                                            : " is in a coverage hole (no BS reaches radio.rsrp_min_dbm)"));
          continue;
        }
        Serving srv;
        if (negotiated) {
          const auto elig = world.eligible(u.nodes[s]);
          if (std::find(elig.begin(), elig.end(), u.serving[s]) == elig.end())
            problem(step + ": serving BS " + bs_label(world, u.serving[s]) + " is not eligible there");
          srv = {u.serving[s], own_traffic_cost(world, final_load, u.nodes[s], u.serving[s], t)};
        } else {
          srv = serve_for(method, world, load, u.nodes[s], t);
          if (handover > 0 && s > 0) {
            // A choice, not the rule: it must be one the search may make.
            if (const auto c = choice_cost(method, world, load, u.nodes[s], t, u.serving[s]))
              srv = {u.serving[s], *c};
            else
              problem(step + ": serving BS " + bs_label(world, u.serving[s]) +
                      " is not one the method may serve from there");
          }
        }
        if (srv.bs != u.serving[s])
          problem(step + ": serving BS " + bs_label(world, u.serving[s]) + " is not the method's choice " +
                  bs_label(world, srv.bs));
        if (s == 0) continue;
        const int m = world.move_between(u.nodes[s - 1], u.nodes[s]);
        if (m < 0 || (m == kWait && !scenario.motion.allow_wait)) {
          problem("step " + std::to_string(s) + " is not a legal move");
          continue;
        }
        length += world.move_length(m);
        const double change = u.serving[s] != u.serving[s - 1] ? handover : 0.0;
        cost += alpha * world.move_length(m) + (srv.cost + change);
      }
    }
    ev.costs[k] = cost;
    ev.lengths_m[k] = length;
    if (shaped && uses_load_feedback(method)) load.add_traffic(u.departure, u.serving, u.rate_mbps);
  }
  // Metrics only of a plan whose every path is well formed (indices in range).
  if (all_shaped) ev.metrics = compute_metrics(world, uavs);
  return ev;
}

}  // namespace stwo
