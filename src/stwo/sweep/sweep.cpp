#include "stwo/sweep/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "stwo/io/files.hpp"
#include "stwo/model/generator.hpp"
#include "stwo/io/scenario_io.hpp"

namespace stwo {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& what) { throw InputError(what); }

bool is_integer_param(const std::string& name) { return name == "uavs" || name == "horizon"; }

std::string format_number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15)
    return std::to_string(static_cast<long long>(v));
  return json(v).dump();  // shortest text that reads back to the same double
}

const std::vector<std::string>& metric_columns() {
  static const std::vector<std::string> cols = {
      "peak_load",      "congestion_ratio", "hotspot_ratio", "peak_load_bs_agg",
      "peak_load_agg_core", "avg_rsrp_dbm", "avg_length_m",  "makespan",
      "handovers",      "min_rsrp_dbm",     "below_target_ratio", "mean_flight_steps"};
  return cols;
}

std::vector<double> metric_values(const Metrics& m) {
  auto kind = [&](const char* k) {
    auto it = m.peak_load_by_kind.find(k);
    return it == m.peak_load_by_kind.end() ? 0.0 : it->second;
  };
  return {m.peak_load,       m.congestion_ratio,        m.hotspot_ratio,
          kind("bs_agg"),    kind("agg_core"),          m.avg_rsrp_dbm,
          m.avg_length_m,    static_cast<double>(m.makespan), static_cast<double>(m.handovers),
          m.min_rsrp_dbm,    m.below_target_ratio,      m.mean_flight_steps};
}

json spec_json(const Scenario& base, const SweepSpec& spec) {
  json vary = json::array();
  for (const auto& p : spec.vary) vary.push_back({{"name", p.name}, {"values", p.values}});
  json methods = json::array();
  for (Method m : spec.methods) methods.push_back(method_name(m));
  return {{"schema", "stwo.sweep/1"},
          {"scenario", scenario_to_json(base)},
          {"vary", vary},
          {"seeds", spec.seeds},
          {"first_seed", spec.first_seed},
          {"regenerate_uavs", spec.regenerate},
          {"methods", methods}};
}

json read_json(const std::string& path) {
  try {
    return json::parse(read_text_file(path));
  } catch (const json::parse_error& e) {
    throw InputError(path + ": malformed JSON (" + e.what() + ")");
  }
}

std::string job_file(const std::string& dir, int job) {
  char name[32];
  std::snprintf(name, sizeof name, "job-%06d.csv", job);
  return (fs::path(dir) / "jobs" / name).string();
}

// The varied parameters of a sweep definition, for the CSV headers.
std::vector<std::string> param_names(const json& def) {
  std::vector<std::string> names;
  for (const auto& p : def.at("vary")) names.push_back(p.at("name").get<std::string>());
  return names;
}

struct Row {
  int job = 0;
  std::vector<std::string> cells;  // as written, after the job column
};

// Reads every job file of DIR, in job order.
std::vector<Row> read_rows(const std::string& dir) {
  std::vector<Row> rows;
  const fs::path jobs = fs::path(dir) / "jobs";
  if (!fs::exists(jobs)) return rows;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(jobs))
    if (e.path().extension() == ".csv" && e.path().filename().string().rfind("job-", 0) == 0)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::istringstream in(read_text_file(f.string()));
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      Row r;
      std::stringstream ss(line);
      std::string cell;
      std::getline(ss, cell, ',');
      r.job = std::atoi(cell.c_str());
      while (std::getline(ss, cell, ',')) r.cells.push_back(cell);
      rows.push_back(std::move(r));
    }
  }
  return rows;
}

void write_tables(const std::string& dir, const json& def) {
  const auto params = param_names(def);
  const auto& metrics = metric_columns();
  const std::vector<Row> rows = read_rows(dir);

  std::ostringstream runs;
  runs << "job";
  for (const auto& p : params) runs << ',' << p;
  runs << ",seed,method";
  for (const auto& m : metrics) runs << ',' << m;
  runs << ",wall_ms,expansions\n";
  for (const auto& r : rows) {
    runs << r.job;
    for (const auto& c : r.cells) runs << ',' << c;
    runs << '\n';
  }
  write_file_atomic((fs::path(dir) / "runs.csv").string(), runs.str());

  // Group by (point, method) in order of first appearance (= job order).
  const std::size_t np = params.size();
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Row*>> groups;
  for (const auto& r : rows) {
    std::string key;
    for (std::size_t i = 0; i < np; ++i) key += r.cells[i] + ',';
    key += r.cells[np + 1];  // method
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  std::ostringstream sum;
  for (const auto& p : params) sum << p << ',';
  sum << "method,n";
  std::vector<std::string> stat_cols = metrics;
  stat_cols.push_back("wall_ms");
  stat_cols.push_back("expansions");
  for (const auto& m : stat_cols) sum << ',' << m << "_mean," << m << "_sd," << m << "_ci95";
  sum << '\n';
  for (const auto& key : order) {
    const auto& g = groups[key];
    sum << key << ',' << g.size();
    for (std::size_t c = 0; c < stat_cols.size(); ++c) {
      std::vector<double> xs;
      for (const Row* r : g) xs.push_back(std::strtod(r->cells[np + 2 + c].c_str(), nullptr));
      const SampleStats st = sample_stats(xs);
      // With one sample the spread is undefined: left empty rather than 0.
      sum << ',' << format_number(st.mean) << ',' << (st.n > 1 ? format_number(st.sd) : "") << ','
          << (st.n > 1 ? format_number(st.ci95) : "");
    }
    sum << '\n';
  }
  write_file_atomic((fs::path(dir) / "summary.csv").string(), sum.str());
}

std::string describe_job(const SweepSpec& spec, const SweepJob& job) {
  std::string s = "job " + std::to_string(job.index) + " (";
  for (std::size_t i = 0; i < spec.vary.size(); ++i)
    s += spec.vary[i].name + "=" + format_number(job.point[i]) + ", ";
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

}  // namespace

const std::vector<std::string>& sweep_parameter_names() {
  static const std::vector<std::string> names = {
      "uavs", "rate_mbps", "agg_core_gbps", "bs_agg_gbps", "alpha", "beta",
      "gamma", "theta",     "k",             "rsrp_min_dbm", "horizon"};
  return names;
}

SweepParam parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    fail("--vary " + text + ": expected PARAM=v1,v2,... (e.g. uavs=40,80,120)");
  SweepParam p;
  p.name = text.substr(0, eq);
  const auto& names = sweep_parameter_names();
  if (std::find(names.begin(), names.end(), p.name) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    fail("--vary " + text + ": unknown parameter \"" + p.name + "\" (known: " + known + ")");
  }
  std::stringstream ss(text.substr(eq + 1));
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v))
      fail("--vary " + text + ": \"" + item + "\" is not a number");
    if (is_integer_param(p.name) && (v != std::floor(v) || v < 1))
      fail("--vary " + text + ": " + p.name + " takes positive integers, got \"" + item + "\"");
    const bool positive = p.name == "rate_mbps" || p.name == "agg_core_gbps" || p.name == "bs_agg_gbps";
    if (positive && !(v > 0)) fail("--vary " + text + ": " + p.name + " must be positive, got " + item);
    if (!positive && p.name != "rsrp_min_dbm" && v < 0)
      fail("--vary " + text + ": " + p.name + " must be >= 0, got " + item);
    p.values.push_back(v);
  }
  if (p.values.empty()) fail("--vary " + text + ": the list of values is empty");
  return p;
}

void apply_sweep_param(Scenario& s, const std::string& name, double v) {
  if (name == "uavs") {
    if (!s.uav_generator) fail("--vary uavs needs a uav_generator in the scenario");
    s.uav_generator->count = static_cast<int>(v);
  } else if (name == "rate_mbps") {
    if (s.uav_generator) s.uav_generator->rate_mbps = v;
    for (auto& u : s.uavs) u.rate_mbps = v;
  } else if (name == "agg_core_gbps" || name == "bs_agg_gbps") {
    const std::string kind = name == "agg_core_gbps" ? "agg_core" : "bs_agg";
    for (auto& l : s.links)
      if (l.kind == kind) l.capacity_gbps = v;
  } else if (name == "alpha") {
    s.cost.alpha = v;
  } else if (name == "beta") {
    s.cost.beta = v;
  } else if (name == "gamma") {
    s.cost.gamma = v;
  } else if (name == "theta") {
    s.cost.theta = v;
  } else if (name == "k") {
    s.cost.k = v;
  } else if (name == "rsrp_min_dbm") {
    s.radio.rsrp_min_dbm = v;
  } else if (name == "horizon") {
    s.motion.horizon = static_cast<int>(v);
  } else {
    fail("unknown sweep parameter \"" + name + "\"");
  }
}

std::vector<SweepJob> sweep_jobs(const SweepSpec& spec) {
  std::vector<SweepJob> jobs;
  std::vector<std::size_t> idx(spec.vary.size(), 0);
  for (;;) {
    std::vector<double> point;
    for (std::size_t i = 0; i < spec.vary.size(); ++i) point.push_back(spec.vary[i].values[idx[i]]);
    for (int seed = spec.first_seed; seed < spec.first_seed + spec.seeds; ++seed)
      jobs.push_back({static_cast<int>(jobs.size()), point, seed});
    // Odometer: the last parameter varies fastest.
    int i = static_cast<int>(spec.vary.size()) - 1;
    while (i >= 0 && ++idx[i] == spec.vary[i].values.size()) idx[i--] = 0;
    if (i < 0) break;
  }
  return jobs;
}

Scenario job_scenario(const Scenario& base, const SweepSpec& spec, const SweepJob& job) {
  Scenario s = base;
  const bool generated = spec.regenerate && s.uav_generator.has_value();
  if (generated) s.uav_generator->seed = static_cast<std::uint64_t>(job.seed);
  for (std::size_t i = 0; i < spec.vary.size(); ++i) apply_sweep_param(s, spec.vary[i].name, job.point[i]);
  if (generated) {
    regenerate_uavs(s);
    for (std::size_t i = 0; i < spec.vary.size(); ++i)  // rates apply to the regenerated UAVs
      if (spec.vary[i].name == "rate_mbps") apply_sweep_param(s, "rate_mbps", job.point[i]);
  }
  return s;
}

Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  char* end = nullptr;
  if (slash != std::string::npos) {
    s.index = static_cast<int>(std::strtol(text.c_str(), &end, 10));
    const bool first_ok = end == text.c_str() + slash;
    s.count = static_cast<int>(std::strtol(text.c_str() + slash + 1, &end, 10));
    if (first_ok && *end == '\0' && s.count >= 1 && s.index >= 1 && s.index <= s.count) return s;
  }
  fail("--shard " + text + ": expected i/n with 1 <= i <= n, e.g. 2/8");
}

SweepOutcome run_sweep(const Scenario& base, const SweepSpec& spec, const std::string& dir,
                       const SweepOptions& options) {
  if (spec.seeds < 1) fail("--seeds must be >= 1");
  if (spec.methods.empty()) fail("--methods: give at least one method");
  for (std::size_t i = 0; i < spec.vary.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (spec.vary[i].name == spec.vary[j].name)
        fail("--vary " + spec.vary[i].name + " is given twice; list all its values in one --vary");
  const bool varies_uavs = std::any_of(spec.vary.begin(), spec.vary.end(),
                                       [](const SweepParam& p) { return p.name == "uavs"; });
  if (!spec.regenerate && (spec.seeds > 1 || varies_uavs))
    fail("--seeds > 1 and --vary uavs draw the UAVs from the generator");
  if (spec.regenerate && !base.uav_generator) {
    if (spec.seeds > 1) fail("--seeds > 1 needs a uav_generator in the scenario");
    if (varies_uavs) fail("--vary uavs needs a uav_generator in the scenario");
  }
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
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "jobs", ec);
  if (ec) fail(dir + ": cannot create the sweep directory (" + ec.message() + ")");
  const std::string def_path = (fs::path(dir) / "sweep.json").string();
  if (fs::exists(def_path)) {
    if (read_json(def_path) != def)
      fail(dir + ": holds a different sweep (sweep.json differs); use another --out");
  } else {
    write_file_atomic(def_path, def.dump(2) + "\n");
  }

  std::vector<const SweepJob*> pending;
  SweepOutcome outcome;
  for (const auto& job : all) {
    if (job.index % options.shard.count != options.shard.index - 1) continue;
    ++outcome.jobs_total;
    if (fs::exists(job_file(dir, job.index))) {
      ++outcome.jobs_skipped;
      continue;
    }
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
        const std::string rows = run_job(base, spec, *pending[i]);
        write_file_atomic(job_file(dir, pending[i]->index), rows);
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
  write_tables(dir, def);
  return outcome;
}

// The parts of a sweep.json that enumerate its jobs; throws InputError naming
// the file when it is not one this program wrote.
static SweepSpec spec_from_file(const std::string& path) {
  const json def = read_json(path);
  try {
    if (def.at("schema") != "stwo.sweep/1") throw InputError(path + ": not a stwo sweep definition");
    SweepSpec spec;
    for (const auto& p : def.at("vary"))
      spec.vary.push_back({p.at("name").get<std::string>(), p.at("values").get<std::vector<double>>()});
    spec.seeds = def.at("seeds").get<int>();
    spec.first_seed = def.at("first_seed").get<int>();
    return spec;
  } catch (const json::exception& e) {
    throw InputError(path + ": not a stwo sweep definition (" + e.what() + ")");
  }
}

std::vector<int> missing_jobs(const std::string& dir) {
  const SweepSpec spec = spec_from_file((fs::path(dir) / "sweep.json").string());
  std::vector<int> missing;
  for (const auto& job : sweep_jobs(spec))
    if (!fs::exists(job_file(dir, job.index))) missing.push_back(job.index);
  return missing;
}

void merge_sweeps(const std::vector<std::string>& dirs, const std::string& out) {
  if (dirs.empty()) fail("merge: give at least one sweep directory");
  json def;
  for (const auto& d : dirs) {
    const std::string path = (fs::path(d) / "sweep.json").string();
    if (!fs::exists(path)) fail(d + ": not a sweep directory (no sweep.json)");
    spec_from_file(path);  // refuse anything but a sweep definition before writing
    const json j = read_json(path);
    if (def.is_null()) def = j;
    else if (j != def) fail(d + ": holds a different sweep than " + dirs.front());
  }
  std::error_code ec;
  fs::create_directories(fs::path(out) / "jobs", ec);
  if (ec) fail(out + ": cannot create (" + ec.message() + ")");
  const std::string out_def = (fs::path(out) / "sweep.json").string();
  if (fs::exists(out_def) && read_json(out_def) != def)
    fail(out + ": holds a different sweep (sweep.json differs)");
  write_file_atomic(out_def, def.dump(2) + "\n");
  for (const auto& d : dirs) {
    const fs::path jobs = fs::path(d) / "jobs";
    if (!fs::exists(jobs)) continue;
    for (const auto& e : fs::directory_iterator(jobs)) {
      if (e.path().extension() != ".csv") continue;
      // The first directory that holds a job wins (shards do not overlap).
      const fs::path target = fs::path(out) / "jobs" / e.path().filename();
      if (!fs::exists(target)) write_file_atomic(target.string(), read_text_file(e.path().string()));
    }
  }
  write_tables(out, def);
}

double student_t975(int df) {
  static const double t[] = {0,      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                             2.262,  2.228,  2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110,
                             2.101,  2.093,  2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
                             2.052,  2.048,  2.045, 2.042};
  if (df <= 0) return 0.0;
  if (df <= 30) return t[df];
  // Cornish-Fisher expansion around the normal quantile: within 1e-3 for df > 30.
  const double z = 1.959963984540054, n = df;
  return z + (z * z * z + z) / (4 * n) + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * n * n);
}

SampleStats sample_stats(const std::vector<double>& xs) {
  SampleStats s;
  s.n = static_cast<int>(xs.size());
  if (s.n == 0) return s;
  double sum = 0;
  for (double x : xs) sum += x;
  s.mean = sum / s.n;
  if (s.n > 1) {
    double ss = 0;
    for (double x : xs) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / (s.n - 1));
    s.ci95 = student_t975(s.n - 1) * s.sd / std::sqrt(static_cast<double>(s.n));
  }
  return s;
}

}  // namespace stwo
