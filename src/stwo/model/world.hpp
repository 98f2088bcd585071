// The scenario compiled for search: node grid, no-fly mask, precomputed radio
// tables (RSRP per node and BS, eligible BSs in serving order), backhaul paths
// as link indices, and per-node legal moves.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "stwo/model/scenario.hpp"
#include "stwo/model/radio.hpp"

namespace stwo {

// Moves 0..7 go to the 8 neighbours; kWait stays in place.
// Departures and horizons are bounded so that time indices stay small ints.
inline constexpr int kMaxSteps = 1'000'000;

inline constexpr int kMoveCount = 8;
inline constexpr int kWait = 8;
inline constexpr std::array<int, 9> kMoveDi = {1, -1, 0, 0, 1, 1, -1, -1, 0};
inline constexpr std::array<int, 9> kMoveDj = {0, 0, 1, -1, 1, -1, 1, -1, 0};

class World {
 public:
  // Validates the static part of the scenario (grid, links, BSs, parameters);
  // throws InputError naming the field. UAVs are checked by validate_uavs().
  explicit World(const Scenario& scenario);

  const Scenario& scenario() const { return scenario_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int node_count() const { return width_ * height_; }
  double resolution() const { return res_; }
  int node(int i, int j) const { return j * width_ + i; }
  int node_i(int n) const { return n % width_; }
  int node_j(int n) const { return n / width_; }
  Point3 node_point(int n) const;

  // Nearest node of a point (SPEC §1 rounding), or -1 when off the grid.
  int snap(Point2 p) const;

  bool no_fly(int n) const { return no_fly_[n] != 0; }
  bool coverage_hole(int n) const { return eligible_count_[n] == 0; }
  bool passable(int n) const { return !no_fly(n) && !coverage_hole(n); }

  // Bit m set when move m (0..7) from n is legal: target on the grid and
  // passable, and for diagonals both orthogonal neighbours passable.
  std::uint8_t move_mask(int n) const { return move_mask_[n]; }
  int move_target(int n, int move) const { return n + move_offset_[move]; }
  // The move from a to b: kWait when a == b, -1 when b is not a legal neighbour.
  int move_between(int a, int b) const;
  double move_length(int move) const { return move_length_[move]; }

  int bs_count() const { return bs_count_; }
  int link_count() const { return static_cast<int>(scenario_.links.size()); }
  const std::vector<int>& backhaul(int bs) const { return backhaul_[bs]; }

  double rsrp(int n, int bs) const { return rsrp_[static_cast<std::size_t>(n) * bs_count_ + bs]; }
  double csig(int n, int bs) const {
    return signal_cost(scenario_.radio.rsrp_target_dbm, rsrp(n, bs));
  }
  // Eligible BSs at n, by RSRP descending then index ascending: scanning in this
  // order with a strict "<" applies SPEC §3's tie rule by itself.
  std::span<const std::uint16_t> eligible(int n) const {
    return {&order_[static_cast<std::size_t>(n) * bs_count_],
            static_cast<std::size_t>(eligible_count_[n])};
  }
  int best_rsrp_bs(int n) const { return order_[static_cast<std::size_t>(n) * bs_count_]; }
  double min_csig(int n) const { return csig(n, best_rsrp_bs(n)); }

 private:
  Scenario scenario_;
  int width_, height_, bs_count_;
  double res_;
  std::vector<std::uint8_t> no_fly_;
  std::vector<std::uint8_t> move_mask_;
  std::array<int, 9> move_offset_{};
  std::array<double, 9> move_length_{};
  std::vector<std::vector<int>> backhaul_;
  std::vector<double> rsrp_;
  std::vector<std::uint16_t> order_;
  std::vector<std::uint16_t> eligible_count_;
};

// A UAV's start and goal as nodes.
struct UavNodes {
  int start = -1;
  int goal = -1;
};

// Checks every UAV (start/goal on the grid, not no-fly, not in a coverage hole,
// positive rate, departure >= 0, unique ids) and returns their nodes.
std::vector<UavNodes> validate_uavs(const World& world);

}  // namespace stwo
