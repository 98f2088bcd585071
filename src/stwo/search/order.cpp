#include "stwo/search/order.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "stwo/model/rng.hpp"
#include "stwo/search/heuristic.hpp"

namespace stwo {

std::optional<PlanOrder> parse_order(const std::string& text) {
  if (text == "given") return PlanOrder{};
  if (text == "longest-first") return PlanOrder{PlanOrder::Kind::LongestFirst, 0};
  if (text == "shortest-first") return PlanOrder{PlanOrder::Kind::ShortestFirst, 0};
  const std::string prefix = "random:";
  if (text.rfind(prefix, 0) != 0 || text.size() == prefix.size() || text.size() > prefix.size() + 19)
    return std::nullopt;
  const std::string digits = text.substr(prefix.size());
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
  return PlanOrder{PlanOrder::Kind::Random, std::stoull(digits)};
}

std::string order_name(const PlanOrder& order) {
  switch (order.kind) {
    case PlanOrder::Kind::Given:
      return "given";
    case PlanOrder::Kind::LongestFirst:
      return "longest-first";
    case PlanOrder::Kind::ShortestFirst:
      return "shortest-first";
    case PlanOrder::Kind::Random:
      return "random:" + std::to_string(order.seed);
  }
  return "?";
}

std::vector<int> planning_order(const World& world, const PlanOrder& order) {
  const auto& uavs = world.scenario().uavs;
  std::vector<int> idx(uavs.size());
  std::iota(idx.begin(), idx.end(), 0);
  if (order.kind == PlanOrder::Kind::Given) return idx;
  if (order.kind == PlanOrder::Kind::Random) {
    SplitMix64 rng(order.seed);
    for (std::size_t i = idx.size(); i > 1; --i)
      std::swap(idx[i - 1], idx[static_cast<std::size_t>(rng.uniform_int(0, static_cast<long long>(i) - 1))]);
    return idx;
  }
  const auto nodes = validate_uavs(world);
  const std::vector<double> zero(world.node_count(), 0.0);
  std::map<int, std::vector<double>> metres;  // per goal: shortest flight distance
  std::vector<double> length(uavs.size());
  for (std::size_t k = 0; k < uavs.size(); ++k) {
    auto it = metres.find(nodes[k].goal);
    if (it == metres.end())
      it = metres.emplace(nodes[k].goal, static_cost_to_go(world, nodes[k].goal, zero, 1.0).cost).first;
    length[k] = it->second[nodes[k].start];
  }
  const bool longest = order.kind == PlanOrder::Kind::LongestFirst;
  std::stable_sort(idx.begin(), idx.end(),
                   [&](int a, int b) { return longest ? length[a] > length[b] : length[a] < length[b]; });
  return idx;
}

}  // namespace stwo
