// Grazing contacts with polygon buildings: segments that touch the closed
// solid at a single point (a vertical edge, a roof or raised-floor edge, a
// courtyard wall top) must be blocked, near misses must not. Checked against
// an independent reference in exact rational arithmetic (128-bit integers),
// on integer footprints with holes and raised floors, with segments built to
// pass exactly through a boundary point; and on the reproducers in
// tests/data/graze through World (brute force and the grid-accelerated table).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "stwo/io/scenario_io.hpp"
#include "stwo/model/geometry.hpp"
#include "stwo/model/geometry_exact.hpp"
#include "stwo/model/los_grid.hpp"
#include "stwo/model/radio.hpp"
#include "stwo/model/rng.hpp"
#include "stwo/model/world.hpp"
#include "support.hpp"

namespace stwo {
namespace {

__extension__ typedef __int128 Int;

Int mul(Int a, Int b) {
  Int r = 0;
  if (__builtin_mul_overflow(a, b, &r)) throw std::overflow_error("rational reference overflowed");
  return r;
}
Int add(Int a, Int b) {
  Int r = 0;
  if (__builtin_add_overflow(a, b, &r)) throw std::overflow_error("rational reference overflowed");
  return r;
}

// An exact rational n / d, d > 0, in lowest terms.
struct Rat {
  Int n = 0, d = 1;
};
Rat make(Int n, Int d) {
  if (d < 0) n = -n, d = -d;
  Int a = n < 0 ? -n : n, b = d;
  while (b != 0) {
    const Int t = a % b;
    a = b, b = t;
  }
  return a > 1 ? Rat{n / a, d / a} : Rat{n, d};
}
Rat operator+(Rat a, Rat b) { return make(add(mul(a.n, b.d), mul(b.n, a.d)), mul(a.d, b.d)); }
Rat operator-(Rat a) { return {-a.n, a.d}; }
Rat operator-(Rat a, Rat b) { return a + -b; }
Rat operator*(Rat a, Rat b) { return make(mul(a.n, b.n), mul(a.d, b.d)); }
Rat operator/(Rat a, Rat b) { return make(mul(a.n, b.d), mul(a.d, b.n)); }
int sign(Rat a) { return (a.n > 0) - (a.n < 0); }
bool operator<(Rat a, Rat b) { return sign(a - b) < 0; }
bool operator<=(Rat a, Rat b) { return sign(a - b) <= 0; }
bool operator==(Rat a, Rat b) { return a.n == b.n && a.d == b.d; }

// Test inputs are multiples of 1/1024: exactly a double and a rational.
Rat rat(double x) {
  const double scaled = x * 1024;
  if (scaled != std::floor(scaled) || std::abs(scaled) > 1e15) throw std::invalid_argument("not a test value");
  return make(static_cast<Int>(scaled), 1024);
}

struct RPoint {
  Rat x, y;
};
RPoint rpoint(Point2 p) { return {rat(p.x), rat(p.y)}; }
Rat cross(RPoint u, RPoint v) { return u.x * v.y - u.y * v.x; }
RPoint sub(RPoint a, RPoint b) { return {a.x - b.x, a.y - b.y}; }

// 0 outside, 1 on the boundary, 2 inside (non-zero winding number, counted
// by Sunday's upward/downward crossings).
int ref_ring(RPoint x, const std::vector<Point2>& ring) {
  int winding = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const RPoint a = rpoint(ring[k]), b = rpoint(ring[(k + 1) % ring.size()]);
    const int side = sign(cross(sub(b, a), sub(x, a)));
    const bool in_x = (a.x <= x.x && x.x <= b.x) || (b.x <= x.x && x.x <= a.x);
    const bool in_y = (a.y <= x.y && x.y <= b.y) || (b.y <= x.y && x.y <= a.y);
    if (side == 0 && in_x && in_y) return 1;
    if (a.y <= x.y) {
      if (x.y < b.y && side > 0) ++winding;
    } else if (b.y <= x.y && side < 0) {
      --winding;
    }
  }
  return winding != 0 ? 2 : 0;
}

bool ref_in(RPoint x, const Building& b) {
  if (ref_ring(x, b.footprint) == 0) return false;
  for (const auto& h : b.holes)
    if (ref_ring(x, h) == 2) return false;
  return true;
}

enum class Contact { None, Touch, Through };

// The segment's parameters in the height slab, cut at every parameter where
// its plan line meets a ring edge; membership is constant between cuts, so
// the cuts and the midpoints between them decide. Touch: only isolated
// points are in the solid.
Contact reference(const Point3& p, const Point3& q, const Building& b) {
  const Rat pz = rat(p.z), qz = rat(q.z), lo = rat(b.min_height_m), hi = rat(b.height_m);
  Rat s0{0, 1}, s1{1, 1};
  if (pz == qz) {
    if (pz < lo || hi < pz) return Contact::None;
  } else {
    Rat a = (lo - pz) / (qz - pz), c = (hi - pz) / (qz - pz);
    if (c < a) std::swap(a, c);
    if (s0 < a) s0 = a;
    if (c < s1) s1 = c;
    if (s1 < s0) return Contact::None;
  }
  const RPoint p2 = rpoint({p.x, p.y}), dir = sub(rpoint({q.x, q.y}), p2);
  std::vector<Rat> cuts{s0, s1};
  auto cut = [&](Rat s) {
    if (s0 <= s && s <= s1) cuts.push_back(s);
  };
  if (sign(dir.x) != 0 || sign(dir.y) != 0) {
    std::vector<std::vector<Point2>> rings{b.footprint};
    rings.insert(rings.end(), b.holes.begin(), b.holes.end());
    for (const auto& r : rings)
      for (std::size_t k = 0; k < r.size(); ++k) {
        const RPoint c = rpoint(r[k]), e = sub(rpoint(r[(k + 1) % r.size()]), c), w = sub(c, p2);
        const Rat den = cross(dir, e);
        if (sign(den) != 0) {
          const Rat t = cross(w, dir) / den;
          if (Rat{0, 1} <= t && t <= Rat{1, 1}) cut(cross(w, e) / den);
        } else if (sign(cross(w, dir)) == 0) {  // along the plan line: its ends
          const Rat len2 = dir.x * dir.x + dir.y * dir.y;
          for (const RPoint v : {c, RPoint{c.x + e.x, c.y + e.y}}) {
            const RPoint u = sub(v, p2);
            cut((u.x * dir.x + u.y * dir.y) / len2);
          }
        }
      }
  }
  std::sort(cuts.begin(), cuts.end());
  auto at = [&](Rat s) { return RPoint{p2.x + s * dir.x, p2.y + s * dir.y}; };
  bool touch = false;
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    if (k > 0 && !(cuts[k - 1] == cuts[k]) && ref_in(at((cuts[k - 1] + cuts[k]) * Rat{1, 2}), b))
      return Contact::Through;
    touch = touch || ref_in(at(cuts[k]), b);
  }
  return touch ? Contact::Touch : Contact::None;
}

// Integer footprints: a star with an optional hole (rounded, kept if
// simple), an L shape or a rectangle; a raised floor on every third.
Building random_building(SplitMix64& rng, int kind, Point2 centre) {
  Building b;
  for (;;) {
    if (kind == 0) {
      b = test::random_polygon_building(rng, centre, 40, rng.uniform01() < 0.6, "P");
      auto round_ring = [](std::vector<Point2>& r) {
        for (auto& v : r) v = {std::round(v.x), std::round(v.y)};
        r = clean_ring(r);
      };
      round_ring(b.footprint);
      for (auto& h : b.holes) round_ring(h);
      set_bounding_box(b);
      if (!ring_is_simple(b.footprint) ||
          std::any_of(b.holes.begin(), b.holes.end(), [](const auto& h) { return !ring_is_simple(h); }))
        continue;
    } else {
      const double x = centre.x - 30, y = centre.y - 30, w = 10 + static_cast<double>(rng.uniform_int(0, 50));
      const double h = 10 + static_cast<double>(rng.uniform_int(0, 50));
      b.footprint = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
      if (kind == 1) b.footprint = {{x, y}, {x + w, y}, {x + w, y + 5}, {x + 5, y + 5}, {x + 5, y + h}, {x, y + h}};
      set_bounding_box(b);
    }
    break;
  }
  b.min_height_m = rng.uniform_int(0, 2) == 0 ? static_cast<double>(rng.uniform_int(5, 40)) : 0.0;
  b.height_m = b.min_height_m + static_cast<double>(rng.uniform_int(10, 60));
  return b;
}

struct Probe3 {
  Point3 p, q;
  bool contact;  // passes through a point of the closed solid by construction
};

Point3 along(Point3 b, Point3 d, double s) { return {b.x + s * d.x, b.y + s * d.y, b.z + s * d.z}; }

// A segment through (or just beside) a boundary point of the solid: a
// vertex at any height in the slab (a vertical edge), an edge midpoint at
// the roof or floor height crossing the edge so that the segment rises over
// the roof (or drops under the floor) inside, on the footprint or a hole.
Probe3 grazing_segment(SplitMix64& rng, const Building& b) {
  const auto& rings = b.holes.empty() || rng.uniform01() < 0.5 ? b.footprint : b.holes[0];
  const std::size_t n = rings.size(), k = rng.uniform_int(0, static_cast<std::int64_t>(n) - 1);
  const Point2 u = rings[(k + n - 1) % n], v = rings[k], w = rings[(k + 1) % n];
  const bool miss = rng.uniform01() < 0.3;
  auto whole = [&](double lo, double hi) {
    return static_cast<double>(rng.uniform_int(static_cast<long long>(lo), static_cast<long long>(hi)));
  };
  const double s1 = 0.5 * whole(1, 8), s2 = 0.5 * whole(0, 8);
  Point3 at, dir;
  if (rng.uniform01() < 0.4) {  // a vertical edge, along the chord of its neighbours
    at = {v.x, v.y, b.min_height_m + whole(0, b.height_m - b.min_height_m)};
    dir = {w.x - u.x, w.y - u.y, whole(-6, 6)};
    if (miss) at = {v.x + (v.x - (u.x + w.x) / 2) / 16, v.y + (v.y - (u.y + w.y) / 2) / 16, at.z};
  } else {  // an edge at the roof or the floor
    const Point2 m{(v.x + w.x) / 2, (v.y + w.y) / 2};
    Point2 normal{-(w.y - v.y), w.x - v.x};
    if (!point_in_footprint({m.x + normal.x / 64, m.y + normal.y / 64}, b)) normal = {-normal.x, -normal.y};
    const bool roof = b.min_height_m == 0 || rng.uniform01() < 0.5;
    const double rise = whole(1, 9) * (roof ? 1 : -1);
    at = {m.x, m.y, (roof ? b.height_m : b.min_height_m) + (miss ? rise / std::abs(rise) / 4 : 0.0)};
    dir = {normal.x, normal.y, rise};
  }
  return {along(at, dir, -s1), along(at, dir, s2), !miss};
}

TEST(GeometryGraze, ExactAgainstRationalReferenceOnGrazingSegments) {
  SplitMix64 rng(915);
  int touches = 0, throughs = 0, clear = 0, random_total = 0;
  for (int world = 0; world < 300; ++world) {
    const Building b = random_building(rng, world % 3, {50, 50});
    for (int k = 0; k < 80; ++k) {
      Probe3 s;
      if (k % 4 == 3) {  // plain random integer segments (some horizontal, some vertical)
        auto point = [&] {
          return Point3{std::round(rng.uniform01() * 140 - 20), std::round(rng.uniform01() * 140 - 20),
                        std::round(rng.uniform01() * 120)};
        };
        s.p = point();
        s.q = point();
        if (k % 16 == 3) s.q.z = s.p.z;
        if (k % 16 == 7) s.q.x = s.p.x, s.q.y = s.p.y;
        s.contact = false;
        ++random_total;
      } else {
        s = grazing_segment(rng, b);
      }
      const Contact ref = reference(s.p, s.q, b);
      if (s.contact) {
        ASSERT_NE(ref, Contact::None) << "the reference missed a constructed contact";
      }
      const bool expected = ref != Contact::None;
      const auto where = ::testing::Message() << "world " << world << " segment " << k << " (" << s.p.x << "," << s.p.y
                                              << "," << s.p.z << ")-(" << s.q.x << "," << s.q.y << "," << s.q.z << ")";
      ASSERT_EQ(segment_hits_prism(s.p, s.q, b), expected) << where;
      ASSERT_EQ(segment_hits_prism(s.q, s.p, b), expected) << where << " reversed";
      touches += ref == Contact::Touch;
      throughs += ref == Contact::Through;
      clear += ref == Contact::None;
    }
  }
  // Every kind of answer was seen many times, single-point touches included.
  EXPECT_GT(touches, 1000);
  EXPECT_GT(throughs, 1000);
  EXPECT_GT(clear, 1000);
  EXPECT_GT(random_total, 1000);
}

// The box form is tested by its own (unchanged) slab test; a rectangle
// written as a polygon gives the same answers, grazing contacts included.
TEST(GeometryGraze, RectanglePolygonAgreesWithBoxAtGrazingContacts) {
  SplitMix64 rng(77);
  int hits = 0, total = 0;
  for (int world = 0; world < 200; ++world) {
    const Building poly = random_building(rng, 2, {50, 50});
    Building box;
    box.x0 = poly.x0, box.y0 = poly.y0, box.x1 = poly.x1, box.y1 = poly.y1;
    box.min_height_m = poly.min_height_m, box.height_m = poly.height_m;
    for (int k = 0; k < 60; ++k, ++total) {
      const Probe3 s = grazing_segment(rng, poly);
      const bool expected = reference(s.p, s.q, poly) != Contact::None;
      ASSERT_EQ(segment_hits_box(s.p, s.q, box), expected) << "world " << world << " segment " << k;
      ASSERT_EQ(segment_hits_building(s.p, s.q, box), expected);
      ASSERT_EQ(segment_hits_prism(s.p, s.q, poly), expected);
      hits += expected;
    }
  }
  EXPECT_GT(hits, total / 3);
  EXPECT_LT(hits, total);
}

// The grid visits every cell a segment's plan touches (closed, padded), so
// a single-point contact is never culled: the same answers as brute force.
TEST(GeometryGraze, GridKeepsGrazingContacts) {
  SplitMix64 rng(5150);
  int blocked = 0, total = 0;
  for (int world = 0; world < 30; ++world) {
    std::vector<Building> city;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        city.push_back(random_building(rng, (i + j + world) % 3, {100.0 * i + 50, 100.0 * j + 50}));
    const BuildingGrid grid(city);
    BuildingGrid::Query query(grid);
    for (int k = 0; k < 300; ++k, ++total) {
      const Probe3 s = grazing_segment(rng, city[rng.uniform_int(0, static_cast<std::int64_t>(city.size()) - 1)]);
      const bool brute = line_of_sight_blocked(s.p, s.q, city);
      if (s.contact) {
        ASSERT_TRUE(brute) << "world " << world << " segment " << k;
      }
      ASSERT_EQ(query.blocked(s.p, s.q), brute) << "world " << world << " segment " << k;
      blocked += brute;
    }
  }
  EXPECT_GT(blocked, total / 2);
  EXPECT_LT(blocked, total);
}

// The predicates on fractional doubles where the answer is known but the
// plain double formula cancels: a point one ulp off the line through two
// others, and a segment's crossing of a height one ulp off a line.
TEST(GeometryGraze, ExactPredicatesOnNearDegenerateDoubles) {
  SplitMix64 rng(31);
  auto coord = [&] { return std::ldexp(static_cast<double>(rng.uniform_int(-(1LL << 44), 1LL << 44)), -20); };
  int naive_wrong = 0;
  for (int k = 0; k < 20000; ++k) {
    const Point2 c{coord(), coord()}, d{coord(), coord()};
    if (c.x == d.x) continue;
    const Point2 m{(c.x + d.x) / 2, (c.y + d.y) / 2};  // exact: on the line c-d
    ASSERT_EQ(exact::orient2d(c, d, m), 0);
    const int up = exact::orient2d(c, d, {m.x, std::nextafter(m.y, 1e300)});
    ASSERT_EQ(up, c.x < d.x ? 1 : -1) << k;
    const double naive = (d.x - c.x) * (std::nextafter(m.y, 1e300) - c.y) - (d.y - c.y) * (m.x - c.x);
    naive_wrong += (naive > 0) - (naive < 0) != up;
    // p-q crosses height z0 at its midpoint m (on the line c-d); one ulp
    // higher it crosses on q's side of that line.
    const Point2 v{std::ldexp(static_cast<double>(rng.uniform_int(1, 1 << 20)), -21),
                   std::ldexp(static_cast<double>(rng.uniform_int(1, 1 << 20)), -21)};
    const Point2 p{m.x - v.x, m.y - v.y}, q{m.x + v.x, m.y + v.y};
    const double z0 = 50.3, t = 25, pz = z0 - t, qz = z0 + t;
    ASSERT_EQ(exact::weighted_orient(c, d, p, q, {qz, z0, z0, pz}), exact::orient2d(c, d, m)) << k;
    const double h = std::nextafter(z0, 1e300);
    ASSERT_EQ(exact::weighted_orient(c, d, p, q, {qz, h, h, pz}), exact::orient2d(c, d, q)) << k;
    ASSERT_EQ(exact::weighted_sign(qz, h, p.x, m.x, h, pz, q.x, m.x), 1) << k;  // just past m towards q
  }
  EXPECT_GT(naive_wrong, 1000);  // the plain formula fails often here
}

// The reproducers: one node, one BS, LOS touching the solid at one point.
struct Reproducer {
  const char* file;
  int i, j;         // the node
  double rsrp_dbm;  // blocked
};

TEST(GeometryGraze, ReproducersAreBlocked) {
  const Reproducer cases[] = {{"verify_poly_graze_floor.json", 8, 11, -104.09},
                              {"verify_poly_graze_roof.json", 8, 9, -97.60},
                              {"verify_poly_graze_vertex.json", 20, 7, -102.70}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const Scenario s = load_scenario_file(std::string(STWO_GRAZE_DATA) + "/" + c.file);
    ASSERT_EQ(s.buildings.size(), 1u);
    ASSERT_EQ(s.base_stations.size(), 1u);
    const auto& bs = s.base_stations[0];
    const Point3 node{c.i * s.grid.resolution_m, c.j * s.grid.resolution_m, s.altitude_m}, q{bs.x, bs.y, bs.height_m};
    EXPECT_TRUE(segment_hits_prism(node, q, s.buildings[0]));
    EXPECT_TRUE(segment_hits_prism(q, node, s.buildings[0]));
    const World w(s);
    const int n = w.node(c.i, c.j);
    EXPECT_NEAR(w.rsrp(n, 0), c.rsrp_dbm, 0.005);  // brute force
    ASSERT_EQ(w.eligible(n).size(), 1u);
    EXPECT_NEAR(w.eligible_rsrp(n, 0), c.rsrp_dbm, 0.005);  // the grid-accelerated table
  }
}

}  // namespace
}  // namespace stwo
