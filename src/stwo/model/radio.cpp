#include "stwo/model/radio.hpp"

#include <algorithm>
#include <cmath>

#include "stwo/model/geometry.hpp"

namespace stwo {

bool segment_hits_box(const Point3& p, const Point3& q, const Building& box) {
  const double origin[3] = {p.x, p.y, p.z};
  const double delta[3] = {q.x - p.x, q.y - p.y, q.z - p.z};
  const double lo[3] = {std::min(box.x0, box.x1), std::min(box.y0, box.y1), box.min_height_m};
  const double hi[3] = {std::max(box.x0, box.x1), std::max(box.y0, box.y1), box.height_m};
  double t_enter = 0.0;
  double t_leave = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (delta[axis] == 0.0) {
      // Parallel to this slab: inside it for the whole segment or never.
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis]) return false;
      continue;
    }
    double t0 = (lo[axis] - origin[axis]) / delta[axis];
    double t1 = (hi[axis] - origin[axis]) / delta[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_leave = std::min(t_leave, t1);
    if (t_enter > t_leave) return false;
  }
  return true;
}

bool segment_hits_building(const Point3& p, const Point3& q, const Building& building) {
  return building.is_polygon() ? segment_hits_prism(p, q, building) : segment_hits_box(p, q, building);
}

bool line_of_sight_blocked(const Point3& uav, const Point3& bs, const std::vector<Building>& buildings) {
  return std::any_of(buildings.begin(), buildings.end(),
                     [&](const Building& b) { return segment_hits_building(uav, bs, b); });
}

// Eq. (3)
double rsrp_dbm(double p0_dbm, double distance_m, bool blocked, double block_loss_db) {
  return p0_dbm - 20.0 * std::log10(std::max(distance_m, 1.0)) - (blocked ? block_loss_db : 0.0);
}

}  // namespace stwo
