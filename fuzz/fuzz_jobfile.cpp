// libFuzzer harness (c): sweep job files (parse_job_file) and, for accepted
// ones, the runs.csv/summary.csv builder that resume and merge run on them.
// The first byte picks the job of a fixed sweep; the rest is the file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "stwo/sweep/sweep.hpp"
#include "stwo/sweep/sweep_files.hpp"

namespace {

const stwo::SweepSpec& fixed_spec() {
  static const stwo::SweepSpec spec = [] {
    stwo::SweepSpec s;
    s.vary = {stwo::parse_vary("uavs=4,5"), stwo::parse_vary("rate_mbps=800,1500")};
    s.seeds = 2;
    s.methods = {stwo::Method::Vanilla, stwo::Method::Stwo};
    return s;
  }();
  return spec;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stwo;
  if (size == 0) return 0;
  const auto jobs = sweep_jobs(fixed_spec());
  const SweepJob& job = jobs[data[0] % jobs.size()];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::string why;
  const auto rows = parse_job_file(text, fixed_spec(), job, &why);
  if (!rows) {
    if (why.empty()) std::abort();  // a refusal must say why
    return 0;
  }
  std::map<int, JobRows> finished{{job.index, *rows}};
  const auto tables = sweep_detail::build_tables(fixed_spec(), finished);
  std::size_t lines = 0;
  for (char c : tables.runs) lines += c == '\n';
  if (lines != 1 + fixed_spec().methods.size()) {
    std::fprintf(stderr, "fuzz invariant violated: runs.csv has %zu lines\n", lines);
    std::abort();
  }
  return 0;
}
