// The compiled world: no-fly nodes, coverage holes, legal moves, serving-BS
// rules and ties, and the worked step cost of docs/MODEL.md.
#include <gtest/gtest.h>

#include <cmath>

#include "stwo/search/planners.hpp"
#include "stwo/model/world.hpp"

using namespace stwo;

namespace {
Scenario base() {
  Scenario s;
  s.grid = {6, 6, 10.0};
  s.base_stations = {{"A", 0, 0, 25, {"A-AGG", "CORE"}}};
  s.links = {{"A-AGG", "bs_agg", 10, 0}, {"CORE", "agg_core", 20, 0}};
  s.uavs = {{0, {0, 0}, {50, 50}, 1000, 0}};
  return s;
}
}  // namespace

TEST(World, TallBuildingsAreNoFlyLowOnesAreNot) {
  Scenario s = base();
  s.buildings = {{"tall", 10, 10, 20, 20, 100}, {"low", 30, 30, 40, 40, 99.9}};
  const World w(s);
  EXPECT_TRUE(w.no_fly(w.node(1, 1)));
  EXPECT_TRUE(w.no_fly(w.node(2, 2)));  // closed footprint: the far corner too
  EXPECT_TRUE(w.no_fly(w.node(1, 2)));
  EXPECT_FALSE(w.no_fly(w.node(0, 1)));
  EXPECT_FALSE(w.no_fly(w.node(3, 3)));  // low building: flown over
  EXPECT_FALSE(w.no_fly(w.node(4, 4)));
}

TEST(World, NoCornerCutting) {
  Scenario s = base();
  s.buildings = {{"tall", 10, 0, 10, 0, 150}};  // node (1, 0) only
  const World w(s);
  const int origin = w.node(0, 0);
  // Moves: 0 = +i, 2 = +j, 4 = (+1, +1).
  EXPECT_FALSE(w.move_mask(origin) & (1u << 0));
  EXPECT_TRUE(w.move_mask(origin) & (1u << 2));
  EXPECT_FALSE(w.move_mask(origin) & (1u << 4));  // would cut the corner of (1, 0)
  const int up = w.node(0, 1);
  EXPECT_TRUE(w.move_mask(up) & (1u << 4));   // (0,1) -> (1,2): (1,1) and (0,2) free
  EXPECT_FALSE(w.move_mask(up) & (1u << 5));  // (0,1) -> (1,0) is no-fly
}

TEST(World, AttachFloorMakesCoverageHoles) {
  Scenario s = base();
  s.base_stations[0].x = 0;
  s.base_stations[0].y = 0;
  // RSRP at (0,0): -35 - 20 log10(75) = -72.5; at (50,50): d = 103.08 -> -75.26.
  s.radio.rsrp_min_dbm = -75.0;
  const World w(s);
  EXPECT_FALSE(w.coverage_hole(w.node(0, 0)));
  EXPECT_TRUE(w.coverage_hole(w.node(5, 5)));
  EXPECT_FALSE(w.passable(w.node(5, 5)));
  EXPECT_THROW(validate_uavs(w), InputError);  // the goal sits in the hole
}

TEST(World, SnapRoundsToTheNearestNode) {
  const World w(base());
  EXPECT_EQ(w.snap({14.9, 25.1}), w.node(1, 3));
  EXPECT_EQ(w.snap({-4.9, 0}), w.node(0, 0));
  EXPECT_EQ(w.snap({-5.1, 0}), -1);
  EXPECT_EQ(w.snap({55.1, 0}), -1);
}

TEST(World, WorkedDiagonalStepCost) {
  // docs/MODEL.md: a diagonal step at 10 m into the node (300, 400) served by the BS
  // at (0, 0, 25) with U_max = 0.9: 14.1421 + 32.6901 + 1908 = 1954.8322.
  Scenario s;
  s.grid = {41, 41, 10.0};
  s.base_stations = {{"A", 0, 0, 25, {"L"}}};
  s.links = {{"L", "bs_core", 10, 9.0}};
  s.uavs = {{0, {0, 0}, {300, 400}, 1000, 0}};
  const World w(s);
  LoadState load(w, 5);
  const Serving srv = StwoPolicy(w, load).serve(w.node(30, 40), 1);
  EXPECT_EQ(srv.bs, 0);
  const double step = s.cost.alpha * w.move_length(4) + srv.cost;
  EXPECT_NEAR(w.move_length(4), 14.1421, 1e-4);
  EXPECT_NEAR(srv.cost, 32.6901 + 1908.0, 1e-4);
  EXPECT_NEAR(step, 1954.8322, 1e-4);
}

TEST(Serving, TiesGoToHigherRsrpThenLowerIndex) {
  // Two BSs mirrored about the grid's diagonal: equal RSRP on the diagonal.
  Scenario s;
  s.grid = {5, 5, 10.0};
  s.base_stations = {{"A", 40, 0, 25, {"LA"}}, {"B", 0, 40, 25, {"LB"}}};
  s.links = {{"LA", "bs_core", 10, 0}, {"LB", "bs_core", 10, 0}};
  s.uavs = {{0, {0, 0}, {40, 40}, 1000, 0}};
  const World w(s);
  LoadState load(w, 4);
  const int diag = w.node(2, 2), near_b = w.node(0, 3);
  ASSERT_EQ(w.rsrp(diag, 0), w.rsrp(diag, 1));
  for (Method m : kPaperMethods) EXPECT_EQ(serve_for(m, w, load, diag, 1).bs, 0) << method_name(m);
  // Off the diagonal: equal load, so every method takes the stronger BS.
  for (Method m : kPaperMethods) EXPECT_EQ(serve_for(m, w, load, near_b, 1).bs, 1) << method_name(m);
  // Load B: the optical methods move to A, the others stay.
  load.add_traffic(1, {1}, 5000.0);
  EXPECT_EQ(serve_for(Method::Vanilla, w, load, near_b, 1).bs, 1);
  EXPECT_EQ(serve_for(Method::Signal, w, load, near_b, 1).bs, 1);
  EXPECT_EQ(serve_for(Method::Optical, w, load, near_b, 1).bs, 0);
  EXPECT_EQ(serve_for(Method::Stwo, w, load, near_b, 1).bs, 0);
}

TEST(Serving, OpticalTieOnLoadPrefersHigherRsrp) {
  Scenario s;
  s.grid = {5, 5, 10.0};
  s.base_stations = {{"A", 40, 40, 25, {"LA"}}, {"B", 0, 0, 25, {"LB"}}};
  s.links = {{"LA", "bs_core", 10, 2}, {"LB", "bs_core", 10, 2}};
  s.uavs = {{0, {0, 0}, {40, 40}, 1000, 0}};
  const World w(s);
  LoadState load(w, 4);
  EXPECT_EQ(serve_for(Method::Optical, w, load, w.node(0, 1), 1).bs, 1);  // B is nearer
  EXPECT_EQ(serve_for(Method::Optical, w, load, w.node(4, 3), 1).bs, 0);  // A is nearer
}

TEST(World, BadStaticInputIsRefusedWithTheField) {
  auto expect_error = [](Scenario s, const std::string& needle) {
    try {
      World w(s);
      FAIL() << "accepted, expected an error about " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  Scenario s = base();
  s.links[0].capacity_gbps = 0;
  expect_error(s, "links[0] (A-AGG).capacity_gbps");
  s = base();
  s.links[1].capacity_gbps = -3;
  expect_error(s, "links[1] (CORE).capacity_gbps");
  s = base();
  s.base_stations[0].backhaul = {"A-AGG", "NOPE"};
  expect_error(s, "base_stations[0] (A).backhaul[1]: unknown link \"NOPE\"");
  s = base();
  s.grid.width = 0;
  expect_error(s, "grid");
  s = base();
  s.links[0].background_gbps = -1;
  expect_error(s, "background_gbps");
}

TEST(World, BadUavsNameTheUav) {
  auto expect_error = [](Scenario s, const std::string& needle) {
    try {
      validate_uavs(World(s));
      FAIL() << "accepted, expected an error about " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  Scenario s = base();
  s.uavs.push_back({7, {100, 0}, {50, 50}, 1000, 0});
  expect_error(s, "uavs[1] (id 7).start (100, 0) is outside the grid");
  s = base();
  s.buildings = {{"tall", 20, 20, 30, 30, 150}};
  s.uavs[0].start = {20, 30};
  expect_error(s, "uavs[0] (id 0).start (20, 30) is inside a building");
  s = base();
  s.uavs[0].rate_mbps = 0;
  expect_error(s, "rate_mbps must be a positive number");
  s = base();
  s.uavs.push_back(s.uavs[0]);
  expect_error(s, "id 0 is used twice");
}
