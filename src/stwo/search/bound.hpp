// A certified lower bound on the PeakLoad of every plan of a scenario's UAVs
// (docs/BEYOND.md, `stwo bound`): no choice of legal paths within the horizon and of
// eligible serving BSs has max_{l,t} U_l(t) below it.
#pragma once

#include <string>

#include "stwo/model/world.hpp"

namespace stwo {

struct PeakLoadBound {
  double peak_load_lower_bound = 0;  // Z, as a ratio (1.0 = 100 %)
  int at_step = 0;                   // the step t whose relaxation gives Z
  int uavs_flying = 0;               // UAVs certainly airborne at that step
  bool tree_backhaul = true;         // backhaul paths form a forest (exact flow model)
  std::string how;                   // one line for a reader
};

// The time-slice flow relaxation, maximised over t (proof in bound.cpp).
// Throws InputError like plan() when a UAV cannot be planned.
PeakLoadBound peak_load_lower_bound(const World& world);

}  // namespace stwo
