// docs/MODEL.md metrics on a hand-computed plan, and the re-evaluator catching
// tampered plans.
#include <gtest/gtest.h>

#include "stwo/eval/evaluate.hpp"
#include "stwo/model/metrics.hpp"

using namespace stwo;

namespace {
Scenario line_scenario() {
  // 4 x 1 corridor, two BSs on separate links to one core.
  Scenario s;
  s.grid = {4, 1, 10.0};
  s.base_stations = {{"A", 0, 0, 25, {"LA", "CORE"}}, {"B", 30, 0, 25, {"LB", "CORE"}}};
  s.links = {{"LA", "bs_agg", 2, 0}, {"LB", "bs_agg", 1, 0.5}, {"CORE", "agg_core", 4, 0}};
  s.uavs = {{0, {0, 0}, {30, 0}, 1000, 0}, {1, {0, 0}, {20, 0}, 1000, 1}};
  return s;
}
}  // namespace

TEST(Metrics, HandComputedPlan) {
  const World w(line_scenario());
  UavPlan a{0, 1000, 0, 3, {0, 1, 2, 3}, {0, 0, 1, 1}, 30, 0, 0};
  UavPlan b{1, 1000, 1, 3, {0, 1, 2}, {0, 1, 1}, 20, 0, 0};
  const Metrics m = compute_metrics(w, {a, b});
  // Loads (Gbps) for t = 0..3:
  //   LA:   1, 2, 0, 0         -> U = .5, 1, 0, 0
  //   LB:   .5, .5, 2.5, 2.5   -> U = .5, .5, 2.5, 2.5  (background .5)
  //   CORE: 1, 2, 2, 2         -> U = .25, .5, .5, .5
  EXPECT_EQ(m.makespan, 3);
  EXPECT_DOUBLE_EQ(m.peak_load, 2.5);
  EXPECT_DOUBLE_EQ(m.peak_load_by_kind.at("bs_agg"), 2.5);
  EXPECT_DOUBLE_EQ(m.peak_load_by_kind.at("agg_core"), 0.5);
  EXPECT_DOUBLE_EQ(m.congestion_ratio, 2.0 / 12.0);  // U > 1.0: LB at t = 2, 3
  EXPECT_DOUBLE_EQ(m.hotspot_ratio, 3.0 / 12.0);     // U > 0.8: those and LA at t = 1
  EXPECT_DOUBLE_EQ(m.avg_length_m, 25.0);
  EXPECT_EQ(m.handovers, 2);  // a: 0->1 at step 2; b: 0->1 at step 1
  double rsrp_sum = 0;
  for (auto [n, bs] : {std::pair{0, 0}, {1, 0}, {2, 1}, {3, 1}, {0, 0}, {1, 1}, {2, 1}}) rsrp_sum += w.rsrp(n, bs);
  EXPECT_DOUBLE_EQ(m.avg_rsrp_dbm, rsrp_sum / 7.0);
  EXPECT_DOUBLE_EQ(m.mean_flight_steps, (3.0 + 2.0) / 2.0);
  const auto loads = link_loads_gbps(w, {a, b});
  EXPECT_EQ(loads[1], (std::vector<double>{0.5, 0.5, 2.5, 2.5}));
  EXPECT_EQ(loads[2], (std::vector<double>{1, 2, 2, 2}));
}

TEST(Metrics, ThresholdsAreStrict) {
  Scenario s = line_scenario();
  s.links[0].capacity_gbps = 1.0;  // one UAV on LA is exactly U = 1.0: not congested
  s.uavs.resize(1);
  const World w(s);
  UavPlan a{0, 1000, 0, 3, {0, 1, 2, 3}, {0, 0, 0, 0}, 30, 0, 0};
  const Metrics m = compute_metrics(w, {a});
  EXPECT_DOUBLE_EQ(m.peak_load, 1.0);
  EXPECT_DOUBLE_EQ(m.congestion_ratio, 0.0);
  EXPECT_DOUBLE_EQ(m.hotspot_ratio, 4.0 / 12.0);
}

TEST(Evaluate, CatchesTamperedPlans) {
  const World w(line_scenario());
  const PlanResult r = plan(w, Method::Stwo);
  ASSERT_TRUE(evaluate_plans(w, Method::Stwo, r.uavs).problems.empty());

  auto bad = r.uavs;
  bad[0].serving[1] = 1 - bad[0].serving[1];
  EXPECT_FALSE(evaluate_plans(w, Method::Stwo, bad).problems.empty());

  bad = r.uavs;
  bad[0].nodes = {0, 2, 3, 3};  // a jump of two nodes
  EXPECT_FALSE(evaluate_plans(w, Method::Stwo, bad).problems.empty());

  bad = r.uavs;
  bad[1].nodes.pop_back();  // does not reach its goal
  bad[1].serving.pop_back();
  bad[1].arrival -= 1;
  EXPECT_FALSE(evaluate_plans(w, Method::Stwo, bad).problems.empty());
}
