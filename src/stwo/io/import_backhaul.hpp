// Optical backhaul of imported base stations: a CSV "bs,agg" or a
// deterministic k-means of BS positions; one BS-AGG link per BS and one
// AGG-Core link per AGG.
#pragma once

#include <string>
#include <vector>

#include "stwo/model/scenario.hpp"

namespace stwo {

struct BackhaulOptions {
  std::string file;  // CSV bs,agg (header optional); empty: k-means
  int aggs = 0;      // k-means clusters; 0: min(3, number of BSs)
  double bs_agg_gbps = 50.0;
  double agg_core_gbps = 100.0;
};

// Cluster of each point: Lloyd's iterations from a farthest-point start at
// point 0; ties go to the lower cluster. Deterministic.
std::vector<int> kmeans(const std::vector<Point2>& points, int k);

// Fills `links` and each BS's backhaul (["BS-AGG", "AGG-CORE"]).
void attach_backhaul(std::vector<BaseStation>& stations, std::vector<Link>& links, const BackhaulOptions& o);

}  // namespace stwo
