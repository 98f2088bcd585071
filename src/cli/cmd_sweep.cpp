// `stwo sweep` and `stwo merge`: resumable parameter sweeps and their shards.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include "progress.hpp"
#include "stwo/io/files.hpp"
#include "stwo/sweep/sweep.hpp"
#include "stwo/sweep/shard_env.hpp"

#include "common.hpp"

namespace stwo::cli {
namespace {

using nlohmann::json;

struct SweepArgs {
  std::vector<std::string> vary;
  int seeds = 1;
  std::vector<std::string> methods = paper_method_names();
  int threads = 0;
  std::string shard = "1/1";
};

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
  const bool varies_uavs =
      std::any_of(spec.vary.begin(), spec.vary.end(), [](const SweepParam& p) { return p.name == "uavs"; });
  spec.regenerate = a.seeds > 1 || varies_uavs || so.seed.has_value() || so.uavs.has_value();
  for (std::size_t i = 0; i < spec.vary.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (spec.vary[i].name == spec.vary[j].name)
        throw UsageError("--vary " + spec.vary[i].name + " is given twice; list all its values in one --vary");
  return spec;
}

int cmd_sweep(const ScenarioOptions& so, const SweepArgs& a, const std::string& out) {
  if (a.vary.empty()) throw UsageError("--vary: give at least one PARAM=v1,v2,...");
  for (const char* file : {"sweep.json", "runs.csv", "summary.csv"})
    refuse_same_file(out + "/" + file, so.file, "--scenario file", "--out " + out + ":");
  const SweepSpec spec = sweep_spec(a, so);
  Shard shard;
  try {
    shard = a.shard == "auto" ? shard_from_environment() : parse_shard(a.shard);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  const Scenario base = load_world(so)->scenario();
  // Each varied point, before any job draws its UAVs: `--vary uavs=1e9` is
  // refused at once with the estimate, not by the OOM killer.
  const std::vector<SweepJob> jobs = sweep_jobs(spec);
  for (const SweepJob& job : jobs) {
    if (job.seed != spec.first_seed) continue;  // seeds do not change the size
    Scenario point = base;
    try {
      for (std::size_t i = 0; i < spec.vary.size(); ++i) apply_sweep_param(point, spec.vary[i].name, job.point[i]);
    } catch (const InputError&) {
      continue;  // run_sweep refuses the point with its own message
    }
    if (spec.regenerate) point.uavs.clear();
    Workload w = so.workload;
    w.writes_result = false;  // jobs write CSV rows
    w.parallel_jobs = std::min<int>(default_threads(a.threads), static_cast<int>(jobs.size()));
    try {
      check_memory(point, w, so.memory_mb);
    } catch (const InputError& e) {
      throw InputError(source_name(so) + ": sweep job " + std::to_string(job.index) + ": " + e.what());
    }
  }
  return run_one_sweep(base, spec, out, default_threads(a.threads), shard, "sweep");
}

void print_warning(const std::string& line) { std::cerr << "stwo: warning: " << line << "\n"; }

int cmd_merge(const std::vector<std::string>& dirs, const std::string& out, bool allow_missing) {
  MergeOptions options;
  options.allow_missing = allow_missing;
  options.on_warning = print_warning;
  const std::vector<int> missing = merge_sweeps(dirs, out, options).missing;
  std::cerr << "stwo: merged " << count(static_cast<long long>(dirs.size()), "sweep directory", "sweep directories")
            << " into " << out << "\n";
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 10; ++i) list += (i ? ", " : "") + std::to_string(missing[i]);
    std::cerr << "stwo: warning: the merged sweep lacks " << count(static_cast<long long>(missing.size()), "job")
              << " (" << list << (missing.size() > 10 ? ", ..." : "")
              << "): a shard is missing or unfinished; runs.csv and summary.csv cover the rest\n";
  }
  return 0;
}

// This process's command line, shell-quoted, to repeat it in a message.
std::string own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::ostringstream raw;
  raw << in.rdbuf();
  const std::string args = raw.str();
  std::string line;
  for (std::size_t start = 0; start < args.size();) {
    std::size_t end = args.find('\0', start);
    if (end == std::string::npos) end = args.size();
    std::string arg = args.substr(start, end - start), quoted = "'";
    for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789-_=.,/:+@%") == std::string::npos;
    line += (line.empty() ? "" : " ") + (plain ? arg : quoted + "'");
    start = end + 1;
  }
  return line.empty() ? std::string("the same command") : line;
}

// The SIGINT message, built before the handler may need it (a handler may
// only write(2) and _exit(2)).
char g_interrupt_message[8192];
std::size_t g_interrupt_length = 0;
struct sigaction g_previous_sigint {};

extern "C" void on_interrupt(int) {
  ssize_t ignored = ::write(STDERR_FILENO, g_interrupt_message, g_interrupt_length);
  (void)ignored;
  ::_exit(130);
}

}  // namespace

// While a sweep runs, Ctrl-C ends it with exit status 130 and says how to
// resume; finished job files stay (they are written atomically).
InterruptNotice::InterruptNotice(const std::string& dir) {
  const std::string text = "\nstwo: interrupted; the finished jobs are kept in " + dir +
                           "/jobs. To resume, run the same command again:\n  " + own_command_line() + "\n";
  g_interrupt_length = std::min(text.size(), sizeof g_interrupt_message);
  std::memcpy(g_interrupt_message, text.data(), g_interrupt_length);
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  installed_ = ::sigaction(SIGINT, &sa, &g_previous_sigint) == 0;
}

InterruptNotice::~InterruptNotice() {
  if (installed_) ::sigaction(SIGINT, &g_previous_sigint, nullptr);
}

void add_sweep_command(CLI::App& app, Action& action) {
  auto so = std::make_shared<ScenarioOptions>();
  auto a = std::make_shared<SweepArgs>();
  auto out = std::make_shared<std::string>();
  auto* sweep = app.add_subcommand("sweep", "Run a parameter sweep: values x seeds x methods, resumable");
  add_scenario_options(*sweep, *so);
  sweep
      ->add_option("--vary", a->vary,
                   "PARAM=v1,v2,... (repeatable; uavs, rate_mbps, agg_core_gbps, bs_agg_gbps, alpha, "
                   "beta, gamma, theta, k, rsrp_min_dbm, horizon, handover_cost, count_own_traffic)")
      ->required();
  sweep->add_option("--seeds", a->seeds, "Seeds 1..K of the UAV generator")->capture_default_str();
  sweep->add_option("--methods", a->methods,
                    "Comma-separated methods: " + method_names(", ") + " (default: the paper's " +
                        method_names(", ", [](const MethodInfo& i) { return i.paper; }) + ")");
  sweep->add_option("--threads", a->threads, "Worker threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  sweep->add_option("--shard", a->shard, "Run only shard i of n (i/n); auto: from the Slurm job array's variables")
      ->capture_default_str();
  sweep->add_option("--out", *out, "Sweep directory (a rerun resumes it)")->required();
  sweep->callback([&action, so, a, out] { action = [so, a, out] { return cmd_sweep(*so, *a, *out); }; });
}

void add_merge_command(CLI::App& app, Action& action) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto* merge = app.add_subcommand("merge", "Join the shards of one sweep into one directory");
  merge->add_option("dirs", *dirs, "Sweep directories (shards)")->required();
  merge->add_option("--out", *out, "Merged sweep directory")->required();
  auto allow_missing = std::make_shared<bool>(false);
  merge->add_flag("--allow-missing", *allow_missing,
                  "Merge what is there when jobs are missing (a warning lists them)");
  merge->callback([&action, dirs, out, allow_missing] {
    action = [dirs, out, allow_missing] { return cmd_merge(*dirs, *out, *allow_missing); };
  });
}

int run_one_sweep(const Scenario& base, const SweepSpec& spec, const std::string& dir, int threads, Shard shard,
                  const std::string& label) {
  Progress progress("stwo: " + label, "jobs");
  SweepOptions options;
  options.threads = threads;
  options.shard = shard;
  options.on_progress = [&](int done, int total) { progress.update(done, total); };
  options.on_warning = print_warning;
  const InterruptNotice notice(dir);
  const SweepOutcome o = run_sweep(base, spec, dir, options);
  progress.finish();
  std::cerr << "stwo: " << label << ": " << count(o.jobs_run, "job") << " run, " << o.jobs_skipped << " already done, "
            << o.jobs_total << " in this shard; wrote " << dir << "/runs.csv and summary.csv\n";
  return 0;
}

}  // namespace stwo::cli
