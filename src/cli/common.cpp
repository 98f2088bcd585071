#include "common.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "progress.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/sweep/sweep.hpp"
#include "stwo/io/json_file.hpp"
#include "stwo/io/known_fields.hpp"
#include "stwo/io/scenario_io.hpp"
#include "stwo/model/generator.hpp"
#include "stwo/model/validate.hpp"

namespace stwo::cli {

void add_scenario_options(CLI::App& cmd, ScenarioOptions& o) {
  cmd.add_option("--scenario", o.file, "Scenario JSON file (default: the embedded paper scenario)");
  cmd.add_option("--uavs", o.uavs, "Regenerate N UAVs from the scenario's uav_generator");
  cmd.add_option("--seed", o.seed, "Seed of the UAV generator (regenerates the UAVs)");
  cmd.add_option("--rate-mbps", o.rate_mbps, "Traffic rate of every UAV, Mbps");
  cmd.add_option("--agg-core-gbps", o.agg_core_gbps, "Capacity of every agg_core link, Gbps");
  cmd.add_option("--bs-agg-gbps", o.bs_agg_gbps, "Capacity of every bs_agg link, Gbps");
  cmd.add_option("--horizon", o.horizon, "Most steps a UAV may take (motion.horizon)");
  cmd.add_flag("--allow-wait", o.allow_wait, "Let UAVs wait in place (motion.allow_wait)");
  cmd.add_option("--handover-cost", o.handover_cost,
                 "Cost added per change of serving BS (cost.handover_cost; the serving BS becomes a choice)");
  cmd.add_flag("--own-traffic", o.own_traffic,
               "Count each UAV's own rate in the load it plans against (cost.count_own_traffic)");
  cmd.add_flag("--strict", o.strict, "Treat warnings (unknown fields, an unused uav_generator.count) as errors");
  cmd.add_option("--memory-mb", o.memory_mb, "Refuse runs estimated to need more memory (default: 75 % of physical)")
      ->check(positive_mb());
}

CLI::Validator positive_mb() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (end == v.c_str() || *end != '\0' || !(x > 0) || !std::isfinite(x))
          return "must be a positive number of MB, got " + v;
        return "";
      },
      "MB > 0");
}

void report_warnings(const std::string& file, const std::vector<std::string>& warnings, bool strict) {
  if (warnings.empty()) return;
  if (strict)
    throw InputError(file + ": " + warnings.front() +
                     (warnings.size() > 1 ? " (and " + std::to_string(warnings.size() - 1) + " more)" : "") +
                     " [--strict]");
  for (const auto& w : warnings) std::cerr << "stwo: warning: " << file << ": " << w << "\n";
}

void check_memory(const Scenario& s, const Workload& w, const std::optional<double>& memory_mb) {
  require_memory(estimate_memory(s, w), memory_mb ? *memory_mb : default_memory_limit_mb());
}

namespace {
// The scenario of --scenario, its unknown fields reported (or refused).
Scenario read_scenario(const ScenarioOptions& o) {
  if (o.file.empty()) return default_scenario();
  const nlohmann::json j = read_json_file(o.file);
  Scenario s;
  try {
    s = scenario_from_json(j);
  } catch (const InputError& e) {
    throw InputError(o.file + ": " + e.what());
  }
  std::vector<std::string> warnings;
  for (const auto& u : unknown_scenario_fields(j)) warnings.push_back(u.message());
  const bool regenerates = o.uavs || o.seed;
  if (!regenerates && s.uav_generator && !s.uavs.empty() &&
      static_cast<std::size_t>(s.uav_generator->count) != s.uavs.size())
    warnings.push_back("uav_generator.count is " + std::to_string(s.uav_generator->count) + " but uavs lists " +
                       std::to_string(s.uavs.size()) +
                       " UAVs: the uavs list is planned (the generator draws only with --uavs or --seed, or "
                       "when \"uavs\" is absent)");
  report_warnings(o.file, warnings, o.strict);
  return s;
}
}  // namespace

std::string source_name(const ScenarioOptions& o) { return o.file.empty() ? std::string("default scenario") : o.file; }

std::unique_ptr<World> load_world(const ScenarioOptions& o) {
  return compile_world(read_scenario(o), o, source_name(o));
}

std::unique_ptr<World> compile_world(Scenario s, const ScenarioOptions& o, const std::string& source) {
  if (o.uavs && *o.uavs <= 0) throw UsageError("--uavs must be positive, got " + std::to_string(*o.uavs));
  if (o.seed && *o.seed < 0) throw UsageError("--seed must be >= 0");
  if (o.rate_mbps && !(*o.rate_mbps > 0 && std::isfinite(*o.rate_mbps)))
    throw UsageError("--rate-mbps must be a positive number");
  if (o.agg_core_gbps && !(*o.agg_core_gbps > 0 && std::isfinite(*o.agg_core_gbps)))
    throw UsageError("--agg-core-gbps must be a positive number");
  if (o.bs_agg_gbps && !(*o.bs_agg_gbps > 0 && std::isfinite(*o.bs_agg_gbps)))
    throw UsageError("--bs-agg-gbps must be a positive number");
  if (o.horizon && *o.horizon <= 0) throw UsageError("--horizon must be positive");
  if (o.handover_cost && !(*o.handover_cost >= 0 && std::isfinite(*o.handover_cost)))
    throw UsageError("--handover-cost must be a number >= 0");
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
    if (o.handover_cost) apply_sweep_param(s, "handover_cost", *o.handover_cost);
    if (o.own_traffic) s.cost.count_own_traffic = true;
    if (regenerate) s.uavs.clear();  // drawn below, after the memory check
    check_memory(s, o.workload, o.memory_mb);
    if (regenerate) regenerate_uavs(s);
    resolve_uavs(s);
    if (o.rate_mbps) apply_sweep_param(s, "rate_mbps", *o.rate_mbps);  // generator and every UAV
    auto world = std::make_unique<World>(s);
    check_plannable(*world);
    return world;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

std::vector<std::string> split_list(const std::vector<std::string>& values, const std::string& option) {
  std::vector<std::string> items;
  for (const std::string& v : values) {
    std::size_t start = 0, place = 1;
    for (;; ++place) {
      const std::size_t comma = v.find(',', start);
      const std::string item = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (item.empty())
        throw UsageError(option + ": item " + std::to_string(place) + " of \"" + v +
                         "\" is empty; separate the names by single commas");
      items.push_back(item);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return items;
}

std::string unknown_item(const std::string& option, const std::string& what, const std::string& item,
                         const std::vector<std::string>& known) {
  std::string expected;
  for (std::size_t i = 0; i < known.size(); ++i)
    expected += (i == 0 ? "" : i + 1 == known.size() ? " or " : ", ") + known[i];
  const std::string near = nearest_name(item, known);
  return option + ": unknown " + what + " \"" + item + "\"" + (near.empty() ? "" : "; did you mean " + near + "?") +
         " (expected " + expected + ")";
}

std::vector<std::string> paper_method_names() {
  std::vector<std::string> out;
  for (Method m : kPaperMethods) out.push_back(method_name(m));
  return out;
}

std::vector<Method> parse_methods(const std::vector<std::string>& names, const std::string& option) {
  std::vector<Method> out;
  std::vector<std::string> known;
  for (const MethodInfo& i : kMethods) known.emplace_back(i.name);
  for (const auto& n : split_list(names, option)) {
    auto m = parse_method(n);
    if (!m) throw UsageError(unknown_item(option, "method", n, known));
    out.push_back(*m);
  }
  if (out.empty()) throw UsageError(option + ": give at least one method");
  return out;
}

void add_search_options(CLI::App& cmd, SearchArgs& a) {
  cmd.add_option("--table-memory-mb", a.table_memory_mb,
                 "Memory for the exact cost-to-go tables; past it the plain heuristic serves "
                 "(default: half of --memory-mb)")
      ->check(positive_mb());
  cmd.add_option("--order", a.order,
                 "Sequential planning order: given | longest-first | shortest-first | random:S "
                 "(longest = static shortest flight distance; results keep the scenario's order)")
      ->capture_default_str();
  cmd.add_option("--rounds", a.rounds, "nc: most negotiated-congestion rounds")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--suboptimality", a.suboptimality,
                 "EPS >= 0: every UAV's cost within (1 + EPS) of its optimum given the load it saw "
                 "(0: exact); the result records uavs[k].bound")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd.add_flag("--no-tables", a.no_tables,
               "Plain heuristic only: still optimal, far slower (ties may pick other equal-cost paths)");
  cmd.add_option("--cost-to-go", a.cost_to_go,
                 "Exact bound of the load-aware searches: auto (per UAV, the cheapest), tables (one per goal), "
                 "regions (one per UAV, over the states a path of at most the static path's cost can visit) or "
                 "coarse (coupled block tables pruning an exact DP; for large grids); all optimal")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "tables", "regions", "coarse"}));
  cmd.add_option("--coarse-block", a.coarse_block,
                 "Block side K (nodes) of the coarse tables; 0 picks it from the grid's side")
      ->capture_default_str()
      ->check(CLI::Range(0, 64));
}

SearchArgs resolve_table_memory(SearchArgs search, const ScenarioOptions& so) {
  if (!search.table_memory_mb)
    search.table_memory_mb = 0.5 * (so.memory_mb ? *so.memory_mb : default_memory_limit_mb());
  return search;
}

PlanResult plan_with_progress(const World& world, Method method, const std::string& source, const SearchArgs& search) {
  Progress progress("stwo: " + method_name(method));
  PlanOptions options;
  options.table_memory_mb = search.table_memory_mb.value_or(PlanOptions{}.table_memory_mb);
  options.use_tables = !search.no_tables;
  options.cost_to_go = search.cost_to_go == "tables"    ? PlanOptions::CostToGo::Tables
                       : search.cost_to_go == "regions" ? PlanOptions::CostToGo::Regions
                       : search.cost_to_go == "coarse"  ? PlanOptions::CostToGo::Coarse
                                                        : PlanOptions::CostToGo::Auto;
  options.coarse_block = search.coarse_block;
  const auto order = parse_order(search.order);
  if (!order)
    throw UsageError("--order: expected given, longest-first, shortest-first or random:S, got \"" + search.order +
                     "\"");
  options.order = *order;
  options.nc_rounds = search.rounds;
  options.suboptimality = search.suboptimality;
  options.on_progress = [&](int done, int total) { progress.update(done, total); };
  if (method == Method::Nc) {
    // Round 0 is the STWO plan (on_progress); each later round re-plans every
    // UAV once, in the planning order (on_replan).
    const int uavs = std::max<int>(1, static_cast<int>(world.scenario().uavs.size()));
    const std::string rounds = std::to_string(search.rounds);
    progress.set_label("stwo: nc round 0/" + rounds);
    auto replans = std::make_shared<long long>(0);
    options.on_replan = [&progress, replans, uavs, rounds](int, const LoadState&, double,
                                                           const std::vector<std::vector<double>>&, const UavPlan&) {
      const long long n = (*replans)++;
      const int in_round = static_cast<int>(n % uavs) + 1;
      if (in_round == 1) progress.set_label("stwo: nc round " + std::to_string(n / uavs + 1) + "/" + rounds);
      progress.update(in_round, uavs);
    };
  }
  const bool handover = world.scenario().cost.handover_cost > 0;
  if (handover && options.cost_to_go == PlanOptions::CostToGo::Regions && uses_load_feedback(method) &&
      options.use_tables) {
    std::cerr << "stwo: note: method " << method_name(method)
              << ": --cost-to-go regions is not used with cost.handover_cost > 0 (a region's bound ignores "
                 "handovers); the goal tables serve instead\n";
    options.cost_to_go = PlanOptions::CostToGo::Tables;
  }
  if (handover && options.cost_to_go == PlanOptions::CostToGo::Coarse && uses_load_feedback(method))
    throw UsageError(
        "--cost-to-go coarse: not available with cost.handover_cost > 0 (its DP keeps no serving BS "
        "in the state); use --cost-to-go auto or tables");
  if (options.cost_to_go == PlanOptions::CostToGo::Coarse && search.no_tables)
    throw UsageError("--cost-to-go coarse: not available with --no-tables (it is a cost-to-go table option)");
  if (uses_load_feedback(method) && options.use_tables && options.cost_to_go != PlanOptions::CostToGo::Regions &&
      !coarse_serves(world, options)) {
    // Said before the work, not after it: a cut table can make a run hours long.
    const EngineMemory need = engine_memory_bytes(world, method, options);
    if (need.tables > options.table_memory_mb * 1024.0 * 1024.0)
      std::cerr << "stwo: note: method " << method_name(method) << ": the exact cost-to-go tables of "
                << count(need.table_goals, "goal") << " may need up to " << human_bytes(need.tables)
                << " (every step of the horizon), more than --table-memory-mb ("
                << human_bytes(options.table_memory_mb * 1024.0 * 1024.0)
                << "); past it they are cut and later steps use the flat bound (still optimal, much slower)\n";
  }
  try {
    PlanResult r = plan(world, method, options);
    progress.finish();
    if (r.tables_truncated && !r.table_fallback)
      std::cerr << "stwo: note: method " << method_name(method)
                << ": the cost-to-go tables were cut to fit --table-memory-mb; later steps use the "
                   "flat bound (same optimality, slower)\n";
    if (r.table_fallback)
      std::cerr << "stwo: note: method " << method_name(method)
                << ": the exact cost-to-go tables outgrew --table-memory-mb; the plain heuristic "
                   "served instead (same optimality, much slower)\n";
    return r;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

std::string count(long long n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many.empty() ? one + "s" : many);
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

int default_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

}  // namespace stwo::cli
