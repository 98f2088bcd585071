// A sweep directory on disk: sweep.json, validated job files, runs.csv and
// summary.csv.
#include "stwo/sweep/sweep_files.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "stwo/io/files.hpp"
#include "stwo/io/scenario_io.hpp"

namespace stwo {

namespace fs = std::filesystem;
using nlohmann::json;

namespace sweep_detail {

void fail(const std::string& what) { throw InputError(what); }

std::string format_number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return json(v).dump();  // shortest text that reads back to the same double
}

const std::vector<std::string>& metric_columns() {
  static const std::vector<std::string> cols = {"peak_load",        "congestion_ratio",   "hotspot_ratio",
                                                "peak_load_bs_agg", "peak_load_agg_core", "avg_rsrp_dbm",
                                                "avg_length_m",     "makespan",           "handovers",
                                                "min_rsrp_dbm",     "below_target_ratio", "mean_flight_steps"};
  return cols;
}

std::vector<double> metric_values(const Metrics& m) {
  auto kind = [&](const char* k) {
    auto it = m.peak_load_by_kind.find(k);
    return it == m.peak_load_by_kind.end() ? 0.0 : it->second;
  };
  return {m.peak_load,
          m.congestion_ratio,
          m.hotspot_ratio,
          kind("bs_agg"),
          kind("agg_core"),
          m.avg_rsrp_dbm,
          m.avg_length_m,
          static_cast<double>(m.makespan),
          static_cast<double>(m.handovers),
          m.min_rsrp_dbm,
          m.below_target_ratio,
          m.mean_flight_steps};
}

json spec_json(const Scenario& base, const SweepSpec& spec) {
  json vary = json::array();
  for (const auto& p : spec.vary) vary.push_back({{"name", p.name}, {"values", p.values}});
  json methods = json::array();
  for (Method m : spec.methods) methods.push_back(method_name(m));
  return {{"schema", "stwo.sweep/1"}, {"scenario", scenario_to_json(base)}, {"vary", vary},
          {"seeds", spec.seeds},      {"first_seed", spec.first_seed},      {"regenerate_uavs", spec.regenerate},
          {"methods", methods}};
}

json read_json(const std::string& path) {
  try {
    return json::parse(read_text_file(path));
  } catch (const json::parse_error& e) {
    throw InputError(path + ": malformed JSON (" + e.what() + ")");
  }
}

std::string definition_path(const std::string& dir) { return (fs::path(dir) / "sweep.json").string(); }

std::string job_file(const std::string& dir, int job) {
  char name[32];
  std::snprintf(name, sizeof name, "job-%06d.csv", job);
  return (fs::path(dir) / "jobs" / name).string();
}

void refuse_foreign_directory(const std::string& dir, const std::string& option) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) fail(option + " " + dir + ": exists and is not a directory");
  if (fs::exists(definition_path(dir), ec)) return;
  if (!fs::is_empty(dir, ec))
    fail(option + " " + dir +
         ": a non-empty directory that is not a sweep (it has no sweep.json); "
         "use a new or empty directory");
}

std::optional<JobRows> read_job(const std::string& dir, const SweepSpec& spec, const SweepJob& job,
                                const std::function<void(const std::string&)>& warn, const char* then) {
  const std::string path = job_file(dir, job.index);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  std::string why;
  std::optional<JobRows> rows;
  try {
    rows = parse_job_file(read_text_file(path), spec, job, &why);
  } catch (const InputError& e) {
    why = e.what();
  }
  if (!rows && warn) warn(path + ": " + why + "; " + then);
  return rows;
}

Tables build_tables(const SweepSpec& spec, const std::map<int, JobRows>& jobs) {
  const auto& metrics = metric_columns();
  Tables t;
  std::ostringstream runs;
  runs << "job";
  for (const auto& p : spec.vary) runs << ',' << p.name;
  runs << ",seed,method";
  for (const auto& m : metrics) runs << ',' << m;
  runs << ",wall_ms,expansions\n";
  for (const auto& [index, rows] : jobs)
    for (const auto& cells : rows) {
      runs << index;
      for (const auto& c : cells) runs << ',' << c;
      runs << '\n';
    }
  t.runs = runs.str();

  // Group by (point, method) in order of first appearance (= job order).
  // parse_job_file guarantees every row has np + 2 + stat columns cells.
  const std::size_t np = spec.vary.size();
  std::vector<std::string> stat_cols = metrics;
  stat_cols.push_back("wall_ms");
  stat_cols.push_back("expansions");
  std::vector<std::string> order;
  std::map<std::string, std::vector<const std::vector<std::string>*>> groups;
  for (const auto& [index, rows] : jobs)
    for (const auto& cells : rows) {
      std::string key;
      for (std::size_t i = 0; i < np; ++i) key += cells[i] + ',';
      key += cells[np + 1];  // method
      if (!groups.count(key)) order.push_back(key);
      groups[key].push_back(&cells);
    }
  std::ostringstream sum;
  for (const auto& p : spec.vary) sum << p.name << ',';
  sum << "method,n";
  for (const auto& m : stat_cols) sum << ',' << m << "_mean," << m << "_sd," << m << "_ci95";
  sum << '\n';
  for (const auto& key : order) {
    const auto& g = groups[key];
    sum << key << ',' << g.size();
    for (std::size_t c = 0; c < stat_cols.size(); ++c) {
      std::vector<double> xs;
      for (const auto* cells : g) xs.push_back(std::strtod((*cells)[np + 2 + c].c_str(), nullptr));
      const SampleStats st = sample_stats(xs);
      // With one sample the spread is undefined: left empty rather than 0.
      sum << ',' << format_number(st.mean) << ',' << (st.n > 1 ? format_number(st.sd) : "") << ','
          << (st.n > 1 ? format_number(st.ci95) : "");
    }
    sum << '\n';
  }
  t.summary = sum.str();
  return t;
}

void write_tables(const std::string& dir, const SweepSpec& spec, const std::map<int, JobRows>& jobs) {
  const Tables t = build_tables(spec, jobs);
  write_file_atomic((fs::path(dir) / "runs.csv").string(), t.runs);
  write_file_atomic((fs::path(dir) / "summary.csv").string(), t.summary);
}

}  // namespace sweep_detail

namespace {

// A number as run_job writes it: strtod reads all of it, or "null" (what a
// non-finite metric becomes).
bool is_number_cell(const std::string& cell) {
  if (cell == "null") return true;
  if (cell.empty() || cell.size() > 64) return false;
  char* end = nullptr;
  (void)std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size();
}

}  // namespace

std::optional<JobRows> parse_job_file(const std::string& text, const SweepSpec& spec, const SweepJob& job,
                                      std::string* why) {
  auto bad = [&](const std::string& reason) -> std::optional<JobRows> {
    if (why) *why = reason;
    return std::nullopt;
  };
  if (text.empty()) return bad("empty job file");
  if (text.back() != '\n') return bad("truncated job file (no final newline)");
  const std::size_t np = spec.vary.size();
  const std::size_t cells_per_row = np + 2 + sweep_detail::metric_columns().size() + 2;
  JobRows rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::string where = "line " + std::to_string(rows.size() + 1);
    if (rows.size() == spec.methods.size()) return bad(where + ": more rows than the sweep's methods");
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');
    if (cell != std::to_string(job.index)) return bad(where + ": not a row of job " + std::to_string(job.index));
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (cells.size() != cells_per_row)
      return bad(where + ": " + std::to_string(cells.size() + 1) + " columns, expected " +
                 std::to_string(cells_per_row + 1));
    for (std::size_t i = 0; i < np; ++i)
      if (cells[i] != sweep_detail::format_number(job.point[i]))
        return bad(where + ": " + spec.vary[i].name + " is " + cells[i] + ", not the job's " +
                   sweep_detail::format_number(job.point[i]));
    if (cells[np] != std::to_string(job.seed)) return bad(where + ": not the job's seed " + std::to_string(job.seed));
    const std::string method = method_name(spec.methods[rows.size()]);
    if (cells[np + 1] != method) return bad(where + ": method " + cells[np + 1] + ", expected " + method);
    for (std::size_t c = np + 2; c < cells.size(); ++c)
      if (!is_number_cell(cells[c])) return bad(where + ": column " + std::to_string(c + 2) + " is not a number");
    rows.push_back(std::move(cells));
  }
  if (rows.size() != spec.methods.size())
    return bad(std::to_string(rows.size()) + " of " + std::to_string(spec.methods.size()) + " method rows");
  return rows;
}

SweepSpec sweep_spec_from_json(const json& def, const std::string& what) {
  try {
    if (!def.is_object() || def.at("schema") != "stwo.sweep/1")
      throw InputError(what + ": not a stwo sweep definition");
    SweepSpec spec;
    for (const auto& p : def.at("vary")) {
      SweepParam param{p.at("name").get<std::string>(), p.at("values").get<std::vector<double>>()};
      if (param.values.empty()) throw InputError(what + ": vary " + param.name + " has no values");
      spec.vary.push_back(std::move(param));
    }
    spec.seeds = def.at("seeds").get<int>();
    spec.first_seed = def.at("first_seed").get<int>();
    spec.regenerate = def.at("regenerate_uavs").get<bool>();
    for (const auto& m : def.at("methods")) {
      const auto method = parse_method(m.get<std::string>());
      if (!method) throw InputError(what + ": unknown method " + m.dump());
      spec.methods.push_back(*method);
    }
    // Bounds that keep the job enumeration small and its indices in range.
    double jobs = spec.seeds;
    for (const auto& p : spec.vary) jobs *= static_cast<double>(p.values.size());
    if (spec.seeds < 1 || spec.methods.empty() || jobs > 1e6 || spec.first_seed < 0 || spec.first_seed > 1'000'000'000)
      throw InputError(what + ": not a stwo sweep definition (bad seeds, methods or size)");
    return spec;
  } catch (const json::exception& e) {
    throw InputError(what + ": not a stwo sweep definition (" + e.what() + ")");
  }
}

}  // namespace stwo
