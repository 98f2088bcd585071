// Polygon buildings (docs/FORMATS.md) against independent references: point in
// polygon by winding angle, segment-prism by dense sampling plus an interval
// computation, on many random footprints with holes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stwo/model/geometry.hpp"
#include "stwo/model/radio.hpp"
#include "stwo/model/rng.hpp"
#include "stwo/model/world.hpp"
#include "support.hpp"

namespace stwo {
namespace {

using test::reference_in_footprint;
bool reference_inside(Point2 p, const Building& b) { return reference_in_footprint(p, b); }

double distance_to_segment(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

double distance_to_rings(Point2 p, const Building& b) {
  double d = 1e300;
  for (const auto& r : building_rings(b))
    for (std::size_t k = 0; k < r.size(); ++k) d = std::min(d, distance_to_segment(p, r[k], r[(k + 1) % r.size()]));
  return d;
}

TEST(Geometry, PointInPolygonMatchesWindingOnRandomPoints) {
  SplitMix64 rng(42);
  int inside = 0, checked = 0;
  for (int w = 0; w < 200; ++w) {
    Building b = test::random_polygon_building(rng, {50, 50}, 40, w % 2 == 0, "P");
    if (w % 3 == 0) std::reverse(b.footprint.begin(), b.footprint.end());  // orientation must not matter
    if (w % 5 == 0) b.footprint.push_back(b.footprint.front());            // closed ring
    for (int k = 0; k < 500; ++k) {
      const Point2 p{rng.uniform01() * 100, rng.uniform01() * 100};
      if (distance_to_rings(p, b) < 1e-6) continue;  // boundary: checked below
      ++checked;
      const bool ref = reference_inside(p, b);
      inside += ref;
      ASSERT_EQ(point_in_footprint(p, b), ref) << "polygon " << w << " point (" << p.x << ", " << p.y << ")";
    }
  }
  EXPECT_GT(inside, checked / 10);  // the test saw both answers many times
  EXPECT_LT(inside, checked);
}

TEST(Geometry, BoundaryIncludedHolesExcluded) {
  Building b;
  b.footprint = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  b.holes = {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}};
  set_bounding_box(b);
  EXPECT_TRUE(point_in_footprint({0, 0}, b));   // vertex
  EXPECT_TRUE(point_in_footprint({10, 5}, b));  // edge
  EXPECT_TRUE(point_in_footprint({2, 2}, b));
  EXPECT_FALSE(point_in_footprint({5, 5}, b));  // hole interior
  EXPECT_TRUE(point_in_footprint({4, 5}, b));   // hole boundary belongs to the solid
  EXPECT_FALSE(point_in_footprint({10.5, 5}, b));
  EXPECT_EQ(b.x0, 0);
  EXPECT_EQ(b.y1, 10);
}

TEST(Geometry, SimpleRings) {
  EXPECT_TRUE(ring_is_simple(std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0, 0}}));
  EXPECT_FALSE(ring_is_simple(std::vector<Point2>{{0, 0}, {1, 1}, {1, 0}, {0, 1}}));  // bow tie
  EXPECT_FALSE(ring_is_simple(std::vector<Point2>{{0, 0}, {1, 0}, {0, 0}}));          // 2 distinct points
  EXPECT_FALSE(ring_is_simple(std::vector<Point2>{{0, 0}, {1, 0}, {2, 0}}));          // no area
  EXPECT_FALSE(ring_is_simple(std::vector<Point2>{{0, 0}, {2, 0}, {2, 2}, {1, 0}}));  // vertex on an edge
}

// Reference for the segment-prism test: the segment's length inside the
// solid, from the ring crossings (interval midpoints tested by winding).
double inside_length(const Point3& p, const Point3& q, const Building& b) {
  double t0 = 0, t1 = 1;
  const double dz = q.z - p.z;
  if (dz == 0) {
    if (p.z < b.min_height_m || p.z > b.height_m) return 0;
  } else {
    double ta = (b.min_height_m - p.z) / dz, tb = (b.height_m - p.z) / dz;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(0.0, ta), t1 = std::min(1.0, tb);
    if (t0 >= t1) return 0;
  }
  std::vector<double> ts = {t0, t1};
  const double dx = q.x - p.x, dy = q.y - p.y;
  for (const auto& r : building_rings(b))
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Point2 a = r[k], c = r[(k + 1) % r.size()];
      const double ex = c.x - a.x, ey = c.y - a.y, den = dx * ey - dy * ex;
      if (den == 0) continue;
      const double t = ((a.x - p.x) * ey - (a.y - p.y) * ex) / den;
      const double s = ((a.x - p.x) * dy - (a.y - p.y) * dx) / den;
      if (s >= 0 && s <= 1 && t > t0 && t < t1) ts.push_back(t);
    }
  std::sort(ts.begin(), ts.end());
  double len = 0;
  const double full = std::sqrt(dx * dx + dy * dy + dz * dz);
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    const double m = (ts[k] + ts[k + 1]) / 2;
    if (reference_inside({p.x + m * dx, p.y + m * dy}, b)) len += (ts[k + 1] - ts[k]) * full;
  }
  return len;
}

TEST(Geometry, SegmentPrismMatchesSamplingOnRandomWorlds) {
  SplitMix64 rng(7);
  int hits = 0, grazing = 0, total = 0;
  for (int w = 0; w < 200; ++w) {
    Building b = test::random_polygon_building(rng, {50, 50}, 40, w % 2 == 0, "P");
    b.height_m = 20 + 60 * rng.uniform01();
    b.min_height_m = w % 4 == 0 ? 10 * rng.uniform01() : 0.0;
    for (int k = 0; k < 60; ++k, ++total) {
      const Point3 p{rng.uniform01() * 120 - 10, rng.uniform01() * 120 - 10, rng.uniform01() * 100};
      const Point3 q{rng.uniform01() * 120 - 10, rng.uniform01() * 120 - 10,
                     k % 7 == 0 ? p.z : rng.uniform01() * 100};  // some horizontal segments
      bool sampled = false;
      for (int s = 0; s <= 4000 && !sampled; ++s) {
        const double t = s / 4000.0;
        const Point3 x{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.z + t * (q.z - p.z)};
        sampled = x.z >= b.min_height_m && x.z <= b.height_m && x.x >= b.x0 && x.x <= b.x1 && x.y >= b.y0 &&
                  x.y <= b.y1 && reference_inside({x.x, x.y}, b);
      }
      const double len = inside_length(p, q, b);
      const bool exact = segment_hits_prism(p, q, b);
      ASSERT_EQ(segment_hits_building(p, q, b), exact);
      if (sampled || len > 1e-6) {
        ASSERT_TRUE(exact) << "world " << w << " segment " << k << " inside length " << len;
      } else if (exact) {
        ++grazing;  // a hit no sample saw: the chord inside must be tiny
        ASSERT_LT(len, 0.1) << "world " << w << " segment " << k;
      }
      hits += exact;
    }
  }
  EXPECT_GT(hits, total / 10);
  EXPECT_LT(hits, total - total / 10);
  EXPECT_LT(grazing, total / 100);
}

TEST(Geometry, PrismEdgeCases) {
  Building b;
  b.footprint = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  b.holes = {{{2, 2}, {8, 2}, {8, 8}, {2, 8}}};
  b.height_m = 30;
  b.min_height_m = 10;
  set_bounding_box(b);
  EXPECT_FALSE(segment_hits_prism({5, 5, 0}, {5, 5, 50}, b));    // straight up through the courtyard
  EXPECT_TRUE(segment_hits_prism({1, 1, 0}, {1, 1, 50}, b));     // up through the wall ring
  EXPECT_FALSE(segment_hits_prism({1, 1, 0}, {1, 1, 9.9}, b));   // below the part: the gap is clear
  EXPECT_TRUE(segment_hits_prism({1, 1, 0}, {1, 1, 10}, b));     // touching the underside
  EXPECT_TRUE(segment_hits_prism({-5, 5, 20}, {15, 5, 20}, b));  // across, through both walls
  EXPECT_TRUE(segment_hits_prism({-5, 0, 30}, {15, 0, 30}, b));  // grazing the top edge: closed
  EXPECT_FALSE(segment_hits_prism({-5, -1, 20}, {15, -1, 20}, b));
  EXPECT_FALSE(segment_hits_prism({3, 3, 20}, {7, 7, 25}, b));  // inside the courtyard only
}

TEST(Geometry, NoFlyUsesPolygonAndMinHeight) {
  Scenario s;
  s.grid = {10, 10, 10.0};
  Building l;  // an L-shaped tower: the notch corner (90, 90) stays free
  l.name = "L";
  l.footprint = {{0, 0}, {60, 0}, {60, 30}, {30, 30}, {30, 60}, {0, 60}};
  l.height_m = 150;
  Building floating = l;  // a bridge-like part from 120 m up: flown under
  floating.name = "upper";
  floating.footprint = {{70, 70}, {90, 70}, {90, 90}, {70, 90}};
  floating.min_height_m = 120;
  s.buildings = {l, floating};
  s.base_stations = {{"BS", 95, 5, 25, {"L1"}}};
  s.links = {{"L1", "bs_core", 10, 0}};
  const World w(s);
  EXPECT_TRUE(w.no_fly(w.node(0, 0)));
  EXPECT_TRUE(w.no_fly(w.node(6, 3)));  // boundary vertex
  EXPECT_TRUE(w.no_fly(w.node(3, 6)));
  EXPECT_FALSE(w.no_fly(w.node(4, 4)));  // in the notch
  EXPECT_FALSE(w.no_fly(w.node(8, 8)));  // under the floating part
  EXPECT_EQ(std::count_if(w.scenario().buildings.begin(), w.scenario().buildings.end(),
                          [](const Building& b) { return b.x1 == 60 && b.y1 == 60; }),
            1);
}

}  // namespace
}  // namespace stwo
