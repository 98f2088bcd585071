#include "stwo/service/replay.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "stwo/model/metrics.hpp"

namespace stwo::service {

using nlohmann::json;

namespace {

bool close(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); }

struct Entry {
  std::string flight_id;
  UavPlan plan;
  double reported_cost = 0;
  int start = -1, goal = -1;  // booked flights: the scenario's nodes; -1: not checked
  bool cancelled = false;
};

// A cancelled flight's entry (the shape of a result's UAV entry).
UavPlan plan_of(const World& world, const json& u) {
  UavPlan p;
  p.rate_mbps = u.at("rate_mbps").get<double>();
  p.departure = u.at("departure").get<int>();
  p.arrival = u.at("arrival").get<int>();
  for (const auto& ij : u.at("path")) {
    const int i = ij.at(0).get<int>(), j = ij.at(1).get<int>();
    if (i < 0 || j < 0 || i >= world.width() || j >= world.height()) throw InputError("path: node off the grid");
    p.nodes.push_back(world.node(i, j));
  }
  p.serving = u.at("serving_bs").get<std::vector<int>>();
  p.length_m = u.at("length_m").get<double>();
  p.cost = u.at("cost").get<double>();
  return p;
}

// The path's cost under `load` by the method's rule; problems go to `out`.
double path_cost(const World& world, Method method, LoadState& load, const Entry& e, const std::string& who,
                 std::vector<std::string>& out, double& length) {
  const auto& s = world.scenario();
  const UavPlan& u = e.plan;
  auto problem = [&](const std::string& what) { out.push_back(who + ": " + what); };
  if (u.nodes.empty() || u.nodes.size() != u.serving.size() || !(u.rate_mbps > 0) || u.departure < 0 ||
      u.arrival != u.departure + static_cast<int>(u.nodes.size()) - 1 || u.arrival - u.departure > s.horizon()) {
    problem("departure, arrival, path and serving_bs do not agree (or it arrives after the horizon)");
    return 0.0;
  }
  for (int b : u.serving)
    if (b < 0 || b >= world.bs_count()) {
      problem("serving BS index " + std::to_string(b) + " out of range");
      return 0.0;
    }
  if (e.start >= 0 && u.nodes.front() != e.start) problem("path does not begin at the start node");
  if (e.goal >= 0 && u.nodes.back() != e.goal) problem("path does not end at the goal node");
  if (s.cost.count_own_traffic && uses_load_feedback(method)) load.set_own_rate(u.rate_mbps);
  double cost = 0.0;
  length = 0.0;
  for (std::size_t k = 0; k < u.nodes.size(); ++k) {
    const int t = u.departure + static_cast<int>(k), n = u.nodes[k];
    const std::string step = "step " + std::to_string(k) + " (t=" + std::to_string(t) + ")";
    if (!world.passable(n)) {
      problem(step + ": the node is not passable (building or coverage hole)");
      continue;
    }
    Serving srv = serve_for(method, world, load, n, t);
    if (s.cost.handover_cost > 0 && k > 0) {
      if (const auto c = choice_cost(method, world, load, n, t, u.serving[k])) srv = {u.serving[k], *c};
    }
    if (srv.bs != u.serving[k])
      problem(step + ": serving BS " + std::to_string(u.serving[k]) + " is not the method's choice " +
              std::to_string(srv.bs) + " under the load at its booking");
    if (k == 0) continue;
    const int m = world.move_between(u.nodes[k - 1], n);
    if (m < 0 || (m == kWait && !s.motion.allow_wait)) {
      problem(step + ": not a legal move");
      continue;
    }
    length += world.move_length(m);
    const double change = u.serving[k] != u.serving[k - 1] ? s.cost.handover_cost : 0.0;
    cost += s.cost.alpha * world.move_length(m) + (srv.cost + change);
  }
  return cost;
}

}  // namespace

Evaluation evaluate_events(const World& world, Method method, const std::vector<UavPlan>& uavs, const json& result) {
  Evaluation ev;
  ev.costs.assign(uavs.size(), 0.0);
  ev.lengths_m.assign(uavs.size(), 0.0);
  const auto& scenario = world.scenario();
  std::vector<Entry> entries;
  std::map<std::string, std::size_t> by_id;
  try {
    const json& listed = result.at("uavs");
    for (std::size_t k = 0; k < uavs.size(); ++k) {
      Entry e{listed.at(k).at("flight_id").get<std::string>(), uavs[k], uavs[k].cost};
      if (k < scenario.uavs.size()) {
        e.start = world.snap(scenario.uavs[k].start);
        e.goal = world.snap(scenario.uavs[k].goal);
      }
      entries.push_back(std::move(e));
    }
    if (result.contains("cancelled"))
      for (const auto& u : result.at("cancelled")) {
        Entry e{u.at("flight_id").get<std::string>(), plan_of(world, u), 0.0};
        e.reported_cost = e.plan.cost;
        e.cancelled = true;
        entries.push_back(std::move(e));
      }
  } catch (const std::exception& e) {
    ev.problems.push_back(std::string("uavs/cancelled: an entry is malformed (") + e.what() + ")");
    return ev;
  }
  int latest = 0;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (!by_id.emplace(entries[k].flight_id, k).second)
      ev.problems.push_back("flight \"" + entries[k].flight_id + "\" is listed twice");
    latest = std::max(latest, entries[k].plan.departure);
  }
  if (!ev.problems.empty()) return ev;
  LoadState load(world, std::min(latest, kMaxSteps) + scenario.horizon() + 1);
  enum State { kUnseen, kBooked, kCancelled };
  std::vector<State> state(entries.size(), kUnseen);
  std::vector<std::size_t> booking_order;  // entries still booked, in booking order
  const json& events = result.at("events");
  if (!events.is_array()) {
    ev.problems.push_back("events: expected an array");
    return ev;
  }
  for (std::size_t i = 0; i < events.size(); ++i) {
    const json& event = events[i];
    const std::string where = "events[" + std::to_string(i) + "]";
    const bool booking = event.is_object() && event.size() == 1 && event.contains("book") && event["book"].is_string();
    const bool cancel =
        event.is_object() && event.size() == 1 && event.contains("cancel") && event["cancel"].is_string();
    if (!booking && !cancel) {
      ev.problems.push_back(where + ": expected {\"book\": id} or {\"cancel\": id}");
      continue;
    }
    const std::string id = event.begin()->get<std::string>();
    const auto it = by_id.find(id);
    if (it == by_id.end()) {
      ev.problems.push_back(where + ": flight \"" + id + "\" is neither in uavs nor in cancelled");
      continue;
    }
    Entry& e = entries[it->second];
    const std::string who = where + " (flight \"" + id + "\")";
    if (booking) {
      if (state[it->second] != kUnseen) {
        ev.problems.push_back(who + ": booked twice");
        continue;
      }
      double length = 0;
      const std::size_t before = ev.problems.size();
      const double cost = path_cost(world, method, load, e, who, ev.problems, length);
      if (ev.problems.size() > before) continue;  // not added: its shape is wrong
      if (!close(cost, e.reported_cost))
        ev.problems.push_back(who + ": reported cost " + json(e.reported_cost).dump() + " but the path costs " +
                              json(cost).dump() + " under the load at its booking");
      if (!e.cancelled) {
        ev.costs[it->second] = cost;
        ev.lengths_m[it->second] = length;
      }
      load.add_traffic(e.plan.departure, e.plan.serving, e.plan.rate_mbps);
      state[it->second] = kBooked;
      booking_order.push_back(it->second);
    } else {
      if (state[it->second] != kBooked) {
        ev.problems.push_back(who + ": cancelled while not booked");
        continue;
      }
      load.add_traffic(e.plan.departure, e.plan.serving, -e.plan.rate_mbps);
      state[it->second] = kCancelled;
      booking_order.erase(std::find(booking_order.begin(), booking_order.end(), it->second));
    }
  }
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::string who = "flight \"" + entries[k].flight_id + "\"";
    if (!entries[k].cancelled && state[k] != kBooked)
      ev.problems.push_back(who + ": listed in uavs but not booked by the events");
    if (entries[k].cancelled && state[k] != kCancelled)
      ev.problems.push_back(who + ": listed in cancelled but not cancelled by the events");
  }
  for (std::size_t k = 0; k < booking_order.size() && k < uavs.size(); ++k)
    if (booking_order[k] != k) {
      ev.problems.push_back("uavs: not in booking order (uavs[" + std::to_string(k) + "] is flight \"" +
                            entries[k].flight_id + "\")");
      break;
    }
  if (ev.problems.empty()) ev.metrics = compute_metrics(world, uavs);
  return ev;
}

}  // namespace stwo::service
