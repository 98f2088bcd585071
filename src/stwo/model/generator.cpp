#include "stwo/model/generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <string>
#include <vector>

#include "stwo/model/rng.hpp"
#include "stwo/model/world.hpp"

namespace stwo {

namespace {
// "BS" + 3 -> "BS3" (appending avoids a GCC 12 -Wrestrict false positive).
std::string label(const char* prefix, long long n) {
  std::string s(prefix);
  s += std::to_string(n);
  return s;
}

// The passable node nearest to `n` (Chebyshev rings, scanned in node order),
// or -1 when there is none.
int nearest_passable(const World& world, int n) {
  const int i0 = world.node_i(n), j0 = world.node_j(n);
  const int rmax = std::max(world.width(), world.height());
  for (int r = 0; r <= rmax; ++r)
    for (int j = std::max(0, j0 - r); j <= std::min(world.height() - 1, j0 + r); ++j)
      for (int i = std::max(0, i0 - r); i <= std::min(world.width() - 1, i0 + r); ++i) {
        if (std::max(std::abs(i - i0), std::abs(j - j0)) != r) continue;
        if (world.passable(world.node(i, j))) return world.node(i, j);
      }
  return -1;
}

// Steps from `from` to every node over legal moves (-1: unreachable). Moves
// are symmetric, so these are also the steps from every node to `from`.
std::vector<int> steps_from(const World& w, int from) {
  std::vector<int> d(w.node_count(), -1);
  std::deque<int> queue = {from};
  d[from] = 0;
  while (!queue.empty()) {
    const int n = queue.front();
    queue.pop_front();
    for (int m = 0; m < kMoveCount; ++m)
      if (w.move_mask(n) & (1u << m))
        if (const int t = w.move_target(n, m); d[t] < 0) d[t] = d[n] + 1, queue.push_back(t);
  }
  return d;
}

// UAVs flying from the start region to one of `hubs`, departing in [0, window].
void draw_hub_uavs(Scenario& s, const std::vector<Point2>& hubs, int window, std::uint64_t seed) {
  const UavGenerator g = *s.uav_generator;
  s.uav_generator.reset();
  s.uavs.clear();
  const World world(s);
  const double res = world.resolution();
  std::vector<int> hub_nodes;
  for (std::size_t h = 0; h < hubs.size(); ++h) {
    const int n = nearest_passable(world, world.snap(hubs[h]));
    if (n < 0) throw InputError("generate: goal hub " + std::to_string(h) + " has no flyable node near it");
    hub_nodes.push_back(n);
  }
  std::vector<int> starts;
  const int i1 = static_cast<int>(std::floor(g.region[2] / res)), j1 = static_cast<int>(std::floor(g.region[3] / res));
  for (int j = 0; j <= std::min(j1, world.height() - 1); ++j)
    for (int i = 0; i <= std::min(i1, world.width() - 1); ++i) {
      const int n = world.node(i, j);
      if (world.passable(n) && std::find(hub_nodes.begin(), hub_nodes.end(), n) == hub_nodes.end()) starts.push_back(n);
    }
  if (starts.empty()) throw InputError("generate: the start region has no flyable node");
  SplitMix64 rng(seed);
  for (int k = 0; k < g.count; ++k) {
    const int n = starts[static_cast<std::size_t>(rng.uniform_int(0, static_cast<long long>(starts.size()) - 1))];
    const int goal =
        hub_nodes[static_cast<std::size_t>(rng.uniform_int(0, static_cast<long long>(hub_nodes.size()) - 1))];
    UavSpec u;
    u.id = k;
    u.start = {world.node_i(n) * res, world.node_j(n) * res};
    u.goal = {world.node_i(goal) * res, world.node_j(goal) * res};
    u.rate_mbps = g.rate_mbps;
    u.departure = static_cast<int>(rng.uniform_int(0, window));
    s.uavs.push_back(u);
  }
}
}  // namespace

bool apply_city_preset(const std::string& name, CityOptions& o) {
  // Capacities: about 10 UAVs of 1 Gbps saturate one BS-AGG link, so the
  // BSs on the hubs' approaches congest under Vanilla's strongest-signal rule
  // while their neighbours stay idle (docs/PERFORMANCE.md, "Presets").
  if (name == "district") {
    o.width = o.height = 400;
    o.buildings = 200;
    o.base_stations = 20;
    o.aggregation_nodes = 6;
    o.uavs = 300;
    o.goals = 4;
  } else if (name == "city") {
    o.width = o.height = 1000;
    o.buildings = 1000;
    o.base_stations = 100;
    o.aggregation_nodes = 20;
    o.uavs = 1000;
    o.goals = 10;
  } else {
    return false;
  }
  o.departure_window = 600;
  o.bs_agg_gbps = 10.0;
  o.agg_core_gbps = 40.0;
  o.rsrp_min_dbm = -100.0;
  return true;
}

void regenerate_uavs(Scenario& scenario) {
  if (!scenario.uav_generator) throw InputError("uav_generator: the scenario has no UAV generator to draw UAVs from");
  scenario.uavs.clear();
  regenerate_uavs(scenario, World(scenario));
}

void regenerate_uavs(Scenario& scenario, const World& world) {
  if (!scenario.uav_generator) throw InputError("uav_generator: the scenario has no UAV generator to draw UAVs from");
  const UavGenerator& g = *scenario.uav_generator;
  scenario.uavs.clear();
  if (g.departure_window < 0 || g.departure_window > kMaxSteps)
    throw InputError("uav_generator.departure_window must be in 0.." + std::to_string(kMaxSteps));
  const double res = world.resolution();
  // UAV k flies to goals[k mod K]; a start must reach its goal within the horizon.
  const std::vector<Point2> goal_points = g.goals.empty() ? std::vector<Point2>{g.goal} : g.goals;
  std::vector<int> goals;
  std::vector<std::vector<int>> steps;
  for (std::size_t k = 0; k < goal_points.size(); ++k) {
    const std::string what = g.goals.empty() ? "uav_generator.goal" : "uav_generator.goals[" + std::to_string(k) + "]";
    const int n = world.snap(goal_points[k]);
    if (n < 0) throw InputError(what + " is outside the grid");
    if (!world.passable(n)) throw InputError(what + " is in a building or a coverage hole");
    goals.push_back(n);
    steps.push_back(steps_from(world, n));
  }
  const long long i0 = std::max(0LL, static_cast<long long>(std::ceil(g.region[0] / res)));
  const long long j0 = std::max(0LL, static_cast<long long>(std::ceil(g.region[1] / res)));
  const long long i1 = std::min<long long>(world.width() - 1, static_cast<long long>(std::floor(g.region[2] / res)));
  const long long j1 = std::min<long long>(world.height() - 1, static_cast<long long>(std::floor(g.region[3] / res)));
  if (i0 > i1 || j0 > j1) throw InputError("uav_generator.start_region holds no grid node");
  const int horizon = world.scenario().horizon();
  auto usable = [&](int n, std::size_t k) {
    return world.passable(n) && n != goals[k] && steps[k][n] >= 0 && steps[k][n] <= horizon;
  };
  const std::size_t used_goals = std::min<std::size_t>(goals.size(), static_cast<std::size_t>(std::max(0, g.count)));
  for (std::size_t k = 0; k < used_goals; ++k) {
    bool any = false;
    for (long long j = j0; j <= j1 && !any; ++j)
      for (long long i = i0; i <= i1 && !any; ++i)
        any = usable(world.node(static_cast<int>(i), static_cast<int>(j)), k);
    if (!any)
      throw InputError("uav_generator.start_region has no flyable node that reaches " +
                       std::string(g.goals.empty() ? "the goal" : "goal " + std::to_string(k)) +
                       " within the horizon (all in buildings or coverage holes, or cut off)");
  }
  SplitMix64 rng(g.seed);
  for (int k = 0; k < g.count; ++k) {
    const std::size_t goal = static_cast<std::size_t>(k) % goals.size();
    int n;
    do {
      n = world.node(static_cast<int>(rng.uniform_int(i0, i1)), static_cast<int>(rng.uniform_int(j0, j1)));
    } while (!usable(n, goal));
    UavSpec u;
    u.id = k;
    u.start = {world.node_i(n) * res, world.node_j(n) * res};
    u.goal = goal_points[goal];
    u.rate_mbps = g.rate_mbps;
    // Drawn only with a window, so that generators without one keep their UAVs.
    u.departure = g.departure_window > 0 ? static_cast<int>(rng.uniform_int(0, g.departure_window)) : 0;
    scenario.uavs.push_back(u);
  }
}

void resolve_uavs(Scenario& scenario) {
  if (scenario.uavs.empty() && scenario.uav_generator) regenerate_uavs(scenario);
}

Scenario generate_city(const CityOptions& o) {
  if (o.width <= 1 || o.height <= 1) throw InputError("generate: --width and --height must be at least 2");
  if (o.base_stations <= 0) throw InputError("generate: --bs must be positive");
  if (o.aggregation_nodes <= 0) throw InputError("generate: --aggs must be positive");
  if (o.buildings < 0) throw InputError("generate: --buildings must be >= 0");
  if (o.uavs <= 0) throw InputError("generate: --uavs must be positive");
  if (!(o.resolution_m > 0)) throw InputError("generate: --resolution-m must be positive");
  if (o.goals <= 0) throw InputError("generate: --goals must be positive");
  if (o.departure_window < 0 || o.departure_window > kMaxSteps)
    throw InputError("generate: --departure-window must be in 0.." + std::to_string(kMaxSteps));
  if (o.rsrp_min_dbm && !std::isfinite(*o.rsrp_min_dbm))
    throw InputError("generate: --rsrp-min-dbm must be a finite number");
  if (!(o.rate_mbps > 0)) throw InputError("generate: --rate-mbps must be positive");
  if (!(o.bs_agg_gbps > 0)) throw InputError("generate: --bs-agg-gbps must be positive");
  if (!(o.agg_core_gbps > 0)) throw InputError("generate: --agg-core-gbps must be positive");
  if (!(o.building_min_height_m >= 0) || o.building_min_height_m > o.building_max_height_m)
    throw InputError("generate: needs 0 <= --min-height-m <= --max-height-m");
  SplitMix64 rng(o.seed);
  Scenario s;
  s.name = label("city-", o.width) + label("x", o.height) + label("-seed", static_cast<long long>(o.seed));
  s.grid = {o.width, o.height, o.resolution_m};
  const double size_x = (o.width - 1) * o.resolution_m, size_y = (o.height - 1) * o.resolution_m;
  const double goal_x = std::round(0.9 * (o.width - 1)) * o.resolution_m;
  const double goal_y = std::round(0.9 * (o.height - 1)) * o.resolution_m;
  if (o.rsrp_min_dbm) s.radio.rsrp_min_dbm = *o.rsrp_min_dbm;
  // Hub 0 is the classic goal; the others lie outside the start region, drawn
  // from their own stream so that one-goal cities stay as they were.
  std::vector<Point2> hubs{{goal_x, goal_y}};
  SplitMix64 hub_rng(o.seed ^ 0x9e3779b97f4a7c15ull);
  while (static_cast<int>(hubs.size()) < o.goals) {
    const double fx = 0.95 * hub_rng.uniform01(), fy = 0.95 * hub_rng.uniform01();
    if (std::max(fx, fy) < 0.7) continue;
    hubs.push_back({std::round(fx * (o.width - 1)) * o.resolution_m, std::round(fy * (o.height - 1)) * o.resolution_m});
  }
  const double footprint = std::min(1.0, std::sqrt(10.0 / std::max(1, o.buildings)));

  // Buildings: footprints 3-12 % of the side, kept off the goal.
  for (int b = 0; b < o.buildings; ++b) {
    Building box;
    box.name = label("B", b + 1);
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double w = (0.03 + 0.09 * rng.uniform01()) * footprint * size_x;
      const double h = (0.03 + 0.09 * rng.uniform01()) * footprint * size_y;
      box.x0 = std::round(rng.uniform01() * (size_x - w));
      box.y0 = std::round(rng.uniform01() * (size_y - h));
      box.x1 = std::round(box.x0 + w);
      box.y1 = std::round(box.y0 + h);
      const double margin = 3 * o.resolution_m;
      const bool clear = std::all_of(hubs.begin(), hubs.end(), [&](const Point2& g) {
        return g.x < box.x0 - margin || g.x > box.x1 + margin || g.y < box.y0 - margin || g.y > box.y1 + margin;
      });
      if (clear) break;
    }
    box.height_m =
        std::round(o.building_min_height_m + (o.building_max_height_m - o.building_min_height_m) * rng.uniform01());
    s.buildings.push_back(box);
  }

  // Optical links: one AGG-Core link per AGG, one BS-AGG link per BS.
  for (int a = 0; a < o.aggregation_nodes; ++a)
    s.links.push_back({label("AGG", a + 1) + "-CORE", "agg_core", o.agg_core_gbps, 0.0});

  // BSs on a jittered lattice; each homed on the nearest AGG slot.
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(o.base_stations))));
  const int rows = (o.base_stations + cols - 1) / cols;
  for (int b = 0; b < o.base_stations; ++b) {
    const int c = b % cols, r = b / cols;
    BaseStation bs;
    bs.name = label("BS", b + 1);
    bs.x = std::round(((c + 0.25 + 0.5 * rng.uniform01()) / cols) * size_x);
    bs.y = std::round(((r + 0.25 + 0.5 * rng.uniform01()) / rows) * size_y);
    bs.height_m = std::round(20.0 + 20.0 * rng.uniform01());
    const int agg = (b * o.aggregation_nodes) / o.base_stations;
    const std::string bs_link = bs.name + "-AGG" + std::to_string(agg + 1);
    s.links.push_back({bs_link, "bs_agg", o.bs_agg_gbps, 0.0});
    bs.backhaul = {bs_link, label("AGG", agg + 1) + "-CORE"};
    s.base_stations.push_back(bs);
  }

  UavGenerator g;
  g.count = o.uavs;
  g.seed = o.seed;
  g.region[0] = 0;
  g.region[1] = 0;
  g.region[2] = 0.6 * size_x;
  g.region[3] = 0.6 * size_y;
  g.goal = {goal_x, goal_y};
  g.rate_mbps = o.rate_mbps;
  s.uav_generator = g;
  if (o.goals == 1 && o.departure_window == 0)
    regenerate_uavs(s);
  else
    draw_hub_uavs(s, hubs, o.departure_window, o.seed);
  return s;
}

}  // namespace stwo
