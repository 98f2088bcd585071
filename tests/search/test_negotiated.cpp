// STWO-NC: every re-plan is an exact minimum of the negotiated cost it states
// (brute-force Dijkstra over the space-time graph, under the other UAVs' load,
// which falls when a UAV is ripped up), the kept plan is never worse than
// STWO's by (PeakLoad, congestion), its result re-evaluates cleanly, and the
// negotiated cost matches an independent recomputation.
#include <gtest/gtest.h>

#include <queue>

#include "stwo/eval/evaluate.hpp"
#include "stwo/model/world.hpp"
#include "stwo/search/negotiated.hpp"
#include "support.hpp"

using namespace stwo;
using namespace stwo::test;

namespace {

// Plain Dijkstra over (node, tau) with the negotiated node cost.
double brute_force(const World& w, const UavSpec& u, const std::function<double(int, int)>& node_cost) {
  const auto nodes = validate_uavs(w);
  const int start = w.snap(u.start), goal = w.snap(u.goal), T = w.scenario().horizon();
  const int n = w.node_count();
  std::vector<double> dist(static_cast<std::size_t>(n) * (T + 1), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[start] = 0;
  open.push({0, static_cast<std::size_t>(start)});
  while (!open.empty()) {
    auto [d, s] = open.top();
    open.pop();
    if (d > dist[s]) continue;
    const int p = static_cast<int>(s % n), tau = static_cast<int>(s / n);
    if (p == goal) return d;
    if (tau == T) continue;
    for (int m = 0; m <= (w.scenario().motion.allow_wait ? kWait : kMoveCount - 1); ++m) {
      if (m < kMoveCount && !(w.move_mask(p) & (1u << m))) continue;
      const int q = m == kWait ? p : w.move_target(p, m);
      const std::size_t s2 = static_cast<std::size_t>(tau + 1) * n + q;
      const double c = d + (w.scenario().cost.alpha * w.move_length(m) + node_cost(q, u.departure + tau + 1));
      if (c < dist[s2]) dist[s2] = c, open.push({c, s2});
    }
  }
  return std::numeric_limits<double>::infinity();
}

// The same over (node, tau, BS) with a handover cost H: any eligible BS
// serves, a change costs H more, the start's BS is the negotiated argmin.
double brute_force_handover(const World& w, const UavSpec& u, const std::function<double(int, int, int)>& cost_of,
                            int start_bs) {
  const int start = w.snap(u.start), goal = w.snap(u.goal), T = w.scenario().horizon();
  const int n = w.node_count(), B = w.bs_count();
  const double H = w.scenario().cost.handover_cost;
  std::vector<double> dist(static_cast<std::size_t>(n) * (T + 1) * B, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[static_cast<std::size_t>(start) * B + start_bs] = 0;
  open.push({0, static_cast<std::size_t>(start) * B + start_bs});
  while (!open.empty()) {
    auto [d, s] = open.top();
    open.pop();
    if (d > dist[s]) continue;
    const int b = static_cast<int>(s % B), p = static_cast<int>(s / B % n), tau = static_cast<int>(s / B / n);
    if (p == goal) return d;
    if (tau == T) continue;
    for (int m = 0; m <= (w.scenario().motion.allow_wait ? kWait : kMoveCount - 1); ++m) {
      if (m < kMoveCount && !(w.move_mask(p) & (1u << m))) continue;
      const int q = m == kWait ? p : w.move_target(p, m);
      for (int b2 : w.eligible(q)) {
        const std::size_t s2 = (static_cast<std::size_t>(tau + 1) * n + q) * B + b2;
        const double c = d + (w.scenario().cost.alpha * w.move_length(m) + cost_of(q, b2, u.departure + tau + 1) +
                              (b2 != b ? H : 0.0));
        if (c < dist[s2]) dist[s2] = c, open.push({c, s2});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(Negotiated, EveryReplanIsExactWithAHandoverCost) {
  int replans = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    Scenario s = random_scenario(540 + seed, {.departures = seed % 2 == 1, .background = true});
    s.cost.handover_cost = seed < 4 ? 5.0 : 80.0;
    const World w(s);
    PlanOptions options;
    options.nc_rounds = 2;
    options.nc_replan = PlanOptions::NcReplan::All;  // many re-plans to check
    options.on_replan = [&](int k, const LoadState& others, double present,
                            const std::vector<std::vector<double>>& history, const UavPlan& p) {
      const double rate = s.uavs[k].rate_mbps;
      const int start_bs =
          negotiated_serve(w, others, rate, present, history, w.snap(s.uavs[k].start), s.uavs[k].departure).bs;
      const double best = brute_force_handover(
          w, s.uavs[k],
          [&](int q, int b, int t) { return negotiated_choice_cost(w, others, rate, present, history, q, b, t); },
          start_bs);
      ASSERT_TRUE(near(p.cost, best)) << "seed " << seed << " uav " << k << ": " << p.cost << " vs " << best;
      ++replans;
    };
    const PlanResult r = plan(w, Method::Nc, options);
    const Evaluation ev = evaluate_plans(w, Method::Nc, r.uavs);
    ASSERT_TRUE(ev.problems.empty()) << ev.problems.front();
    for (std::size_t k = 0; k < r.uavs.size(); ++k) EXPECT_TRUE(near(ev.costs[k], r.uavs[k].cost)) << seed;
  }
  EXPECT_GT(replans, 40);
}

TEST(Negotiated, EveryReplanIsExactUnderTheCostItStates) {
  int replans = 0, with_history = 0;
  for (std::uint64_t seed = 0; seed < 16; ++seed) {
    RandomOptions o;
    o.allow_wait = seed % 2;
    o.departures = (seed / 2) % 2;
    o.background = (seed / 4) % 2;
    const Scenario s = random_scenario(500 + seed, o);
    const World w(s);
    PlanOptions options;
    options.nc_rounds = 3;
    options.nc_replan = seed % 2 ? PlanOptions::NcReplan::All : PlanOptions::NcReplan::Congested;
    options.use_tables = seed % 3 != 0;
    // Some seeds cap the tables to a few layers (the shared cache's budget)
    // or split their layers over two threads.
    if (seed % 4 == 1) options.table_memory_mb = 0.004;
    if (seed % 4 == 2) options.threads = 2, options.parallel_min_cells = 0;
    options.on_replan = [&](int k, const LoadState& others, double present,
                            const std::vector<std::vector<double>>& history, const UavPlan& p) {
      const double best = brute_force(w, s.uavs[k], [&](int q, int t) {
        return negotiated_serve(w, others, s.uavs[k].rate_mbps, present, history, q, t).cost;
      });
      ASSERT_TRUE(near(p.cost, best)) << "seed " << seed << " uav " << k << ": " << p.cost << " vs " << best;
      ++replans;
      for (const auto& row : history)
        for (double h : row) with_history += h > 0;
    };
    (void)plan(w, Method::Nc, options);
  }
  EXPECT_GT(replans, 100);
  EXPECT_GT(with_history, 0);  // some re-plans saw history costs
}

TEST(Negotiated, ServeMatchesAnIndependentRecomputation) {
  const Scenario s = random_scenario(77, {.background = true});
  const World w(s);
  const Reference ref(s);
  const PlanResult r = plan(w, Method::Stwo);
  LoadState others(w, time_steps_needed(w));
  for (std::size_t k = 1; k < r.uavs.size(); ++k)
    others.add_traffic(r.uavs[k].departure, r.uavs[k].serving, r.uavs[k].rate_mbps);
  const std::vector<UavPlan> earlier(r.uavs.begin() + 1, r.uavs.end());
  const auto L = ref.loads(earlier, time_steps_needed(w));
  const double rate = s.uavs[0].rate_mbps, present = 3.0;
  for (int n = 0; n < w.node_count(); ++n) {
    if (!w.passable(n)) continue;
    for (int t = 0; t < 5; ++t) {
      double best = std::numeric_limits<double>::infinity();
      for (int b = 0; b < w.bs_count(); ++b) {
        if (!ref.eligible(w.node_i(n), w.node_j(n), b)) continue;
        double u = 0;
        for (const auto& name : s.base_stations[b].backhaul)
          for (std::size_t l = 0; l < s.links.size(); ++l)
            if (s.links[l].name == name) u = std::max(u, (L.gbps[l][t] + rate / 1000) / s.links[l].capacity_gbps);
        const double csig = std::max(0.0, s.radio.rsrp_target_dbm - ref.rsrp(w.node_i(n), w.node_j(n), b));
        const double copt = u + s.cost.k * std::pow(std::max(0.0, u - s.cost.theta), 2);
        best = std::min(best, s.cost.beta * csig + s.cost.gamma * (copt + present * std::max(0.0, u - 1)));
      }
      EXPECT_NEAR(negotiated_serve(w, others, rate, present, {}, n, t).cost, best, 1e-6 * std::max(1.0, best));
    }
  }
}

// The re-plans take their tables from the same cache as plan() (#18: one
// cost-to-go cache): under a budget too small for a whole table they keep a
// capped one (before, NC dropped to the plain bound), and the plans stay the
// same bytes as with a full budget, and with two threads.
TEST(Negotiated, ReplansUseTheSharedCacheWithinItsBudget) {
  int capped = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const Scenario s = random_scenario(760 + seed, {.departures = seed % 2 == 1, .background = true});
    const World w(s);
    PlanOptions full;
    full.nc_rounds = 3;
    full.nc_replan = PlanOptions::NcReplan::All;
    const PlanResult a = plan(w, Method::Nc, full);
    PlanOptions small = full;
    small.table_memory_mb = 0.004;  // a few layers of this grid
    const PlanResult b = plan(w, Method::Nc, small);
    PlanOptions two = full;
    two.threads = 2;
    two.parallel_min_cells = 0;
    const PlanResult c = plan(w, Method::Nc, two);
    ASSERT_EQ(a.uavs.size(), b.uavs.size());
    for (std::size_t k = 0; k < a.uavs.size(); ++k) {
      EXPECT_TRUE(near(a.uavs[k].cost, b.uavs[k].cost)) << seed << " uav " << k;
      EXPECT_EQ(a.uavs[k].nodes, c.uavs[k].nodes) << seed << " uav " << k;
      EXPECT_EQ(a.uavs[k].cost, c.uavs[k].cost) << seed << " uav " << k;
    }
    // Round 0 updates each table at most once per UAV; the re-plans add theirs.
    EXPECT_GT(a.table_updates, static_cast<int>(s.uavs.size())) << seed;
    if (b.tables_truncated && !b.table_fallback) {
      ++capped;
      EXPECT_GT(b.table_updates, static_cast<int>(s.uavs.size())) << seed;
    }
  }
  EXPECT_GT(capped, 0);
}

// --nc-replan congested (the default): a round re-plans exactly the UAVs
// whose path uses a link above the threshold when it starts, in planning
// order, and the run stops once none does. Checked against plans tracked
// from round 0 and loads recomputed by the reference model.
TEST(Negotiated, ACongestedRoundReplansExactlyTheUavsOnOverusedLinks) {
  int rounds_checked = 0, skipped = 0;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    const Scenario s = random_scenario(800 + seed, {.departures = seed % 2 == 1, .background = true});
    const World w(s);
    const Reference ref(s);
    const int steps = time_steps_needed(w);
    std::vector<UavPlan> tracked = plan(w, Method::Stwo).uavs;  // NC's round 0
    const std::vector<int> order = plan(w, Method::Stwo).planning_order;
    auto overused = [&](const Reference::Loads& L, const UavPlan& u, double margin) {
      for (std::size_t k = 0; k < u.serving.size(); ++k)
        for (const auto& name : s.base_stations[u.serving[k]].backhaul)
          for (std::size_t l = 0; l < s.links.size(); ++l)
            if (s.links[l].name == name && L.gbps[l][u.departure + k] / s.links[l].capacity_gbps > 1.0 + margin)
              return true;
      return false;
    };
    std::vector<int> expected, seen, per_round;
    PlanOptions options;
    options.nc_rounds = 6;
    options.on_nc_round = [&](int, int replans) {
      per_round.push_back(0);
      EXPECT_EQ(seen, expected) << seed;  // the previous round re-planned its set, in order
      expected.clear(), seen.clear();
      const auto L = ref.loads(tracked, steps);
      for (int k : order) {
        const bool surely = overused(L, tracked[k], 1e-9), maybe = overused(L, tracked[k], -1e-9);
        if (surely)
          expected.push_back(k);
        else if (maybe)
          ADD_FAILURE() << "seed " << seed << ": a load within 1e-9 of the threshold";
        skipped += !maybe;
      }
      EXPECT_EQ(replans, static_cast<int>(expected.size())) << seed;
      ++rounds_checked;
    };
    options.on_replan = [&](int k, const LoadState&, double, const std::vector<std::vector<double>>&,
                            const UavPlan& p) {
      seen.push_back(k);
      ++per_round.back();
      tracked[k] = p;
    };
    const PlanResult r = plan(w, Method::Nc, options);
    EXPECT_EQ(seen, expected) << seed;
    const int last = r.rounds.back().round;
    if (last < options.nc_rounds && r.rounds.back().changed > 0) {
      const auto L = ref.loads(tracked, steps);
      for (int k : order)
        EXPECT_FALSE(overused(L, tracked[k], -1e-9)) << seed << ": stopped with UAV " << k << " congested";
    }
    ASSERT_EQ(r.rounds.size(), per_round.size() + 1) << seed;
    for (std::size_t i = 1; i < r.rounds.size(); ++i) EXPECT_EQ(r.rounds[i].replanned, per_round[i - 1]) << seed;
  }
  EXPECT_GT(rounds_checked, 12);
  EXPECT_GT(skipped, 0);  // some rounds left uncongested UAVs alone
}

TEST(Negotiated, KeepsAPlanNoWorseThanStwoAndReEvaluatesCleanly) {
  int strictly_better = 0;
  for (std::uint64_t seed = 0; seed < 24; ++seed) {
    const Scenario s = random_scenario(700 + seed, {.departures = seed % 2 == 1});
    const World w(s);
    const Metrics stwo = compute_metrics(w, plan(w, Method::Stwo).uavs);
    PlanOptions options;
    if (seed % 3 == 0) options.nc_replan = PlanOptions::NcReplan::All;
    const PlanResult nc = plan(w, Method::Nc, options);
    const Metrics m = compute_metrics(w, nc.uavs);
    EXPECT_LE(m.peak_load, stwo.peak_load + 1e-12) << seed;
    if (m.peak_load == stwo.peak_load) {
      EXPECT_LE(m.congestion_ratio, stwo.congestion_ratio + 1e-12) << seed;
    }
    strictly_better += m.peak_load < stwo.peak_load - 1e-12;
    ASSERT_FALSE(nc.rounds.empty());
    EXPECT_EQ(nc.rounds[0].peak_load, stwo.peak_load);
    const Evaluation ev = evaluate_plans(w, Method::Nc, nc.uavs);
    ASSERT_TRUE(ev.problems.empty()) << ev.problems.front();
    for (std::size_t k = 0; k < nc.uavs.size(); ++k) EXPECT_TRUE(near(ev.costs[k], nc.uavs[k].cost));
    // Deterministic.
    const PlanResult again = plan(w, Method::Nc, options);
    for (std::size_t k = 0; k < nc.uavs.size(); ++k) EXPECT_EQ(again.uavs[k].nodes, nc.uavs[k].nodes);
  }
  EXPECT_GT(strictly_better, 0);
}

}  // namespace
