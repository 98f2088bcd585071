// One UAV's planned flight: its path in the space-time graph and the BS that
// serves each step. Plain data, read by the metrics (metrics.hpp), written by
// the planners (search/planners.hpp) and the result files (io/result_io.hpp).
#pragma once

#include <cstdint>
#include <vector>

namespace stwo {

struct UavPlan {
  int id = 0;
  double rate_mbps = 0;
  int departure = 0;
  int arrival = 0;
  std::vector<int> nodes;
  std::vector<int> serving;
  double length_m = 0;
  double cost = 0;
  // A lower bound on this UAV's optimum under the load it saw, proven by its
  // search (SearchResult::bound); cost <= (1 + suboptimality) * bound.
  double bound = 0;
  std::int64_t expansions = 0;
};

}  // namespace stwo
