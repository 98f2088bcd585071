#include "stwo/model/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace stwo {
namespace {

// (b - a) x (c - a): > 0 when c is left of a->b, 0 when collinear.
double orient(Point2 a, Point2 b, Point2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// c lies on the closed segment a-b, given that the three are collinear.
bool within(Point2 a, Point2 b, Point2 c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

bool same_point(Point2 a, Point2 b) { return a.x == b.x && a.y == b.y; }

// Ring length without a repeated closing point.
std::size_t open_size(std::span<const Point2> ring) {
  std::size_t n = ring.size();
  if (n > 1 && same_point(ring[0], ring[n - 1])) --n;
  return n;
}

Point2 lerp2(const Point3& p, const Point3& q, double t) {
  if (t == 0.0) return {p.x, p.y};
  if (t == 1.0) return {q.x, q.y};
  return {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
}

}  // namespace

RingSide locate_in_ring(Point2 p, std::span<const Point2> ring) {
  const std::size_t n = open_size(ring);
  bool inside = false;
  for (std::size_t k = 0; k < n; ++k) {
    const Point2 a = ring[k], b = ring[(k + 1) % n];
    const double o = orient(a, b, p);
    if (o == 0.0 && within(a, b, p)) return RingSide::Boundary;
    // Crossing number along the ray from p towards +x: the edge straddles the
    // ray's line (half-open in y) and p is left of the upward-directed edge.
    if ((a.y > p.y) != (b.y > p.y) && (a.y < b.y ? o > 0.0 : o < 0.0)) inside = !inside;
  }
  return inside ? RingSide::Inside : RingSide::Outside;
}

bool point_in_footprint(Point2 p, const Building& b) {
  if (!b.is_polygon())
    return p.x >= b.x0 && p.x <= b.x1 && p.y >= b.y0 && p.y <= b.y1;
  if (p.x < b.x0 || p.x > b.x1 || p.y < b.y0 || p.y > b.y1) return false;
  if (locate_in_ring(p, b.footprint) == RingSide::Outside) return false;
  return std::none_of(b.holes.begin(), b.holes.end(),
                      [&](const auto& h) { return locate_in_ring(p, h) == RingSide::Inside; });
}

bool segments_intersect(Point2 a, Point2 b, Point2 c, Point2 d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

bool segment_hits_prism(const Point3& p, const Point3& q, const Building& b) {
  // The bounding box (over the same height span) rejects most segments and
  // is the whole answer for the box form.
  if (!segment_hits_box(p, q, b)) return false;
  if (!b.is_polygon()) return true;
  double t0 = 0.0, t1 = 1.0;
  const double dz = q.z - p.z;
  if (dz == 0.0) {
    if (p.z < b.min_height_m || p.z > b.height_m) return false;
  } else {
    double ta = (b.min_height_m - p.z) / dz, tb = (b.height_m - p.z) / dz;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  const Point2 a = lerp2(p, q, t0), e = lerp2(p, q, t1);
  if (point_in_footprint(a, b) || point_in_footprint(e, b)) return true;
  auto crosses = [&](const std::vector<Point2>& ring) {
    const std::size_t n = open_size(ring);
    for (std::size_t k = 0; k < n; ++k)
      if (segments_intersect(a, e, ring[k], ring[(k + 1) % n])) return true;
    return false;
  };
  return crosses(b.footprint) || std::any_of(b.holes.begin(), b.holes.end(), crosses);
}

std::vector<std::vector<Point2>> building_rings(const Building& b) {
  if (!b.is_polygon()) return {{{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}}};
  std::vector<std::vector<Point2>> rings;
  rings.push_back(clean_ring(b.footprint));
  for (const auto& h : b.holes) rings.push_back(clean_ring(h));
  return rings;
}

std::vector<Point2> clean_ring(std::span<const Point2> ring) {
  std::vector<Point2> out;
  for (const Point2& p : ring)
    if (out.empty() || !same_point(out.back(), p)) out.push_back(p);
  while (out.size() > 1 && same_point(out.front(), out.back())) out.pop_back();
  return out;
}

bool ring_is_simple(std::span<const Point2> raw) {
  const std::vector<Point2> r = clean_ring(raw);
  const std::size_t n = r.size();
  if (n < 3) return false;
  double area2 = 0;
  for (std::size_t k = 0; k < n; ++k) area2 += orient(r[0], r[k], r[(k + 1) % n]);
  if (area2 == 0.0) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = r[i], b = r[(i + 1) % n];
    // The next edge must not fold back over this one (a spike).
    const Point2 c = r[(i + 2) % n];
    if (orient(a, b, c) == 0.0 && (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y) < 0) return false;
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing vertex
      if (segments_intersect(a, b, r[j], r[(j + 1) % n])) return false;
    }
  }
  return true;
}

void set_bounding_box(Building& b) {
  if (!b.is_polygon()) return;
  b.x0 = b.x1 = b.footprint[0].x;
  b.y0 = b.y1 = b.footprint[0].y;
  for (const Point2& p : b.footprint) {
    b.x0 = std::min(b.x0, p.x), b.x1 = std::max(b.x1, p.x);
    b.y0 = std::min(b.y0, p.y), b.y1 = std::max(b.y1, p.y);
  }
}

}  // namespace stwo
