// Parameter sweeps (the cartesian product of parameter values x seeds x
// methods), resumable, shardable and independent of the thread count, and the
// statistics of their results.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "stwo/model/metrics.hpp"
#include "stwo/model/scenario.hpp"
#include "stwo/search/planners.hpp"

namespace stwo {

// The parameters a sweep may vary; `uavs` regenerates the UAVs.
const std::vector<std::string>& sweep_parameter_names();

struct SweepParam {
  std::string name;
  std::vector<double> values;
};

// "rate_mbps=500,750,1000" -> {rate_mbps, [500, 750, 1000]}; throws InputError
// naming the problem (unknown parameter, empty list, a value of the wrong type).
SweepParam parse_vary(const std::string& text);

// Sets one sweep parameter on a scenario (uavs: the generator's count).
void apply_sweep_param(Scenario& s, const std::string& name, double value);

struct SweepSpec {
  std::vector<SweepParam> vary;  // the first varies slowest; each name at most once
  int seeds = 1;                 // K seeds: first_seed .. first_seed + K - 1
  int first_seed = 1;
  // Draw each job's UAVs from the scenario's uav_generator with the job's seed.
  // False: every job keeps the scenario's own UAV list (one seed only).
  bool regenerate = true;
  std::vector<Method> methods;
};

// A job is one (point, seed): the scenario is built once and every method runs on it.
struct SweepJob {
  int index = 0;
  std::vector<double> point;  // one value per SweepSpec::vary
  int seed = 1;
};
std::vector<SweepJob> sweep_jobs(const SweepSpec& spec);

// The scenario of one job: base, seed, then the point's parameters.
Scenario job_scenario(const Scenario& base, const SweepSpec& spec, const SweepJob& job);

struct Shard {
  int index = 1;  // 1-based
  int count = 1;
};
Shard parse_shard(const std::string& text);  // "2/8"

struct SweepOptions {
  int threads = 1;
  Shard shard;
  // Called after each finished job with (done, total) of this invocation's jobs.
  std::function<void(int, int)> on_progress;
  // Called with one line per damaged job file found (it is run again).
  std::function<void(const std::string&)> on_warning;
};

struct SweepOutcome {
  int jobs_total = 0;    // in this shard
  int jobs_skipped = 0;  // already finished in DIR
  int jobs_run = 0;
};

// Runs the sweep into DIR: DIR/sweep.json (the definition, and what marks a
// directory as a sweep), DIR/jobs/ (one file per finished job, written
// atomically; a rerun skips the valid ones and reruns damaged ones), then
// DIR/runs.csv and DIR/summary.csv from every finished job in DIR. Refuses a
// DIR that holds a different sweep, and a non-empty DIR without sweep.json.
SweepOutcome run_sweep(const Scenario& base, const SweepSpec& spec, const std::string& dir,
                       const SweepOptions& options);

struct MergeOptions {
  bool allow_missing = false;  // merge what is there when jobs are missing
  std::function<void(const std::string&)> on_warning;
};
struct MergeOutcome {
  int jobs_total = 0;
  std::vector<int> missing;  // jobs no input holds (only with allow_missing)
};

// Joins the job files of several sweep directories of one sweep into `out`
// and writes its runs.csv and summary.csv. Reads and validates every input
// first and writes nothing when one is bad, when `out` is one of them, when
// `out` is a non-empty directory that is not a sweep, or (unless
// allow_missing) when a job is in none of them. A job file of `out` itself
// counts as an input, after the others. Damaged job files are skipped with a
// warning.
MergeOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out,
                          const MergeOptions& options = {});

// The rows of one job file (the cells after the job column, one row per
// method) when `text` is the complete file of `job` in `spec`: one row per
// method in order, the job's parameters and seed, numeric metrics, a final
// newline. Otherwise nullopt, with the reason in *why. Never throws on bad text.
using JobRows = std::vector<std::vector<std::string>>;
std::optional<JobRows> parse_job_file(const std::string& text, const SweepSpec& spec, const SweepJob& job,
                                      std::string* why);

// The definition a sweep.json holds (vary, seeds, methods); throws InputError
// naming `what` when it is not one this program wrote.
SweepSpec sweep_spec_from_json(const nlohmann::json& def, const std::string& what);

// Jobs of the sweep in DIR that have no result file (e.g. after merging an
// incomplete set of shards).
std::vector<int> missing_jobs(const std::string& dir);

// Statistics of a sample: mean, sample standard deviation and the half-width
// of the 95 % confidence interval of the mean (Student's t).
struct SampleStats {
  int n = 0;
  double mean = 0, sd = 0, ci95 = 0;
};
SampleStats sample_stats(const std::vector<double>& xs);
double student_t975(int degrees_of_freedom);

}  // namespace stwo
