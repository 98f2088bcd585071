// Radio model: line of sight, RSRP (Eq. 3) and the RSRP deficit C_sig (Eq. 4).
#pragma once

#include "stwo/model/scenario.hpp"

namespace stwo {

struct Point3 {
  double x = 0, y = 0, z = 0;
};

// Exact closed segment-box test (slab method): true when the segment p-q
// shares at least one point with the building box, touching included.
bool segment_hits_box(const Point3& p, const Point3& q, const Building& box);

// The one exact per-building test every line-of-sight query runs: today the
// box test above (buildings are boxes x0..x1 x y0..y1 x 0..height_m). A
// building of another shape plugs in here, keeping x0..y1 as its bounding box
// (BuildingGrid buckets by it).
bool segment_hits_building(const Point3& p, const Point3& q, const Building& building);

// True when any building blocks the straight UAV-BS segment (SPEC §1).
bool line_of_sight_blocked(const Point3& uav, const Point3& bs,
                           const std::vector<Building>& buildings);

// Eq. (3): RSRP = P0 - 20 log10(max(d, 1 m)) - L_block * [blocked].
double rsrp_dbm(double p0_dbm, double distance_m, bool blocked, double block_loss_db);

// Eq. (4): C_sig = max(0, RSRP_tar - RSRP).
double signal_cost(double rsrp_target_dbm, double rsrp);

}  // namespace stwo
