// The paper's default scenario (Table I) with the layout this project chose;
// the README documents the layout and why.
#pragma once

#include "stwo/model/scenario.hpp"

namespace stwo {

// Resolved: the UAV list is generated (120 UAVs, seed 1).
Scenario default_scenario();

}  // namespace stwo
