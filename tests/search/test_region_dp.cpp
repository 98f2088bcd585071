// The region DP on its own (region_dp.hpp), with the beams that lower U on
// the way made to run after a few states: every UAV still gets its
// brute-force optimum under its earlier UAVs' load, the paths pass the
// independent evaluator, the beams do lower U and drop states, and one and
// two threads (every layer split, or the beams beside the programme) give
// the same paths.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "stwo/eval/evaluate.hpp"
#include "stwo/model/optical.hpp"
#include "stwo/search/heuristic.hpp"
#include "stwo/search/planners.hpp"
#include "stwo/search/policies.hpp"
#include "stwo/search/region_dp.hpp"
#include "support.hpp"

using namespace stwo;
using namespace stwo::test;

namespace {

constexpr int kDpScenarios = 40;

TEST(RegionDp, BeamsOnTheWayKeepEveryUavOptimal) {
  int checked = 0, tightened = 0, dropped = 0, evaluated = 0;
  for (std::uint64_t seed = 0; seed < kDpScenarios; ++seed) {
    Scenario s = random_scenario(900 + seed, cycled_options(seed));
    s.cost.handover_cost = 0;          // the DP's states carry no serving BS,
    s.cost.count_own_traffic = false;  // and own traffic is the planners' business
    const World world(s);
    const Reference ref(s);
    LoadState load(world, time_steps_needed(world));
    const StwoPolicy policy(world, load);
    const auto nodes = validate_uavs(world);
    std::vector<double> floor(static_cast<std::size_t>(world.node_count()));
    for (int n = 0; n < world.node_count(); ++n) floor[static_cast<std::size_t>(n)] = policy.static_lower_bound(n);
    std::vector<UavPlan> earlier;
    RegionDp whole, tightened_dp, two_threads, beside;
    for (std::size_t k = 0; k < s.uavs.size(); ++k) {
      const StaticCostToGo to_goal = static_cost_to_go(world, nodes[k].goal, floor, s.cost.alpha);
      const auto h = [&](int n, int, int) { return to_goal.cost[static_cast<std::size_t>(n)]; };
      RegionDpQuery q{nodes[k].start, nodes[k].goal, s.uavs[k].departure, s.horizon(), s.motion.allow_wait};
      const RegionDpResult all = whole.run(world, policy, h, to_goal, q);  // U = infinity: every state
      q.tighten_width = 2;
      q.tighten_cost = 1;
      const RegionDpResult r = tightened_dp.run(world, policy, h, to_goal, q);
      q.threads = 2;  // every layer split (the beams' too)
      q.parallel_min = 1;
      const RegionDpResult r2 = two_threads.run(world, policy, h, to_goal, q);
      q.parallel_min = RegionDpQuery::kNeverSplit;  // no layer split: each beam runs beside the programme
      const RegionDpResult r3 = beside.run(world, policy, h, to_goal, q);
      ASSERT_EQ(r3.nodes, r.nodes) << "seed " << seed << " uav " << k;
      ASSERT_EQ(r3.cost, r.cost) << "seed " << seed << " uav " << k;
      ASSERT_EQ(r3.states, r.states) << "seed " << seed << " uav " << k;
      ASSERT_EQ(r3.tighten_states, r.tighten_states) << "seed " << seed << " uav " << k;
      ASSERT_EQ(r3.tightenings, r.tightenings) << "seed " << seed << " uav " << k;
      ASSERT_EQ(r.found, all.found) << "seed " << seed << " uav " << k;
      ASSERT_EQ(r2.nodes, r.nodes) << "seed " << seed << " uav " << k;
      ASSERT_EQ(r2.cost, r.cost) << "seed " << seed << " uav " << k;
      ASSERT_EQ(r2.states, r.states) << "seed " << seed << " uav " << k;
      ASSERT_EQ(r2.tighten_states, r.tighten_states) << "seed " << seed << " uav " << k;
      ASSERT_EQ(r2.tightenings, r.tightenings) << "seed " << seed << " uav " << k;
      if (!r.found) continue;
      const double brute = ref.brute_force_cost(Method::Stwo, earlier, s.uavs[k]);
      ASSERT_TRUE(near(all.cost, brute)) << "seed " << seed << " uav " << k << ": " << all.cost << " vs " << brute;
      ASSERT_TRUE(near(r.cost, brute)) << "seed " << seed << " uav " << k << ": " << r.cost << " vs " << brute;
      UavPlan plan;
      plan.id = s.uavs[k].id;
      plan.departure = s.uavs[k].departure;
      plan.arrival = plan.departure + static_cast<int>(r.nodes.size()) - 1;
      plan.rate_mbps = s.uavs[k].rate_mbps;
      plan.nodes = r.nodes;
      plan.cost = r.cost;
      for (std::size_t j = 0; j < r.nodes.size(); ++j)
        plan.serving.push_back(policy.serve(r.nodes[j], plan.departure + static_cast<int>(j)).bs);
      tightened += r.tightenings;
      dropped += r.states < all.states;
      ++checked;
      load.add_traffic(plan.departure, plan.serving, plan.rate_mbps);
      earlier.push_back(plan);
    }
    // Every path legal (moves, waits only where allowed, the serving rule)
    // and costing what the DP says, by the independent evaluator.
    if (earlier.size() < s.uavs.size()) continue;  // a UAV without a path: nothing to evaluate
    const Evaluation ev = evaluate_plans(world, Method::Stwo, earlier);
    ASSERT_TRUE(ev.problems.empty()) << "seed " << seed << ": " << ev.problems.front();
    for (std::size_t k = 0; k < earlier.size(); ++k)
      ASSERT_TRUE(near(ev.costs[k], earlier[k].cost)) << "seed " << seed << " uav " << k;
    ++evaluated;
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(evaluated, kDpScenarios / 2);
  EXPECT_GT(tightened, checked / 4);  // the beams on the way lowered U, often
  EXPECT_GT(dropped, checked / 4);    // and the runs kept fewer states than the whole graph
}

// What a beam on the worker throws reaches the caller, as it would on one
// thread, and the DP is usable afterwards (the worker waited for, not left running).
TEST(RegionDp, ABeamBesideTheProgrammeRethrowsOnTheCaller) {
  const Scenario s = random_scenario(900, cycled_options(0));
  const World world(s);
  LoadState load(world, time_steps_needed(world));
  const StwoPolicy policy(world, load);
  const auto nodes = validate_uavs(world);
  std::vector<double> floor(static_cast<std::size_t>(world.node_count()), 0.0);
  const StaticCostToGo to_goal = static_cost_to_go(world, nodes[0].goal, floor, s.cost.alpha);
  const auto throwing = [&](int n, int, int part) {
    if (part == 1) throw std::runtime_error("beam on the worker");
    return to_goal.cost[static_cast<std::size_t>(n)];
  };
  RegionDpQuery q{nodes[0].start, nodes[0].goal, s.uavs[0].departure, s.horizon(), s.motion.allow_wait};
  q.tighten_width = 2;
  q.tighten_cost = 1;
  q.threads = 2;  // no split layers (the default): the beams run beside the programme
  RegionDp dp;
  EXPECT_THROW(dp.run(world, policy, throwing, to_goal, q), std::runtime_error);
  const auto h = [&](int n, int, int) { return to_goal.cost[static_cast<std::size_t>(n)]; };
  EXPECT_TRUE(dp.run(world, policy, h, to_goal, q).found);
}

}  // namespace
