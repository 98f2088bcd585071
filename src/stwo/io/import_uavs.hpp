// UAVs for an imported city: a uav_generator whose goals lie in the largest
// connected free region (passable: no building, no coverage hole), drawing
// starts anywhere on the grid that reach their goal within the horizon.
#pragma once

#include <cstdint>

#include "stwo/model/scenario.hpp"

namespace stwo {

class World;

struct UavPlacement {
  int count = 10;
  std::uint64_t seed = 1;
  int goals = 1;             // distinct goal nodes, UAV u flies to goal u mod K
  int departure_window = 0;  // departures uniform in [0, W]
  double rate_mbps = 1000.0;
};

// Sets scenario.uav_generator and draws scenario.uavs from it (deterministic
// in the seed), so that `--uavs N` / `--seed S` on any command redraw them
// the same way; `world` is compiled from `scenario`. Throws InputError when
// the city leaves too little free space.
void place_uavs(Scenario& scenario, const World& world, const UavPlacement& placement);

}  // namespace stwo
