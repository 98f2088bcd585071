// Parameter sweeps (the cartesian product of parameter values x seeds x
// methods), resumable, shardable and independent of the thread count, and the
// statistics of their results.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stwo/eval/metrics.hpp"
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
};

struct SweepOutcome {
  int jobs_total = 0;    // in this shard
  int jobs_skipped = 0;  // already finished in DIR
  int jobs_run = 0;
};

// Runs the sweep into DIR: DIR/sweep.json (the definition), DIR/jobs/ (one
// file per finished job, written atomically; a rerun skips them), then
// DIR/runs.csv and DIR/summary.csv from every finished job in DIR. Refuses a
// DIR that holds a different sweep.
SweepOutcome run_sweep(const Scenario& base, const SweepSpec& spec, const std::string& dir,
                       const SweepOptions& options);

// Joins the job files of several sweep directories of one sweep into `out`
// and writes its runs.csv and summary.csv.
void merge_sweeps(const std::vector<std::string>& dirs, const std::string& out);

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
