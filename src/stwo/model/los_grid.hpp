// Line-of-sight queries that scale with the building count: buildings are
// bucketed by their bounding box x0, y0, x1, y1 into a uniform grid, and a
// query visits only the cells the segment's ground projection crosses,
// running the exact per-building test (segment_hits_building) on the
// buildings found there. Same answers as line_of_sight_blocked (tested on
// random worlds), at a cost that grows with the segment's length in cells.
// Cells and bounding boxes are closed and padded, so a segment that only
// touches a building (one point of its boundary: a vertical edge, a roof
// edge) still visits a cell listing it; the exact per-building test decides.
#pragma once

#include <cstdint>
#include <vector>

#include "stwo/model/radio.hpp"

namespace stwo {

class BuildingGrid {
 public:
  explicit BuildingGrid(const std::vector<Building>& buildings);

  // Per-thread scratch: one stamp per building, so that a building spanning
  // several cells is tested once per query.
  class Query {
   public:
    explicit Query(const BuildingGrid& grid) : grid_(grid), seen_(grid.buildings_.size(), 0) {}
    bool blocked(const Point3& p, const Point3& q);

   private:
    const BuildingGrid& grid_;
    std::vector<std::uint32_t> seen_;
    std::uint32_t stamp_ = 0;
  };

  int columns() const { return cols_; }
  int rows() const { return rows_; }

 private:
  // Cell index range [lo, hi] holding coordinate interval [a, b] along one
  // axis, padded by a hair on both sides so that a touch on a cell edge
  // is never lost to rounding: visiting an extra cell costs only time.
  void span(double a, double b, double origin, int count, int& lo, int& hi) const;

  const std::vector<Building>& buildings_;
  double x_origin_ = 0, y_origin_ = 0, cell_ = 1, pad_ = 0;
  int cols_ = 0, rows_ = 0;
  std::vector<std::uint32_t> start_;  // CSR: cell -> first entry in ids_
  std::vector<std::uint32_t> ids_;
};

}  // namespace stwo
