// Pieces every command shares: scenario loading with overrides, method and
// search options, the usage-error type and number formatting.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "stwo/model/world.hpp"
#include "stwo/search/planners.hpp"
#include "stwo/sweep/sweep.hpp"

namespace stwo::cli {

// Usage errors (exit 2) as opposed to bad input (InputError, exit 1).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a parsed subcommand runs; returns the exit status.
using Action = std::function<int()>;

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

void add_scenario_options(CLI::App& cmd, ScenarioOptions& o);
std::string source_name(const ScenarioOptions& o);

// Loads the scenario, applies the overrides, resolves the UAVs and compiles
// it, checking that every UAV can be planned. The World holds the scenario.
std::unique_ptr<World> load_world(const ScenarioOptions& o);

std::vector<Method> parse_methods(const std::vector<std::string>& names, const std::string& option);

// Search settings of plan and compare (they change effort, never results).
struct SearchArgs {
  double table_memory_mb = PlanOptions{}.table_memory_mb;
  bool no_tables = false;
  double suboptimality = 0;
};

void add_search_options(CLI::App& cmd, SearchArgs& a);
PlanResult plan_with_progress(const World& world, Method method, const std::string& source,
                              const SearchArgs& search);

// "3 jobs", "1 job".
std::string count(long long n, const std::string& one, const std::string& many = "");
std::string fixed(double v, int digits);
// Worker threads: the request, or all cores for 0.
int default_threads(int requested);

// Runs one sweep with progress and a summary line (sweep, reproduce).
int run_one_sweep(const Scenario& base, const SweepSpec& spec, const std::string& dir, int threads,
                  Shard shard, const std::string& label);

// One registration function per command (cli/cmd_*.cpp).
void add_scenario_command(CLI::App& app, Action& action);
void add_plan_command(CLI::App& app, Action& action);
void add_compare_command(CLI::App& app, Action& action);
void add_check_command(CLI::App& app, Action& action);
void add_generate_command(CLI::App& app, Action& action);
void add_sweep_command(CLI::App& app, Action& action);
void add_merge_command(CLI::App& app, Action& action);
void add_reproduce_command(CLI::App& app, Action& action);

}  // namespace stwo::cli
