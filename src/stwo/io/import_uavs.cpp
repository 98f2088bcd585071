#include "stwo/io/import_uavs.hpp"

#include <algorithm>

#include "stwo/model/generator.hpp"
#include "stwo/model/rng.hpp"
#include "stwo/model/world.hpp"

namespace stwo {

void place_uavs(Scenario& s, const World& w, const UavPlacement& p) {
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
  // Goals from their own stream: the generator's seed then draws only starts
  // and departures, and `--seed` redraws those around the same goals.
  SplitMix64 rng(p.seed ^ 0x9e3779b97f4a7c15ull);
  std::vector<int> goals;
  while (static_cast<int>(goals.size()) < p.goals) {
    const int g = region[static_cast<std::size_t>(rng.uniform_int(0, static_cast<long long>(region.size()) - 1))];
    if (std::find(goals.begin(), goals.end(), g) == goals.end()) goals.push_back(g);
  }
  const double res = w.resolution();
  UavGenerator g;
  g.count = p.count;
  g.seed = p.seed;
  g.region[0] = 0;
  g.region[1] = 0;
  g.region[2] = (w.width() - 1) * res;
  g.region[3] = (w.height() - 1) * res;
  for (int n : goals) g.goals.push_back({w.node_i(n) * res, w.node_j(n) * res});
  g.goal = g.goals[0];
  if (g.goals.size() == 1) g.goals.clear();
  g.departure_window = p.departure_window;
  g.rate_mbps = p.rate_mbps;
  s.uav_generator = g;
  regenerate_uavs(s, w);
}

}  // namespace stwo
