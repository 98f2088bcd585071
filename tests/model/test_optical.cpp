// Eqs. (2), (5), (6) and the time-indexed load of Alg. 1.
#include <gtest/gtest.h>

#include "stwo/model/optical.hpp"
#include "stwo/model/world.hpp"

using namespace stwo;

TEST(Optical, WorkedOpticalCosts) {
  EXPECT_NEAR(optical_cost(0.5, 0.8, 16), 0.5, 1e-12);
  EXPECT_NEAR(optical_cost(0.8, 0.8, 16), 0.8, 1e-12);
  EXPECT_NEAR(optical_cost(0.9, 0.8, 16), 1.06, 1e-12);
  EXPECT_NEAR(optical_cost(1.2, 0.8, 16), 3.76, 1e-12);
  EXPECT_NEAR(optical_cost(2.8, 0.8, 16), 66.8, 1e-12);
}

TEST(Optical, OfferedLoadRatio) {
  EXPECT_DOUBLE_EQ(offered_load_ratio(140.0, 50.0), 2.8);
  EXPECT_DOUBLE_EQ(offered_load_ratio(0.0, 50.0), 0.0);
}

namespace {
Scenario two_bs_scenario() {
  Scenario s;
  s.grid = {5, 5, 10.0};
  s.base_stations = {{"A", 0, 0, 25, {"A-AGG", "CORE"}}, {"B", 40, 40, 25, {"B-AGG", "CORE"}}};
  s.links = {{"A-AGG", "bs_agg", 10, 1.0}, {"B-AGG", "bs_agg", 5, 0}, {"CORE", "agg_core", 20, 2.0}};
  s.uavs = {{0, {0, 0}, {40, 40}, 1000, 0}};
  return s;
}
}  // namespace

TEST(LoadState, BackgroundAndUmaxAlongThePath) {
  const World world(two_bs_scenario());
  LoadState load(world, 10);
  // Eq. (5): U_max(A) = max(1/10, 2/20) = 0.1; U_max(B) = max(0/5, 2/20) = 0.1.
  EXPECT_DOUBLE_EQ(load.u_max(0, 3), 0.1);
  EXPECT_DOUBLE_EQ(load.u_max(1, 3), 0.1);
  // 3 UAV-steps of 2000 Mbps on B at t = 2, 3, 4; then one on A at t = 5.
  load.add_traffic(2, {1, 1, 1, 0}, 2000.0);
  EXPECT_DOUBLE_EQ(load.load_mbps(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(load.load_mbps(1, 2), 2000.0);
  EXPECT_DOUBLE_EQ(load.load_mbps(2, 4), 4000.0);  // core: background 2 Gbps + 2 Gbps
  EXPECT_DOUBLE_EQ(load.u_max(1, 3), 0.4);         // B-AGG 2/5 beats core 4/20
  EXPECT_DOUBLE_EQ(load.u_max(0, 3), 0.2);         // A sees the shared core link: 4/20
  EXPECT_DOUBLE_EQ(load.u_max(0, 5), 0.3);         // A-AGG 3/10
  EXPECT_DOUBLE_EQ(load.c_opt(1, 3), optical_cost(0.4, 0.8, 16));
  EXPECT_DOUBLE_EQ(load.min_c_opt(3), optical_cost(0.2, 0.8, 16));
  EXPECT_EQ(load.quiet_from(), 6);
}
