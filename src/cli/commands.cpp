#include "commands.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "progress.hpp"
#include "stwo/default_scenario.hpp"
#include "stwo/evaluate.hpp"
#include "stwo/files.hpp"
#include "stwo/generator.hpp"
#include "stwo/metrics.hpp"
#include "stwo/planners.hpp"
#include "stwo/result_io.hpp"
#include "stwo/scenario_io.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;

// Usage errors (exit 2) as opposed to bad input (InputError, exit 1).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ScenarioOptions {
  std::string file;
  std::optional<int> uavs;
  std::optional<long long> seed;
  std::optional<double> rate_mbps;
  std::optional<double> agg_core_gbps;
  std::optional<double> bs_agg_gbps;
  std::optional<int> horizon;
  bool allow_wait = false;
};

void add_scenario_options(CLI::App& cmd, ScenarioOptions& o) {
  cmd.add_option("--scenario", o.file, "Scenario JSON file (default: the embedded paper scenario)");
  cmd.add_option("--uavs", o.uavs, "Regenerate N UAVs from the scenario's uav_generator");
  cmd.add_option("--seed", o.seed, "Seed of the UAV generator (regenerates the UAVs)");
  cmd.add_option("--rate-mbps", o.rate_mbps, "Traffic rate of every UAV, Mbps");
  cmd.add_option("--agg-core-gbps", o.agg_core_gbps, "Capacity of every agg_core link, Gbps");
  cmd.add_option("--bs-agg-gbps", o.bs_agg_gbps, "Capacity of every bs_agg link, Gbps");
  cmd.add_option("--horizon", o.horizon, "Most steps a UAV may take (motion.horizon)");
  cmd.add_flag("--allow-wait", o.allow_wait, "Let UAVs wait in place (motion.allow_wait)");
}

std::string source_name(const ScenarioOptions& o) {
  return o.file.empty() ? std::string("default scenario") : o.file;
}

// Loads the scenario, applies the overrides and resolves the UAVs.
Scenario load_scenario(const ScenarioOptions& o) {
  Scenario s = o.file.empty() ? default_scenario() : load_scenario_file(o.file);
  if (o.uavs && *o.uavs <= 0) throw UsageError("--uavs must be positive, got " + std::to_string(*o.uavs));
  if (o.seed && *o.seed < 0) throw UsageError("--seed must be >= 0");
  if (o.rate_mbps && !(*o.rate_mbps > 0 && std::isfinite(*o.rate_mbps)))
    throw UsageError("--rate-mbps must be a positive number");
  if (o.agg_core_gbps && !(*o.agg_core_gbps > 0 && std::isfinite(*o.agg_core_gbps)))
    throw UsageError("--agg-core-gbps must be a positive number");
  if (o.bs_agg_gbps && !(*o.bs_agg_gbps > 0 && std::isfinite(*o.bs_agg_gbps)))
    throw UsageError("--bs-agg-gbps must be a positive number");
  if (o.horizon && *o.horizon <= 0) throw UsageError("--horizon must be positive");
  try {
    const bool regenerate = o.uavs || o.seed;
    if (regenerate && !s.uav_generator)
      throw InputError("uav_generator: --uavs and --seed need a uav_generator in the scenario");
    if (s.uav_generator) {
      if (o.uavs) s.uav_generator->count = *o.uavs;
      if (o.seed) s.uav_generator->seed = static_cast<std::uint64_t>(*o.seed);
      if (o.rate_mbps) s.uav_generator->rate_mbps = *o.rate_mbps;
    }
    if (o.horizon) s.motion.horizon = *o.horizon;
    if (o.allow_wait) s.motion.allow_wait = true;
    for (auto& l : s.links) {
      if (o.agg_core_gbps && l.kind == "agg_core") l.capacity_gbps = *o.agg_core_gbps;
      if (o.bs_agg_gbps && l.kind == "bs_agg") l.capacity_gbps = *o.bs_agg_gbps;
    }
    if (regenerate) regenerate_uavs(s);
    resolve_uavs(s);
    if (o.rate_mbps)
      for (auto& u : s.uavs) u.rate_mbps = *o.rate_mbps;
    validate_uavs(World(s));
  } catch (const InputError& e) {
    throw InputError(source_name(o) + ": " + e.what());
  }
  return s;
}

std::vector<Method> parse_methods(const std::vector<std::string>& names, const std::string& option) {
  std::vector<Method> out;
  for (const auto& n : names) {
    auto m = parse_method(n);
    if (!m)
      throw UsageError(option + ": unknown method \"" + n +
                       "\" (expected vanilla, signal, optical or stwo)");
    out.push_back(*m);
  }
  if (out.empty()) throw UsageError(option + ": give at least one method");
  return out;
}

PlanResult plan_with_progress(const World& world, Method method, const std::string& source) {
  Progress progress("stwo: " + method_name(method));
  PlanOptions options;
  options.on_progress = [&](int done, int total) { progress.update(done, total); };
  try {
    return plan(world, method, options);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// --- commands ---------------------------------------------------------------

int cmd_scenario(const ScenarioOptions& so, const std::string& out) {
  const Scenario s = load_scenario(so);
  write_file_atomic(out, scenario_to_json(s).dump(2) + "\n");
  std::cerr << "stwo: wrote " << out << " (" << s.uavs.size() << " UAVs)\n";
  return 0;
}

int cmd_plan(const ScenarioOptions& so, const std::string& method_text, const std::string& out,
             bool no_timing) {
  const Method method = parse_methods({method_text}, "--method").front();
  const Scenario s = load_scenario(so);
  const World world(s);
  const PlanResult r = plan_with_progress(world, method, source_name(so));
  const Metrics m = compute_metrics(world, r.uavs);
  write_file_atomic(out, result_to_json(world, r, m, !no_timing).dump() + "\n");
  std::cerr << "stwo plan: " << method_name(method) << ", " << r.uavs.size() << " UAVs in "
            << fixed(r.wall_ms, 1) << " ms, peak load " << fixed(100 * m.peak_load, 2)
            << " %, wrote " << out << "\n";
  return 0;
}

int cmd_compare(const ScenarioOptions& so, const std::vector<std::string>& method_names,
                const std::string& format) {
  const auto methods = parse_methods(method_names, "--methods");
  const Scenario s = load_scenario(so);
  const World world(s);
  struct Row {
    Method method;
    Metrics metrics;
    PlanResult result;
  };
  std::vector<Row> rows;
  for (Method m : methods) {
    PlanResult r = plan_with_progress(world, m, source_name(so));
    Metrics metrics = compute_metrics(world, r.uavs);
    rows.push_back({m, std::move(metrics), std::move(r)});
  }
  if (format == "json") {
    json results = json::array();
    for (const auto& row : rows)
      results.push_back({{"method", method_name(row.method)},
                         {"metrics", metrics_to_json(row.metrics)},
                         {"stats", {{"wall_ms", row.result.wall_ms}, {"expansions", row.result.expansions}}}});
    json j = {{"schema", "stwo.compare/1"}, {"scenario", s.name}, {"uavs", s.uavs.size()},
              {"results", std::move(results)}};
    std::cout << j.dump(2) << "\n";
  } else if (format == "csv") {
    std::cout << "method,peak_load,congestion_ratio,hotspot_ratio,peak_load_bs_agg,peak_load_agg_core,"
                 "avg_rsrp_dbm,avg_length_m,makespan,handovers,min_rsrp_dbm,below_target_ratio,"
                 "wall_ms,expansions\n";
    for (const auto& row : rows) {
      const auto& m = row.metrics;
      auto kind = [&](const char* k) {
        auto it = m.peak_load_by_kind.find(k);
        return it == m.peak_load_by_kind.end() ? std::string() : json(it->second).dump();
      };
      std::cout << method_name(row.method) << ',' << json(m.peak_load).dump() << ','
                << json(m.congestion_ratio).dump() << ',' << json(m.hotspot_ratio).dump() << ','
                << kind("bs_agg") << ',' << kind("agg_core") << ',' << json(m.avg_rsrp_dbm).dump()
                << ',' << json(m.avg_length_m).dump() << ',' << m.makespan << ',' << m.handovers
                << ',' << json(m.min_rsrp_dbm).dump() << ',' << json(m.below_target_ratio).dump()
                << ',' << fixed(row.result.wall_ms, 3) << ',' << row.result.expansions << "\n";
    }
  } else {
    std::cout << s.name << ": " << s.uavs.size() << " UAVs, grid " << s.grid.width << " x "
              << s.grid.height << ", " << s.base_stations.size() << " BSs, " << s.links.size()
              << " links\n";
    std::cout << std::left << std::setw(28) << "Method" << std::right << std::setw(12)
              << "PeakLoad(%)" << std::setw(9) << "Cong(%)" << std::setw(12) << "Hotspot(%)"
              << std::setw(14) << "AvgRSRP(dBm)" << std::setw(11) << "AvgLen(m)" << std::setw(10)
              << "Makespan" << std::setw(11) << "Handovers" << std::setw(11) << "Time(ms)"
              << "\n";
    for (const auto& row : rows) {
      const auto& m = row.metrics;
      std::cout << std::left << std::setw(28) << method_label(row.method) << std::right
                << std::setw(12) << fixed(100 * m.peak_load, 2) << std::setw(9)
                << fixed(100 * m.congestion_ratio, 2) << std::setw(12)
                << fixed(100 * m.hotspot_ratio, 2) << std::setw(14) << fixed(m.avg_rsrp_dbm, 2)
                << std::setw(11) << fixed(m.avg_length_m, 1) << std::setw(10) << m.makespan
                << std::setw(11) << m.handovers << std::setw(11) << fixed(row.result.wall_ms, 1)
                << "\n";
    }
  }
  return 0;
}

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
  const Evaluation ev = evaluate_plans(*world, r.method, r.uavs);
  std::vector<std::string> problems = ev.problems;
  for (std::size_t k = 0; k < r.uavs.size() && k < ev.costs.size(); ++k) {
    const double tol = 1e-9 * std::max(1.0, std::fabs(ev.costs[k]));
    if (std::fabs(ev.costs[k] - r.uavs[k].cost) > tol)
      problems.push_back("uavs[" + std::to_string(k) + "]: reported cost " + json(r.uavs[k].cost).dump() +
                         " but the path costs " + json(ev.costs[k]).dump());
  }
  const json recomputed = metrics_to_json(ev.metrics);
  for (const auto& [key, value] : recomputed.items()) {
    if (!r.reported_metrics.contains(key)) continue;
    if (r.reported_metrics[key] != value &&
        !(value.is_number() && r.reported_metrics[key].is_number() &&
          std::fabs(value.get<double>() - r.reported_metrics[key].get<double>()) <= 1e-9))
      problems.push_back("metrics." + key + ": reported " + r.reported_metrics[key].dump() +
                         ", recomputed " + value.dump());
  }
  if (!problems.empty()) {
    for (const auto& p : problems) std::cerr << "stwo: check: " << file << ": " << p << "\n";
    return 1;
  }
  std::cout << file << ": ok (" << r.uavs.size() << " UAVs, method " << method_name(r.method)
            << "; paths legal, serving BSs, costs and metrics recomputed)\n";
  return 0;
}

int cmd_generate(const CityOptions& o, const std::string& out) {
  const Scenario s = generate_city(o);
  write_file_atomic(out, scenario_to_json(s).dump(2) + "\n");
  std::cerr << "stwo: wrote " << out << " (" << s.grid.width << " x " << s.grid.height << " grid, "
            << s.base_stations.size() << " BSs, " << s.uavs.size() << " UAVs)\n";
  return 0;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"stwo: backhaul-aware multi-UAV path planning (STWO and its baselines)"};
  app.set_version_flag("--version", std::string("stwo ") + STWO_VERSION);
  app.require_subcommand(1);

  ScenarioOptions so;
  std::string out, method = "stwo", format = "table", result_file;
  std::vector<std::string> methods = {"vanilla", "signal", "optical", "stwo"};
  bool no_timing = false;
  CityOptions city;

  auto* scenario = app.add_subcommand("scenario", "Write the resolved scenario (start of a scenario of your own)");
  add_scenario_options(*scenario, so);
  scenario->add_option("--out", out, "Output scenario JSON")->required();

  auto* plan_cmd = app.add_subcommand("plan", "Plan every UAV with one method and write a result file");
  add_scenario_options(*plan_cmd, so);
  plan_cmd->add_option("--method", method, "vanilla | signal | optical | stwo")->required();
  plan_cmd->add_option("--out", out, "Output result JSON")->required();
  plan_cmd->add_flag("--no-timing", no_timing, "Leave stats.wall_ms out (byte-identical reruns)");

  auto* compare = app.add_subcommand("compare", "Run several methods on one scenario, one row each");
  add_scenario_options(*compare, so);
  compare->add_option("--methods", methods, "Comma-separated methods (default: all four)")->delimiter(',');
  compare->add_option("--format", format, "table | json | csv")
      ->check(CLI::IsMember({"table", "json", "csv"}));

  auto* check = app.add_subcommand("check", "Re-evaluate a result file: legal paths, serving BSs, costs, metrics");
  check->add_option("result", result_file, "Result JSON written by `stwo plan`")->required();

  auto* generate = app.add_subcommand("generate", "Write a random synthetic city scenario");
  generate->add_option("--width", city.width, "Grid nodes along x")->capture_default_str();
  generate->add_option("--height", city.height, "Grid nodes along y")->capture_default_str();
  generate->add_option("--resolution-m", city.resolution_m, "Node spacing, m")->capture_default_str();
  generate->add_option("--buildings", city.buildings, "Number of buildings")->capture_default_str();
  generate->add_option("--min-height-m", city.building_min_height_m, "Lowest building, m")->capture_default_str();
  generate->add_option("--max-height-m", city.building_max_height_m, "Tallest building, m")->capture_default_str();
  generate->add_option("--bs", city.base_stations, "Number of base stations")->capture_default_str();
  generate->add_option("--aggs", city.aggregation_nodes, "Number of aggregation nodes")->capture_default_str();
  generate->add_option("--uavs", city.uavs, "Number of UAVs")->capture_default_str();
  generate->add_option("--rate-mbps", city.rate_mbps, "Rate of every UAV, Mbps")->capture_default_str();
  generate->add_option("--bs-agg-gbps", city.bs_agg_gbps, "BS-AGG link capacity, Gbps")->capture_default_str();
  generate->add_option("--agg-core-gbps", city.agg_core_gbps, "AGG-Core link capacity, Gbps")->capture_default_str();
  generate->add_option("--seed", city.seed, "Random seed")->capture_default_str();
  generate->add_option("--out", out, "Output scenario JSON")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (scenario->parsed()) return cmd_scenario(so, out);
    if (plan_cmd->parsed()) return cmd_plan(so, method, out, no_timing);
    if (compare->parsed()) return cmd_compare(so, methods, format);
    if (check->parsed()) return cmd_check(result_file);
    if (generate->parsed()) return cmd_generate(city, out);
  } catch (const UsageError& e) {
    std::cerr << "stwo: error: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "stwo: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "stwo: error: out of memory\n";
    return 1;
  }
  return 2;
}

}  // namespace stwo::cli
