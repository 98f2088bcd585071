// The heuristic is admissible (never above the brute-force cost to go) and
// consistent (h(n) <= c(n, n') + h(n')) on random states of random scenarios,
// for every method, with the plain bound and with an exact table built under
// an earlier, lighter load state (the reuse the planner relies on).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "stwo/model/default_scenario.hpp"
#include "support.hpp"

using namespace stwo;
using namespace stwo::test;

namespace {

class HeuristicTest : public ::testing::TestWithParam<Method> {};

TEST_P(HeuristicTest, AdmissibleAndConsistentOnRandomStates) {
  const Method method = GetParam();
  int consistency_checks = 0, admissibility_checks = 0;
  for (std::uint64_t seed = 300; seed < 340; ++seed) {
    RandomOptions o;
    o.allow_wait = seed % 2 == 0;
    o.background = seed % 3 == 0;
    o.attach_floor = seed % 4 == 1;
    o.departures = seed % 5 < 2;
    const Scenario s = random_scenario(seed, o);
    const World world(s);
    const Reference ref(s);
    const PlanResult r = plan(world, method);
    const int k = static_cast<int>(s.uavs.size()) - 1;  // the last UAV sees the most load
    const auto nodes = validate_uavs(world);
    const int goal = nodes[k].goal, dep = s.uavs[k].departure, deadline = dep + s.horizon();

    LoadState stale(world, time_steps_needed(world)), load(world, time_steps_needed(world));
    if (uses_load_feedback(method))
      for (int u = 0; u < k; ++u) {
        load.add_traffic(r.uavs[u].departure, r.uavs[u].serving, r.uavs[u].rate_mbps);
        if (u < k / 2) stale.add_traffic(r.uavs[u].departure, r.uavs[u].serving, r.uavs[u].rate_mbps);
      }
    const HeuristicParts plain = heuristic_parts(method, world, load, goal, false);
    HeuristicParts with_table = heuristic_parts(method, world, load, goal, false);
    with_table.table = heuristic_parts(method, world, stale, goal, true).table;
    const std::vector<UavPlan> earlier(r.uavs.begin(), r.uavs.begin() + k);

    SplitMix64 rng(seed);
    for (int trial = 0; trial < 25; ++trial) {
      const int p = static_cast<int>(rng.uniform_int(0, world.node_count() - 1));
      const int t = static_cast<int>(rng.uniform_int(dep, deadline - 1));
      if (!world.passable(p) || p == goal || t + plain.to_go.steps[p] > deadline) continue;
      const HeuristicParts* variants[] = {&plain, &with_table};
      for (const HeuristicParts* parts : variants) {
        const Heuristic h = parts->view();
        const double hp = h(p, t);
        // Consistency over every successor the search could generate.
        for (int m = 0; m <= kMoveCount; ++m) {
          if (m == kWait ? !s.motion.allow_wait : !(world.move_mask(p) & (1u << m))) continue;
          const int q = world.move_target(p, m);
          if (t + 1 + h.steps(q) > deadline) continue;
          const double c = s.cost.alpha * world.move_length(m) + serve_for(method, world, load, q, t + 1).cost;
          EXPECT_LE(hp, c + h(q, t + 1) + 1e-9 * std::max(1.0, hp))
              << method_name(method) << " seed " << seed << " node " << p << " t " << t << " move " << m;
          ++consistency_checks;
        }
        // Admissibility against brute force from (p, t) with the UAV's deadline.
        UavSpec from = s.uavs[k];
        from.start = {world.node_i(p) * s.grid.resolution_m, world.node_j(p) * s.grid.resolution_m};
        from.departure = t;
        const double to_go = ref.brute_force_cost(method, earlier, from, deadline - t);
        EXPECT_LE(hp, to_go + 1e-9 * std::max(1.0, to_go))
            << method_name(method) << " seed " << seed << " node " << p << " t " << t;
        ++admissibility_checks;
      }
    }
  }
  EXPECT_GT(consistency_checks, 500);
  EXPECT_GT(admissibility_checks, 100);
}

TEST(Heuristic, ExactTableIsTheTrueCostToGoUnderItsOwnLoad) {
  // Built under the very load the search sees, the table equals the brute-force
  // cost to go wherever the deadline does not bind.
  int checks = 0;
  for (std::uint64_t seed = 400; seed < 420; ++seed) {
    const Scenario s = random_scenario(seed, RandomOptions{});
    const World world(s);
    const Reference ref(s);
    const PlanResult r = plan(world, Method::Stwo);
    const int k = static_cast<int>(s.uavs.size()) - 1;
    LoadState load(world, time_steps_needed(world));
    for (int u = 0; u < k; ++u) load.add_traffic(r.uavs[u].departure, r.uavs[u].serving, r.uavs[u].rate_mbps);
    const int goal = validate_uavs(world)[k].goal;
    const HeuristicParts parts = heuristic_parts(Method::Stwo, world, load, goal, true);
    ASSERT_TRUE(parts.table.has_value());
    const std::vector<UavPlan> earlier(r.uavs.begin(), r.uavs.begin() + k);
    SplitMix64 rng(seed);
    for (int trial = 0; trial < 10; ++trial) {
      const int p = static_cast<int>(rng.uniform_int(0, world.node_count() - 1));
      const int t = static_cast<int>(rng.uniform_int(0, 6));
      if (!world.passable(p)) continue;
      UavSpec from = s.uavs[k];
      from.start = {world.node_i(p) * s.grid.resolution_m, world.node_j(p) * s.grid.resolution_m};
      from.departure = t;
      // A deadline far beyond every loaded step does not bind.
      const double to_go = ref.brute_force_cost(Method::Stwo, earlier, from, 4 * (s.grid.width + s.grid.height));
      EXPECT_NEAR(parts.table->at(p, t), to_go, 1e-9 * std::max(1.0, to_go)) << "seed " << seed;
      ++checks;
    }
  }
  EXPECT_GT(checks, 50);
}

// An update for one start (CostToGoTable::update) makes every cell that a
// search from there can reach equal to a table built afresh under the same
// load: after traffic is added, for a second start with no new traffic
// (the rectangles grow), and after traffic is removed (STWO-NC's rip-ups),
// on the default scenario's 100 x 100 grid where the reach is far from all.
TEST(Heuristic, AnUpdateForOneStartIsExactWhereverItsSearchCanReach) {
  Scenario s = default_scenario();
  s.uav_generator->count = 40;
  regenerate_uavs(s);
  const World world(s);
  const PlanResult r = plan(world, Method::Stwo);
  const auto nodes = validate_uavs(world);
  const int goal = nodes[0].goal, steps = time_steps_needed(world);
  const auto terms = std::make_shared<const SlotTerms>(world, s.cost.beta);
  LoadState load(world, steps);
  auto add = [&](int from, int to, double sign) {
    int last = 0;
    for (int u = from; u < to; ++u) {
      load.add_traffic(r.uavs[u].departure, r.uavs[u].serving, sign * r.uavs[u].rate_mbps);
      last = std::max(last, r.uavs[u].arrival);
    }
    return last + 1;
  };
  add(0, 10, 1.0);
  CostToGoTable table(world, goal, terms, s.cost.gamma, load);
  // The same with every layer's rows split over two threads, however small.
  CostToGoTable split(world, goal, terms, s.cost.gamma, load, 2, 0);
  long long checked = 0, unreached = 0;
  auto expect_exact_in_reach = [&](int start, int departure, const char* what) {
    const CostToGoTable fresh(world, goal, terms, s.cost.gamma, load);
    ASSERT_EQ(fresh.t_flat(), table.t_flat());
    for (int t = departure; t <= table.t_flat(); ++t)
      for (int p = 0; p < world.node_count(); ++p) {
        const int reach =
            std::max(std::abs(world.node_i(p) - world.node_i(start)), std::abs(world.node_j(p) - world.node_j(start)));
        if (!world.passable(p)) continue;
        if (reach > t - departure) {
          ++unreached;
          continue;
        }
        ASSERT_EQ(table.at(p, t), fresh.at(p, t)) << what << ": node " << p << " t " << t;
        ASSERT_EQ(split.at(p, t), fresh.at(p, t)) << what << " (two threads): node " << p << " t " << t;
        ++checked;
      }
  };
  auto update = [&](int changed, int from, int start) {
    table.update(load, changed, from, start);
    split.update(load, changed, from, start);
  };
  int changed = add(10, 25, 1.0);
  update(changed, 0, nodes[25].start);
  expect_exact_in_reach(nodes[25].start, 0, "after bookings");
  update(0, 0, nodes[30].start);  // no new traffic, another start
  expect_exact_in_reach(nodes[30].start, 0, "another start");
  changed = add(5, 20, -1.0);  // rip-ups: the load falls
  update(changed, 3, nodes[35].start);
  expect_exact_in_reach(nodes[35].start, 3, "after rip-ups");
  // Then a search departing earlier, from the grid's border.
  int border = -1;
  for (int p = 0; p < world.node_count() && border < 0; ++p)
    if (world.passable(p) && world.node_j(p) == 0) border = p;
  ASSERT_GE(border, 0);
  update(0, 0, border);
  expect_exact_in_reach(border, 0, "an earlier departure from the border");
  EXPECT_GT(checked, 100000);
  EXPECT_GT(unreached, 10000);  // the reach left much of the grid out
}

TEST(Heuristic, RoundDownToFloatGivesTheLargestFloatNotAbove) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(round_down_to_float(inf), std::numeric_limits<float>::infinity());
  EXPECT_EQ(round_down_to_float(-inf), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(round_down_to_float(1e300), std::numeric_limits<float>::max());
  EXPECT_EQ(round_down_to_float(0.0), 0.0f);
  EXPECT_EQ(round_down_to_float(-1e-300), -std::numeric_limits<float>::denorm_min());
  SplitMix64 rng(7);
  for (int k = 0; k < 100000; ++k) {
    const double v = (rng.uniform01() - 0.3) * std::pow(10.0, static_cast<double>(rng.uniform_int(-8, 8)));
    const float f = round_down_to_float(v);
    ASSERT_LE(static_cast<double>(f), v) << v;
    ASSERT_GT(static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity())), v) << v;
  }
}

TEST(Heuristic, FloatLayersAreTheDoubleLayersRoundedDown) {
  // Built in one pass, each float layer is its double layer rounded down
  // once (the pass itself runs in double), so h only drops by one rounding.
  int checks = 0;
  for (std::uint64_t seed = 430; seed < 440; ++seed) {
    const Scenario s = random_scenario(seed, RandomOptions{});
    const World world(s);
    const PlanResult r = plan(world, Method::Stwo);
    LoadState load(world, time_steps_needed(world));
    for (const auto& u : r.uavs) load.add_traffic(u.departure, u.serving, u.rate_mbps);
    const int goal = validate_uavs(world)[0].goal;
    const auto terms = std::make_shared<const SlotTerms>(world, s.cost.beta);
    const CostToGoTable exact(world, goal, terms, s.cost.gamma, load);
    const CostToGoTable rounded(world, goal, terms, s.cost.gamma, load, 1, CostToGoTable::kParallelMinCells,
                                std::numeric_limits<int>::max(), true);
    ASSERT_EQ(exact.t_flat(), rounded.t_flat());
    ASSERT_GT(exact.t_flat(), 0) << "seed " << seed << ": no layers to compare";
    ASSERT_TRUE(rounded.float_layers());
    for (int t = 0; t <= exact.t_flat(); ++t)
      for (int p = 0; p < world.node_count(); ++p) {
        if (!world.passable(p)) continue;
        const double d = exact.at(p, t);
        ASSERT_EQ(rounded.at(p, t), t >= exact.t_flat() ? d : static_cast<double>(round_down_to_float(d)))
            << "seed " << seed << " node " << p << " t " << t;
        ++checks;
      }
  }
  EXPECT_GT(checks, 1000);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, HeuristicTest, ::testing::ValuesIn(kOnePassMethods),
                         [](const auto& param_info) { return test_name(param_info.param); });

}  // namespace
