// --order: planning orders are the documented permutations, results keep the
// scenario's UAV order, every UAV is still optimal under the load of the UAVs
// planned before it, and `check`'s re-evaluation follows the recorded order.
#include <gtest/gtest.h>

#include <numeric>

#include "stwo/eval/evaluate.hpp"
#include "support.hpp"

using namespace stwo;
using namespace stwo::test;

namespace {

TEST(Order, ParsesTheDocumentedNames) {
  for (const char* name : {"given", "longest-first", "shortest-first", "random:0", "random:42"})
    EXPECT_EQ(order_name(*parse_order(name)), name);
  for (const char* bad : {"", "longest", "random:", "random:-1", "random:x", "Given"})
    EXPECT_FALSE(parse_order(bad)) << bad;
}

TEST(Order, LongestFirstSortsByStaticShortestDistanceWithTiesByIndex) {
  const Scenario s = random_scenario(5, {});
  const World w(s);
  const auto nodes = validate_uavs(w);
  const auto longest = planning_order(w, *parse_order("longest-first"));
  const auto shortest = planning_order(w, *parse_order("shortest-first"));
  auto dist = [&](int k) {
    return static_cost_to_go(w, nodes[k].goal, std::vector<double>(w.node_count(), 0.0), 1.0).cost[nodes[k].start];
  };
  for (std::size_t i = 1; i < longest.size(); ++i) {
    EXPECT_TRUE(dist(longest[i - 1]) > dist(longest[i]) ||
                (dist(longest[i - 1]) == dist(longest[i]) && longest[i - 1] < longest[i]));
    EXPECT_TRUE(dist(shortest[i - 1]) < dist(shortest[i]) ||
                (dist(shortest[i - 1]) == dist(shortest[i]) && shortest[i - 1] < shortest[i]));
  }
  std::vector<int> given(s.uavs.size());
  std::iota(given.begin(), given.end(), 0);
  EXPECT_EQ(planning_order(w, {}), given);
  auto r1 = planning_order(w, *parse_order("random:7")), r2 = planning_order(w, *parse_order("random:7"));
  EXPECT_EQ(r1, r2);
  std::sort(r1.begin(), r1.end());
  EXPECT_EQ(r1, given);
}

TEST(Order, EveryUavIsOptimalUnderTheUavsPlannedBeforeIt) {
  int reordered = 0;
  for (std::uint64_t seed = 0; seed < 24; ++seed) {
    RandomOptions o;
    o.allow_wait = seed % 2;
    o.departures = (seed / 2) % 2;
    const Scenario s = random_scenario(300 + seed, o);
    const World w(s);
    const Reference ref(s);
    for (const char* name : {"longest-first", "shortest-first", "random:3"}) {
      PlanOptions options;
      options.order = *parse_order(name);
      for (Method m : {Method::Optical, Method::Stwo}) {
        const PlanResult r = plan(w, m, options);
        ASSERT_EQ(r.uavs.size(), s.uavs.size());
        for (std::size_t k = 0; k < r.uavs.size(); ++k) EXPECT_EQ(r.uavs[k].id, s.uavs[k].id);  // scenario order kept
        ASSERT_EQ(r.planning_order.size(), s.uavs.size());
        ASSERT_TRUE(every_uav_optimal(ref, m, s, r)) << name << " seed " << seed;
        EXPECT_TRUE(evaluate_plans(w, m, r.uavs, r.planning_order).problems.empty());
        std::vector<int> given(s.uavs.size());
        std::iota(given.begin(), given.end(), 0);
        reordered += r.planning_order != given;
      }
    }
  }
  EXPECT_GT(reordered, 100);
}

}  // namespace
