#include "stwo/model/geometry.hpp"

#include <algorithm>
#include <cmath>

#include "stwo/model/geometry_exact.hpp"

namespace stwo {
namespace {

using exact::orient2d;
using exact::sign_of;

// (b - a) x (c - a) in doubles: only for the area of a ring, never a decision.
double orient(Point2 a, Point2 b, Point2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

bool same_point(Point2 a, Point2 b) { return a.x == b.x && a.y == b.y; }

// c lies on the closed segment a-b, given that the three are collinear.
bool within(Point2 a, Point2 b, Point2 c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

// Ring length without a repeated closing point.
std::size_t open_size(std::span<const Point2> ring) {
  std::size_t n = ring.size();
  if (n > 1 && same_point(ring[0], ring[n - 1])) --n;
  return n;
}

// A point of the plane as the tests below see it: p itself, or the point
// (wp p + wq q) / (wp + wq) of the plane segment p-q with exact weights
// (where the 3-D segment crosses a height). Every question is one exact sign.
struct Probe {
  Point2 p, q;
  bool between = false;
  exact::Weights w{};

  explicit Probe(Point2 point) : p(point), q(point) {}
  Probe(Point2 from, Point2 to) : p(from), q(to) {}

  // Sign of X.x - c (axis 0) or X.y - c (axis 1).
  int compare(int axis, double c) const {
    const double pc = axis == 0 ? p.x : p.y;
    if (!between) return sign_of(pc - c);
    const double qc = axis == 0 ? q.x : q.y;
    return exact::weighted_sign(w.wp1, w.wp0, pc, c, w.wq1, w.wq0, qc, c);
  }
  // Sign of (b - a) x (X - a).
  int orient(Point2 a, Point2 b) const { return between ? exact::weighted_orient(a, b, p, q, w) : orient2d(a, b, p); }
};

RingSide locate(const Probe& x, std::span<const Point2> ring) {
  const std::size_t n = open_size(ring);
  if (n == 0) return RingSide::Outside;
  bool inside = false;
  const int y0 = x.compare(1, ring[0].y);  // sign of X.y - (vertex).y
  int ya = y0;
  for (std::size_t k = 0; k < n; ++k) {
    const Point2 a = ring[k], b = ring[(k + 1) % n];
    const int yb = k + 1 < n ? x.compare(1, b.y) : y0;
    if (ya * yb <= 0) {  // X.y within the edge's closed y-range
      const int o = x.orient(a, b);
      if (o == 0 && x.compare(0, a.x) * x.compare(0, b.x) <= 0) return RingSide::Boundary;
      // Crossing number along the ray from X towards +x: the edge straddles
      // the ray's line (half-open in y) and X is left of the upward edge.
      if ((ya < 0) != (yb < 0) && (a.y < b.y ? o > 0 : o < 0)) inside = !inside;
    }
    ya = yb;
  }
  return inside ? RingSide::Inside : RingSide::Outside;
}

bool in_footprint(const Probe& x, const Building& b) {
  if (locate(x, b.footprint) == RingSide::Outside) return false;
  return std::none_of(b.holes.begin(), b.holes.end(), [&](const auto& h) { return locate(x, h) == RingSide::Inside; });
}

// The point of segment p-q at height h, given min(p.z, q.z) <= h <= max(p.z, q.z)
// and p.z != q.z: weights q.z - h and h - p.z (both signs flipped when q is
// lower, so that both are >= 0).
Probe at_height(const Point3& p, const Point3& q, double h) {
  Probe x({p.x, p.y}, {q.x, q.y});
  if (h == p.z) return x;
  if (h == q.z) {
    x.p = x.q;
    return x;
  }
  x.between = true;
  x.w = q.z > p.z ? exact::Weights{q.z, h, h, p.z} : exact::Weights{h, q.z, p.z, h};
  return x;
}

// Does the plane segment a-e (on the line through p-q, p != q) meet a ring
// edge? The ring's vertices are sorted by side of that line once: a vertex on
// the line is a hit when it lies between a and e along a moving axis; an edge
// with its ends strictly on both sides crosses the line at one point, inside
// a-e unless a and e lie strictly on one side of the edge; an edge along the
// line with no end between a and e meets a-e only when it holds a.
bool crosses_ring(const Probe& a, const Probe& e, Point2 p, Point2 q, int axis, std::span<const Point2> ring) {
  const std::size_t n = open_size(ring);
  if (n == 0) return false;
  auto on_piece = [&](Point2 v) {
    const double c = axis == 0 ? v.x : v.y;
    return a.compare(axis, c) * e.compare(axis, c) <= 0;
  };
  const int first = orient2d(p, q, ring[0]);
  if (first == 0 && on_piece(ring[0])) return true;
  int prev = first;
  for (std::size_t k = 0; k < n; ++k) {
    const Point2 c = ring[k], d = ring[(k + 1) % n];
    int cur = first;
    if (k + 1 < n) {
      cur = orient2d(p, q, d);
      if (cur == 0 && on_piece(d)) return true;
    }
    if (prev == 0 && cur == 0) {
      if (a.compare(axis, axis == 0 ? c.x : c.y) * a.compare(axis, axis == 0 ? d.x : d.y) < 0) return true;
    } else if (prev * cur < 0) {
      const int oa = a.orient(c, d), oe = e.orient(c, d);
      if (oa * oe <= 0) return true;
    }
    prev = cur;
  }
  return false;
}

}  // namespace

RingSide locate_in_ring(Point2 p, std::span<const Point2> ring) { return locate(Probe(p), ring); }

bool point_in_footprint(Point2 p, const Building& b) {
  if (!b.is_polygon()) return p.x >= b.x0 && p.x <= b.x1 && p.y >= b.y0 && p.y <= b.y1;
  if (p.x < b.x0 || p.x > b.x1 || p.y < b.y0 || p.y > b.y1) return false;
  return in_footprint(Probe(p), b);
}

bool segments_intersect(Point2 a, Point2 b, Point2 c, Point2 d) {
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) || (o3 == 0 && within(c, d, a)) ||
         (o4 == 0 && within(c, d, b));
}

bool segment_hits_prism(const Point3& p, const Point3& q, const Building& b) {
  if (!b.is_polygon()) return segment_hits_box(p, q, b);
  // Cheap exact rejections: the segment's height and plane ranges against
  // the solid's height span and the footprint's bounding box.
  if (std::max(p.z, q.z) < b.min_height_m || std::min(p.z, q.z) > b.height_m) return false;
  if (std::max(p.x, q.x) < b.x0 || std::min(p.x, q.x) > b.x1 || std::max(p.y, q.y) < b.y0 || std::min(p.y, q.y) > b.y1)
    return false;
  const Point2 p2{p.x, p.y}, q2{q.x, q.y};
  if (same_point(p2, q2)) return in_footprint(Probe(p2), b);  // vertical: one plane point
  // Clip to the height slab: the part of the segment in the slab runs between
  // its points at heights lo and hi (ends of p-q where p.z, q.z lie inside).
  Probe a(p2), e(q2);
  bool single = false;
  if (p.z != q.z) {
    const double lo = std::max(std::min(p.z, q.z), b.min_height_m);
    const double hi = std::min(std::max(p.z, q.z), b.height_m);
    a = at_height(p, q, lo);
    e = at_height(p, q, hi);
    single = lo == hi;
  }
  // The clipped part's line against the bounding box: all corners on one side.
  const int c00 = orient2d(p2, q2, {b.x0, b.y0}), c10 = orient2d(p2, q2, {b.x1, b.y0});
  const int c11 = orient2d(p2, q2, {b.x1, b.y1}), c01 = orient2d(p2, q2, {b.x0, b.y1});
  if ((c00 > 0 && c10 > 0 && c11 > 0 && c01 > 0) || (c00 < 0 && c10 < 0 && c11 < 0 && c01 < 0)) return false;
  // The clipped part against the bounding box: both ends beyond one side.
  for (int axis = 0; axis < 2 && (a.between || e.between); ++axis) {
    const double lo = axis == 0 ? b.x0 : b.y0, hi = axis == 0 ? b.x1 : b.y1;
    if ((a.compare(axis, lo) < 0 && e.compare(axis, lo) < 0) || (a.compare(axis, hi) > 0 && e.compare(axis, hi) > 0))
      return false;
  }
  // A connected piece meets the closed region F iff one end lies in F or it
  // meets F's boundary, which the ring edges make up. Test the end that is
  // an input point when there is one (cheaper).
  if (in_footprint(a.between ? e : a, b)) return true;
  if (single) return false;
  const int axis = std::abs(q.x - p.x) >= std::abs(q.y - p.y) ? 0 : 1;
  if (crosses_ring(a, e, p2, q2, axis, b.footprint)) return true;
  return std::any_of(b.holes.begin(), b.holes.end(),
                     [&](const auto& h) { return crosses_ring(a, e, p2, q2, axis, h); });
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
    if (orient2d(a, b, c) == 0 && (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y) < 0) return false;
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
