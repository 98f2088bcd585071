// Eq. (3), Eq. (4) and the line-of-sight test on hand-computed cases (docs/MODEL.md).
#include <gtest/gtest.h>

#include <cmath>

#include "stwo/model/radio.hpp"

using namespace stwo;

namespace {
constexpr double kP0 = -35.0, kBlock = 25.0, kTarget = -76.0;
double dist(Point3 a, Point3 b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}
}  // namespace

TEST(Radio, WorkedCaseClear) {
  const Point3 uav{300, 400, 100}, bs{0, 0, 25};
  EXPECT_NEAR(dist(uav, bs), 505.594, 1e-3);
  const double r = rsrp_dbm(kP0, dist(uav, bs), false, kBlock);
  EXPECT_NEAR(r, -89.0760, 1e-4);
  EXPECT_NEAR(signal_cost(kTarget, r), 13.0760, 1e-4);
}

TEST(Radio, WorkedCaseBlocked) {
  const Point3 uav{300, 400, 100}, bs{0, 0, 25};
  EXPECT_NEAR(rsrp_dbm(kP0, dist(uav, bs), true, kBlock), -114.0760, 1e-4);
}

TEST(Radio, WorkedCaseNearIsAboveTarget) {
  const Point3 uav{50, 0, 100}, bs{0, 0, 25};
  EXPECT_NEAR(dist(uav, bs), 90.139, 1e-3);
  const double r = rsrp_dbm(kP0, dist(uav, bs), false, kBlock);
  EXPECT_NEAR(r, -74.0982, 1e-4);
  EXPECT_EQ(signal_cost(kTarget, r), 0.0);
}

TEST(Radio, DistanceBelowOneMetreIsClamped) {
  EXPECT_DOUBLE_EQ(rsrp_dbm(kP0, 0.2, false, kBlock), kP0);
  EXPECT_DOUBLE_EQ(rsrp_dbm(kP0, 10.0, false, kBlock), kP0 - 20.0);
}

TEST(LineOfSight, SegmentThroughBuildingIsBlocked) {
  const Building b{"B", 100, 100, 200, 200, 150};
  EXPECT_TRUE(segment_hits_box({0, 150, 100}, {300, 150, 25}, b));
  EXPECT_TRUE(line_of_sight_blocked({0, 150, 100}, {300, 150, 25}, {b}));
}

TEST(LineOfSight, SegmentBesideBuildingIsClear) {
  const Building b{"B", 100, 100, 200, 200, 150};
  EXPECT_FALSE(segment_hits_box({0, 250, 100}, {300, 250, 25}, b));
  EXPECT_FALSE(segment_hits_box({0, 0, 100}, {90, 300, 25}, b));  // passes west of x0
}

TEST(LineOfSight, SegmentOverLowRoofIsClear) {
  // Roof at 20 m; the segment runs from 100 m down to 25 m, always above it.
  const Building low{"L", 100, 100, 200, 200, 20};
  EXPECT_FALSE(segment_hits_box({0, 150, 100}, {300, 150, 25}, low));
  // A roof at 60 m: the segment is at z = 100 - 75*(x/300), i.e. 75 m at x = 100,
  // 50 m at x = 200: it enters the box through the roof.
  const Building mid{"M", 100, 100, 200, 200, 60};
  EXPECT_TRUE(segment_hits_box({0, 150, 100}, {300, 150, 25}, mid));
}

TEST(LineOfSight, TouchingAnEdgeCountsAsBlocked) {
  const Building b{"B", 100, 100, 200, 200, 150};
  // Runs exactly along the face x = 100.
  EXPECT_TRUE(segment_hits_box({100, 0, 100}, {100, 300, 25}, b));
  // Grazes the vertical edge at (200, 200).
  EXPECT_TRUE(segment_hits_box({100, 300, 50}, {300, 100, 50}, b));
  // Touches the roof edge exactly: the horizontal segment at z = 150 over the box.
  EXPECT_TRUE(segment_hits_box({0, 150, 150}, {300, 150, 150}, b));
  // Just above the roof.
  EXPECT_FALSE(segment_hits_box({0, 150, 150.001}, {300, 150, 150.001}, b));
}

TEST(LineOfSight, EndpointsInsideOrShortSegments) {
  const Building b{"B", 100, 100, 200, 200, 150};
  EXPECT_TRUE(segment_hits_box({150, 150, 50}, {150, 150, 60}, b));    // wholly inside
  EXPECT_FALSE(segment_hits_box({0, 0, 100}, {50, 50, 100}, b));       // stops short
  EXPECT_TRUE(segment_hits_box({150, 150, 100}, {150, 150, 100}, b));  // a point inside
}

TEST(LineOfSight, AnyOfSeveralBuildings) {
  const std::vector<Building> city{{"A", 0, 500, 10, 510, 200}, {"B", 100, 100, 200, 200, 150}};
  EXPECT_TRUE(line_of_sight_blocked({0, 150, 100}, {300, 150, 25}, city));
  EXPECT_FALSE(line_of_sight_blocked({0, 0, 100}, {300, 0, 25}, city));
  EXPECT_FALSE(line_of_sight_blocked({0, 0, 100}, {300, 0, 25}, {}));
}
