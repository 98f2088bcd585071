// Building outlines as rings of points: the one place exports and the report
// learn a building's shape, so polygon footprints need only extend it.
#pragma once

#include <vector>

#include "stwo/model/scenario.hpp"

namespace stwo {

// The outer ring first, then one ring per hole (open rings: the first point is
// not repeated). A box gives its 4 corners counter-clockwise.
std::vector<std::vector<Point2>> building_rings(const Building& b);

}  // namespace stwo
