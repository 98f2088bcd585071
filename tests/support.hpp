// Test support: random small scenarios and an independent brute-force planner
// (plain Dijkstra over the whole space-time graph, costs recomputed naively
// from the equations), used to prove every planner optimal.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <limits>
#include <queue>
#include <vector>

#include "stwo/model/geometry.hpp"
#include "stwo/model/optical.hpp"
#include "stwo/search/planners.hpp"
#include "stwo/model/radio.hpp"
#include "stwo/model/rng.hpp"
#include "stwo/model/world.hpp"
#include "testing.hpp"

namespace stwo::test {

// "BS" + 3 -> "BS3" (appending avoids a GCC 12 -Wrestrict false positive).
inline std::string label(const char* prefix, long long n) {
  std::string s(prefix);
  s += std::to_string(n);
  return s;
}

// Winding number by summed angles (no code shared with the planner's
// crossing-number test); meaningful away from the boundary.
inline bool winding_inside(Point2 p, const std::vector<Point2>& ring) {
  double total = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Point2 a = ring[k], b = ring[(k + 1) % ring.size()];
    total += std::atan2((a.x - p.x) * (b.y - p.y) - (a.y - p.y) * (b.x - p.x),
                        (a.x - p.x) * (b.x - p.x) + (a.y - p.y) * (b.y - p.y));
  }
  return std::lround(total / (2 * std::numbers::pi)) != 0;
}

// In the footprint minus holes (box or polygon), by the winding reference.
inline bool reference_in_footprint(Point2 p, const Building& b) {
  if (!b.is_polygon()) return p.x >= b.x0 && p.x <= b.x1 && p.y >= b.y0 && p.y <= b.y1;
  if (!winding_inside(p, b.footprint)) return false;
  for (const auto& h : b.holes)
    if (winding_inside(p, h)) return false;
  return true;
}

// A random simple footprint: vertices by jittered angle around `centre`, radii
// in [R/2, R]; an optional hole within R/5 of the centre, which such an outer
// ring always contains.
inline Building random_polygon_building(SplitMix64& rng, Point2 centre, double radius, bool with_hole,
                                        const std::string& name) {
  auto star = [&](int n, double r_lo, double r_hi) {
    std::vector<Point2> ring;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * std::numbers::pi * (k + 0.8 * rng.uniform01()) / n;
      const double r = r_lo + (r_hi - r_lo) * rng.uniform01();
      ring.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
    }
    return ring;
  };
  Building b;
  b.name = name;
  b.footprint = star(static_cast<int>(rng.uniform_int(5, 12)), radius / 2, radius);
  if (with_hole) b.holes.push_back(star(static_cast<int>(rng.uniform_int(3, 6)), radius / 10, radius / 5));
  b.height_m = 40.0 + 120.0 * rng.uniform01();
  set_bounding_box(b);
  return b;
}

struct RandomOptions {
  bool allow_wait = false;
  bool departures = false;
  bool background = false;
  bool attach_floor = false;
  bool random_weights = false;
  bool polygons = false;  // buildings as random footprints with holes and raised parts
};

// Options that cycle with the seed's bits: waits, departures, background
// load and an attach floor (every combination in 16 seeds).
inline RandomOptions cycled_options(std::uint64_t seed) {
  RandomOptions o;
  o.allow_wait = seed % 2 == 1;
  o.departures = (seed / 2) % 2 == 1;
  o.background = (seed / 4) % 2 == 1;
  o.attach_floor = (seed / 8) % 2 == 1;
  return o;
}

// A small random city. UAV start and goal points are passable and connected
// within the horizon (regenerated until they are).
inline Scenario random_scenario(std::uint64_t seed, const RandomOptions& o) {
  SplitMix64 rng(seed * 7919 + 17);
  for (int attempt = 0;; ++attempt) {
    Scenario s;
    s.name = label("random-", static_cast<long long>(seed));
    s.grid = {static_cast<int>(rng.uniform_int(5, 10)), static_cast<int>(rng.uniform_int(5, 10)), 10.0};
    const double sx = (s.grid.width - 1) * 10.0, sy = (s.grid.height - 1) * 10.0;
    const int nb = static_cast<int>(rng.uniform_int(0, 3));
    for (int b = 0; b < nb; ++b) {
      const double x0 = std::round(rng.uniform01() * sx), y0 = std::round(rng.uniform01() * sy);
      s.buildings.push_back({label("B", static_cast<long long>(b)), x0, y0, x0 + std::round(rng.uniform01() * 25),
                             y0 + std::round(rng.uniform01() * 25), 40.0 + 120.0 * rng.uniform01()});
    }
    if (o.polygons)
      for (auto& b : s.buildings) {
        const Point2 c{(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2};
        const double h = b.height_m;
        b = random_polygon_building(rng, c, 8 + 20 * rng.uniform01(), rng.uniform01() < 0.5, b.name);
        b.height_m = h;
        if (rng.uniform01() < 0.3) b.min_height_m = std::round(rng.uniform01() * 1.3 * s.altitude_m);
        b.min_height_m = std::min(b.min_height_m, b.height_m);
      }
    const int n_bs = static_cast<int>(rng.uniform_int(2, 4));
    const int n_agg = static_cast<int>(rng.uniform_int(1, 2));
    for (int a = 0; a < n_agg; ++a)
      s.links.push_back({label("AGG", static_cast<long long>(a)), "agg_core", 2.0 + rng.uniform_int(0, 3),
                         o.background ? std::round(rng.uniform01() * 10) / 10 : 0.0});
    for (int b = 0; b < n_bs; ++b) {
      const std::string name = label("BS", static_cast<long long>(b));
      s.links.push_back({name + "-AGG", "bs_agg", 1.0 + rng.uniform_int(0, 2),
                         o.background ? std::round(rng.uniform01() * 5) / 10 : 0.0});
      s.base_stations.push_back({name,
                                 std::round(rng.uniform01() * sx),
                                 std::round(rng.uniform01() * sy),
                                 20.0 + std::round(rng.uniform01() * 20),
                                 {name + "-AGG", label("AGG", static_cast<long long>(b % n_agg))}});
    }
    if (o.attach_floor) s.radio.rsrp_min_dbm = -78.0 - std::round(rng.uniform01() * 25);
    if (o.random_weights) {
      s.cost.alpha = std::round(rng.uniform01() * 20) / 10;
      s.cost.beta = std::round(rng.uniform01() * 100) / 10;
      s.cost.gamma = std::round(rng.uniform01() * 3000);
      s.cost.theta = 0.3 + std::round(rng.uniform01() * 8) / 10;
      s.cost.k = std::round(rng.uniform01() * 30);
    }
    s.motion.allow_wait = o.allow_wait;
    s.motion.horizon = s.grid.width + s.grid.height + static_cast<int>(rng.uniform_int(0, 6));
    const int n_uav = static_cast<int>(rng.uniform_int(3, 6));
    bool ok = true;
    try {
      const World w(s);
      std::vector<int> free;
      for (int n = 0; n < w.node_count(); ++n)
        if (w.passable(n)) free.push_back(n);
      if (free.size() < 2) throw InputError("too few free nodes");
      const int goal = free[rng.uniform_int(0, static_cast<long long>(free.size()) - 1)];
      for (int u = 0; u < n_uav; ++u) {
        const int start = free[rng.uniform_int(0, static_cast<long long>(free.size()) - 1)];
        // Some UAVs get their own goal, most share one (as in the paper).
        const int g = rng.uniform01() < 0.3 ? free[rng.uniform_int(0, static_cast<long long>(free.size()) - 1)] : goal;
        s.uavs.push_back({u,
                          {w.node_i(start) * 10.0, w.node_j(start) * 10.0},
                          {w.node_i(g) * 10.0, w.node_j(g) * 10.0},
                          500.0 * static_cast<double>(rng.uniform_int(1, 3)),
                          o.departures ? static_cast<int>(rng.uniform_int(0, 4)) : 0});
      }
      (void)plan(World(s), Method::Vanilla);  // throws when some goal is out of reach
    } catch (const InputError&) {
      ok = false;
    }
    if (ok) return s;
    if (attempt > 200) throw std::runtime_error("random_scenario: no valid scenario");
  }
}

// ---- the independent reference ------------------------------------------------

// Everything recomputed from the scenario alone: geometry, RSRP, eligibility.
class Reference {
 public:
  explicit Reference(const Scenario& s) : s_(s) {}

  bool in_building(int i, int j) const {
    const double x = i * s_.grid.resolution_m, y = j * s_.grid.resolution_m;
    for (const auto& b : s_.buildings)
      if (b.height_m >= s_.altitude_m && b.min_height_m <= s_.altitude_m && reference_in_footprint({x, y}, b))
        return true;
    return false;
  }
  double rsrp(int i, int j, int b) const {
    const auto& bs = s_.base_stations[b];
    const Point3 p{i * s_.grid.resolution_m, j * s_.grid.resolution_m, s_.altitude_m};
    const Point3 q{bs.x, bs.y, bs.height_m};
    const double d = std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
    return rsrp_dbm(s_.radio.p0_dbm, d, line_of_sight_blocked(p, q, s_.buildings), s_.radio.block_loss_db);
  }
  bool eligible(int i, int j, int b) const { return !s_.radio.rsrp_min_dbm || rsrp(i, j, b) >= *s_.radio.rsrp_min_dbm; }
  bool passable(int i, int j) const {
    if (i < 0 || j < 0 || i >= s_.grid.width || j >= s_.grid.height || in_building(i, j)) return false;
    for (std::size_t b = 0; b < s_.base_stations.size(); ++b)
      if (eligible(i, j, static_cast<int>(b))) return true;
    return false;
  }

  // U_l(t) from the background and the given earlier plans.
  struct Loads {
    std::vector<std::vector<double>> gbps;  // [link][t]
    double own_gbps = 0;                    // cost.count_own_traffic: the planned UAV's rate
  };
  Loads loads(const std::vector<UavPlan>& earlier, int steps) const {
    Loads L;
    for (const auto& l : s_.links) L.gbps.push_back(std::vector<double>(steps, l.background_gbps));
    for (const auto& u : earlier)
      for (std::size_t k = 0; k < u.serving.size(); ++k)
        for (const auto& name : s_.base_stations[u.serving[k]].backhaul)
          for (std::size_t l = 0; l < s_.links.size(); ++l)
            if (s_.links[l].name == name) L.gbps[l][u.departure + k] += u.rate_mbps / 1000.0;
    return L;
  }
  double copt(const Loads& L, int b, int t) const {
    double u = 0;
    for (const auto& name : s_.base_stations[b].backhaul)
      for (std::size_t l = 0; l < s_.links.size(); ++l)
        if (s_.links[l].name == name) u = std::max(u, (L.gbps[l][t] + L.own_gbps) / s_.links[l].capacity_gbps);
    return u + s_.cost.k * std::pow(std::max(0.0, u - s_.cost.theta), 2);
  }
  // Node part of the step cost into (i, j) at t, and the serving BS, per docs/MODEL.md.
  std::pair<double, int> node_cost(Method m, const Loads& L, int i, int j, int t) const {
    int best = -1;
    double best_key = 0, best_rsrp = 0, best_cost = 0;
    for (int b = 0; b < static_cast<int>(s_.base_stations.size()); ++b) {
      if (!eligible(i, j, b)) continue;
      const double r = rsrp(i, j, b);
      const double csig = std::max(0.0, s_.radio.rsrp_target_dbm - r);
      double key = 0, cost = 0;
      switch (m) {
        case Method::Vanilla:
          key = -r;
          cost = 0;
          break;
        case Method::Signal:
          key = -r;
          cost = s_.cost.beta * csig;
          break;
        case Method::Optical:
          key = copt(L, b, t);
          cost = s_.cost.gamma * key;
          break;
        case Method::Stwo:
          key = s_.cost.beta * csig + s_.cost.gamma * copt(L, b, t);
          cost = key;
          break;
        case Method::Nc:
        case Method::StwoStatic:  // STWO's cost; brute_force_cost gives it the background load alone
          key = s_.cost.beta * csig + s_.cost.gamma * copt(L, b, t);
          cost = key;
          break;
      }
      // Lower key wins; ties: higher RSRP, then lower index (b ascending). Keys
      // within 1e-9 (relative) count as ties: this reference sums loads in Gbps
      // and so rounds where the planner's integral Mbps sums are exact.
      const double eps = 1e-9 * std::max(1.0, std::fabs(best_key));
      const bool better =
          best < 0 || key < best_key - eps || (std::fabs(key - best_key) <= eps && r > best_rsrp + 1e-12);
      if (better) best = b, best_key = key, best_rsrp = r, best_cost = cost;
    }
    return {best_cost, best};
  }

  // With a handover cost the serving BS is a choice (docs/BEYOND.md): every
  // eligible BS for the load-aware methods, the rule's for the others.
  std::vector<std::pair<double, int>> choices(Method m, const Loads& L, int i, int j, int t) const {
    if (!method_info(m).reads_load) return {node_cost(m, L, i, j, t)};
    std::vector<std::pair<double, int>> out;
    for (int b = 0; b < static_cast<int>(s_.base_stations.size()); ++b) {
      if (!eligible(i, j, b)) continue;
      const double csig = std::max(0.0, s_.radio.rsrp_target_dbm - rsrp(i, j, b));
      const double opt = s_.cost.gamma * copt(L, b, t);
      out.push_back({m == Method::Optical ? opt : s_.cost.beta * csig + opt, b});
    }
    return out;
  }

  std::string describe(Method m, const Loads& L, int i, int j, int t) const {
    std::string out;
    for (int b = 0; b < static_cast<int>(s_.base_stations.size()); ++b) {
      const double r = rsrp(i, j, b);
      const double csig = std::max(0.0, s_.radio.rsrp_target_dbm - r);
      char buf[200];
      std::snprintf(buf, sizeof buf, "[b%d elig %d rsrp %.17g copt %.17g stwo %.17g] ", b, eligible(i, j, b), r,
                    copt(L, b, t), s_.cost.beta * csig + s_.cost.gamma * copt(L, b, t));
      out += buf;
    }
    (void)m;
    return out;
  }

  // Plain Dijkstra over (i, j, tau), tau = 0..horizon, and with a handover
  // cost over (i, j, tau, serving BS) (the start's BS by the method's rule);
  // the goal is absorbing. `horizon` overrides the scenario's (for cost-to-go
  // from a later state).
  double brute_force_cost(Method m, const std::vector<UavPlan>& earlier, const UavSpec& u, int horizon = -1) const {
    const double res = s_.grid.resolution_m;
    const int W = s_.grid.width, Hg = s_.grid.height, T = horizon >= 0 ? horizon : s_.horizon();
    const int si = static_cast<int>(std::round(u.start.x / res)), sj = static_cast<int>(std::round(u.start.y / res));
    const int gi = static_cast<int>(std::round(u.goal.x / res)), gj = static_cast<int>(std::round(u.goal.y / res));
    Loads L = loads(uses_load_feedback(m) ? earlier : std::vector<UavPlan>{}, u.departure + T + 2);
    if (uses_load_feedback(m) && s_.cost.count_own_traffic) L.own_gbps = u.rate_mbps / 1000.0;
    const double H = s_.cost.handover_cost;
    const int B = H > 0 ? static_cast<int>(s_.base_stations.size()) : 1;
    auto id = [&](int i, int j, int tau, int b) { return ((static_cast<std::size_t>(tau) * Hg + j) * W + i) * B + b; };
    std::vector<double> dist(static_cast<std::size_t>(W) * Hg * (T + 1) * B, std::numeric_limits<double>::infinity());
    std::vector<int> free_cache(static_cast<std::size_t>(W) * Hg, -1);
    // Node costs (and serving BSs) per (i, j, tau), computed once.
    std::vector<std::vector<std::pair<double, int>>> option_cache(static_cast<std::size_t>(W) * Hg * (T + 1));
    auto free = [&](int i, int j) {
      if (i < 0 || j < 0 || i >= W || j >= Hg) return false;
      int& f = free_cache[static_cast<std::size_t>(j) * W + i];
      if (f < 0) f = passable(i, j);
      return f == 1;
    };
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    const int b0 = H > 0 ? node_cost(m, L, si, sj, u.departure).second : 0;
    dist[id(si, sj, 0, b0)] = 0;
    open.push({0, id(si, sj, 0, b0)});
    while (!open.empty()) {
      auto [d, s] = open.top();
      open.pop();
      if (d > dist[s]) continue;
      const int b = static_cast<int>(s % B);
      const std::size_t cell = s / B;
      const int i = static_cast<int>(cell % W), j = static_cast<int>((cell / W) % Hg),
                tau = static_cast<int>(cell / (static_cast<std::size_t>(W) * Hg));
      if (i == gi && j == gj) return d;
      if (tau == T) continue;
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          if (di == 0 && dj == 0 && !s_.motion.allow_wait) continue;
          const int ni = i + di, nj = j + dj;
          if (!free(ni, nj)) continue;
          if (di != 0 && dj != 0 && !(free(i + di, j) && free(i, j + dj))) continue;
          const double len = (di != 0 && dj != 0) ? res * std::sqrt(2.0) : (di != 0 || dj != 0) ? res : 0.0;
          const int t = u.departure + tau + 1;
          auto& options = option_cache[(static_cast<std::size_t>(tau + 1) * Hg + nj) * W + ni];
          if (options.empty()) options = H > 0 ? choices(m, L, ni, nj, t) : std::vector{node_cost(m, L, ni, nj, t)};
          for (const auto& [node_part, bs] : options) {
            const int nb = H > 0 ? bs : 0;
            const double c = s_.cost.alpha * len + node_part + (H > 0 && bs != b ? H : 0.0);
            const std::size_t n2 = id(ni, nj, tau + 1, nb);
            if (d + c < dist[n2]) {
              dist[n2] = d + c;
              open.push({d + c, n2});
            }
          }
        }
    }
    return std::numeric_limits<double>::infinity();
  }

 private:
  const Scenario& s_;
};

// A method's name as a GoogleTest parameter name ("stwo-static" -> "stwo_static").
inline std::string test_name(Method m) {
  std::string n = method_name(m);
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

// The oracle's verdict on a whole plan: each UAV's reported cost equals the
// brute-force optimum for `m` under the plans of the UAVs planned before it
// (r.planning_order; scenario order when it is empty).
inline ::testing::AssertionResult every_uav_optimal(const Reference& ref, Method m, const Scenario& s,
                                                    const PlanResult& r) {
  if (r.uavs.size() != s.uavs.size())
    return ::testing::AssertionFailure() << r.uavs.size() << " plans for " << s.uavs.size() << " UAVs";
  std::vector<int> order = r.planning_order;
  if (order.empty())
    for (std::size_t k = 0; k < r.uavs.size(); ++k) order.push_back(static_cast<int>(k));
  std::vector<UavPlan> earlier;
  for (int k : order) {
    const double best = ref.brute_force_cost(m, earlier, s.uavs[k]);
    if (!near(r.uavs[k].cost, best))
      return ::testing::AssertionFailure()
             << method_name(m) << " uav " << k << ": planner " << r.uavs[k].cost << " vs brute force " << best;
    earlier.push_back(r.uavs[k]);
  }
  return ::testing::AssertionSuccess();
}

}  // namespace stwo::test
