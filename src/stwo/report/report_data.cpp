// The report's data: what the page's script needs, compact (paths as node
// indices, values rounded to what the page shows).
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string_view>
#include <utility>

#include "stwo/eval/metric_labels.hpp"
#include "stwo/io/result_file.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/geometry.hpp"
#include "stwo/model/world.hpp"
#include "stwo/report/report.hpp"

namespace stwo {
namespace {

using nlohmann::json;

double rounded(double v, double unit) { return std::round(v / unit) * unit; }

// BSs that share an aggregation node share their AGG-core link: that link (the
// path's first of kind agg_core, else its last) names the group.
std::string agg_group(const Scenario& s, const BaseStation& b) {
  for (const std::string& name : b.backhaul)
    for (const Link& l : s.links)
      if (l.name == name && l.kind == "agg_core") return name;
  return b.backhaul.empty() ? std::string() : b.backhaul.back();
}

// "A-B" as {A, B}; {} unless the name is two non-empty parts joined by one '-'.
std::pair<std::string, std::string> link_ends(const std::string& name) {
  const auto dash = name.find('-');
  if (dash == std::string::npos || dash == 0 || dash + 1 == name.size() ||
      name.find('-', dash + 1) != std::string::npos)
    return {};
  return {name.substr(0, dash), name.substr(dash + 1)};
}

// The AGG's own name, from the names of its links: the node a member's bs_agg
// link and the group's agg_core link share (BS1-AGG1 and AGG1-CORE: AGG1),
// else the near end of the agg_core link or the far end of the bs_agg link;
// "AGG <n>" when the names say nothing.
std::string agg_name(const Scenario& s, const BaseStation& b, const std::string& group, int n) {
  std::pair<std::string, std::string> up, core;
  for (const std::string& name : b.backhaul)
    for (const Link& l : s.links)
      if (l.name == name && l.kind == "bs_agg" && up.first.empty()) up = link_ends(name);
  for (const Link& l : s.links)
    if (l.name == group && l.kind == "agg_core") core = link_ends(group);
  if (!up.first.empty() && !core.first.empty()) {
    for (const std::string& a : {up.second, up.first})
      if (a == core.first || a == core.second) return a;
  }
  if (!core.first.empty()) return core.first;
  if (!up.first.empty()) return up.second;
  return "AGG " + std::to_string(n);
}

// The metrics table's rows, labelled as the CLI labels them: the shared
// table's order, the per-kind peak loads after Hotspot (as compare's CSV
// orders them), then any key the table does not know, as it is stored.
json metric_rows(const std::vector<ReportInput>& inputs) {
  std::set<std::string> present, kinds;  // metric keys in any result; link kinds in peak_load_by_kind
  for (const ReportInput& in : inputs)
    for (const auto& [key, v] : in.result.reported_metrics.items()) {
      present.insert(key);
      if (key == kPeakLoadByKindKey && v.is_object())
        for (const auto& kind : v.items()) kinds.insert(kind.key());
    }
  json rows = json::array();
  auto row = [&](std::string_view key, const std::string& sub, const std::string& label, double scale, int decimals) {
    rows.push_back({{"key", key}, {"sub", sub}, {"label", label}, {"scale", scale}, {"decimals", decimals}});
  };
  std::set<std::string> unlabelled = present;
  unlabelled.erase(std::string(kPeakLoadByKindKey));
  for (const MetricLabel& m : kMetricLabels) {
    if (!present.count(std::string(m.key))) continue;
    unlabelled.erase(std::string(m.key));
    row(m.key, "", std::string(m.label), m.scale, m.decimals);
    if (m.key == "hotspot_ratio")
      for (const std::string& kind : kinds) row(kPeakLoadByKindKey, kind, peak_load_by_kind_label(kind), 100, 2);
  }
  for (const std::string& key : unlabelled) row(key, "", key, 1, 4);
  return rows;
}

// Run lengths of the coverage-hole mask over node indices, starting with a run
// of non-holes (possibly 0).
json hole_runs(const World& world) {
  json runs = json::array();
  bool in_hole = false;
  int run = 0;
  for (int n = 0; n < world.node_count(); ++n) {
    if (world.coverage_hole(n) != in_hole) {
      runs.push_back(run);
      run = 0;
      in_hole = !in_hole;
    }
    ++run;
  }
  runs.push_back(run);
  return runs;
}

json scenario_part(const Scenario& s, const World& world) {
  json buildings = json::array();
  for (const Building& b : s.buildings) {
    json rings = json::array();
    for (const auto& ring : building_rings(b)) {
      json pts = json::array();
      for (const Point2& p : ring) pts.push_back({p.x, p.y});
      rings.push_back(std::move(pts));
    }
    buildings.push_back({{"name", b.name},
                         {"height_m", b.height_m},
                         {"no_fly", b.height_m >= s.altitude_m},
                         {"rings", std::move(rings)}});
  }
  json bss = json::array();
  std::map<std::string, std::string> agg_names;  // group -> the AGG's name, from its first BS
  for (const BaseStation& b : s.base_stations) {
    const std::string group = agg_group(s, b);
    if (!agg_names.count(group)) agg_names[group] = agg_name(s, b, group, static_cast<int>(agg_names.size()) + 1);
    bss.push_back({{"name", b.name},
                   {"x", b.x},
                   {"y", b.y},
                   {"height_m", b.height_m},
                   {"backhaul", b.backhaul},
                   {"agg", group},
                   {"agg_name", agg_names[group]}});
  }
  json links = json::array();
  for (const Link& l : s.links)
    links.push_back({{"name", l.name}, {"kind", l.kind}, {"capacity_gbps", l.capacity_gbps}});
  return {{"name", s.name},
          {"width", s.grid.width},
          {"height", s.grid.height},
          {"resolution_m", s.grid.resolution_m},
          {"altitude_m", s.altitude_m},
          {"theta", s.cost.theta},
          {"rsrp_target_dbm", s.radio.rsrp_target_dbm},
          {"buildings", std::move(buildings)},
          {"base_stations", std::move(bss)},
          {"links", std::move(links)},
          {"holes", hole_runs(world)}};
}

json result_part(const LoadedResult& r, const std::string& name) {
  json uavs = json::array();
  for (std::size_t k = 0; k < r.uavs.size(); ++k) {
    const UavPlan& u = r.uavs[k];
    json rsrp = json::array();
    for (double v : r.reported_rsrp[k]) rsrp.push_back(rounded(v, 0.01));
    uavs.push_back({{"id", u.id},
                    {"departure", u.departure},
                    {"path", u.nodes},
                    {"serving", u.serving},
                    {"rsrp", std::move(rsrp)},
                    {"length_m", u.length_m}});
  }
  json loads = json::array();
  for (const auto& series : r.reported_link_loads) {
    json l = json::array();
    for (double v : series) l.push_back(rounded(v, 1e-4));
    loads.push_back(std::move(l));
  }
  return {{"name", name},
          {"label", method_label(r.method)},
          {"metrics", r.reported_metrics},
          {"uavs", std::move(uavs)},
          {"link_loads", std::move(loads)}};
}

}  // namespace

json report_data(const std::vector<ReportInput>& inputs) {
  if (inputs.empty()) throw InputError("no result given");
  const json first = scenario_to_json(inputs.front().result.scenario);
  std::map<std::string, int> seen;
  json results = json::array();
  for (const ReportInput& in : inputs) {
    if (scenario_to_json(in.result.scenario) != first)
      throw InputError(in.path + ": its scenario differs from " + inputs.front().path +
                       "'s; a report compares results of one scenario");
    try {
      check_result_complete(in.result);
    } catch (const InputError& e) {
      throw InputError(in.path + ": " + e.what());
    }
    const std::string method = method_name(in.result.method);
    const int n = ++seen[method];
    results.push_back(result_part(in.result, n == 1 ? method : method + "#" + std::to_string(n)));
  }
  std::unique_ptr<World> world;
  try {
    world = std::make_unique<World>(inputs.front().result.scenario);
  } catch (const InputError& e) {
    throw InputError(inputs.front().path + ": scenario." + e.what());
  }
  return {{"schema", "stwo.report-data/1"},
          {"scenario", scenario_part(inputs.front().result.scenario, *world)},
          {"results", std::move(results)},
          {"metric_rows", metric_rows(inputs)}};
}

}  // namespace stwo
