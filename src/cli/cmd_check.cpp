// `stwo check`: re-evaluate a result file from its paths alone.
#include <algorithm>
#include <cmath>
#include <iostream>
#include "stwo/eval/evaluate.hpp"
#include "stwo/eval/metrics.hpp"
#include "stwo/io/files.hpp"
#include "stwo/io/result_io.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;

int cmd_check(const std::string& file) {
  json j;
  try {
    j = json::parse(read_text_file(file));
  } catch (const json::parse_error& e) {
    throw InputError(file + ": malformed JSON (" + e.what() + ")");
  }
  LoadedResult r;
  try {
    r = result_from_json(j);
  } catch (const InputError& e) {
    throw InputError(file + ": " + e.what());
  }
  std::unique_ptr<World> world;
  try {
    world = std::make_unique<World>(r.scenario);
  } catch (const InputError& e) {
    throw InputError(file + ": scenario." + e.what());
  }
  const Evaluation ev = evaluate_plans(*world, r.method, r.uavs, r.planning_order);
  std::vector<std::string> problems = ev.problems;
  auto close = [](double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); };
  if (problems.empty()) {
    for (std::size_t k = 0; k < r.uavs.size(); ++k) {
      const std::string who = "uavs[" + std::to_string(k) + "]";
      const UavPlan& u = r.uavs[k];
      if (!close(ev.costs[k], u.cost))
        problems.push_back(who + ": reported cost " + json(u.cost).dump() + " but the path costs " +
                           json(ev.costs[k]).dump());
      if (!close(ev.lengths_m[k], u.length_m))
        problems.push_back(who + ": reported length_m " + json(u.length_m).dump() + " but the path is " +
                           json(ev.lengths_m[k]).dump() + " m");
      const auto& rsrp = r.reported_rsrp[k];
      bool rsrp_ok = rsrp.size() == u.nodes.size();
      for (std::size_t s = 0; rsrp_ok && s < rsrp.size(); ++s)
        rsrp_ok = close(rsrp[s], world->rsrp(u.nodes[s], u.serving[s]));
      if (!rsrp_ok) problems.push_back(who + ": rsrp_dbm differs from Eq. (3) along the path");
    }
    const auto loads = link_loads_gbps(*world, r.uavs);
    bool loads_ok = loads.size() == r.reported_link_loads.size();
    for (std::size_t l = 0; loads_ok && l < loads.size(); ++l) {
      loads_ok = loads[l].size() == r.reported_link_loads[l].size();
      for (std::size_t t = 0; loads_ok && t < loads[l].size(); ++t) loads_ok = close(loads[l][t], r.reported_link_loads[l][t]);
    }
    if (!loads_ok) problems.push_back("links: load_gbps differs from the load of the paths");
    const json recomputed = metrics_to_json(ev.metrics);
    for (const auto& [key, value] : recomputed.items()) {
      if (!r.reported_metrics.contains(key)) {
        problems.push_back("metrics." + key + ": missing");
        continue;
      }
      const json& got = r.reported_metrics[key];
      const bool same = got == value || (value.is_number() && got.is_number() &&
                                         close(got.get<double>(), value.get<double>()));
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
  auto file = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("check", "Re-evaluate a result file: legal paths, serving BSs, costs, metrics");
  cmd->add_option("result", *file, "Result JSON written by `stwo plan`")->required();
  cmd->callback([&action, file] { action = [file] { return cmd_check(*file); }; });
}

}  // namespace stwo::cli
