// City-scale machinery: the bucketed line-of-sight grid equals the
// brute-force test, the sparse radio lists equal Eq. (3) over every BS, and
// World construction gives the same lists on 1 and 2 threads.
#include <gtest/gtest.h>

#include <cmath>

#include "stwo/model/generator.hpp"
#include "stwo/model/los_grid.hpp"
#include "stwo/model/rng.hpp"
#include "stwo/model/world.hpp"

using namespace stwo;

namespace {

std::vector<Building> random_buildings(SplitMix64& rng, int count, double size, bool degenerate) {
  std::vector<Building> out;
  for (int k = 0; k < count; ++k) {
    Building b;
    b.name = "B";  // appended, not "B" + to_string: GCC 12 -Wrestrict false positive
    b.name += std::to_string(k);
    // Coordinates on a coarse lattice, so that segments often touch edges and
    // corners exactly; some footprints are zero-width.
    b.x0 = std::round(rng.uniform01() * size / 5) * 5;
    b.y0 = std::round(rng.uniform01() * size / 5) * 5;
    b.x1 = b.x0 + (degenerate && k % 3 == 0 ? 0 : std::round(rng.uniform01() * size / 40) * 5);
    b.y1 = b.y0 + (degenerate && k % 4 == 0 ? 0 : std::round(rng.uniform01() * size / 40) * 5);
    b.height_m = std::round(rng.uniform01() * 30) * 5;
    out.push_back(b);
  }
  return out;
}

Point3 random_point(SplitMix64& rng, double size, double z_max) {
  // A margin outside the city too: segments may start or end off the grid.
  return {std::round((rng.uniform01() * 1.2 - 0.1) * size / 5) * 5,
          std::round((rng.uniform01() * 1.2 - 0.1) * size / 5) * 5, std::round(rng.uniform01() * z_max / 5) * 5};
}

}  // namespace

TEST(LosGrid, EqualsBruteForceOnRandomWorlds) {
  SplitMix64 rng(2024);
  long long blocked = 0, total = 0;
  for (int world = 0; world < 40; ++world) {
    const double size = 200 + 2000 * rng.uniform01();
    const auto buildings = random_buildings(rng, 1 + static_cast<int>(rng.uniform_int(0, 120)), size, world % 2 == 0);
    const BuildingGrid grid(buildings);
    BuildingGrid::Query query(grid);
    for (int s = 0; s < 400; ++s) {
      Point3 p = random_point(rng, size, 150), q = random_point(rng, size, 150);
      if (s % 10 == 0) q.x = p.x;  // vertical in plan view
      if (s % 10 == 1) q.y = p.y;  // horizontal
      if (s % 25 == 2) q = p;      // a point
      const bool expected = line_of_sight_blocked(p, q, buildings);
      ASSERT_EQ(query.blocked(p, q), expected) << "world " << world << " segment (" << p.x << "," << p.y << "," << p.z
                                               << ")-(" << q.x << "," << q.y << "," << q.z << ")";
      blocked += expected;
      ++total;
    }
  }
  // Both outcomes are exercised.
  EXPECT_GT(blocked, total / 10);
  EXPECT_LT(blocked, total * 9 / 10);
}

TEST(LosGrid, NoBuildingsNeverBlocks) {
  const std::vector<Building> none;
  const BuildingGrid grid(none);
  BuildingGrid::Query query(grid);
  EXPECT_FALSE(query.blocked({0, 0, 0}, {100, 100, 0}));
}

namespace {
Scenario small_city(std::uint64_t seed, bool floor) {
  CityOptions o;
  o.width = 40;
  o.height = 30;
  o.buildings = 25;
  o.base_stations = 9;
  o.uavs = 5;
  o.seed = seed;
  if (floor) o.rsrp_min_dbm = -92.0;
  return generate_city(o);
}
}  // namespace

TEST(SparseRadio, ListsEqualEquationThreeOverEveryBs) {
  for (bool floor : {false, true}) {
    const Scenario s = small_city(3, floor);
    const World w(s, 1);
    std::size_t pairs = 0;
    for (int n = 0; n < w.node_count(); ++n) {
      const Point3 p = w.node_point(n);
      std::vector<std::pair<double, int>> expected;
      for (int b = 0; b < w.bs_count(); ++b) {
        const auto& bs = s.base_stations[b];
        const Point3 q{bs.x, bs.y, bs.height_m};
        const double d = std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
        const double r = rsrp_dbm(s.radio.p0_dbm, d, line_of_sight_blocked(p, q, s.buildings), s.radio.block_loss_db);
        if (!s.radio.rsrp_min_dbm || r >= *s.radio.rsrp_min_dbm) expected.push_back({r, b});
        ASSERT_EQ(w.rsrp(n, b), r);  // stored or recomputed, the same double
      }
      std::stable_sort(expected.begin(), expected.end(), [](auto& a, auto& b) { return a.first > b.first; });
      const auto list = w.eligible(n);
      ASSERT_EQ(list.size(), expected.size()) << "node " << n;
      for (std::size_t k = 0; k < list.size(); ++k) {
        EXPECT_EQ(list[k], expected[k].second);
        EXPECT_EQ(w.eligible_rsrp(n, k), expected[k].first);
        if (k > 0) {
          EXPECT_LE(w.eligible_csig(n, k - 1), w.eligible_csig(n, k));  // early exit relies on it
        }
      }
      pairs += list.size();
    }
    EXPECT_EQ(w.eligible_pairs(), pairs);
    if (floor) {
      EXPECT_LT(pairs, static_cast<std::size_t>(w.node_count() * w.bs_count()));
    }
  }
}

TEST(SparseRadio, OneAndTwoThreadsBuildTheSameWorld) {
  const Scenario s = small_city(5, true);
  const World one(s, 1), two(s, 2), three(s, 3);
  for (int n = 0; n < one.node_count(); ++n) {
    const auto a = one.eligible(n), b = two.eligible(n), c = three.eligible(n);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "node " << n;
    ASSERT_TRUE(std::equal(a.begin(), a.end(), c.begin(), c.end())) << "node " << n;
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(one.eligible_rsrp(n, k), two.eligible_rsrp(n, k));
    ASSERT_EQ(one.move_mask(n), two.move_mask(n));
  }
}
