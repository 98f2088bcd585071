#include "stwo/io/result_io.hpp"

#include <cmath>
#include <cstdint>
#include <algorithm>

#include "stwo/io/known_fields.hpp"
#include "stwo/io/scenario_io.hpp"

namespace stwo {

using nlohmann::json;

json metrics_to_json(const Metrics& m) {
  return {{"peak_load", m.peak_load},
          {"congestion_ratio", m.congestion_ratio},
          {"hotspot_ratio", m.hotspot_ratio},
          {"peak_load_by_kind", m.peak_load_by_kind},
          {"avg_rsrp_dbm", m.avg_rsrp_dbm},
          {"avg_length_m", m.avg_length_m},
          {"makespan", m.makespan},
          {"handovers", m.handovers},
          {"min_rsrp_dbm", m.min_rsrp_dbm},
          {"below_target_ratio", m.below_target_ratio},
          {"mean_flight_steps", m.mean_flight_steps}};
}

json rounds_to_json(const PlanResult& result) {
  json rounds = json::array();
  for (const auto& r : result.rounds)
    rounds.push_back({{"round", r.round},
                      {"peak_load", r.peak_load},
                      {"congestion_ratio", r.congestion_ratio},
                      {"total_cost", r.total_cost},
                      {"avg_length_m", r.avg_length_m},
                      {"makespan", r.makespan},
                      {"replanned", r.replanned},
                      {"changed", r.changed}});
  return rounds;
}

json result_to_json(const World& world, const PlanResult& result, const Metrics& metrics, bool include_timing) {
  json j;
  j["schema"] = kResultSchema;
  j["method"] = method_name(result.method);
  j["scenario"] = scenario_to_json(world.scenario());
  json uavs = json::array();
  for (const auto& u : result.uavs) {
    json path = json::array(), rsrp = json::array();
    for (int n : u.nodes) path.push_back({world.node_i(n), world.node_j(n)});
    for (std::size_t s = 0; s < u.nodes.size(); ++s) rsrp.push_back(world.rsrp(u.nodes[s], u.serving[s]));
    uavs.push_back({{"id", u.id},
                    {"rate_mbps", u.rate_mbps},
                    {"departure", u.departure},
                    {"arrival", u.arrival},
                    {"path", std::move(path)},
                    {"serving_bs", u.serving},
                    {"rsrp_dbm", std::move(rsrp)},
                    {"length_m", u.length_m},
                    {"cost", u.cost},
                    {"expansions", u.expansions}});
    if (result.suboptimality > 0) uavs.back()["bound"] = u.bound;
  }
  j["uavs"] = std::move(uavs);
  // The sequential planning order, when it is not the scenario's (--order):
  // `check` needs it to know the load each UAV saw.
  bool given_order = true;
  for (std::size_t k = 0; k < result.planning_order.size(); ++k)
    given_order = given_order && result.planning_order[k] == static_cast<int>(k);
  if (!given_order) j["planning_order"] = result.planning_order;
  const auto loads = link_loads_gbps(world, result.uavs);
  json links = json::array();
  for (std::size_t l = 0; l < loads.size(); ++l) {
    const auto& link = world.scenario().links[l];
    links.push_back(
        {{"name", link.name}, {"kind", link.kind}, {"capacity_gbps", link.capacity_gbps}, {"load_gbps", loads[l]}});
  }
  j["links"] = std::move(links);
  j["metrics"] = metrics_to_json(metrics);
  json stats = {{"expansions", result.expansions}};
  if (include_timing) stats["wall_ms"] = result.wall_ms;
  if (!result.rounds.empty()) stats["rounds"] = rounds_to_json(result);
  if (result.region_tables > 0) {
    stats["region_tables"] = result.region_tables;
    stats["region_states"] = result.region_states;
  }
  // Which exact cost-to-go option served each UAV.
  stats["cost_to_go"] = {{"tables", result.table_searches},
                         {"stale_tables", result.stale_searches},
                         {"regions", result.region_tables},
                         {"coarse", result.coarse_solves},
                         {"plain", result.plain_searches}};
  if (result.coarse_solves > 0) {
    stats["coarse_block"] = result.coarse_block;
    stats["coarse_dp_states"] = result.coarse_states;
    stats["coarse_dp_rounds"] = result.coarse_rounds;
    stats["coarse_beam_states"] = result.coarse_beam_states;
    stats["coarse_tightenings"] = result.coarse_tightenings;
    stats["coarse_probe_states"] = result.coarse_probe_states;
    stats["coarse_probe_hits"] = result.coarse_probe_hits;
  }
  if (result.stale_searches > 0 || result.stale_expansions > 0) {
    stats["stale_table_searches"] = result.stale_searches;
    stats["stale_table_expansions_dropped"] = result.stale_expansions;
  }
  if (result.suboptimality > 0) {
    // What the bounded mode certified: every cost <= (1 + EPS) * bound.
    double worst = 1.0;
    for (const auto& u : result.uavs)
      if (u.bound > 0) worst = std::max(worst, u.cost / u.bound);
    stats["suboptimality"] = result.suboptimality;
    stats["certified_ratio_max"] = worst;
  }
  j["stats"] = std::move(stats);
  return j;
}

namespace {
[[noreturn]] void fail(const std::string& field, const std::string& what) { throw InputError(field + ": " + what); }
const json& need(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    fail(where + key, "missing required field" +
                          misspelled_required(j, where.empty() ? where : where.substr(0, where.size() - 1), key));
  return j.at(key);
}
// An int without a cast of an out-of-range double (UB): 1e10 or 2.5 is refused.
int int_of(const json& v, const std::string& field) {
  if (v.is_number_unsigned()) {
    if (v.get<std::uint64_t>() <= 2'000'000'000u) return static_cast<int>(v.get<std::uint64_t>());
  } else if (v.is_number_integer()) {
    const auto x = v.get<std::int64_t>();
    if (x >= -2'000'000'000 && x <= 2'000'000'000) return static_cast<int>(x);
  } else if (v.is_number_float()) {
    const double d = v.get<double>();
    if (d == std::floor(d) && std::fabs(d) <= 2e9) return static_cast<int>(d);
  }
  fail(field, "expected an integer in +-2e9, got " + v.dump());
}
std::vector<int> ints_of(const json& v, const std::string& field) {
  if (!v.is_array()) fail(field, "expected an array of integers");
  std::vector<int> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(int_of(v[i], field + "[" + std::to_string(i) + "]"));
  return out;
}
}  // namespace

LoadedResult result_from_json(const json& j) {
  if (!j.is_object()) fail("(top level)", "expected an object");
  if (j.value("schema", std::string()) != kResultSchema)
    fail("schema", std::string("expected \"") + kResultSchema + "\"");
  LoadedResult r;
  const auto method_text = need(j, "method", "");
  if (!method_text.is_string() || !parse_method(method_text.get<std::string>()))
    fail("method", "unknown method " + method_text.dump());
  r.method = *parse_method(method_text.get<std::string>());
  try {
    r.scenario = scenario_from_json(need(j, "scenario", ""));
  } catch (const InputError& e) {
    throw InputError(std::string("scenario.") + e.what());
  }
  const int width = r.scenario.grid.width, height = r.scenario.grid.height;
  const json& uavs = need(j, "uavs", "");
  if (!uavs.is_array()) fail("uavs", "expected an array");
  try {
    for (std::size_t k = 0; k < uavs.size(); ++k) {
      const json& u = uavs[k];
      const std::string w = "uavs[" + std::to_string(k) + "].";
      UavPlan p;
      p.id = int_of(need(u, "id", w), w + "id");
      p.rate_mbps = need(u, "rate_mbps", w).get<double>();
      p.departure = int_of(need(u, "departure", w), w + "departure");
      p.arrival = int_of(need(u, "arrival", w), w + "arrival");
      const json& path = need(u, "path", w);
      if (!path.is_array()) fail(w + "path", "expected an array of [i, j] nodes");
      for (std::size_t s = 0; s < path.size(); ++s) {
        const std::string step = w + "path[" + std::to_string(s) + "]";
        const std::vector<int> ij = ints_of(path[s], step);
        if (ij.size() != 2) fail(step, "expected [i, j]");
        const int col = ij[0], row = ij[1];
        if (col < 0 || row < 0 || col >= width || row >= height)
          fail(w + "path[" + std::to_string(s) + "]",
               "node (" + std::to_string(col) + ", " + std::to_string(row) + ") is outside the grid");
        p.nodes.push_back(row * width + col);
      }
      p.serving = ints_of(need(u, "serving_bs", w), w + "serving_bs");
      p.length_m = need(u, "length_m", w).get<double>();
      p.cost = need(u, "cost", w).get<double>();
      if (const auto e = u.find("expansions"); e != u.end() && e->is_number_integer())
        p.expansions = e->get<std::int64_t>();  // statistics only; a float is not cast
      r.reported_rsrp.push_back(need(u, "rsrp_dbm", w).get<std::vector<double>>());
      r.uavs.push_back(std::move(p));
    }
  } catch (const json::exception& e) {
    fail("uavs", std::string("wrong type (") + e.what() + ")");
  }
  try {
    for (const auto& link : need(j, "links", ""))
      r.reported_link_loads.push_back(need(link, "load_gbps", "links[].").get<std::vector<double>>());
  } catch (const json::exception& e) {
    fail("links", std::string("wrong type (") + e.what() + ")");
  }
  r.reported_metrics = need(j, "metrics", "");
  if (j.contains("planning_order")) {
    const json& order = j["planning_order"];
    std::vector<char> seen(r.uavs.size(), 0);
    if (!order.is_array() || order.size() != r.uavs.size())
      fail("planning_order", "expected an array of every UAV index once");
    for (const auto& k : order) {
      if (!k.is_number_integer() || k.get<long long>() < 0 ||
          k.get<long long>() >= static_cast<long long>(r.uavs.size()) || seen[k.get<std::size_t>()]++)
        fail("planning_order", "expected an array of every UAV index once");
      r.planning_order.push_back(k.get<int>());
    }
  }
  return r;
}

}  // namespace stwo
