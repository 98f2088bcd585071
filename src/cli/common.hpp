// Pieces every command shares: the scenario and search options as CLI11
// options, progress, number formatting, the commands' registration.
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
#include "stwo/run/options.hpp"
#include "stwo/run/plan_run.hpp"
#include "stwo/run/world_setup.hpp"
#include "stwo/search/planners.hpp"
#include "stwo/sweep/sweep.hpp"

namespace stwo::cli {

// Shared with the Python module (src/stwo/run): usage errors (exit 2, as
// opposed to bad input, InputError, exit 1), scenario overrides, method lists,
// search settings.
using run::check_memory;
using run::compile_world;
using run::load_world;
using run::paper_method_names;
using run::parse_methods;
using run::report_warnings;
using run::resolve_table_memory;
using run::ScenarioOptions;
using run::SearchArgs;
using run::source_name;
using run::split_list;
using run::unknown_item;
using run::UsageError;

// What a parsed subcommand runs; returns the exit status.
using Action = std::function<int()>;

void add_scenario_options(CLI::App& cmd, ScenarioOptions& o);
// A CLI11 check for a positive size in MB with a one-line message.
CLI::Validator positive_mb();

// --table-memory-mb, --order, --rounds, --suboptimality, --no-tables, --cost-to-go, --coarse-block.
void add_search_options(CLI::App& cmd, SearchArgs& a);
// run::run_plan with a progress line on a terminal.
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
