#include "commands.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <sys/wait.h>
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
#include "stwo/sweep.hpp"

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

// Loads the scenario, applies the overrides, resolves the UAVs and compiles
// it, checking that every UAV can be planned. The World holds the scenario.
std::unique_ptr<World> load_world(const ScenarioOptions& o) {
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
    // The same setters as sweep parameters, so an override and a --vary of
    // one name change a scenario the same way.
    if (o.uavs) apply_sweep_param(s, "uavs", *o.uavs);
    if (o.seed) s.uav_generator->seed = static_cast<std::uint64_t>(*o.seed);
    if (o.horizon) apply_sweep_param(s, "horizon", *o.horizon);
    if (o.agg_core_gbps) apply_sweep_param(s, "agg_core_gbps", *o.agg_core_gbps);
    if (o.bs_agg_gbps) apply_sweep_param(s, "bs_agg_gbps", *o.bs_agg_gbps);
    if (o.allow_wait) s.motion.allow_wait = true;
    if (regenerate) regenerate_uavs(s);
    resolve_uavs(s);
    if (o.rate_mbps) apply_sweep_param(s, "rate_mbps", *o.rate_mbps);  // generator and every UAV
    auto world = std::make_unique<World>(s);
    check_plannable(*world);
    return world;
  } catch (const InputError& e) {
    throw InputError(source_name(o) + ": " + e.what());
  }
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

// Search settings of plan and compare (they change effort, never results).
struct SearchArgs {
  double table_memory_mb = PlanOptions{}.table_memory_mb;
  bool no_tables = false;
};

void add_search_options(CLI::App& cmd, SearchArgs& a) {
  cmd.add_option("--table-memory-mb", a.table_memory_mb,
                 "Memory for the exact cost-to-go tables; past it the plain heuristic serves")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--no-tables", a.no_tables, "Plain heuristic only: still optimal, far slower (ties may pick other equal-cost paths)");
}

PlanResult plan_with_progress(const World& world, Method method, const std::string& source,
                              const SearchArgs& search) {
  Progress progress("stwo: " + method_name(method));
  PlanOptions options;
  options.table_memory_mb = search.table_memory_mb;
  options.use_tables = !search.no_tables;
  options.on_progress = [&](int done, int total) { progress.update(done, total); };
  try {
    PlanResult r = plan(world, method, options);
    progress.finish();
    if (r.table_fallback)
      std::cerr << "stwo: note: " << method_name(method)
                << ": the exact cost-to-go tables outgrew --table-memory-mb; the plain heuristic "
                   "served instead (same optimality, much slower)\n";
    return r;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

// "3 jobs", "1 job".
std::string count(long long n, const std::string& one, const std::string& many = "") {
  return std::to_string(n) + " " + (n == 1 ? one : many.empty() ? one + "s" : many);
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// --- commands ---------------------------------------------------------------

int cmd_scenario(const ScenarioOptions& so, const std::string& out) {
  const auto world = load_world(so);
  const Scenario& s = world->scenario();
  write_file_atomic(out, scenario_to_json(s).dump(2) + "\n");
  std::cerr << "stwo: wrote " << out << " (" << s.uavs.size() << " UAVs)\n";
  return 0;
}

int cmd_plan(const ScenarioOptions& so, const SearchArgs& search, const std::string& method_text,
             const std::string& out, bool no_timing) {
  const Method method = parse_methods({method_text}, "--method").front();
  const auto loaded = load_world(so);
  const World& world = *loaded;
  const PlanResult r = plan_with_progress(world, method, source_name(so), search);
  const Metrics m = compute_metrics(world, r.uavs);
  write_file_atomic(out, result_to_json(world, r, m, !no_timing).dump() + "\n");
  std::cerr << "stwo plan: " << method_name(method) << ", " << r.uavs.size() << " UAVs in "
            << fixed(r.wall_ms, 1) << " ms, peak load " << fixed(100 * m.peak_load, 2)
            << " %, wrote " << out << "\n";
  return 0;
}

int cmd_compare(const ScenarioOptions& so, const SearchArgs& search,
                const std::vector<std::string>& method_names, const std::string& format) {
  const auto methods = parse_methods(method_names, "--methods");
  const auto loaded = load_world(so);
  const World& world = *loaded;
  const Scenario& s = world.scenario();
  struct Row {
    Method method;
    Metrics metrics;
    PlanResult result;
  };
  std::vector<Row> rows;
  for (Method m : methods) {
    PlanResult r = plan_with_progress(world, m, source_name(so), search);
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
                 "mean_flight_steps,wall_ms,expansions\n";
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
                << ',' << json(m.mean_flight_steps).dump() << ',' << fixed(row.result.wall_ms, 3) << ',' << row.result.expansions << "\n";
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

struct SweepArgs {
  std::vector<std::string> vary;
  int seeds = 1;
  std::vector<std::string> methods = {"vanilla", "signal", "optical", "stwo"};
  int threads = 0;
  std::string shard = "1/1";
};

int default_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

SweepSpec sweep_spec(const SweepArgs& a, const ScenarioOptions& so) {
  SweepSpec spec;
  // UAVs come from the generator when seeds or the UAV count vary, or a seed
  // is asked for; otherwise every job keeps the scenario's own UAV list.
  if (so.seed && *so.seed > 1'000'000'000)
    throw UsageError("--seed: sweeps take seeds up to 1000000000, got " + std::to_string(*so.seed));
  spec.first_seed = so.seed ? static_cast<int>(*so.seed) : 1;
  for (const auto& v : a.vary) {
    try {
      spec.vary.push_back(parse_vary(v));
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
  }
  if (a.seeds < 1) throw UsageError("--seeds must be >= 1, got " + std::to_string(a.seeds));
  spec.seeds = a.seeds;
  spec.methods = parse_methods(a.methods, "--methods");
  const bool varies_uavs = std::any_of(spec.vary.begin(), spec.vary.end(),
                                       [](const SweepParam& p) { return p.name == "uavs"; });
  spec.regenerate = a.seeds > 1 || varies_uavs || so.seed.has_value() || so.uavs.has_value();
  for (std::size_t i = 0; i < spec.vary.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (spec.vary[i].name == spec.vary[j].name)
        throw UsageError("--vary " + spec.vary[i].name + " is given twice; list all its values in one --vary");
  return spec;
}

int run_one_sweep(const Scenario& base, const SweepSpec& spec, const std::string& dir, int threads,
                  Shard shard, const std::string& label) {
  Progress progress("stwo: " + label, "jobs");
  SweepOptions options;
  options.threads = threads;
  options.shard = shard;
  options.on_progress = [&](int done, int total) { progress.update(done, total); };
  const SweepOutcome o = run_sweep(base, spec, dir, options);
  progress.finish();
  std::cerr << "stwo: " << label << ": " << count(o.jobs_run, "job") << " run, " << o.jobs_skipped
            << " already done, " << o.jobs_total << " in this shard; wrote " << dir
            << "/runs.csv and summary.csv\n";
  return 0;
}

int cmd_sweep(const ScenarioOptions& so, const SweepArgs& a, const std::string& out) {
  if (a.vary.empty()) throw UsageError("--vary: give at least one PARAM=v1,v2,...");
  const SweepSpec spec = sweep_spec(a, so);
  Shard shard;
  try {
    shard = parse_shard(a.shard);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  const Scenario base = load_world(so)->scenario();
  return run_one_sweep(base, spec, out, default_threads(a.threads), shard, "sweep");
}

int cmd_merge(const std::vector<std::string>& dirs, const std::string& out) {
  merge_sweeps(dirs, out);
  std::cerr << "stwo: merged " << count(static_cast<long long>(dirs.size()), "sweep directory", "sweep directories")
            << " into " << out << "\n";
  const std::vector<int> missing = missing_jobs(out);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 10; ++i) list += (i ? ", " : "") + std::to_string(missing[i]);
    std::cerr << "stwo: warning: the merged sweep lacks " << count(static_cast<long long>(missing.size()), "job")
              << " (" << list << (missing.size() > 10 ? ", ..." : "")
              << "): a shard is missing or unfinished; runs.csv and summary.csv cover the rest\n";
  }
  return 0;
}

// The paper's evaluation: four sweeps, then figures and REPORT.md (tools/report.py).
int cmd_reproduce(int seeds, int threads, const std::string& out, bool no_figures) {
  if (seeds < 1) throw UsageError("--seeds must be >= 1");
  const Scenario base = load_world(ScenarioOptions{})->scenario();  // the paper's default, as REPORT.md says
  struct Part {
    const char* dir;
    const char* vary;
  };
  // The ablation setting is not stated in the paper: Vanilla's 336 % is 168
  // UAVs on a 50 Gbps link, which fits N = 240 at 1000 Mbps (README).
  const Part parts[] = {{"uavs", "uavs=40,80,120,160,200"},
                        {"rate", "rate_mbps=500,750,1000,1250,1500"},
                        {"capacity", "agg_core_gbps=50,60,70,80,90,100"},
                        {"ablation", "uavs=240"}};
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& part : parts) {
    SweepSpec spec;
    spec.vary.push_back(parse_vary(part.vary));
    spec.seeds = seeds;
    spec.methods.assign(std::begin(kAllMethods), std::end(kAllMethods));
    run_one_sweep(base, spec, out + "/" + part.dir, default_threads(threads), Shard{}, part.dir);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << "stwo: reproduce: sweeps took " << fixed(secs, 1) << " s\n";
  if (no_figures) return 0;
  const char* env = std::getenv("STWO_TOOLS_DIR");
  const std::string tools = env ? env : STWO_TOOLS_DIR;
  // Debian's matplotlib belongs to /usr/bin/python3, which a python3 earlier
  // on PATH (pyenv, conda) may shadow; STWO_PYTHON overrides.
  const char* py_env = std::getenv("STWO_PYTHON");
  const std::string python = py_env                                   ? py_env
                             : std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3"
                                                                          : "python3";
  const std::string cmd = "'" + python + "' '" + tools + "/report.py' '" + out + "'";
  const int raw = std::system(cmd.c_str());
  const int rc = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
  if (rc != 0)
    throw InputError("reproduce: " + python + " " + tools + "/report.py failed (status " +
                     std::to_string(rc) + "); the CSVs are in " + out +
                     ". Figures need python3 with matplotlib (Debian: python3-matplotlib)");
  std::cerr << "stwo: reproduce: wrote " << out << "/REPORT.md and the figures\n";
  return 0;
}

int cmd_generate(const CityOptions& o, const std::string& out) {
  Scenario s;
  try {
    s = generate_city(o);
  } catch (const InputError& e) {
    throw UsageError(e.what());  // every generate input is an option
  }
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
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("stwo: error: ") + e.what() + " (see --help)\n";
  });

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
  SearchArgs search;
  add_search_options(*plan_cmd, search);

  auto* compare = app.add_subcommand("compare", "Run several methods on one scenario, one row each");
  add_scenario_options(*compare, so);
  compare->add_option("--methods", methods, "Comma-separated methods (default: all four)")->delimiter(',');
  compare->add_option("--format", format, "table | json | csv")
      ->check(CLI::IsMember({"table", "json", "csv"}));
  add_search_options(*compare, search);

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

  SweepArgs sweep_args;
  auto* sweep = app.add_subcommand("sweep", "Run a parameter sweep: values x seeds x methods, resumable");
  add_scenario_options(*sweep, so);
  sweep->add_option("--vary", sweep_args.vary,
                    "PARAM=v1,v2,... (repeatable; uavs, rate_mbps, agg_core_gbps, bs_agg_gbps, alpha, "
                    "beta, gamma, theta, k, rsrp_min_dbm, horizon)")
      ->required();
  sweep->add_option("--seeds", sweep_args.seeds, "Seeds 1..K of the UAV generator")->capture_default_str();
  sweep->add_option("--methods", sweep_args.methods, "Comma-separated methods (default: all four)")->delimiter(',');
  sweep->add_option("--threads", sweep_args.threads, "Worker threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  sweep->add_option("--shard", sweep_args.shard, "Run only shard i of n (i/n), e.g. for a job array")->capture_default_str();
  sweep->add_option("--out", out, "Sweep directory (a rerun resumes it)")->required();

  std::vector<std::string> merge_dirs;
  auto* merge = app.add_subcommand("merge", "Join the shards of one sweep into one directory");
  merge->add_option("dirs", merge_dirs, "Sweep directories (shards)")->required();
  merge->add_option("--out", out, "Merged sweep directory")->required();

  int seeds = 10, threads = 0;
  bool no_figures = false;
  auto* reproduce = app.add_subcommand(
      "reproduce", "Reproduce the paper's evaluation on the default scenario: sweeps, Table II, Figures 2-4, REPORT.md");
  reproduce->add_option("--seeds", seeds, "Seeds per point")->capture_default_str();
  reproduce->add_option("--threads", threads, "Worker threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  reproduce->add_flag("--no-figures", no_figures, "Write the CSVs only");
  reproduce->add_option("--out", out, "Output directory")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (scenario->parsed()) return cmd_scenario(so, out);
    if (plan_cmd->parsed()) return cmd_plan(so, search, method, out, no_timing);
    if (compare->parsed()) return cmd_compare(so, search, methods, format);
    if (check->parsed()) return cmd_check(result_file);
    if (generate->parsed()) return cmd_generate(city, out);
    if (sweep->parsed()) return cmd_sweep(so, sweep_args, out);
    if (merge->parsed()) return cmd_merge(merge_dirs, out);
    if (reproduce->parsed()) return cmd_reproduce(seeds, threads, out, no_figures);
  } catch (const UsageError& e) {
    std::cerr << "stwo: error: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "stwo: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "stwo: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {  // file-system and other unexpected failures
    std::cerr << "stwo: error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace stwo::cli
