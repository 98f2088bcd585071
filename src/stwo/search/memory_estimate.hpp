// How much memory a run will take, estimated from the scenario alone before
// anything big is allocated, so that a run that cannot fit is refused at once
// with the estimate (--memory-mb) instead of ending in "out of memory" or the
// kernel's OOM killer. Each term counts the arrays of one data structure; when
// a structure changes (world.hpp, optical.hpp, search.hpp, heuristic.hpp,
// planners.cpp), its term in memory_estimate.cpp changes with it.
#pragma once

#include <string>
#include <vector>

#include "stwo/model/scenario.hpp"

namespace stwo {

// What the command will do with the world.
struct Workload {
  bool searches = true;           // plans (plan, compare, sweep); false: check only re-evaluates
  bool load_aware = true;         // some method reads the link load (keeps cost-to-go tables)
  bool use_tables = true;         // the exact cost-to-go tables (not --no-tables)
  double table_memory_mb = 3072;  // their budget (--table-memory-mb)
  int results_kept = 1;           // plans held at once (compare keeps one per method)
  bool writes_result = true;      // a result file is built as JSON (plan)
  int parallel_jobs = 1;          // worlds planned at once (sweep threads)
};

struct MemoryTerm {
  std::string name;
  double bytes = 0;
};

struct MemoryEstimate {
  std::vector<MemoryTerm> terms;
  double total_bytes() const;
  // "12.4 GB (radio tables 8.1 GB, search arrays 3.0 GB, ...)", largest first.
  std::string describe() const;
};

MemoryEstimate estimate_memory(const Scenario& s, const Workload& w);

// 75 % of the physical memory (the default of --memory-mb), in MB.
double default_memory_limit_mb();

// Throws InputError "needs about ... ; raise --memory-mb ..." when the
// estimate exceeds limit_mb.
void require_memory(const MemoryEstimate& estimate, double limit_mb);

// "1.5 GB", "320 MB", "12 kB".
std::string human_bytes(double bytes);

}  // namespace stwo
