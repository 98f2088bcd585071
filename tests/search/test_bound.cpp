// The PeakLoad lower bound (search/bound.hpp) is valid: never above any
// planner's PeakLoad on 200 random scenarios, and never above the true
// min-max optimum, found by enumerating every combination of paths (and, per
// step, every assignment of serving BSs) on tiny scenarios.
#include <gtest/gtest.h>

#include <iostream>
#include <unordered_map>

#include "stwo/model/metrics.hpp"
#include "stwo/model/default_scenario.hpp"
#include "stwo/model/generator.hpp"
#include "stwo/search/bound.hpp"
#include "support.hpp"

using namespace stwo;
using namespace stwo::test;

namespace {

TEST(Bound, NeverAboveAnyPlannersPeakLoadOn200RandomScenarios) {
  int positive = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    RandomOptions o;
    o.allow_wait = seed % 2 == 1;
    o.departures = (seed / 2) % 2 == 1;
    o.background = (seed / 4) % 2 == 1;
    o.attach_floor = (seed / 8) % 2 == 1;
    const Scenario s = random_scenario(1000 + seed, o);
    const World world(s);
    const PeakLoadBound b = peak_load_lower_bound(world);
    positive += b.peak_load_lower_bound > 0;
    for (Method m : kPaperMethods) {
      const Metrics metrics = compute_metrics(world, plan(world, m).uavs);
      ASSERT_LE(b.peak_load_lower_bound, metrics.peak_load + 1e-12)
          << "seed " << seed << " " << method_name(m) << ": " << b.how;
    }
  }
  EXPECT_EQ(positive, 200);  // every scenario has traffic: the bound is never vacuous
}

TEST(Bound, DefaultScenarioAtN200IsAllUavsAtTheStart) {
  Scenario s = default_scenario();
  s.uav_generator->count = 200;
  regenerate_uavs(s);
  resolve_uavs(s);
  const PeakLoadBound b = peak_load_lower_bound(World(s));
  // 200 UAVs at 1 Gbps fly at t = 0 in the start region; the issue measured 100 %.
  EXPECT_NEAR(b.peak_load_lower_bound, 1.0, 1e-6);
  EXPECT_EQ(b.at_step, 0);
  EXPECT_EQ(b.uavs_flying, 200);
  EXPECT_TRUE(b.tree_backhaul);
}

// ---- brute force of the min-max problem on tiny scenarios ---------------------

Scenario tiny_scenario(std::uint64_t seed) {
  SplitMix64 rng(seed * 104729 + 3);
  for (;;) {
    Scenario s;
    s.name = label("tiny-", static_cast<long long>(seed));
    s.grid = {static_cast<int>(rng.uniform_int(3, 4)), static_cast<int>(rng.uniform_int(3, 4)), 10.0};
    const double sx = (s.grid.width - 1) * 10.0, sy = (s.grid.height - 1) * 10.0;
    if (rng.uniform01() < 0.5) {
      const double x0 = std::round(rng.uniform01() * sx), y0 = std::round(rng.uniform01() * sy);
      s.buildings.push_back({"B0", x0, y0, x0 + 5, y0 + 5, 150.0});
    }
    const int n_bs = static_cast<int>(rng.uniform_int(2, 3));
    const int n_agg = static_cast<int>(rng.uniform_int(1, 2));
    for (int a = 0; a < n_agg; ++a)
      s.links.push_back(
          {label("AGG", a), "agg_core", 1.0 + rng.uniform_int(0, 2), std::round(rng.uniform01() * 5) / 10});
    for (int b = 0; b < n_bs; ++b) {
      const std::string name = label("BS", b);
      s.links.push_back({name + "-AGG", "bs_agg", 1.0 + rng.uniform_int(0, 1), 0.0});
      s.base_stations.push_back({name,
                                 std::round(rng.uniform01() * sx),
                                 std::round(rng.uniform01() * sy),
                                 30.0,
                                 {name + "-AGG", label("AGG", b % n_agg)}});
    }
    // A floor makes eligibility vary over the grid (so paths matter).
    s.radio.rsrp_min_dbm = -75.0 - std::round(rng.uniform01() * 6);
    s.motion.allow_wait = rng.uniform01() < 0.3;
    s.motion.horizon = static_cast<int>(rng.uniform_int(3, 5));
    const int n_uav = static_cast<int>(rng.uniform_int(2, 3));
    try {
      const World w(s);
      std::vector<int> free;
      for (int n = 0; n < w.node_count(); ++n)
        if (w.passable(n)) free.push_back(n);
      if (free.size() < 3) continue;
      const int goal = free[rng.uniform_int(0, static_cast<long long>(free.size()) - 1)];
      for (int u = 0; u < n_uav; ++u) {
        const int start = free[rng.uniform_int(0, static_cast<long long>(free.size()) - 1)];
        if (start == goal) continue;
        s.uavs.push_back({u,
                          {w.node_i(start) * 10.0, w.node_j(start) * 10.0},
                          {w.node_i(goal) * 10.0, w.node_j(goal) * 10.0},
                          500.0 * static_cast<double>(rng.uniform_int(1, 3)),
                          static_cast<int>(rng.uniform_int(0, 1))});
      }
      if (s.uavs.size() < 2) continue;
      check_plannable(World(s));
      return s;
    } catch (const InputError&) {
    }
  }
}

// Every legal path of one UAV (first arrival at the goal ends it), as nodes.
void all_paths(const World& w, int goal, int horizon, const std::vector<int>& to_goal, std::vector<int>& path,
               std::vector<std::vector<int>>& out) {
  const int p = path.back();
  if (p == goal) {
    out.push_back(path);
    return;
  }
  const int tau = static_cast<int>(path.size()) - 1;
  for (int m = 0; m <= (w.scenario().motion.allow_wait ? kWait : kMoveCount - 1); ++m) {
    if (m < kMoveCount && !(w.move_mask(p) & (1u << m))) continue;
    const int q = m == kWait ? p : w.move_target(p, m);
    if (tau + 1 + to_goal[q] > horizon) continue;
    path.push_back(q);
    all_paths(w, goal, horizon, to_goal, path, out);
    path.pop_back();
  }
}

// min over plans of PeakLoad: per path combination, per step, the best
// assignment of eligible serving BSs (steps are independent given the paths).
// Returns -1 when the combinations would exceed `max_combinations` (skipped).
double brute_force_min_peak(const Scenario& s, double max_combinations) {
  const World w(s);
  const Reference ref(s);
  const auto nodes = validate_uavs(w);
  const std::size_t n = nodes.size();
  std::vector<std::vector<std::vector<int>>> paths(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto to_goal = static_cost_to_go(w, nodes[k].goal, std::vector<double>(w.node_count(), 0.0), 0.0).steps;
    std::vector<int> path{nodes[k].start};
    all_paths(w, nodes[k].goal, s.horizon(), to_goal, path, paths[k]);
  }
  double combinations = 1;
  for (const auto& p : paths) combinations *= static_cast<double>(p.size());
  if (combinations > max_combinations) return -1;
  double background = 0;
  for (const auto& l : s.links) background = std::max(background, l.background_gbps / l.capacity_gbps);
  // Best max-U at one step given where each UAV is (-1: not airborne).
  std::unordered_map<long long, double> cache;
  auto step_value = [&](const std::vector<int>& at) {
    long long key = 0;
    for (int p : at) key = key * 64 + (p + 1);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    double best = std::numeric_limits<double>::infinity();
    std::vector<int> choice(n, -1);
    std::function<void(std::size_t)> assign = [&](std::size_t k) {
      if (k == n) {
        std::vector<double> load(s.links.size());
        for (std::size_t l = 0; l < s.links.size(); ++l) load[l] = s.links[l].background_gbps;
        for (std::size_t u = 0; u < n; ++u)
          if (choice[u] >= 0)
            for (const auto& name : s.base_stations[choice[u]].backhaul)
              for (std::size_t l = 0; l < s.links.size(); ++l)
                if (s.links[l].name == name) load[l] += s.uavs[u].rate_mbps / 1000.0;
        double z = 0;
        for (std::size_t l = 0; l < s.links.size(); ++l) z = std::max(z, load[l] / s.links[l].capacity_gbps);
        best = std::min(best, z);
        return;
      }
      if (at[k] < 0) return assign(k + 1);
      for (int b = 0; b < static_cast<int>(s.base_stations.size()); ++b)
        if (ref.eligible(w.node_i(at[k]), w.node_j(at[k]), b)) choice[k] = b, assign(k + 1);
      choice[k] = -1;
    };
    assign(0);
    cache[key] = best;
    return best;
  };
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> pick(n, 0);
  for (;;) {
    int t_end = 0;
    for (std::size_t k = 0; k < n; ++k)
      t_end = std::max(t_end, s.uavs[k].departure + static_cast<int>(paths[k][pick[k]].size()) - 1);
    double z = background;
    for (int t = 0; t <= t_end; ++t) {
      std::vector<int> at(n, -1);
      for (std::size_t k = 0; k < n; ++k) {
        const int tau = t - s.uavs[k].departure;
        if (tau >= 0 && tau < static_cast<int>(paths[k][pick[k]].size())) at[k] = paths[k][pick[k]][tau];
      }
      z = std::max(z, step_value(at));
    }
    best = std::min(best, z);
    std::size_t k = 0;
    while (k < n && ++pick[k] == paths[k].size()) pick[k++] = 0;
    if (k == n) break;
  }
  return best;
}

TEST(Bound, NeverAboveTheBruteForceMinMaxOptimumOnTinyScenarios) {
  int checked = 0, tight = 0;
  for (std::uint64_t seed = 0; checked < 100 && seed < 2000; ++seed) {
    const Scenario s = tiny_scenario(seed);
    const double optimum = brute_force_min_peak(s, 20000);
    if (optimum < 0) continue;
    const PeakLoadBound b = peak_load_lower_bound(World(s));
    ASSERT_LE(b.peak_load_lower_bound, optimum + 1e-12) << "seed " << seed << ": " << b.how;
    ++checked;
    tight += b.peak_load_lower_bound > optimum - 1e-6;
  }
  EXPECT_EQ(checked, 100);
  // The relaxation is tight on most tiny cases; a broken (vacuous) bound is not.
  EXPECT_GE(tight, 30) << tight << " of " << checked << " tight";
  std::cout << "[ bound ] tight on " << tight << " of " << checked << " tiny scenarios\n";
}

}  // namespace
