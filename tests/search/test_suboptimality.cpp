// The bounded mode (--suboptimality EPS) against brute force: every UAV's cost
// is within (1 + EPS) of its optimum under the load it saw, and its recorded
// bound is a true lower bound; the early-exit serving rule equals the full
// scan; plans are byte-identical on 1 and 2 threads; the memory refusal.
#include <gtest/gtest.h>

#include <chrono>
#include <set>

#include "stwo/model/metrics.hpp"
#include "stwo/io/result_io.hpp"
#include "stwo/model/generator.hpp"
#include "support.hpp"

using namespace stwo;
using namespace stwo::test;

namespace {

constexpr double kTol = 1e-9;

}  // namespace

class Bounded : public ::testing::TestWithParam<Method> {};

TEST_P(Bounded, CostWithinOnePlusEpsOfBruteForceAndBoundBelowIt) {
  const Method method = GetParam();
  int checked = 0, above_optimum = 0;
  for (double eps : {0.05, 0.3, 2.0}) {
    PlanOptions options;
    options.suboptimality = eps;
    for (std::uint64_t seed = 0; seed < 24; ++seed) {
      const Scenario s = random_scenario(seed + 1000, cycled_options(seed));
      const World world(s);
      const Reference ref(s);
      const PlanResult r = plan(world, method, options);
      ASSERT_EQ(r.uavs.size(), s.uavs.size());
      for (std::size_t k = 0; k < s.uavs.size(); ++k) {
        const std::vector<UavPlan> earlier(r.uavs.begin(), r.uavs.begin() + static_cast<long>(k));
        const double best = ref.brute_force_cost(method, earlier, s.uavs[k]);
        const auto& u = r.uavs[k];
        ASSERT_LE(u.cost, (1 + eps) * best * (1 + kTol) + kTol) << "eps " << eps << " seed " << seed << " uav " << k;
        ASSERT_GE(u.cost, best * (1 - kTol) - kTol);
        ASSERT_LE(u.bound, best * (1 + kTol) + kTol) << "bound above the optimum";
        ASSERT_LE(u.cost, (1 + eps) * u.bound * (1 + kTol) + kTol) << "certificate does not hold";
        above_optimum += u.cost > best * (1 + 1e-9) + 1e-9;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 3 * 24 * 3);
  RecordProperty("above_optimum", above_optimum);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, Bounded, ::testing::ValuesIn(kOnePassMethods),
                         [](const auto& param_info) { return test_name(param_info.param); });

TEST(Bounded, KeepsTheGuaranteeOnAGeneratedCity) {
  CityOptions o;
  o.width = 40;
  o.height = 40;
  o.buildings = 8;
  o.base_stations = 6;
  o.uavs = 40;
  o.goals = 2;
  o.departure_window = 20;
  o.bs_agg_gbps = 4;
  o.seed = 7;
  const Scenario s = generate_city(o);
  const World world(s);
  PlanOptions options;
  options.suboptimality = 0.05;
  const PlanResult r = plan(world, Method::Stwo, options);
  LoadState load(world, time_steps_needed(world));
  for (std::size_t k = 0; k < r.uavs.size(); ++k) {
    const SearchResult exact = plan_one(world, Method::Stwo, load, static_cast<int>(k), true);
    ASSERT_TRUE(exact.found);
    ASSERT_LE(r.uavs[k].cost, 1.05 * exact.cost * (1 + kTol)) << "uav " << k;
    ASSERT_LE(r.uavs[k].bound, exact.cost * (1 + kTol)) << "uav " << k;
    load.add_traffic(r.uavs[k].departure, r.uavs[k].serving, r.uavs[k].rate_mbps);
  }
}

TEST(EarlyExit, ServingEqualsTheFullScanBitForBit) {
  int checks = 0;
  for (std::uint64_t seed = 0; seed < 16; ++seed) {
    const Scenario s = random_scenario(seed + 2000, cycled_options(seed));
    const World world(s);
    const PlanResult r = plan(world, Method::Vanilla);  // congests: a varied load
    LoadState load(world, time_steps_needed(world));
    for (const auto& u : r.uavs) load.add_traffic(u.departure, u.serving, u.rate_mbps);
    const auto& c = s.cost;
    for (int n = 0; n < world.node_count(); ++n) {
      if (!world.passable(n)) continue;
      for (int t = 0; t < load.time_steps(); t += 3) {
        int best = -1, best_opt = -1;
        double best_c = 0, best_copt = 0;
        for (int b : world.eligible(n)) {
          const double v = c.beta * world.csig(n, b) + c.gamma * load.c_opt(b, t);
          if (best < 0 || v < best_c) best = b, best_c = v;
          if (best_opt < 0 || load.c_opt(b, t) < best_copt) best_opt = b, best_copt = load.c_opt(b, t);
        }
        const Serving st = serve_for(Method::Stwo, world, load, n, t);
        ASSERT_EQ(st.bs, best);
        ASSERT_EQ(st.cost, best_c);
        const Serving op = serve_for(Method::Optical, world, load, n, t);
        ASSERT_EQ(op.bs, best_opt);
        ASSERT_EQ(op.cost, c.gamma * best_copt);
        ++checks;
      }
    }
  }
  EXPECT_GT(checks, 1000);
}

TEST(Threads, OneAndTwoThreadsGiveByteIdenticalResults) {
  CityOptions o;
  o.width = 48;
  o.height = 40;
  o.buildings = 12;
  o.base_stations = 7;
  o.uavs = 25;
  o.goals = 3;
  o.departure_window = 15;
  o.rsrp_min_dbm = -95;
  o.seed = 11;
  const Scenario s = generate_city(o);
  std::string text[2];
  for (int threads : {1, 2}) {
    const World world(s, threads);
    PlanOptions options;
    options.threads = threads;
    options.parallel_min_cells = 0;  // split even this small grid's layers
    const PlanResult r = plan(world, Method::Stwo, options);
    text[threads - 1] = result_to_json(world, r, compute_metrics(world, r.uavs), false).dump();
  }
  EXPECT_EQ(text[0], text[1]);
  EXPECT_GT(text[0].size(), 1000u);
}

TEST(MemoryBudget, RefusesBeforePlanningWithTheNeed) {
  CityOptions o;
  o.width = 60;
  o.height = 60;
  o.uavs = 10;
  o.goals = 3;
  const Scenario s = generate_city(o);
  const World world(s);
  PlanOptions tables_only;  // the exact tables' formula (auto may take the coarse option instead)
  tables_only.cost_to_go = PlanOptions::CostToGo::Tables;
  const EngineMemory need = engine_memory_bytes(world, Method::Stwo, tables_only);
  std::set<std::pair<double, double>> goals;
  for (const auto& u : s.uavs) goals.insert({u.goal.x, u.goal.y});
  const int g = static_cast<int>(goals.size());
  ASSERT_GE(g, 2);
  EXPECT_EQ(need.table_goals, g);
  // Per goal: the layers and the flat part (8 bytes a cell each), the
  // diagonal mask (1 byte a cell) and a cell index per node; the shared slots.
  EXPECT_NEAR(
      need.tables,
      g * (62.0 * 62 * ((time_steps_needed(world) - 1 + 1) * 8 + 1) + 4.0 * 3600) + 62.0 * 62 * 10 * world.bs_count(),
      1.0);
  EXPECT_EQ(engine_memory_bytes(world, Method::Vanilla, PlanOptions{}).tables, 0.0);
  PlanOptions bounded = tables_only;  // float layers: 4 bytes a cell-layer
  bounded.suboptimality = 0.05;
  EXPECT_NEAR(need.tables - engine_memory_bytes(world, Method::Stwo, bounded).tables,
              g * 62.0 * 62 * (time_steps_needed(world) - 1) * 4, 1.0);
  PlanOptions options = tables_only;
  options.memory_budget_mb = need.total() / (1024.0 * 1024.0) / 2;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    plan(world, Method::Stwo, options);
    FAIL() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs about"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::to_string(g) + " goals"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  options.memory_budget_mb = need.total() / (1024.0 * 1024.0) * 2;
  EXPECT_EQ(plan(world, Method::Stwo, options).uavs.size(), s.uavs.size());
}

TEST(TruncatedTables, CutTablesKeepEveryCostExact) {
  CityOptions o;
  o.width = 40;
  o.height = 40;
  o.buildings = 8;
  o.base_stations = 6;
  o.uavs = 30;
  o.goals = 2;
  o.departure_window = 30;
  o.bs_agg_gbps = 4;
  o.seed = 9;
  const Scenario s = generate_city(o);
  const World world(s);
  const PlanResult full = plan(world, Method::Stwo);
  PlanOptions cut;
  cut.cost_to_go = PlanOptions::CostToGo::Tables;  // auto would take the coarse option here
  // Room for about 20 layers per goal: far fewer than the load spans.
  cut.table_memory_mb = 2 * 20 * CostToGoTable::bytes_for(world, 1) / (1024.0 * 1024.0);
  const PlanResult r = plan(world, Method::Stwo, cut);
  EXPECT_TRUE(r.tables_truncated);
  EXPECT_FALSE(full.tables_truncated);
  ASSERT_EQ(r.uavs.size(), full.uavs.size());
  for (std::size_t k = 0; k < r.uavs.size(); ++k)
    ASSERT_NEAR(r.uavs[k].cost, full.uavs[k].cost, 1e-9 * full.uavs[k].cost) << "uav " << k;
  // The coarse option under the same cut: every UAV costs what a full-table
  // search gives under that plan's own earlier UAVs.
  cut.cost_to_go = PlanOptions::CostToGo::Coarse;
  const PlanResult a = plan(world, Method::Stwo, cut);
  EXPECT_EQ(a.coarse_solves, 30);
  LoadState load(world, time_steps_needed(world));
  for (std::size_t k = 0; k < a.uavs.size(); ++k) {
    const SearchResult t = plan_one(world, Method::Stwo, load, static_cast<int>(k), true);
    ASSERT_NEAR(a.uavs[k].cost, t.cost, 1e-9 * t.cost) << "uav " << k;
    load.add_traffic(a.uavs[k].departure, a.uavs[k].serving, a.uavs[k].rate_mbps);
  }
}
