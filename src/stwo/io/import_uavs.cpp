#include "stwo/io/import_uavs.hpp"

#include <algorithm>
#include <deque>

#include "stwo/model/rng.hpp"
#include "stwo/model/world.hpp"

namespace stwo {
namespace {

// Steps from `from` to every node over legal moves (-1: unreachable).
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

}  // namespace

void place_uavs(Scenario& s, const UavPlacement& p) {
  s.uavs.clear();
  if (p.count <= 0) return;
  const World w(s);
  // The largest connected free region, found from each unvisited passable node.
  // Moves are symmetric, so a flood fill per unvisited node finds each region once.
  std::vector<int> region, comp;
  std::vector<std::uint8_t> seen(w.node_count(), 0);
  for (int n = 0; n < w.node_count(); ++n) {
    if (!w.passable(n) || seen[n]) continue;
    comp = {n};
    seen[n] = 1;
    for (std::size_t k = 0; k < comp.size(); ++k)
      for (int m = 0; m < kMoveCount; ++m)
        if (w.move_mask(comp[k]) & (1u << m))
          if (const int t = w.move_target(comp[k], m); !seen[t]) seen[t] = 1, comp.push_back(t);
    if (comp.size() > region.size()) region.swap(comp);
  }
  std::sort(region.begin(), region.end());
  if (region.size() < 2 || static_cast<int>(region.size()) <= p.goals)
    throw InputError("uavs: the city leaves only " + std::to_string(region.size()) + " connected free nodes");
  SplitMix64 rng(p.seed);
  auto pick = [&](const std::vector<int>& from) { return from[rng.uniform_int(0, static_cast<long long>(from.size()) - 1)]; };
  std::vector<int> goals;
  while (static_cast<int>(goals.size()) < p.goals) {
    const int g = pick(region);
    if (std::find(goals.begin(), goals.end(), g) == goals.end()) goals.push_back(g);
  }
  const double res = s.grid.resolution_m;
  std::vector<std::vector<int>> starts(goals.size());  // nodes within the horizon of each goal
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const auto d = steps_from(w, goals[g]);
    for (int n : region)
      if (n != goals[g] && d[n] <= s.horizon()) starts[g].push_back(n);
    if (starts[g].empty()) throw InputError("uavs: goal " + std::to_string(g) + " has no start within the horizon");
  }
  for (int u = 0; u < p.count; ++u) {
    const std::size_t g = static_cast<std::size_t>(u) % goals.size();
    const int start = pick(starts[g]);
    UavSpec spec;
    spec.id = u;
    spec.start = {w.node_i(start) * res, w.node_j(start) * res};
    spec.goal = {w.node_i(goals[g]) * res, w.node_j(goals[g]) * res};
    spec.rate_mbps = p.rate_mbps;
    spec.departure = static_cast<int>(rng.uniform_int(0, std::max(0, p.departure_window)));
    s.uavs.push_back(spec);
  }
}

}  // namespace stwo
