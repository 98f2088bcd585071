// Exactness: on random small scenarios every planner's per-UAV cost equals a
// brute-force Dijkstra over the whole space-time graph under the same load
// state, for every method, with waits on and off, departures > 0, background
// load and an attach floor; and the heuristic settings only change effort.
#include <gtest/gtest.h>

#include "stwo/model/default_scenario.hpp"
#include "stwo/eval/evaluate.hpp"
#include "stwo/model/generator.hpp"
#include "support.hpp"

using namespace stwo;
using namespace stwo::test;

namespace {

// The cycled options and random weights: every combination in 32 seeds.
RandomOptions options_for(std::uint64_t seed) {
  RandomOptions o = cycled_options(seed);
  o.random_weights = (seed / 16) % 2 == 1;
  return o;
}

constexpr int kScenarios = 64;  // per method: every combination of the five options, twice

class Optimality : public ::testing::TestWithParam<Method> {};

TEST_P(Optimality, EveryUavCostEqualsBruteForceDijkstra) {
  const Method method = GetParam();
  int uavs_checked = 0, with_wait = 0, with_departure = 0, with_floor = 0, with_background = 0;
  for (std::uint64_t seed = 0; seed < kScenarios; ++seed) {
    const RandomOptions o = options_for(seed);
    const Scenario s = random_scenario(seed, o);
    const World world(s);
    const Reference ref(s);
    const PlanResult r = plan(world, method);
    ASSERT_TRUE(every_uav_optimal(ref, method, s, r)) << "seed " << seed;
    uavs_checked += static_cast<int>(s.uavs.size());
    with_wait += o.allow_wait;
    with_departure += o.departures;
    with_floor += o.attach_floor && s.radio.rsrp_min_dbm.has_value();
    with_background += o.background;
  }
  EXPECT_GE(uavs_checked, 3 * kScenarios);
  EXPECT_GT(with_wait, 0);
  EXPECT_GT(with_departure, 0);
  EXPECT_GT(with_floor, 0);
  EXPECT_GT(with_background, 0);
}

// The same proof on cities of polygon footprints with holes and raised parts
// (docs/FORMATS.md): no-fly from the reference's winding-number footprint test.
TEST_P(Optimality, PolygonBuildingsEveryUavCostEqualsBruteForce) {
  const Method method = GetParam();
  int polygons = 0, raised = 0, uavs_checked = 0;
  for (std::uint64_t seed = 100; seed < 100 + kScenarios / 2; ++seed) {
    RandomOptions o = options_for(seed);
    o.polygons = true;
    const Scenario s = random_scenario(seed, o);
    for (const auto& b : s.buildings) polygons += b.is_polygon(), raised += b.min_height_m > 0;
    const World world(s);
    const Reference ref(s);
    for (int n = 0; n < world.node_count(); ++n)
      ASSERT_EQ(world.passable(n), ref.passable(world.node_i(n), world.node_j(n))) << "seed " << seed << " node " << n;
    const PlanResult r = plan(world, method);
    ASSERT_TRUE(every_uav_optimal(ref, method, s, r)) << "seed " << seed;
    uavs_checked += static_cast<int>(s.uavs.size());
  }
  EXPECT_GT(polygons, kScenarios / 4);
  EXPECT_GT(raised, 0);
  EXPECT_GE(uavs_checked, kScenarios);
}

TEST_P(Optimality, ReportedCostsAndServingAgreeWithReevaluation) {
  const Method method = GetParam();
  for (std::uint64_t seed = 100; seed < 100 + kScenarios; ++seed) {
    const Scenario s = random_scenario(seed, options_for(seed));
    const World world(s);
    const PlanResult r = plan(world, method);
    const Evaluation ev = evaluate_plans(world, method, r.uavs);
    ASSERT_TRUE(ev.problems.empty()) << ev.problems.front();
    for (std::size_t k = 0; k < r.uavs.size(); ++k) {
      EXPECT_EQ(ev.costs[k], r.uavs[k].cost) << "seed " << seed << " uav " << k;
      EXPECT_EQ(ev.lengths_m[k], r.uavs[k].length_m);
    }
    // The independent reference agrees on each step's serving BS.
    const Reference ref(s);
    for (std::size_t k = 0; k < r.uavs.size(); ++k) {
      const std::vector<UavPlan> earlier(r.uavs.begin(), r.uavs.begin() + static_cast<long>(k));
      const auto L =
          ref.loads(uses_load_feedback(method) ? earlier : std::vector<UavPlan>{}, time_steps_needed(world) + 1);
      const auto& u = r.uavs[k];
      for (std::size_t t = 0; t < u.nodes.size(); ++t) {
        const int bs = ref.node_cost(method, L, world.node_i(u.nodes[t]), world.node_j(u.nodes[t]),
                                     u.departure + static_cast<int>(t))
                           .second;
        ASSERT_EQ(bs, u.serving[t]) << "seed " << seed << " uav " << k << " step " << t << ": "
                                    << ref.describe(method, L, world.node_i(u.nodes[t]), world.node_j(u.nodes[t]),
                                                    u.departure + static_cast<int>(t));
      }
    }
  }
}

TEST_P(Optimality, EveryHeuristicSettingIsExact) {
  // Ties may give other optimal paths, so later UAVs may see other loads:
  // each run is checked against brute force under its own earlier plans.
  const Method method = GetParam();
  PlanOptions plain;
  plain.use_tables = false;  // the plain bound alone
  PlanOptions regions;       // a region table for every UAV (region_table.hpp)
  regions.cost_to_go = PlanOptions::CostToGo::Regions;
  PlanOptions tables;  // goal tables only
  tables.cost_to_go = PlanOptions::CostToGo::Tables;
  PlanOptions stale;  // every table update first tried stale (planners.cpp)
  stale.stale_first_min_work = 0;
  int region_searches = 0, stale_searches = 0, stale_capped = 0;
  for (std::uint64_t seed = 200; seed < 200 + kScenarios / 2; ++seed) {
    const Scenario s = random_scenario(seed, options_for(seed));
    const World world(s);
    const Reference ref(s);
    for (const auto& [options, label] : {std::pair{plain, "plain heuristic"}, std::pair{regions, "region tables"},
                                         std::pair{tables, "goal tables"}, std::pair{stale, "stale first"}}) {
      const PlanResult r = plan(world, method, options);
      if (options.cost_to_go == PlanOptions::CostToGo::Regions) region_searches += r.region_tables;
      stale_searches += r.stale_searches;
      stale_capped += r.stale_expansions > 0;
      ASSERT_TRUE(every_uav_optimal(ref, method, s, r)) << "seed " << seed << " (" << label << ")";
    }
  }
  if (uses_load_feedback(method)) {
    EXPECT_GE(region_searches, kScenarios / 2) << "regions were never used";
    // Both outcomes of a stale try ran: kept, and given up for a fresh table.
    EXPECT_GT(stale_searches, 0);
    EXPECT_GT(stale_capped, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, Optimality, ::testing::ValuesIn(kOnePassMethods),
                         [](const auto& param_info) { return test_name(param_info.param); });

}  // namespace

namespace {

// Mid-size scenarios: the table-guided search and the plain-bound search give
// the same cost for every UAV under the same load (that of the planned run).
void expect_plain_search_agrees(const Scenario& s, Method method) {
  const World world(s);
  const PlanResult r = plan(world, method);
  LoadState load(world, time_steps_needed(world));
  for (std::size_t k = 0; k < r.uavs.size(); ++k) {
    const SearchResult plain = plan_one(world, method, load, static_cast<int>(k), false);
    const SearchResult tabled = plan_one(world, method, load, static_cast<int>(k), true);
    ASSERT_TRUE(plain.found);
    EXPECT_TRUE(near(plain.cost, r.uavs[k].cost))
        << method_name(method) << " uav " << k << ": plain " << plain.cost << " vs planned " << r.uavs[k].cost;
    EXPECT_TRUE(near(tabled.cost, r.uavs[k].cost)) << method_name(method) << " uav " << k;
    EXPECT_LE(tabled.expansions, plain.expansions) << method_name(method) << " uav " << k;
    load.add_traffic(r.uavs[k].departure, r.uavs[k].serving, r.uavs[k].rate_mbps);
  }
}

TEST(Extremes, HugeWeightsKeepTheSearchExact) {
  // Costs 1e12 times the heuristic's start value once overflowed the open
  // list's integer key; the key is now a double number of quanta.
  for (double beta : {1e6, 1e12, 1e18}) {
    Scenario s;
    s.grid = {3, 3, 200.0};
    s.base_stations = {{"A", 200, 0, 25, {"L"}}};
    s.links = {{"L", "bs_core", 10, 0}};
    s.uavs = {{0, {0, 0}, {200, 0}, 1000, 0}};
    s.cost.beta = beta;
    const World world(s);
    const Reference ref(s);
    for (Method m : kPaperMethods) {
      const PlanResult r = plan(world, m);
      EXPECT_TRUE(near(r.uavs[0].cost, ref.brute_force_cost(m, {}, s.uavs[0])))
          << method_name(m) << " beta " << beta << ": " << r.uavs[0].cost;
      EXPECT_EQ(r.uavs[0].nodes.size(), 2u) << method_name(m) << " beta " << beta;
    }
  }
}

// A generated city whose 5 / 10 Gbps links congest under a few dozen UAVs.
CityOptions congested_city(int side, int buildings_and_bss, int uavs, std::uint64_t seed) {
  CityOptions o;
  o.width = o.height = side;
  o.buildings = o.base_stations = buildings_and_bss;
  o.aggregation_nodes = 3;
  o.uavs = uavs;
  o.bs_agg_gbps = 5;
  o.agg_core_gbps = 10;
  o.seed = seed;
  return o;
}

TEST(MidSize, TablesAgreeWithThePlainSearchOnAGeneratedCity) {
  const Scenario s = generate_city(congested_city(40, 6, 24, 11));
  for (Method m : {Method::Optical, Method::Stwo}) expect_plain_search_agrees(s, m);
}

TEST(MidSize, RegionTablesGiveTheTablesCostsWithAsFewExpansions) {
  CityOptions o = congested_city(60, 8, 30, 5);
  o.goals = 3;
  o.departure_window = 40;
  const World world(generate_city(o));
  PlanOptions tables, regions;
  tables.cost_to_go = PlanOptions::CostToGo::Tables;
  regions.cost_to_go = PlanOptions::CostToGo::Regions;
  for (Method m : {Method::Optical, Method::Stwo}) {
    const PlanResult a = plan(world, m, tables), b = plan(world, m, regions);
    EXPECT_EQ(b.region_tables, 30) << method_name(m);
    EXPECT_GT(b.region_states, 0) << method_name(m);
    for (std::size_t k = 0; k < a.uavs.size(); ++k) {
      // Both exact under the same earlier load as long as the paths agree;
      // where an earlier tie went the other way the loads differ: stop there.
      EXPECT_TRUE(near(a.uavs[k].cost, b.uavs[k].cost)) << method_name(m) << " uav " << k;
      EXPECT_LE(b.uavs[k].expansions, 2 * static_cast<std::int64_t>(b.uavs[k].nodes.size()))
          << method_name(m) << " uav " << k;
      if (a.uavs[k].nodes != b.uavs[k].nodes) break;
    }
  }
}

TEST(MidSize, TablesAgreeWithThePlainSearchOnThePaperScenario) {
  Scenario s = default_scenario();
  s.uav_generator->count = 8;
  s.links[0].capacity_gbps = s.links[1].capacity_gbps = 5;  // make 8 UAVs congest
  regenerate_uavs(s);
  for (Method m : {Method::Optical, Method::Stwo}) expect_plain_search_agrees(s, m);
}

}  // namespace
