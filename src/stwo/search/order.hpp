// Sequential planning order (docs/BEYOND.md, `--order`): which UAV the sequential
// methods plan first. Results always list the UAVs in the scenario's order.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stwo/model/world.hpp"

namespace stwo {

struct PlanOrder {
  enum class Kind { Given, LongestFirst, ShortestFirst, Random };
  Kind kind = Kind::Given;
  std::uint64_t seed = 0;  // Random only
};

// "given", "longest-first", "shortest-first", "random:S" (S a non-negative integer).
std::optional<PlanOrder> parse_order(const std::string& text);
std::string order_name(const PlanOrder& order);

// Scenario indices in planning order. "Longest" is the static shortest flight
// distance from start to goal (metres, obstacles and corner rule included);
// ties keep the scenario's order. Random is a Fisher-Yates shuffle driven by
// SplitMix64(S), the same on every platform.
std::vector<int> planning_order(const World& world, const PlanOrder& order);

}  // namespace stwo
