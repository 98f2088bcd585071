// The scenario compiled for search: node grid, no-fly mask, precomputed radio
// tables (per node, only its eligible BSs in serving order with their RSRP),
// backhaul paths as link indices, and per-node legal moves.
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
  // The radio tables are computed on `threads` threads (0: every core); the
  // result does not depend on it.
  explicit World(const Scenario& scenario, int threads = 0);

  const Scenario& scenario() const { return scenario_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int node_count() const { return width_ * height_; }
  double resolution() const { return res_; }
  int node(int i, int j) const { return j * width_ + i; }
  int node_i(int n) const { return n % width_; }
  int node_j(int n) const { return n / width_; }
  Point3 node_point(int n) const;

  // Nearest node of a point (docs/MODEL.md rounding), or -1 when off the grid.
  int snap(Point2 p) const;

  bool no_fly(int n) const { return no_fly_[n] != 0; }
  bool coverage_hole(int n) const { return elig_start_[n + 1] == elig_start_[n]; }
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

  // RSRP of any BS at n: stored for eligible BSs, recomputed (brute-force line
  // of sight) for the others, which no plan ever serves from.
  double rsrp(int n, int bs) const;
  double csig(int n, int bs) const { return signal_cost(scenario_.radio.rsrp_target_dbm, rsrp(n, bs)); }
  // Eligible BSs at n, by RSRP descending then index ascending: scanning in this
  // order with a strict "<" applies docs/MODEL.md's tie rule by itself. Their C_sig
  // is then non-decreasing along the list, which lets a min over BSs stop
  // early (planners.hpp). The RSRPs are the doubles of Eq. (3), not narrowed.
  std::span<const std::uint16_t> eligible(int n) const {
    return {elig_bs_.data() + elig_start_[n], static_cast<std::size_t>(elig_start_[n + 1] - elig_start_[n])};
  }
  // The k-th eligible BS's RSRP and C_sig at n (k indexes eligible(n)).
  double eligible_rsrp(int n, std::size_t k) const { return elig_rsrp_[elig_start_[n] + k]; }
  double eligible_csig(int n, std::size_t k) const {
    return signal_cost(scenario_.radio.rsrp_target_dbm, eligible_rsrp(n, k));
  }
  // Strongest eligible BS (-1 in a coverage hole, which no path enters).
  int best_rsrp_bs(int n) const { return coverage_hole(n) ? -1 : elig_bs_[elig_start_[n]]; }
  // Its C_sig, the least at n (0 in a coverage hole).
  double min_csig(int n) const { return coverage_hole(n) ? 0.0 : eligible_csig(n, 0); }
  // Eligible (node, BS) pairs in all: the size of the sparse radio lists.
  std::size_t eligible_pairs() const { return elig_bs_.size(); }
  // The longest eligible list of any passable node.
  int max_eligible() const { return max_eligible_; }
  // Bytes the compiled world's arrays take (for memory estimates).
  std::size_t bytes() const;

 private:
  Scenario scenario_;
  int width_, height_, bs_count_;
  double res_;
  std::vector<std::uint8_t> no_fly_;
  std::vector<std::uint8_t> move_mask_;
  std::array<int, 9> move_offset_{};
  std::array<double, 9> move_length_{};
  std::vector<std::vector<int>> backhaul_;
  // Sparse radio lists (CSR): node n's eligible BSs are entries
  // elig_start_[n] .. elig_start_[n+1]-1, in serving order.
  std::vector<std::uint64_t> elig_start_;
  std::vector<std::uint16_t> elig_bs_;
  std::vector<double> elig_rsrp_;
  int max_eligible_ = 0;
  void compute_radio(int threads);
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
