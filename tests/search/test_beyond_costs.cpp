// docs/BEYOND.md's extra costs stay exact: with cost.handover_cost (the serving BS
// then a choice carried in the search state) and cost.count_own_traffic
// (each UAV plans against U with its own rate), every planner's per-UAV cost
// equals a brute-force Dijkstra over (node, t[, BS]) under the same load, the
// result re-evaluates cleanly, and the costs act as they say.
#include <gtest/gtest.h>

#include "stwo/eval/evaluate.hpp"
#include "support.hpp"

using namespace stwo;
using namespace stwo::test;

namespace {

constexpr double kHandoverCosts[] = {0.0, 3.0, 40.0, 400.0};
constexpr int kScenarios = 32;

// Seed-cycled options, a handover cost from kHandoverCosts and own traffic on
// every other group of four seeds.
Scenario scenario_for(std::uint64_t seed) {
  RandomOptions o = cycled_options(seed);
  o.random_weights = seed % 5 == 4;
  Scenario s = random_scenario(900 + seed, o);
  s.cost.handover_cost = kHandoverCosts[seed % 4];
  s.cost.count_own_traffic = (seed / 4) % 2 == 1;
  return s;
}

int handovers(const UavPlan& u) {
  int n = 0;
  for (std::size_t s = 1; s < u.serving.size(); ++s) n += u.serving[s] != u.serving[s - 1];
  return n;
}

class BeyondCosts : public ::testing::TestWithParam<Method> {};

TEST_P(BeyondCosts, EveryUavCostEqualsBruteForceAndReEvaluates) {
  const Method method = GetParam();
  int checked = 0, with_handover = 0, with_own = 0, rate_changes = 0;
  for (std::uint64_t seed = 0; seed < kScenarios; ++seed) {
    const Scenario s = scenario_for(seed);
    const World world(s);
    const Reference ref(s);
    // Tables, the plain bound, every UAV on a region table (regions are not
    // used with a handover cost: that run then uses the tables), and every
    // table update first tried stale.
    for (int mode : {0, 1, 2, 3}) {
      const bool tables = mode != 1;
      PlanOptions options;
      options.use_tables = tables;
      if (mode == 2) options.cost_to_go = PlanOptions::CostToGo::Regions;
      if (mode == 3) options.stale_first_min_work = 0;
      const PlanResult r = plan(world, method, options);
      ASSERT_TRUE(every_uav_optimal(ref, method, s, r)) << "seed " << seed << " mode " << mode;
      checked += static_cast<int>(s.uavs.size());
      for (std::size_t k = 1; k < s.uavs.size(); ++k) rate_changes += s.uavs[k].rate_mbps != s.uavs[k - 1].rate_mbps;
      const Evaluation ev = evaluate_plans(world, method, r.uavs);
      ASSERT_TRUE(ev.problems.empty()) << "seed " << seed << ": " << ev.problems.front();
      for (std::size_t k = 0; k < r.uavs.size(); ++k) ASSERT_TRUE(near(ev.costs[k], r.uavs[k].cost)) << seed;
    }
    with_handover += s.cost.handover_cost > 0;
    with_own += s.cost.count_own_traffic;
  }
  EXPECT_GE(checked, 4 * 3 * kScenarios);
  EXPECT_GT(with_handover, 0);
  EXPECT_GT(with_own, 0);
  if (uses_load_feedback(method)) {
    EXPECT_GT(rate_changes, 0);  // the tables' rebuild path ran
  }
}

// A dearer handover never buys more of them: for one UAV under a fixed load,
// costs C + H*k, so H' > H gives (H' - H)(k' - k) <= 0. The first UAV of a
// plan sees the background alone, so it holds for every method there.
TEST_P(BeyondCosts, ADearerHandoverNeverGivesTheFirstUavMoreHandovers) {
  const Method method = GetParam();
  int fewer = 0;
  for (std::uint64_t seed = 0; seed < kScenarios; ++seed) {
    Scenario s = scenario_for(seed);
    std::vector<int> counts;
    for (double h : kHandoverCosts) {
      s.cost.handover_cost = h;
      counts.push_back(handovers(plan(World(s), method).uavs.front()));
    }
    for (std::size_t i = 1; i < counts.size(); ++i) EXPECT_LE(counts[i], counts[i - 1]) << "seed " << seed;
    fewer += counts.back() < counts.front();
  }
  if (uses_load_feedback(method)) {
    EXPECT_GT(fewer, 0);  // the cost does change choices
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, BeyondCosts, ::testing::ValuesIn(kOnePassMethods),
                         [](const auto& param_info) { return test_name(param_info.param); });

// Own traffic changes costs (a step on a path of capacity C costs at least
// gamma * rate / C), and the evaluation tells the two models apart.
TEST(OwnTraffic, RaisesCostsAndIsWhatTheEvaluationChecks) {
  int raised = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    Scenario s = random_scenario(950 + seed, {});
    const PlanResult paper = plan(World(s), Method::Stwo);
    s.cost.count_own_traffic = true;
    const World world(s);
    const PlanResult own = plan(world, Method::Stwo);
    for (std::size_t k = 0; k < own.uavs.size(); ++k) {
      EXPECT_GT(own.uavs[k].cost, paper.uavs[k].cost - 1e-9) << seed;
      raised += own.uavs[k].cost > paper.uavs[k].cost + 1e-6;
    }
    EXPECT_TRUE(evaluate_plans(world, Method::Stwo, own.uavs).problems.empty());
    // The paper-model plan's costs are not the own-traffic costs.
    const Evaluation ev = evaluate_plans(world, Method::Stwo, paper.uavs);
    bool differs = false;
    for (std::size_t k = 0; k < paper.uavs.size(); ++k) differs = differs || !near(ev.costs[k], paper.uavs[k].cost);
    EXPECT_TRUE(differs) << seed;
  }
  EXPECT_GT(raised, 8);
}

// The evaluation refuses a serving BS the method may not choose, and
// charges each change of BS.
TEST(Handover, EvaluationChecksChoicesAndChargesChanges) {
  Scenario s = random_scenario(960, {});
  s.cost.handover_cost = 25;
  const World world(s);
  const PlanResult r = plan(world, Method::Stwo);
  const Evaluation ev = evaluate_plans(world, Method::Stwo, r.uavs);
  ASSERT_TRUE(ev.problems.empty()) << ev.problems.front();
  // Vanilla may serve only from the strongest BS: a plan that switches to
  // another eligible one somewhere is refused.
  PlanResult v = plan(world, Method::Vanilla);
  bool changed = false;
  for (auto& u : v.uavs)
    for (std::size_t t = 1; t < u.nodes.size() && !changed; ++t)
      if (world.eligible(u.nodes[t]).size() > 1) u.serving[t] = world.eligible(u.nodes[t])[1], changed = true;
  ASSERT_TRUE(changed);
  EXPECT_FALSE(evaluate_plans(world, Method::Vanilla, v.uavs).problems.empty());
}

// stwo-static is STWO with every UAV planned as if it flew alone: each UAV's
// cost equals STWO's for a scenario that holds that UAV only.
TEST(StwoStatic, PlansEachUavAsIfItFlewAlone) {
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const Scenario s = random_scenario(970 + seed, {});
    const World world(s);
    const PlanResult r = plan(world, Method::StwoStatic);
    ASSERT_TRUE(evaluate_plans(world, Method::StwoStatic, r.uavs).problems.empty());
    for (std::size_t k = 0; k < s.uavs.size(); ++k) {
      Scenario alone = s;
      alone.uavs = {s.uavs[k]};
      const PlanResult one = plan(World(alone), Method::Stwo);
      EXPECT_TRUE(near(r.uavs[k].cost, one.uavs[0].cost)) << "seed " << seed << " uav " << k;
    }
  }
}

}  // namespace
