// Radio model: line of sight, RSRP (Eq. 3) and the RSRP deficit C_sig (Eq. 4).
#pragma once

#include <algorithm>

#include "stwo/model/scenario.hpp"

namespace stwo {

struct Point3 {
  double x = 0, y = 0, z = 0;
};

// Exact closed segment-box test (slab method): true when the segment p-q
// shares at least one point with the building box, touching included. The box
// spans [min_height_m, height_m] in z (a polygon building: its bounding box).
bool segment_hits_box(const Point3& p, const Point3& q, const Building& box);

// The one per-building LOS test: the box test for boxes, the exact
// segment-prism test (stwo/model/geometry.hpp) for polygon footprints. BuildingGrid (los_grid.hpp)
// buckets by x0..y1, which a polygon keeps as its bounding box.
bool segment_hits_building(const Point3& p, const Point3& q, const Building& building);

// True when any building blocks the straight UAV-BS segment (docs/MODEL.md).
bool line_of_sight_blocked(const Point3& uav, const Point3& bs, const std::vector<Building>& buildings);

// Eq. (3): RSRP = P0 - 20 log10(max(d, 1 m)) - L_block * [blocked].
double rsrp_dbm(double p0_dbm, double distance_m, bool blocked, double block_loss_db);

// Eq. (4): C_sig = max(0, RSRP_tar - RSRP). Inline: the planners' inner loops call it per eligible BS.
inline double signal_cost(double rsrp_target_dbm, double rsrp) { return std::max(0.0, rsrp_target_dbm - rsrp); }

}  // namespace stwo
