// UAVs for an imported city: starts and goals on passable nodes of the
// largest connected free region, each start within the horizon of its goal.
#pragma once

#include <cstdint>

#include "stwo/model/scenario.hpp"

namespace stwo {

struct UavPlacement {
  int count = 0;
  std::uint64_t seed = 1;
  int goals = 1;             // distinct goal nodes, UAV u flies to goal u mod K
  int departure_window = 0;  // departures uniform in [0, W]
  double rate_mbps = 1000.0;
};

// Fills scenario.uavs (deterministic in the seed); throws InputError when the
// city leaves too little free space.
void place_uavs(Scenario& scenario, const UavPlacement& placement);

}  // namespace stwo
