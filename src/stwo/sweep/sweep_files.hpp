// Internal to src/stwo/sweep: the on-disk layout of a sweep directory (its
// definition, job files and tables), shared by the runner and merge.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stwo/sweep/sweep.hpp"

namespace stwo::sweep_detail {

[[noreturn]] void fail(const std::string& what);

// Integers as integers, other numbers as the shortest text that reads back.
std::string format_number(double v);
const std::vector<std::string>& metric_columns();
std::vector<double> metric_values(const Metrics& m);

nlohmann::json spec_json(const Scenario& base, const SweepSpec& spec);
nlohmann::json read_json(const std::string& path);
std::string definition_path(const std::string& dir);  // DIR/sweep.json
std::string job_file(const std::string& dir, int job);

// Refuses a path that exists but is not a directory, or a non-empty
// directory without a sweep.json: a sweep never writes into foreign files.
void refuse_foreign_directory(const std::string& dir, const std::string& option);

// Reads DIR/jobs/job-N.csv for `job` when it exists: the rows, or nullopt
// (absent, or damaged: then `warn` gets a line naming the file).
std::optional<JobRows> read_job(const std::string& dir, const SweepSpec& spec, const SweepJob& job,
                                const std::function<void(const std::string&)>& warn, const char* then);

struct Tables {
  std::string runs, summary;
};
// runs.csv and summary.csv of the finished jobs (job index -> rows).
Tables build_tables(const SweepSpec& spec, const std::map<int, JobRows>& jobs);
void write_tables(const std::string& dir, const SweepSpec& spec, const std::map<int, JobRows>& jobs);

}  // namespace stwo::sweep_detail
