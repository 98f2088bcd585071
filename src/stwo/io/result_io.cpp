#include "stwo/io/result_io.hpp"

#include <algorithm>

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

json result_to_json(const World& world, const PlanResult& result, const Metrics& metrics,
                    bool include_timing) {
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
  const auto loads = link_loads_gbps(world, result.uavs);
  json links = json::array();
  for (std::size_t l = 0; l < loads.size(); ++l) {
    const auto& link = world.scenario().links[l];
    links.push_back({{"name", link.name},
                     {"kind", link.kind},
                     {"capacity_gbps", link.capacity_gbps},
                     {"load_gbps", loads[l]}});
  }
  j["links"] = std::move(links);
  j["metrics"] = metrics_to_json(metrics);
  json stats = {{"expansions", result.expansions}};
  if (include_timing) stats["wall_ms"] = result.wall_ms;
  if (result.suboptimality > 0) {
    // What the bounded mode certified: every cost <= (1 + EPS) * bound.
    double worst = 1.0;
    for (const auto& u : result.uavs)
      if (u.bound > 0) worst = std::max(worst, u.cost / u.bound);
    stats["suboptimality"] = result.suboptimality;
    stats["certified_ratio_max"] = worst;
    stats["table_updates_skipped"] = result.tables_skipped;
  }
  j["stats"] = std::move(stats);
  return j;
}

namespace {
[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw InputError(field + ": " + what);
}
const json& need(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) fail(where + key, "missing required field");
  return j.at(key);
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
      p.id = need(u, "id", w).get<int>();
      p.rate_mbps = need(u, "rate_mbps", w).get<double>();
      p.departure = need(u, "departure", w).get<int>();
      p.arrival = need(u, "arrival", w).get<int>();
      const json& path = need(u, "path", w);
      for (std::size_t s = 0; s < path.size(); ++s) {
        const int i = path[s].at(0).get<int>(), j = path[s].at(1).get<int>();
        if (i < 0 || j < 0 || i >= width || j >= height)
          fail(w + "path[" + std::to_string(s) + "]", "node (" + std::to_string(i) + ", " + std::to_string(j) +
                                                          ") is outside the grid");
        p.nodes.push_back(j * width + i);
      }
      p.serving = need(u, "serving_bs", w).get<std::vector<int>>();
      p.length_m = need(u, "length_m", w).get<double>();
      p.cost = need(u, "cost", w).get<double>();
      p.expansions = u.value("expansions", std::int64_t{0});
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
  return r;
}

}  // namespace stwo
