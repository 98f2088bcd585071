// Running a sweep (resumable, thread-count independent) and merging shards.
#include "stwo/sweep/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "stwo/io/files.hpp"
#include "stwo/sweep/sweep_files.hpp"

namespace stwo {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sweep_detail;

namespace {

std::string describe_job(const SweepSpec& spec, const SweepJob& job) {
  std::string s = "job " + std::to_string(job.index) + " (";
  for (std::size_t i = 0; i < spec.vary.size(); ++i) s += spec.vary[i].name + "=" + format_number(job.point[i]) + ", ";
  return s + "seed " + std::to_string(job.seed) + ")";
}

std::string run_job(const Scenario& base, const SweepSpec& spec, const SweepJob& job) {
  const Scenario s = job_scenario(base, spec, job);
  const World world(s);
  std::ostringstream out;
  for (Method m : spec.methods) {
    const PlanResult r = plan(world, m);
    const Metrics metrics = compute_metrics(world, r.uavs);
    out << job.index;
    for (double v : job.point) out << ',' << format_number(v);
    out << ',' << job.seed << ',' << method_name(m);
    for (double v : metric_values(metrics)) out << ',' << format_number(v);
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.3f", r.wall_ms);
    out << ',' << wall << ',' << r.expansions << '\n';
  }
  return out.str();
}

std::string job_list(const std::vector<int>& jobs) {
  std::string list;
  for (std::size_t i = 0; i < jobs.size() && i < 10; ++i) list += (i ? ", " : "") + std::to_string(jobs[i]);
  return list + (jobs.size() > 10 ? ", ..." : "");
}

// Refuses a spec that run_sweep cannot run, before anything is written.
void check_spec(const Scenario& base, const SweepSpec& spec) {
  if (spec.seeds < 1) fail("--seeds must be >= 1");
  if (spec.methods.empty()) fail("--methods: give at least one method");
  for (std::size_t i = 0; i < spec.vary.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (spec.vary[i].name == spec.vary[j].name)
        fail("--vary " + spec.vary[i].name + " is given twice; list all its values in one --vary");
  const bool varies_uavs =
      std::any_of(spec.vary.begin(), spec.vary.end(), [](const SweepParam& p) { return p.name == "uavs"; });
  if (!spec.regenerate && (spec.seeds > 1 || varies_uavs))
    fail("--seeds > 1 and --vary uavs draw the UAVs from the generator");
  if (spec.regenerate && !base.uav_generator) {
    if (spec.seeds > 1) fail("--seeds > 1 needs a uav_generator in the scenario");
    if (varies_uavs) fail("--vary uavs needs a uav_generator in the scenario");
  }
}

// Temporary job files of a killed run (write_file_atomic's "NAME.tmp-XXXXXX");
// one sweep directory takes one process at a time, so none is in use.
void remove_stale_temporaries(const std::string& dir, const std::function<void(const std::string&)>& warn) {
  int removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "jobs", ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("job-", 0) == 0 && name.find(".csv.tmp-") != std::string::npos && fs::remove(e.path(), ec))
      ++removed;
  }
  if (removed > 0 && warn)
    warn(dir + "/jobs: removed " + std::to_string(removed) + " temporary file" + (removed > 1 ? "s" : "") +
         " of an interrupted run");
}

}  // namespace

SweepOutcome run_sweep(const Scenario& base, const SweepSpec& spec, const std::string& dir,
                       const SweepOptions& options) {
  check_spec(base, spec);
  const json def = spec_json(base, spec);
  const std::vector<SweepJob> all = sweep_jobs(spec);
  // Check one scenario per point (its first seed) before anything is written
  // or run. Other seeds only move the UAV starts, which the generator keeps
  // valid; a start too far for the horizon still fails at its own job, and the
  // jobs finished by then stay (a rerun resumes).
  const std::vector<double>* last_point = nullptr;
  for (const auto& job : all) {
    if (last_point && job.point == *last_point) continue;
    last_point = &job.point;
    try {
      check_plannable(World(job_scenario(base, spec, job)));
    } catch (const InputError& e) {
      fail(describe_job(spec, job) + ": " + e.what());
    }
  }
  refuse_foreign_directory(dir, "--out");
  const std::string def_path = definition_path(dir);
  if (fs::exists(def_path) && read_json(def_path) != def)
    fail(dir + ": holds a different sweep (sweep.json differs); use another --out");
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "jobs", ec);
  if (ec) fail(dir + ": cannot create the sweep directory (" + ec.message() + ")");
  if (!fs::exists(def_path)) write_file_atomic(def_path, def.dump(2) + "\n");
  remove_stale_temporaries(dir, options.on_warning);

  // Every valid job file counts (also other shards'); a damaged one of this
  // shard is run again.
  std::map<int, JobRows> finished;
  std::vector<const SweepJob*> pending;
  SweepOutcome outcome;
  for (const auto& job : all) {
    const bool mine = job.index % options.shard.count == options.shard.index - 1;
    auto rows = read_job(dir, spec, job, options.on_warning, mine ? "the job is run again" : "skipped");
    if (rows) finished.emplace(job.index, std::move(*rows));
    if (!mine) continue;
    ++outcome.jobs_total;
    if (finished.count(job.index))
      ++outcome.jobs_skipped;
    else
      pending.push_back(&job);
  }
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex mutex;
  std::string error;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= pending.size()) return;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error.empty()) return;
      }
      try {
        const std::string text = run_job(base, spec, *pending[i]);
        std::string why;
        auto rows = parse_job_file(text, spec, *pending[i], &why);
        if (!rows) throw std::logic_error("a job file this program wrote does not read back: " + why);
        write_file_atomic(job_file(dir, pending[i]->index), text);
        std::lock_guard<std::mutex> lock(mutex);
        finished.emplace(pending[i]->index, std::move(*rows));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (error.empty()) error = describe_job(spec, *pending[i]) + ": " + e.what();
        return;
      }
      const int d = ++done;
      if (options.on_progress) {
        std::lock_guard<std::mutex> lock(mutex);
        options.on_progress(d, static_cast<int>(pending.size()));
      }
    }
  };
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(pending.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (!error.empty()) throw InputError(error);
  outcome.jobs_run = done;
  write_tables(dir, spec, finished);
  return outcome;
}

std::vector<int> missing_jobs(const std::string& dir) {
  const std::string path = definition_path(dir);
  const SweepSpec spec = sweep_spec_from_json(read_json(path), path);
  std::vector<int> missing;
  for (const auto& job : sweep_jobs(spec))
    if (!read_job(dir, spec, job, nullptr, "")) missing.push_back(job.index);
  return missing;
}

MergeOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out, const MergeOptions& options) {
  if (dirs.empty()) fail("merge: give at least one sweep directory");
  // Read and check everything first: nothing is written if an input is bad.
  json def;
  for (const auto& d : dirs) {
    refuse_same_file(out, d, "input sweep directory " + d);
    const std::string path = definition_path(d);
    if (!fs::exists(path)) fail(d + ": not a sweep directory (no sweep.json)");
    const json j = read_json(path);
    sweep_spec_from_json(j, path);  // refuse anything but a sweep definition
    if (def.is_null())
      def = j;
    else if (j != def)
      fail(d + ": holds a different sweep than " + dirs.front());
  }
  const SweepSpec spec = sweep_spec_from_json(def, definition_path(dirs.front()));
  refuse_foreign_directory(out, "--out");
  const std::string out_def = definition_path(out);
  if (fs::exists(out_def) && read_json(out_def) != def) fail(out + ": holds a different sweep (sweep.json differs)");

  std::vector<std::string> sources = dirs;
  sources.push_back(out);  // jobs merged into `out` before count too
  std::map<int, JobRows> finished;
  std::map<int, std::string> copies;  // job -> its file's text, as validated
  MergeOutcome outcome;
  for (const auto& job : sweep_jobs(spec)) {
    ++outcome.jobs_total;
    // The first directory that holds a valid copy wins (shards do not overlap).
    for (std::size_t s = 0; s < sources.size(); ++s) {
      auto rows = read_job(sources[s], spec, job, options.on_warning, "skipped");
      if (!rows) continue;
      if (s + 1 < sources.size()) {
        std::string text;
        for (const auto& cells : *rows) {
          text += std::to_string(job.index);
          for (const auto& c : cells) text += ',' + c;
          text += '\n';
        }
        copies.emplace(job.index, std::move(text));
      }
      finished.emplace(job.index, std::move(*rows));
      break;
    }
    if (!finished.count(job.index)) outcome.missing.push_back(job.index);
  }
  if (!outcome.missing.empty() && !options.allow_missing)
    fail("merge: " + std::to_string(outcome.missing.size()) + " of " + std::to_string(outcome.jobs_total) +
         " jobs are in none of the inputs (" + job_list(outcome.missing) +
         "): a shard is missing or unfinished; nothing written (--allow-missing merges the rest)");

  std::error_code ec;
  fs::create_directories(fs::path(out) / "jobs", ec);
  if (ec) fail(out + ": cannot create (" + ec.message() + ")");
  if (!fs::exists(out_def)) write_file_atomic(out_def, def.dump(2) + "\n");
  for (const auto& [job, text] : copies) write_file_atomic(job_file(out, job), text);
  write_tables(out, spec, finished);
  return outcome;
}

}  // namespace stwo
