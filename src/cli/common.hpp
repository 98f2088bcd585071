// Pieces every command shares: scenario loading with overrides, method and
// search options, the usage-error type and number formatting.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "stwo/model/world.hpp"
#include "stwo/search/memory_estimate.hpp"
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
  std::optional<double> handover_cost;  // --handover-cost (cost.handover_cost)
  bool own_traffic = false;             // --own-traffic (cost.count_own_traffic)
  bool strict = false;                  // --strict: warnings (unknown fields, ...) are errors
  std::optional<double> memory_mb;      // --memory-mb; unset: 75 % of physical memory
  Workload workload;                    // what the command does, for the memory estimate
};

void add_scenario_options(CLI::App& cmd, ScenarioOptions& o);
std::string source_name(const ScenarioOptions& o);

// Loads the scenario, applies the overrides, resolves the UAVs and compiles
// it, checking that every UAV can be planned. The World holds the scenario.
std::unique_ptr<World> load_world(const ScenarioOptions& o);
// The same for a scenario already in memory (the Python module); errors are
// prefixed with `source`. o.file is not read.
std::unique_ptr<World> compile_world(Scenario s, const ScenarioOptions& o, const std::string& source);

// Prints each warning as "stwo: warning: FILE: ...", or with --strict throws
// the first as an InputError (exit 1).
void report_warnings(const std::string& file, const std::vector<std::string>& warnings, bool strict);
// Refuses (InputError) a world the memory estimate says will not fit.
void check_memory(const Scenario& s, const Workload& w, const std::optional<double>& memory_mb);
// A CLI11 check for a positive size in MB with a one-line message.
CLI::Validator positive_mb();

// Method names, each value of the option a comma-separated list (split_list);
// an unknown one is named with the nearest known name.
// The paper's four method names, the default of --methods.
std::vector<std::string> paper_method_names();
std::vector<Method> parse_methods(const std::vector<std::string>& names, const std::string& option);

// The comma-separated items of an option's values ("stwo,nc", or several
// values): an empty item ("stwo,,nc", a trailing comma, "") is a UsageError
// naming the option, the value and the item's place.
std::vector<std::string> split_list(const std::vector<std::string>& values, const std::string& option);
// The message for an item that is none of `known`:
// 'OPTION: unknown WHAT "ITEM"; did you mean X? (expected a, b or c)'.
std::string unknown_item(const std::string& option, const std::string& what, const std::string& item,
                         const std::vector<std::string>& known);

// Search settings of plan and compare (they change effort, never results).
struct SearchArgs {
  // --table-memory-mb; unset: half of --memory-mb (resolve_table_memory).
  std::optional<double> table_memory_mb;
  bool no_tables = false;
  std::string cost_to_go = "auto";
  int coarse_block = 0;  // --coarse-block (0: by the grid's side)
  // --order: the sequential methods' planning order (this one changes results).
  std::string order = "given";
  int rounds = PlanOptions{}.nc_rounds;  // --rounds (nc)
  double suboptimality = 0;
};

void add_search_options(CLI::App& cmd, SearchArgs& a);
// The search settings with --table-memory-mb filled in: half of the memory
// limit (--memory-mb, or 75 % of physical memory) when not given.
SearchArgs resolve_table_memory(SearchArgs search, const ScenarioOptions& so);
PlanResult plan_with_progress(const World& world, Method method, const std::string& source, const SearchArgs& search);

// "3 jobs", "1 job".
std::string count(long long n, const std::string& one, const std::string& many = "");
std::string fixed(double v, int digits);
// Worker threads: the request, or all cores for 0.
int default_threads(int requested);

// While alive, SIGINT prints how to resume the sweep in `dir` and exits 130.
class InterruptNotice {
 public:
  explicit InterruptNotice(const std::string& dir);
  ~InterruptNotice();
  InterruptNotice(const InterruptNotice&) = delete;
  InterruptNotice& operator=(const InterruptNotice&) = delete;

 private:
  bool installed_ = false;
};

// Runs one sweep with progress and a summary line (sweep, reproduce).
int run_one_sweep(const Scenario& base, const SweepSpec& spec, const std::string& dir, int threads, Shard shard,
                  const std::string& label);

// One registration function per command (cli/cmd_*.cpp).
void add_scenario_command(CLI::App& app, Action& action);
void add_plan_command(CLI::App& app, Action& action);
void add_compare_command(CLI::App& app, Action& action);
void add_check_command(CLI::App& app, Action& action);
void add_generate_command(CLI::App& app, Action& action);
void add_sweep_command(CLI::App& app, Action& action);
void add_merge_command(CLI::App& app, Action& action);
void add_reproduce_command(CLI::App& app, Action& action);
void add_export_command(CLI::App& app, Action& action);
void add_report_command(CLI::App& app, Action& action);
void add_import_command(CLI::App& app, Action& action);
void add_bound_command(CLI::App& app, Action& action);
void add_methods_command(CLI::App& app, Action& action);
// The method registry as JSON rows (name, label, load_feedback, paper, bookable).
nlohmann::json method_table_json();

}  // namespace stwo::cli
