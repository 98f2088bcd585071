// The coarse cost-to-go option's bookkeeping (coarse_cache.hpp).
#include "stwo/search/coarse_cache.hpp"

#include <cmath>

namespace stwo {

int CoarseCache::default_block(const World& world) {
  const int side = std::max(world.width(), world.height());
  return std::clamp(side / 100, 2, 16);
}

double CoarseCache::bytes_for(const World& world, int block, int goals, int time_steps) {
  if (block <= 0) block = default_block(world);
  const double blocks =
      std::ceil(world.width() / static_cast<double>(block)) * std::ceil(world.height() / static_cast<double>(block));
  const double nodes = world.node_count();
  // Per step and block a float charge and its attaining BS; per step and BS the C_opt seen.
  const double steps = time_steps + block;
  const double charges =
      blocks * steps * 6.0 + steps * world.bs_count() * 8.0 + blocks * world.bs_count() * 10.0 + nodes * 4.0;
  // Per goal one table (two float arrays of layers and its per-block data) and H_bg.
  const double per_goal =
      2.0 * blocks * (time_steps / static_cast<double>(block) + 2.0) * 4.0 + blocks * 40.0 + nodes * 12.0;
  // Per-node stamps, w and h, one set per thread, for the DP and for the beams
  // that lower its U on the way; the states grow with the region.
  const double dp = 2.0 * nodes * 48.0;
  return charges + std::min<double>(goals, kMaxGoals) * per_goal + dp;
}

double CoarseCache::bytes() const {
  double b = charges_ ? charges_->bytes() : 0.0;
  for (const auto& [goal, entry] : goals_)
    if (entry.table)
      b += entry.table->bytes() +
           static_cast<double>(entry.background_to_go.cost.size()) * (sizeof(double) + sizeof(int));
  return b;
}

}  // namespace stwo
