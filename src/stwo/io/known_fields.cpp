#include "stwo/io/known_fields.hpp"

#include <algorithm>

#include "stwo/model/validate.hpp"

namespace stwo {
namespace {

using nlohmann::json;

// Known keys as a json tree: null = a leaf (any value, not descended),
// an object = its known keys, [object] = an array of such objects.
// docs/FORMATS.md and §9 (geo, polygon buildings) are all here, parsed or not.
const json& scenario_fields() {
  static const json fields = json::parse(R"({
    "schema": null, "name": null,
    "grid": {"width": null, "height": null, "resolution_m": null},
    "altitude_m": null,
    "geo": {"crs": null, "origin": null},
    "buildings": [{"name": null, "x0": null, "y0": null, "x1": null, "y1": null, "height_m": null,
                   "footprint": null, "holes": null, "min_height_m": null, "source_id": null}],
    "base_stations": [{"name": null, "x": null, "y": null, "height_m": null, "backhaul": null}],
    "links": [{"name": null, "kind": null, "capacity_gbps": null, "background_gbps": null}],
    "uavs": [{"id": null, "start": null, "goal": null, "rate_mbps": null, "departure": null}],
    "uav_generator": {"count": null, "seed": null, "start_region": null, "goal": null, "rate_mbps": null,
                      "goals": null, "departure_window": null},
    "radio": {"p0_dbm": null, "block_loss_db": null, "rsrp_target_dbm": null, "rsrp_min_dbm": null},
    "cost": {"alpha": null, "beta": null, "gamma": null, "theta": null, "k": null,
             "handover_cost": null, "count_own_traffic": null},
    "metrics": {"congestion_threshold": null, "hotspot_threshold": null},
    "motion": {"allow_wait": null, "horizon": null}
  })");
  return fields;
}

// metrics and stats are compared by `check` key by key, so they are leaves here.
const json& result_fields() {
  static const json fields = [] {
    json f = json::parse(R"({
      "schema": null, "method": null, "scenario": null,
      "uavs": [{"id": null, "rate_mbps": null, "departure": null, "arrival": null, "path": null,
                "serving_bs": null, "rsrp_dbm": null, "length_m": null, "cost": null, "expansions": null,
                "flight_id": null}],
      "links": [{"name": null, "kind": null, "capacity_gbps": null, "load_gbps": null}],
      "metrics": null, "stats": null, "planning_order": null, "cancelled": null, "events": null
    })");
    f["scenario"] = scenario_fields();
    return f;
  }();
  return fields;
}

// Every known key with its path ("motion.allow_wait"), to suggest a known
// field that sits in another section.
void all_paths(const json& fields, const std::string& path, std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [key, sub] : fields.items()) {
    const std::string p = path.empty() ? key : path + "." + key;
    out.emplace_back(key, p);
    if (sub.is_object()) all_paths(sub, p, out);
    if (sub.is_array()) all_paths(sub[0], p + "[]", out);
  }
}

struct Walker {
  const std::vector<std::pair<std::string, std::string>>& everywhere;
  std::vector<UnknownField>& out;

  std::string suggest(const std::string& key, const json& siblings) const {
    std::vector<std::string> near_here;
    for (const auto& [k, v] : siblings.items()) near_here.push_back(k);
    std::string here = nearest_name(key, near_here);
    std::vector<std::string> leaves;
    for (const auto& [leaf, p] : everywhere) leaves.push_back(leaf);
    const std::string there = nearest_name(key, leaves);
    if (there.empty()) return here;
    if (!here.empty() && name_distance(key, here) <= name_distance(key, there)) return here;
    for (const auto& [leaf, p] : everywhere)
      if (leaf == there) return p;  // the first section that has it
    return here;
  }

  void walk(const json& value, const json& fields, const std::string& path) const {
    if (!value.is_object() || !fields.is_object()) return;
    for (const auto& [key, sub] : value.items()) {
      const std::string p = path.empty() ? key : path + "." + key;
      if (!key.empty() && key[0] == '_') continue;  // a comment
      auto known = fields.find(key);
      if (known == fields.end()) {
        out.push_back({p, suggest(key, fields)});
        continue;
      }
      if (known->is_object()) walk(sub, *known, p);
      if (known->is_array() && sub.is_array())
        for (std::size_t i = 0; i < sub.size(); ++i) walk(sub[i], (*known)[0], p + "[" + std::to_string(i) + "]");
    }
  }
};

std::vector<UnknownField> unknown_fields(const json& value, const json& fields, const std::string& prefix) {
  std::vector<std::pair<std::string, std::string>> everywhere;
  all_paths(fields, prefix, everywhere);
  std::vector<UnknownField> out;
  Walker{everywhere, out}.walk(value, fields, prefix);
  return out;
}

// Every key name the scenario and result tables know, in any section.
const std::vector<std::string>& known_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::pair<std::string, std::string>> paths;
    all_paths(result_fields(), "", paths);
    std::vector<std::string> out;
    for (const auto& [leaf, p] : paths) out.push_back(leaf);
    return out;
  }();
  return names;
}

}  // namespace

std::string misspelled_required(const json& object, const std::string& path, const std::string& key) {
  if (!object.is_object()) return "";
  const auto& known = known_names();
  for (const auto& [k, v] : object.items()) {
    if (k.empty() || k[0] == '_' || std::find(known.begin(), known.end(), k) != known.end()) continue;
    if (nearest_name(k, {key}) == key)
      return "; " + (path.empty() ? std::string("the top level") : path) + " has \"" + k + "\": did you mean " + key +
             "?";
  }
  return "";
}

std::string UnknownField::message() const {
  return path + " is not a known field" + (suggestion.empty() ? "" : " (did you mean " + suggestion + "?)");
}

std::vector<UnknownField> unknown_scenario_fields(const json& scenario, const std::string& prefix) {
  return unknown_fields(scenario, scenario_fields(), prefix);
}

std::vector<UnknownField> unknown_result_fields(const json& result) {
  return unknown_fields(result, result_fields(), "");
}

}  // namespace stwo
