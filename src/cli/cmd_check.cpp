// `stwo check`: re-evaluate a result file from its paths alone.
#include <algorithm>
#include <cmath>
#include <iostream>
#include "stwo/eval/evaluate.hpp"
#include "stwo/model/metrics.hpp"
#include "stwo/io/files.hpp"
#include "stwo/io/json_file.hpp"
#include "stwo/io/known_fields.hpp"
#include "stwo/io/result_io.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/service/replay.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;

std::string link_label(const Scenario& s, std::size_t l) {
  return "links[" + std::to_string(l) + "] (" + s.links[l].name + ")";
}

std::string uav_label(const UavPlan& u, std::size_t k) {
  return "uavs[" + std::to_string(k) + "] (id " + std::to_string(u.id) + ")";
}

bool close(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); }

// A file that is not a result says so first, in one line, before any warning
// about the fields a result would not have.
void refuse_other_files(const json& j, const std::string& file) {
  if (!j.is_object()) return;
  const auto schema = j.find("schema");
  const bool scenario =
      schema != j.end() ? *schema == kScenarioSchema : !j.contains("method") && j.contains("base_stations");
  if (scenario)
    throw InputError(file +
                     ": a scenario, not a result: check re-evaluates what `stwo plan` writes (stwo plan "
                     "--scenario " +
                     file + " --method stwo --out result.json, then stwo check result.json)");
  if (schema != j.end() && *schema != kResultSchema)
    throw InputError(file + ": not a result (schema " + schema->dump() + "; a result's is \"" + kResultSchema + "\")");
}

// Every field a result repeats from its embedded scenario must agree with it.
std::vector<std::string> repeated_field_problems(const json& j, const LoadedResult& r) {
  std::vector<std::string> out;
  auto differs = [](const json& got, const json& want) {
    return want.is_number() ? !got.is_number() || !close(got.get<double>(), want.get<double>()) : got != want;
  };
  auto compare = [&](const json& item, const std::string& at, const char* key, const json& want,
                     const std::string& of) {
    if (const auto got = item.find(key); got != item.end() && differs(*got, want))
      out.push_back(at + "." + key + ": " + got->dump() + " but " + of + "." + key + " is " + want.dump());
  };
  const json& links = j.at("links");
  for (std::size_t l = 0; l < links.size() && l < r.scenario.links.size(); ++l) {
    const Link& want = r.scenario.links[l];
    const std::string at = "links[" + std::to_string(l) + "]";
    if (!links[l].is_object()) continue;
    for (const auto& [key, value] :
         {std::pair<const char*, json>{"name", want.name}, {"kind", want.kind}, {"capacity_gbps", want.capacity_gbps}})
      compare(links[l], at, key, value, "scenario." + at);
  }
  const json& uavs = j.at("uavs");
  for (std::size_t k = 0; k < r.uavs.size() && k < r.scenario.uavs.size(); ++k) {
    const UavSpec& want = r.scenario.uavs[k];
    const std::string at = "uavs[" + std::to_string(k) + "]";
    for (const auto& [key, value] :
         {std::pair<const char*, json>{"id", want.id}, {"rate_mbps", want.rate_mbps}, {"departure", want.departure}})
      compare(uavs[k], at, key, value, "scenario." + at);
    const UavPlan& u = r.uavs[k];
    if (!u.nodes.empty() && u.arrival != u.departure + static_cast<int>(u.nodes.size()) - 1)
      out.push_back(at + ".arrival: " + std::to_string(u.arrival) + " but its path of " +
                    std::to_string(u.nodes.size()) + " steps from departure " + std::to_string(u.departure) +
                    " arrives at " + std::to_string(u.departure + static_cast<int>(u.nodes.size()) - 1));
  }
  return out;
}

int cmd_check(const std::string& file, bool strict, const std::optional<double>& memory_mb) {
  const json j = read_json_file(file);
  refuse_other_files(j, file);
  std::vector<std::string> warnings;
  for (const auto& u : unknown_result_fields(j)) warnings.push_back(u.message());
  report_warnings(file, warnings, strict);
  LoadedResult r;
  try {
    r = result_from_json(j);
  } catch (const InputError& e) {
    throw InputError(file + ": " + e.what());
  }
  std::unique_ptr<World> world;
  try {
    Workload check_only;
    check_only.searches = false;  // re-evaluation: World, load arrays, the parsed file
    check_memory(r.scenario, check_only, memory_mb);
  } catch (const InputError& e) {
    throw InputError(file + ": " + e.what());
  }
  try {
    world = std::make_unique<World>(r.scenario);
  } catch (const InputError& e) {
    throw InputError(file + ": scenario." + e.what());
  }
  // A service's result (docs/SERVICE.md) carries its booking history: each
  // booking is checked against the flights booked and not cancelled then.
  const Evaluation ev = j.contains("events") ? service::evaluate_events(*world, r.method, r.uavs, j)
                                             : evaluate_plans(*world, r.method, r.uavs, r.planning_order);
  std::vector<std::string> problems = repeated_field_problems(j, r);
  problems.insert(problems.end(), ev.problems.begin(), ev.problems.end());
  if (ev.problems.empty()) {
    for (std::size_t k = 0; k < r.uavs.size(); ++k) {
      const UavPlan& u = r.uavs[k];
      const std::string who = uav_label(u, k);
      if (!close(ev.costs[k], u.cost))
        problems.push_back(who + ": reported cost " + json(u.cost).dump() + " but the path costs " +
                           json(ev.costs[k]).dump());
      if (!close(ev.lengths_m[k], u.length_m))
        problems.push_back(who + ": reported length_m " + json(u.length_m).dump() + " but the path is " +
                           json(ev.lengths_m[k]).dump() + " m");
      const auto& rsrp = r.reported_rsrp[k];
      if (rsrp.size() != u.nodes.size())
        problems.push_back(who + ": rsrp_dbm has " + std::to_string(rsrp.size()) + " values for " +
                           std::to_string(u.nodes.size()) + " steps");
      for (std::size_t s = 0; s < rsrp.size() && s < u.nodes.size(); ++s) {
        const double expected = world->rsrp(u.nodes[s], u.serving[s]);
        if (close(rsrp[s], expected)) continue;
        problems.push_back(who + ": step " + std::to_string(s) + ": rsrp_dbm " + json(rsrp[s]).dump() +
                           " but Eq. (3) gives " + json(expected).dump() + " for serving BS \"" +
                           r.scenario.base_stations[u.serving[s]].name + "\"");
        break;  // the first step says enough
      }
    }
    const auto loads = link_loads_gbps(*world, r.uavs);
    if (loads.size() != r.reported_link_loads.size())
      problems.push_back("links: the file lists " + std::to_string(r.reported_link_loads.size()) +
                         " links, the scenario " + std::to_string(loads.size()));
    for (std::size_t l = 0; l < loads.size() && l < r.reported_link_loads.size(); ++l) {
      const auto& got = r.reported_link_loads[l];
      if (got.size() != loads[l].size()) {
        problems.push_back(link_label(r.scenario, l) + ": load_gbps has " + std::to_string(got.size()) +
                           " values, the paths give t = 0.." + std::to_string(loads[l].size() - 1));
        continue;
      }
      for (std::size_t t = 0; t < got.size(); ++t) {
        if (close(loads[l][t], got[t])) continue;
        problems.push_back(link_label(r.scenario, l) + " t=" + std::to_string(t) + ": load_gbps " +
                           json(got[t]).dump() + " but the paths give " + json(loads[l][t]).dump());
        break;  // the first step of each link
      }
    }
    const json recomputed = metrics_to_json(ev.metrics);
    for (const auto& [key, value] : recomputed.items()) {
      if (!r.reported_metrics.contains(key)) {
        problems.push_back("metrics." + key + ": missing");
        continue;
      }
      const json& got = r.reported_metrics[key];
      const bool same =
          got == value || (value.is_number() && got.is_number() && close(got.get<double>(), value.get<double>()));
      if (!same) problems.push_back("metrics." + key + ": reported " + got.dump() + ", recomputed " + value.dump());
    }
  }
  if (!problems.empty()) {
    constexpr std::size_t kShown = 20;
    for (std::size_t i = 0; i < problems.size() && i < kShown; ++i)
      std::cerr << "stwo: check: " << file << ": " << problems[i] << "\n";
    if (problems.size() > kShown)
      std::cerr << "stwo: check: " << file << ": ... and " << problems.size() - kShown << " more\n";
    std::cerr << "stwo: check: " << file << ": " << count(static_cast<long long>(problems.size()), "problem")
              << " found\n";
    return 1;
  }
  std::cout << file << ": ok (" << r.uavs.size() << " UAVs, method " << method_name(r.method)
            << "; paths legal, serving BSs, costs and metrics recomputed)\n";
  return 0;
}

}  // namespace

void add_check_command(CLI::App& app, Action& action) {
  struct Args {
    std::string file;
    bool strict = false;
    std::optional<double> memory_mb;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("check", "Re-evaluate a result file: legal paths, serving BSs, costs, metrics");
  cmd->add_option("result", a->file, "Result JSON written by `stwo plan`")->required();
  cmd->add_flag("--strict", a->strict, "Treat warnings (unknown fields) as errors");
  cmd->add_option("--memory-mb", a->memory_mb, "Refuse files estimated to need more memory (default: 75 % of physical)")
      ->check(positive_mb());
  cmd->callback([&action, a] { action = [a] { return cmd_check(a->file, a->strict, a->memory_mb); }; });
}

}  // namespace stwo::cli
