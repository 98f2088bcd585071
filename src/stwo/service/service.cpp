#include "stwo/service/service.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "stwo/model/metrics.hpp"
#include "stwo/io/result_io.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/model/generator.hpp"
#include "stwo/report/report.hpp"
#include "stwo/service/request.hpp"

namespace stwo::service {

using nlohmann::json;

namespace {
// The table memory a booking's search may take (planners.hpp plan_spec).
constexpr double kTableMemoryMb = 512;

Reply error(int status, const std::string& what) { return {status, json{{"error", what}}}; }
}  // namespace

json world_json(const Scenario& s) {
  json j = scenario_to_json(s);
  j.erase("uavs");
  j.erase("uav_generator");
  return j;
}

Service::Service(const ServiceConfig& config) : store_(std::make_unique<Store>(config.db_path)) {
  const std::string db = "--db " + config.db_path;
  Scenario scenario;
  if (const auto meta = store_->meta()) {
    try {
      scenario = scenario_from_json(json::parse(meta->scenario_json));
    } catch (const std::exception& e) {
      throw InputError(db + ": its stored scenario does not parse (" + e.what() + ")");
    }
    const auto stored = parse_method(meta->method);
    if (!stored) throw InputError(db + ": unknown stored method \"" + meta->method + "\"");
    method_ = *stored;
    if (config.method && *config.method != method_)
      throw InputError("--method " + method_name(*config.method) + ": " + db + " serves --method " +
                       method_name(method_) + " (use another --db for another method)");
    if (config.scenario) {
      const json given = world_json(*config.scenario), have = world_json(scenario);
      if (given != have) {
        std::string field;
        for (const auto& [key, value] : have.items())
          if (!given.contains(key) || given.at(key) != value) field = field.empty() ? key : field;
        for (const auto& [key, value] : given.items())
          if (!have.contains(key)) field = field.empty() ? key : field;
        throw InputError(config.scenario_label + ": its world differs from the one " + db + " serves (field \"" +
                         field + "\"; only uavs and uav_generator may differ; use another --db)");
      }
    }
  } else {
    if (config.scenario) {
      scenario = *config.scenario;
    } else {
      scenario = default_scenario();
      resolve_uavs(scenario);
    }
    method_ = config.method.value_or(Method::Stwo);
    if (!method_info(method_).bookable)
      throw InputError("--method " + method_name(method_) + ": the service books " +
                       method_names(", ", [](const MethodInfo& i) { return i.bookable; }));
    store_->init({scenario_to_json(scenario).dump(), method_name(method_)});
  }
  world_ = std::make_unique<World>(scenario);
  replay_store();
}

void Service::replay_store() {
  flights_.clear();
  by_id_.clear();
  events_.clear();
  load_.reset();
  latest_departure_ = 0;
  planner_ = std::make_unique<SpecPlanner>(*world_, method_, kTableMemoryMb);
  const std::string db = "--db " + store_->path();
  for (const auto& e : store_->events()) {
    if (e.booking) {
      json reply;
      try {
        reply = json::parse(e.flight_json);
      } catch (const std::exception& ex) {
        throw InputError(db + ": event " + std::to_string(e.seq) + " does not parse (" + ex.what() + ")");
      }
      UavPlan p;
      p.rate_mbps = reply.at("rate_mbps").get<double>();
      p.departure = reply.at("departure").get<int>();
      p.arrival = reply.at("arrival").get<int>();
      for (const auto& ij : reply.at("path")) p.nodes.push_back(world_->node(ij.at(0).get<int>(), ij.at(1).get<int>()));
      p.serving = reply.at("serving_bs").get<std::vector<int>>();
      p.length_m = reply.at("length_m").get<double>();
      p.cost = reply.at("cost").get<double>();
      p.expansions = reply.value("expansions", std::int64_t{0});
      add_flight(e.flight_id, std::move(p), std::move(reply));
    } else {
      release(e.flight_id);
    }
  }
}

void Service::ensure_steps(int departure) {
  const int latest = std::max(latest_departure_, departure);
  const int need = latest + world_->scenario().horizon() + 1;
  if (load_ && load_->time_steps() >= need) return;
  latest_departure_ = latest;
  // The same additions and releases in the same order: the same doubles.
  load_ = std::make_unique<LoadState>(*world_, need);
  for (const auto& [booking, id] : events_) {
    const UavPlan& p = flights_[by_id_.at(id)].plan;
    load_->add_traffic(p.departure, p.serving, booking ? p.rate_mbps : -p.rate_mbps);
  }
}

void Service::add_flight(const std::string& id, UavPlan plan, json reply) {
  ensure_steps(plan.departure);
  load_->add_traffic(plan.departure, plan.serving, plan.rate_mbps);
  planner_->load_changed(plan.arrival + 1);
  by_id_[id] = flights_.size();
  flights_.push_back({id, std::move(plan), std::move(reply), false});
  events_.emplace_back(true, id);
}

void Service::release(const std::string& id) {
  Flight& f = flights_.at(by_id_.at(id));
  load_->add_traffic(f.plan.departure, f.plan.serving, -f.plan.rate_mbps);  // as negotiated.cpp rips up
  planner_->load_changed(f.plan.arrival + 1);
  f.cancelled = true;
  events_.emplace_back(false, id);
}

json Service::flight_json(const std::string& id, const UavPlan& p) const {
  json path = json::array(), rsrp = json::array();
  for (std::size_t s = 0; s < p.nodes.size(); ++s) {
    path.push_back({world_->node_i(p.nodes[s]), world_->node_j(p.nodes[s])});
    rsrp.push_back(world_->rsrp(p.nodes[s], p.serving[s]));
  }
  return {{"id", id},
          {"rate_mbps", p.rate_mbps},
          {"departure", p.departure},
          {"arrival", p.arrival},
          {"path", std::move(path)},
          {"serving_bs", p.serving},
          {"rsrp_dbm", std::move(rsrp)},
          {"length_m", p.length_m},
          {"cost", p.cost},
          {"expansions", p.expansions}};
}

std::string Service::fresh_id() {
  // Formatted, not "f" + std::to_string(): GCC 12 warns -Wrestrict falsely on that.
  char id[32];
  do std::snprintf(id, sizeof id, "f%lld", next_id_++);
  while (by_id_.count(id));
  return id;
}

std::size_t Service::booked_count() const {
  return static_cast<std::size_t>(
      std::count_if(flights_.begin(), flights_.end(), [](const Flight& f) { return !f.cancelled; }));
}

Reply Service::health() {
  std::lock_guard lock(mutex_);
  return {
      200,
      {{"schema", kServiceSchema}, {"status", "ok"}, {"flights", booked_count()}, {"method", method_name(method_)}}};
}

Reply Service::book(const std::string& body_text, const std::string& key) {
  Request q{&body_text, &key, {}};
  {
    std::lock_guard lock(queue_mutex_);
    queue_.push_back(&q);
  }
  std::lock_guard lock(mutex_);
  if (!q.done) run_batch();  // this thread plans and commits the queue, q included
  return q.reply;
}

void Service::run_batch() {
  std::vector<Request*> batch;
  {
    std::lock_guard lock(queue_mutex_);
    batch.swap(queue_);
  }
  // Planned one at a time, each against the load of those before it; every
  // 201 of the batch is sent only after the one commit of all of them.
  std::vector<Store::Booking> staged;
  for (Request* q : batch) q->reply = book_one(*q, staged);
  if (!staged.empty()) {
    try {
      store_->book(staged);
    } catch (const std::exception& e) {
      replay_store();  // memory back to what the DB holds
      for (Request* q : batch)
        if (q->staged) q->reply = error(500, std::string("not booked: ") + e.what());
    }
  }
  for (Request* q : batch) q->done = true;
}

Reply Service::book_one(Request& q, std::vector<Store::Booking>& staged) {
  const std::string& key = *q.key;
  if (!key.empty() && !valid_idempotency_key(key))
    return error(400, "Idempotency-Key: expected 1-128 printable ASCII characters");
  json body;
  try {
    body = json::parse(*q.body);
  } catch (const json::exception& e) {  // parse_error, out_of_range (1e400)
    return error(400, std::string("(body): malformed JSON (") + e.what() + ")");
  }
  const std::string canonical = body.dump();
  if (!key.empty()) {
    // A key of this batch (not committed yet), else of the DB.
    const auto in_batch =
        std::find_if(staged.begin(), staged.end(), [&](const Store::Booking& b) { return b.key == key; });
    const auto seen = in_batch != staged.end() ? std::optional(in_batch->reply) : store_->idempotent(key);
    if (seen) {
      if (seen->body != canonical) return error(409, "Idempotency-Key: already used with another body");
      q.staged = in_batch != staged.end();
      return {seen->status, json::parse(seen->reply)};
    }
  }
  FlightRequest req;
  try {
    req = parse_flight_request(body, *world_);
  } catch (const InputError& e) {
    return error(400, e.what());
  }
  if (req.id && by_id_.count(*req.id)) return error(409, "id: \"" + *req.id + "\" is in use (booked or cancelled)");
  const std::string id = req.id ? *req.id : fresh_id();
  ensure_steps(req.spec.departure);
  if (world_->scenario().cost.count_own_traffic && uses_load_feedback(method_) &&
      load_->own_rate() != req.spec.rate_mbps)
    load_->set_own_rate(req.spec.rate_mbps);
  SearchResult r = planner_->plan(*load_, req.spec);
  if (!r.found)
    return error(422, "goal: no path joins start and goal within motion.horizon = " +
                          std::to_string(world_->scenario().horizon()) + " steps");
  UavPlan p = uav_plan(*world_, req.spec, std::move(r));
  json reply = flight_json(id, p);
  const std::string text = reply.dump();
  staged.push_back({id, text, key, {canonical, 201, text}});  // committed before the reply
  q.staged = true;
  add_flight(id, std::move(p), reply);
  return {201, std::move(reply)};
}

Reply Service::list() {
  std::lock_guard lock(mutex_);
  json out = json::array();
  for (const auto& f : flights_)
    if (!f.cancelled) out.push_back({{"id", f.id}, {"departure", f.plan.departure}, {"arrival", f.plan.arrival}});
  return {200, {{"flights", std::move(out)}}};
}

Reply Service::get(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto it = by_id_.find(id);
  if (it == by_id_.end() || flights_[it->second].cancelled) return error(404, "flight \"" + id + "\": not booked");
  return {200, flights_[it->second].reply};
}

Reply Service::cancel(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto it = by_id_.find(id);
  if (it == by_id_.end() || flights_[it->second].cancelled) return error(404, "flight \"" + id + "\": not booked");
  store_->cancel(id);  // committed before the reply
  release(id);
  json reply = flights_[it->second].reply;
  reply["cancelled"] = true;
  return {200, std::move(reply)};
}

std::vector<UavPlan> Service::plans(bool cancelled) const {
  std::vector<UavPlan> out;
  for (const auto& f : flights_)
    if (f.cancelled == cancelled) {
      out.push_back(f.plan);
      out.back().id = static_cast<int>(out.size()) - 1;
    }
  return out;
}

json Service::result_locked() const {
  PlanResult booked;
  booked.method = method_;
  booked.uavs = plans(false);
  json j = result_to_json(*world_, booked, compute_metrics(*world_, booked.uavs), false);
  Scenario s = world_->scenario();
  s.uavs.clear();
  for (const auto& p : booked.uavs) {
    const Point3 a = world_->node_point(p.nodes.front()), b = world_->node_point(p.nodes.back());
    s.uavs.push_back({p.id, {a.x, a.y}, {b.x, b.y}, p.rate_mbps, p.departure});
  }
  j["scenario"] = scenario_to_json(s);
  if (s.uavs.empty() && s.uav_generator) j["scenario"].erase("uavs");  // a listed [] does not parse
  PlanResult gone;
  gone.method = method_;
  gone.uavs = plans(true);
  j["cancelled"] = result_to_json(*world_, gone, Metrics{}, false)["uavs"];
  std::size_t booked_k = 0, gone_k = 0;
  json events = json::array();
  for (const auto& f : flights_) (f.cancelled ? j["cancelled"][gone_k++] : j["uavs"][booked_k++])["flight_id"] = f.id;
  for (const auto& [booking, id] : events_) events.push_back({{booking ? "book" : "cancel", id}});
  j["events"] = std::move(events);
  return j;
}

Reply Service::result() {
  std::lock_guard lock(mutex_);
  return {200, result_locked()};
}

Reply Service::metrics() {
  std::lock_guard lock(mutex_);
  return {200, compute_metrics_json()};
}

json Service::compute_metrics_json() const { return metrics_to_json(compute_metrics(*world_, plans(false))); }

Reply Service::link(const std::string& name, long long from, long long to) {
  std::lock_guard lock(mutex_);
  const auto& links = world_->scenario().links;
  const auto it = std::find_if(links.begin(), links.end(), [&](const Link& l) { return l.name == name; });
  if (it == links.end()) return error(404, "link \"" + name + "\": no such link");
  const auto l = static_cast<std::size_t>(it - links.begin());
  const auto loads = link_loads_gbps(*world_, plans(false));
  const long long steps = static_cast<long long>(loads[l].size());
  if (from < 0) from = 0;
  if (to < 0) to = steps;
  if (to < from) return error(400, "to: must be >= from");
  if (to - from > 1'000'000) return error(400, "to: at most 1000000 steps per request");
  json out = json::array();
  for (long long t = from; t < to; ++t)
    out.push_back(t < steps ? loads[l][static_cast<std::size_t>(t)] : it->background_gbps);
  return {200, {{"link", name}, {"capacity_gbps", it->capacity_gbps}, {"load_gbps", std::move(out)}}};
}

std::string Service::report_page() {
  json j;
  {
    std::lock_guard lock(mutex_);
    if (booked_count() == 0)
      return "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>stwo serve</title></head><body>"
             "<p>No flights are booked yet. The plan as a result file: <a href=\"/v1/result\">/v1/result</a>.</p>"
             "</body></html>\n";
    j = result_locked();
  }
  return report_html({ReportInput{"stwo serve", result_from_json(j)}});
}

}  // namespace stwo::service
