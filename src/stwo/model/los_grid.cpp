#include "stwo/model/los_grid.hpp"

#include <algorithm>
#include <cmath>

namespace stwo {

BuildingGrid::BuildingGrid(const std::vector<Building>& buildings) : buildings_(buildings) {
  if (buildings.empty()) return;
  double x0 = std::min(buildings[0].x0, buildings[0].x1), x1 = std::max(buildings[0].x0, buildings[0].x1);
  double y0 = std::min(buildings[0].y0, buildings[0].y1), y1 = std::max(buildings[0].y0, buildings[0].y1);
  double extent_sum = 0;
  for (const auto& b : buildings) {
    x0 = std::min({x0, b.x0, b.x1});
    x1 = std::max({x1, b.x0, b.x1});
    y0 = std::min({y0, b.y0, b.y1});
    y1 = std::max({y1, b.y0, b.y1});
    extent_sum += std::abs(b.x1 - b.x0) + std::abs(b.y1 - b.y0);
  }
  // Cells about the size of a mean building (at least ~4 per side), and
  // at most ~4 cells per building overall so the grid stays small.
  const double area = std::max(1.0, (x1 - x0) * (y1 - y0));
  const double mean_extent = extent_sum / (2.0 * static_cast<double>(buildings.size()));
  cell_ = std::max({mean_extent, std::sqrt(area / (4.0 * static_cast<double>(buildings.size()))), 1e-3});
  cols_ = std::max(1, static_cast<int>(std::min(4096.0, std::ceil((x1 - x0) / cell_) + 1)));
  rows_ = std::max(1, static_cast<int>(std::min(4096.0, std::ceil((y1 - y0) / cell_) + 1)));
  cell_ = std::max(cell_, std::max((x1 - x0) / cols_, (y1 - y0) / rows_));
  x_origin_ = x0;
  y_origin_ = y0;
  pad_ = 1e-9 * (std::abs(x0) + std::abs(x1) + std::abs(y0) + std::abs(y1) + cell_);

  // Two passes (count, then fill) in building order: each cell lists its
  // buildings in ascending index, so queries are deterministic.
  std::vector<std::uint32_t> count(static_cast<std::size_t>(cols_) * rows_ + 1, 0);
  auto for_cells = [&](const Building& b, auto&& f) {
    int c0, c1, r0, r1;
    span(std::min(b.x0, b.x1), std::max(b.x0, b.x1), x_origin_, cols_, c0, c1);
    span(std::min(b.y0, b.y1), std::max(b.y0, b.y1), y_origin_, rows_, r0, r1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) f(static_cast<std::size_t>(r) * cols_ + c);
  };
  for (const auto& b : buildings) for_cells(b, [&](std::size_t cell) { ++count[cell + 1]; });
  for (std::size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
  start_ = count;
  ids_.resize(count.back());
  for (std::size_t k = 0; k < buildings.size(); ++k)
    for_cells(buildings[k], [&](std::size_t cell) { ids_[count[cell]++] = static_cast<std::uint32_t>(k); });
}

void BuildingGrid::span(double a, double b, double origin, int count, int& lo, int& hi) const {
  lo = static_cast<int>(std::clamp(std::floor((a - pad_ - origin) / cell_), 0.0, count - 1.0));
  hi = static_cast<int>(std::clamp(std::floor((b + pad_ - origin) / cell_), 0.0, count - 1.0));
}

// Column sweep (a padded supercover DDA): for each column of cells the
// segment's x-range meets, the segment's y-range within that column picks
// the rows. Every ground point of the segment lies in a visited cell, and
// every point of a building's footprint in a cell its bbox was bucketed
// into, so every building the segment touches is tested. Points outside the
// grid's extent hold no building; clamping only adds cells.
bool BuildingGrid::Query::blocked(const Point3& p, const Point3& q) {
  const auto& g = grid_;
  if (g.buildings_.empty()) return false;
  if (++stamp_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    stamp_ = 1;
  }
  const double xmin = std::min(p.x, q.x), xmax = std::max(p.x, q.x);
  const double grid_x1 = g.x_origin_ + g.cell_ * g.cols_, grid_y1 = g.y_origin_ + g.cell_ * g.rows_;
  if (xmax < g.x_origin_ - g.pad_ || xmin > grid_x1 + g.pad_) return false;
  if (std::max(p.y, q.y) < g.y_origin_ - g.pad_ || std::min(p.y, q.y) > grid_y1 + g.pad_) return false;
  int c0, c1;
  g.span(xmin, xmax, g.x_origin_, g.cols_, c0, c1);
  const double dx = q.x - p.x, dy = q.y - p.y;
  for (int c = c0; c <= c1; ++c) {
    double ya, yb;
    if (dx == 0.0 || c0 == c1) {
      ya = std::min(p.y, q.y);
      yb = std::max(p.y, q.y);
    } else {
      // The segment's y over the column's x-interval, clipped to the segment.
      const double xa = std::max(xmin, g.x_origin_ + c * g.cell_);
      const double xb = std::min(xmax, g.x_origin_ + (c + 1) * g.cell_);
      const double ta = std::clamp((xa - p.x) / dx, 0.0, 1.0), tb = std::clamp((xb - p.x) / dx, 0.0, 1.0);
      ya = std::min(p.y + ta * dy, p.y + tb * dy);
      yb = std::max(p.y + ta * dy, p.y + tb * dy);
      // Rounding of t and y: widen by a relative hair (extra cells are harmless).
      const double slack = 1e-9 * (std::abs(dy) + std::abs(ya) + std::abs(yb) + g.cell_);
      ya -= slack;
      yb += slack;
    }
    int r0, r1;
    g.span(ya, yb, g.y_origin_, g.rows_, r0, r1);
    for (int r = r0; r <= r1; ++r) {
      const std::size_t cell = static_cast<std::size_t>(r) * g.cols_ + c;
      for (std::uint32_t e = g.start_[cell]; e < g.start_[cell + 1]; ++e) {
        const std::uint32_t k = g.ids_[e];
        if (seen_[k] == stamp_) continue;
        seen_[k] = stamp_;
        if (segment_hits_building(p, q, g.buildings_[k])) return true;
      }
    }
  }
  return false;
}

}  // namespace stwo
