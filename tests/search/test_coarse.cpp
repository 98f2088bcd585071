// The coarse cost-to-go option (coarse_bound.hpp, region_dp.hpp,
// coarse_cache.hpp): the coupled block bound never exceeds the exact cost to
// go, every UAV it plans costs what brute force says, it agrees with the
// exact tables on mid-size cities, and it is tight where load dominates.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "stwo/model/generator.hpp"
#include "stwo/eval/evaluate.hpp"
#include "stwo/search/coarse_bound.hpp"
#include "stwo/search/coarse_cache.hpp"

#include <iostream>
#include "support.hpp"

using namespace stwo;
using namespace stwo::test;

namespace {

constexpr int kScenarios = 48;
// The measured share is printed by the test; the pin sits just below it.
constexpr double kTightShare = 0.95;  // measured: mean 0.972, least 0.909

RandomOptions options_for(std::uint64_t seed) {
  RandomOptions o = cycled_options(seed);
  o.random_weights = (seed / 16) % 2 == 1;
  o.polygons = (seed / 32) % 2 == 1;
  return o;
}

// Background node costs as the planner forms them (coarse_cache.hpp).
std::vector<double> background_costs(const World& world, double scale, double gamma, const LoadState& load) {
  std::vector<double> w(static_cast<std::size_t>(world.node_count()), std::numeric_limits<double>::infinity());
  for (int n = 0; n < world.node_count(); ++n) {
    const auto list = world.eligible(n);
    for (std::size_t k = 0; k < list.size(); ++k)
      w[static_cast<std::size_t>(n)] = std::min(
          w[static_cast<std::size_t>(n)], scale * world.eligible_csig(n, k) + gamma * load.background_c_opt()[list[k]]);
  }
  return w;
}

// h^ <= J everywhere: J from an exact table under the same load, for every
// block size, and from a table built under more load than the coarse one saw
// (a stale coarse table stays a lower bound).
TEST(Coarse, BoundNeverExceedsTheExactCostToGo) {
  int checks = 0, polygons = 0, floors = 0, waits = 0;
  for (std::uint64_t seed = 0; seed < kScenarios; ++seed) {
    const RandomOptions o = options_for(seed);
    const Scenario s = random_scenario(500 + seed, o);
    const World world(s);
    for (Method method : {Method::Optical, Method::Stwo}) {
      const PlanResult r = plan(world, method);
      LoadState light(world, time_steps_needed(world)), heavy(world, time_steps_needed(world));
      for (std::size_t u = 0; u < r.uavs.size(); ++u) {
        heavy.add_traffic(r.uavs[u].departure, r.uavs[u].serving, r.uavs[u].rate_mbps);
        if (u < r.uavs.size() / 2) light.add_traffic(r.uavs[u].departure, r.uavs[u].serving, r.uavs[u].rate_mbps);
      }
      const double scale = method == Method::Stwo ? s.cost.beta : 0.0;
      const int goal = validate_uavs(world)[0].goal;
      const auto terms = std::make_shared<const SlotTerms>(world, scale);
      const CostToGoTable exact(world, goal, terms, s.cost.gamma, heavy);
      for (int block : {1, 2, 3, 4}) {
        for (const LoadState* seen : {&light, &heavy}) {
          const CoarseCharges charges(world, block, scale, s.cost.gamma, *seen);
          const StaticCostToGo h_bg =
              static_cost_to_go(world, goal, background_costs(world, scale, s.cost.gamma, *seen), s.cost.alpha);
          const CoarseCostToGo coarse(world, goal, charges, h_bg, *seen);
          for (int t = 0; t < time_steps_needed(world); ++t)
            for (int p = 0; p < world.node_count(); ++p) {
              if (!world.passable(p)) continue;
              const double j = exact.at(p, t), h = coarse.at(p, t);
              if (!(j < std::numeric_limits<double>::infinity())) continue;
              ASSERT_LE(h, j * (1 + 1e-12) + 1e-12)
                  << "seed " << seed << " block " << block << " node " << p << " t " << t << " " << method_name(method);
              ++checks;
            }
        }
      }
    }
    polygons += o.polygons;
    floors += s.radio.rsrp_min_dbm.has_value();
    waits += o.allow_wait;
  }
  EXPECT_GT(checks, 100000);
  EXPECT_GT(polygons, 0);
  EXPECT_GT(floors, 0);
  EXPECT_GT(waits, 0);
}

// What the DP's guide shares per block (coarse_cache.hpp) is what at() gives
// each node: on every block at least K from the goal, bit for bit, at every
// step (past quiet_from too).
TEST(Coarse, BlockPartsGiveEachNodesBoundOnUniformBlocks) {
  int uniform = 0, near = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const Scenario s = random_scenario(520 + seed, options_for(seed * 9));
    const World world(s);
    const PlanResult r = plan(world, Method::Stwo);
    LoadState load(world, time_steps_needed(world));
    for (const UavPlan& u : r.uavs) load.add_traffic(u.departure, u.serving, u.rate_mbps);
    const std::vector<double> bg = background_costs(world, s.cost.beta, s.cost.gamma, load);
    const int goal = validate_uavs(world)[0].goal;
    const StaticCostToGo h_bg = static_cost_to_go(world, goal, bg, s.cost.alpha);
    for (int block : {2, 3}) {
      const CoarseCharges charges(world, block, s.cost.beta, s.cost.gamma, load);
      const CoarseCostToGo table(world, goal, charges, h_bg, load);
      for (int p = 0; p < world.node_count(); ++p) {
        if (!world.passable(p)) continue;
        const int b = table.block_of(p);
        if (!table.uniform(b)) {
          ++near;
          continue;
        }
        ++uniform;
        for (int t = -1; t < time_steps_needed(world); ++t)
          ASSERT_EQ(table.at(p, t), table.with_background(table.block_part(b, t), table.background_to_go(p)))
              << "seed " << seed << " block " << block << " node " << p << " t " << t;
      }
    }
  }
  EXPECT_GT(uniform, 300);  // nodes, each at every step (407 in all)
  EXPECT_GT(near, 0);
}

// Charges brought up to date booking by booking (only the blocks whose
// attaining BS moved are recomputed) equal charges built afresh under the
// final load, bit for bit, on one thread and with the steps split over two;
// so does a table whose every layer is recomputed after each booking in two
// halves of its rows.
TEST(Coarse, ChargesUpdatedAfterBookingsEqualAFreshBuild) {
  int compared = 0, tables = 0;
  PairWorker worker;
  for (std::uint64_t seed = 0; seed < 16; ++seed) {
    const Scenario s = random_scenario(700 + seed, options_for(seed));
    const World world(s);
    const PlanResult r = plan(world, Method::Stwo);
    const int steps = time_steps_needed(world);
    const int goal = validate_uavs(world)[0].goal;
    for (int block : {1, 2, 3}) {
      LoadState booked(world, steps);
      CoarseCharges charges(world, block, s.cost.beta, s.cost.gamma, booked);
      CoarseCharges split(world, block, s.cost.beta, s.cost.gamma, booked);
      const StaticCostToGo h_bg =
          static_cost_to_go(world, goal, background_costs(world, s.cost.beta, s.cost.gamma, booked), s.cost.alpha);
      CoarseCostToGo table(world, goal, split, h_bg, booked);
      for (const UavPlan& u : r.uavs) {
        booked.add_traffic(u.departure, u.serving, u.rate_mbps);
        charges.update(booked, u.departure, u.arrival + 1);
        split.update(booked, u.departure, u.arrival + 1, &worker);
        table.update(booked, 0, steps + block, &worker, 1);
      }
      const CoarseCharges fresh(world, block, s.cost.beta, s.cost.gamma, booked);
      for (int t = 0; t < charges.time_steps(); ++t)
        for (int b = 0; b < charges.block_count(); ++b) {
          ASSERT_EQ(charges.at(b, t), fresh.at(b, t)) << "seed " << seed << " block " << block << " t " << t;
          ASSERT_EQ(split.at(b, t), fresh.at(b, t)) << "seed " << seed << " block " << block << " t " << t;
          ++compared;
        }
      const CoarseCostToGo fresh_table(world, goal, fresh, h_bg, booked);
      for (int t = -1; t < steps; ++t)
        for (int p = 0; p < world.node_count(); ++p)
          if (world.passable(p)) {
            ASSERT_EQ(table.at(p, t), fresh_table.at(p, t)) << "seed " << seed << " block " << block << " t " << t;
            ++tables;
          }
    }
  }
  EXPECT_GT(compared, 10000);
  EXPECT_GT(tables, 10000);
}

// Every UAV planned through the coarse DP costs its brute-force optimum under
// its own earlier plans, for every load-aware method and block size, with
// polygons, holes, attach floors, waits, departures and own traffic.
TEST(Coarse, EveryUavCostEqualsBruteForce) {
  int checked = 0, solves = 0, raised = 0, own = 0, probed = 0;
  for (std::uint64_t seed = 0; seed < kScenarios; ++seed) {
    Scenario s = random_scenario(600 + seed, options_for(seed));
    s.cost.count_own_traffic = seed % 3 == 2;
    own += s.cost.count_own_traffic;
    const World world(s);
    const Reference ref(s);
    for (Method method : {Method::Optical, Method::Stwo})
      for (int block : {1, 2, 3}) {
        PlanOptions options;
        options.cost_to_go = PlanOptions::CostToGo::Coarse;
        options.coarse_block = block;
        // Odd seeds: no beam, so U starts at the bound and is raised.
        if (seed % 2 == 1) options.coarse_beam = 0;
        // Every third seed splits every DP layer over two threads, every third
        // other runs the beams on the way beside the programme (region_dp.hpp).
        options.threads = seed % 3 == 0 ? 1 : 2;
        if (seed % 3 == 1) options.parallel_min_layer = 1;
        const PlanResult r = plan(world, method, options);
        solves += r.coarse_solves;
        raised += r.coarse_rounds > r.coarse_solves;
        // With the beam, U is a real path's cost: one exact round each
        // (region_dp.hpp), unless the probe found the optimum first.
        if (options.coarse_beam > 0) {
          ASSERT_EQ(r.coarse_rounds + r.coarse_probe_hits, r.coarse_solves) << "seed " << seed;
          probed += r.coarse_probe_hits;
        }
        ASSERT_TRUE(every_uav_optimal(ref, method, s, r)) << "seed " << seed << " block " << block;
        checked += static_cast<int>(s.uavs.size());
        const Evaluation ev = evaluate_plans(world, method, r.uavs);
        ASSERT_TRUE(ev.problems.empty()) << ev.problems.front();
        for (std::size_t k = 0; k < r.uavs.size(); ++k) ASSERT_EQ(ev.costs[k], r.uavs[k].cost) << "seed " << seed;
      }
  }
  EXPECT_GE(checked, 6 * 3 * kScenarios);
  EXPECT_EQ(solves, checked);  // every UAV went through the DP
  EXPECT_GT(raised, 0);        // and U had to be raised somewhere
  EXPECT_GT(probed, 0);        // probes solved some, the beam and its round the others
  EXPECT_LT(probed, solves / 2);
  EXPECT_GT(own, 0);
}

CityOptions loaded_city(int side, int uavs, std::uint64_t seed) {
  CityOptions o;
  o.width = o.height = side;
  o.buildings = o.base_stations = 8;
  o.aggregation_nodes = 3;
  o.uavs = uavs;
  o.bs_agg_gbps = 5;
  o.agg_core_gbps = 10;
  o.goals = 3;
  o.departure_window = 40;
  o.seed = seed;
  return o;
}

// On a mid-size city every UAV of a coarse plan costs what a search on the
// exact table gives under the same earlier plans (the region DP's cost is the
// table's cost), and the first UAVs, before any tie can differ, match the
// table plan's costs.
TEST(Coarse, GivesTheTablesCostsOnAMidSizeCity) {
  const World world(generate_city(loaded_city(60, 30, 5)));
  PlanOptions coarse;
  coarse.cost_to_go = PlanOptions::CostToGo::Coarse;
  for (Method m : {Method::Optical, Method::Stwo}) {
    const PlanResult b = plan(world, m, coarse);
    EXPECT_EQ(b.coarse_solves, 30) << method_name(m);
    LoadState load(world, time_steps_needed(world));
    for (std::size_t k = 0; k < b.uavs.size(); ++k) {
      const SearchResult table = plan_one(world, m, load, static_cast<int>(k), true);
      ASSERT_TRUE(table.found);
      EXPECT_TRUE(near(table.cost, b.uavs[k].cost))
          << method_name(m) << " uav " << k << ": table " << table.cost << " coarse " << b.uavs[k].cost;
      load.add_traffic(b.uavs[k].departure, b.uavs[k].serving, b.uavs[k].rate_mbps);
    }
  }
}

// Results do not depend on the thread count, with every DP layer split in
// two (region_dp.hpp: the merge keeps one thread's order and ties), or with
// none split (the default).
TEST(Coarse, SameResultsForOneAndTwoThreads) {
  const World world(generate_city(loaded_city(50, 20, 9)));
  PlanOptions one, two;
  one.cost_to_go = two.cost_to_go = PlanOptions::CostToGo::Coarse;
  one.threads = 1;
  two.threads = 2;
  two.parallel_min_layer = 1;
  PlanOptions beside = two;  // no layer split: the charges and tables split, any beam on the way runs beside
  beside.parallel_min_layer = RegionDpQuery::kNeverSplit;
  const PlanResult a = plan(world, Method::Stwo, one);
  for (const PlanOptions& other : {two, beside}) {
    const PlanResult b = plan(world, Method::Stwo, other);
    EXPECT_EQ(a.coarse_states, b.coarse_states);
    EXPECT_EQ(a.coarse_beam_states, b.coarse_beam_states);
    for (std::size_t k = 0; k < a.uavs.size(); ++k) {
      EXPECT_EQ(a.uavs[k].nodes, b.uavs[k].nodes) << k;
      EXPECT_EQ(a.uavs[k].serving, b.uavs[k].serving) << k;
      EXPECT_EQ(a.uavs[k].cost, b.uavs[k].cost) << k;
    }
  }
}

}  // namespace

namespace {

// Tightness, pinned: on a loaded city the coupled bound at each late UAV's
// start reaches a stated share of its optimum. Dropping the coupling (or
// charging a block less than it must) keeps the bound admissible and the
// plans exact, only slower; this test is what notices.
TEST(Coarse, CoupledBoundIsTightOnALoadedCity) {
  const World world(generate_city(loaded_city(60, 30, 5)));
  const Scenario& s = world.scenario();
  PlanOptions coarse;
  coarse.cost_to_go = PlanOptions::CostToGo::Coarse;
  const PlanResult r = plan(world, Method::Stwo, coarse);
  LoadState load(world, time_steps_needed(world));
  const auto nodes = validate_uavs(world);
  double share_sum = 0, share_min = 1;
  int counted = 0;
  for (std::size_t k = 0; k < r.uavs.size(); ++k) {
    if (k >= 20) {
      const int block = CoarseCache::default_block(world);
      const CoarseCharges charges(world, block, s.cost.beta, s.cost.gamma, load);
      const auto background = background_costs(world, s.cost.beta, s.cost.gamma, load);
      const StaticCostToGo h_bg = static_cost_to_go(world, nodes[k].goal, background, s.cost.alpha);
      const CoarseCostToGo a(world, nodes[k].goal, charges, h_bg, load);
      const int start = nodes[k].start, dep = s.uavs[k].departure;
      const double h = a.at(start, dep);
      EXPECT_LE(h, r.uavs[k].cost * (1 + 1e-12)) << k;
      share_sum += h / r.uavs[k].cost;
      share_min = std::min(share_min, h / r.uavs[k].cost);
      ++counted;
    }
    load.add_traffic(r.uavs[k].departure, r.uavs[k].serving, r.uavs[k].rate_mbps);
  }
  ASSERT_EQ(counted, 10);
  std::cout << "coupled bound / C*: mean " << share_sum / counted << ", least " << share_min << "\n";
  EXPECT_GE(share_sum / counted, kTightShare);
}

}  // namespace
