// Coupled coarse lower bounds on the cost to go of the load-aware methods
// (the `--cost-to-go coarse` option): tables over K x K blocks of nodes whose
// per-step charge keeps the serving-BS choice coupled, cheap enough to keep
// up to date on city grids, used to prune the exact forward DP of
// region_dp.hpp.
//
// Notation. The step into (q, t) costs alpha*len + w(q, t) with
//   w(q, t) = min over eligible b of [term(q, b) + gamma*C_opt(b, t)]
// (term = beta*C_sig for STWO, 0 for Optical-only; planners.hpp). A block B
// is a K x K square of nodes, N(B) the 3 x 3 blocks around it (B included),
// lam = alpha*res (the cheapest move; 0 when waits are allowed).
//
// The block charge. For every t,
//   w^(B, t) = min over passable q in N(B) of w(q, t)
//            = min over b of [sigma(B, b) + gamma*C_opt(b, t)],
//   sigma(B, b) = min over passable q in N(B) eligible to b of term(q, b)
// (two minima commute; floating-point addition is monotone, so the equality
// holds bit for bit). Taking the signal and load minima separately instead
// would let the best-signal BS and the unloaded BS be two different stations
// and is far looser where the two trade off.
//
// The aligned table. For times t = aK (a = 0, 1, ...):
//   J^_a(B) = min( T(B, aK),  K*lam + sum_{j=1..K} w^(B, aK+j) + min_{B' in N(B)} J^_{a+1}(B') )
//   T(B, t) = d*lam + sum_{j=1..d} w^(B, t+j)  when d = min_{p in B} cheb(p, goal) < K, else +inf
// and J^_a(B) = min_{p in B} H_bg(p) for aK >= quiet_from (H_bg: the exact
// static cost to go under background load alone, a Dijkstra).
//
// Admissibility, J^_a(B(p)) <= J(p, aK) for every node p. By induction on a
// from the top. For aK >= quiet_from every later step sees background load
// only, so J(p, aK) = H_bg(p) >= min over B. Below: take an optimal path from
// (p, aK). If it arrives within d' < K steps, then d' >= cheb(p, goal) >= d,
// each of its steps costs >= lam + w^(B, .) (every node it enters is within
// Chebyshev distance d' < K of p, so in N(B)), and charges are >= 0: its cost
// is >= T(B, aK). Otherwise its first K steps enter nodes within Chebyshev K
// of p, hence in N(B), each costing >= lam + w^(B, aK+j); after them it stands
// at p' with B(p') in N(B) (one block at most in each axis), and its remainder
// costs J(p', aK+K) >= J^_{a+1}(B(p')) >= min over N(B). Both cases give
// J(p, aK) >= J^_a(B). Waits (lam = 0) change nothing in the argument.
//
// Between aligned times, t = aK - r with 0 < r < K:
//   h^(p, t) = min( T_p(t),  r*lam + sum_{j=1..r} w^(B, t+j) + min_{B' in N(B)} J^_a(B') )
// with T_p the same terminal charge for d = cheb(p, goal) < r. The same
// argument with r steps instead of K (within r < K steps the path stays in
// N(B), and at aK it stands in a block of N(B)).
//
// Stale is safe. Load only grows (sequential planning adds traffic), so
// w^ and every table computed from older loads stay lower bounds: update()
// recomputes only the layers a booking changed and the UAV will read.
//
// Floating point. Charges are stored as floats rounded down
// (round_down_to_float), sums are formed in double. The bound is then below
// the real-number bound up to double rounding (relative ~1e-15 over a few
// thousand terms); the DP compares g + h against U with a relative slack of
// 1e-9 (region_dp.hpp), so this rounding can never drop a state of an
// optimal path.
//
// The cost of one update is the blocks times the changed steps (charges)
// and times the changed aligned layers (tables): side^2/K^2 x T/K per goal
// against side^2 x T for an exact table. Both are split in two halves on
// two threads (steps for the charges, rows of blocks for a layer), each
// writing only its own cells, so the result does not depend on the threads.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "stwo/model/optical.hpp"
#include "stwo/model/parallel.hpp"
#include "stwo/model/world.hpp"
#include "stwo/search/heuristic.hpp"

namespace stwo {

// The blocks of a grid and the goal-independent block charges w^(B, t).
class CoarseCharges {
 public:
  // term_scale: beta for STWO, 0 for Optical-only (planners.hpp). Charges are
  // computed for every step of `load` (full build; `worker`, if any, takes half the steps).
  CoarseCharges(const World& world, int block, double term_scale, double gamma, const LoadState& load,
                PairWorker* worker = nullptr);

  int block() const { return k_; }
  int blocks_x() const { return bx_; }
  int blocks_y() const { return by_; }
  int block_count() const { return bx_ * by_; }
  int block_of(int node) const { return block_of_[static_cast<std::size_t>(node)]; }
  int time_steps() const { return steps_; }
  // lam: the cheapest move's cost (alpha*res; 0 with waits).
  double per_move() const { return per_move_; }

  // w^(B, t), rounded down to a float.
  float at(int b, int t) const { return step(t)[b]; }
  // Every block's charge at step t.
  const float* step(int t) const {
    return &charge_[static_cast<std::size_t>(t) * static_cast<std::size_t>(block_count())];
  }

  // Recomputes the charges of steps [t0, t1) from `load` (after a booking
  // whose steps lie there), with `worker` (if any) taking half the steps.
  void update(const LoadState& load, int t0, int t1, PairWorker* worker = nullptr);

  double bytes() const;

 private:
  static constexpr std::uint16_t kNoBs = 0xFFFF;  // a block no BS serves
  static constexpr int kParallelSteps = 8;        // fewer steps are not split
  void refresh_step(int t, const double* copt, double least, std::vector<char>& changed);

  int k_, bx_, by_, steps_, bs_count_ = 0;
  double gamma_, per_move_;
  std::vector<int> block_of_;
  // Per block its (sigma, BS) pairs by ascending sigma: [start[b], start[b+1]).
  std::vector<std::uint32_t> start_;
  std::vector<double> sigma_;
  std::vector<std::uint16_t> bs_;
  std::vector<float> charge_;            // [t][block]
  std::vector<std::uint16_t> attained_;  // [t][block]: the BS attaining the charge
  std::vector<double> seen_;             // [t][bs]: the C_opt the charges were computed from
  std::vector<char> changed_[2];         // scratch per thread: per BS, C_opt moved since
};

// The aligned table J^ of one goal and the bound h^(p, t) between aligned steps.
class CoarseCostToGo {
 public:
  // `background_to_go` is H_bg: static_cost_to_go to `goal` of w(q, t) under
  // background load alone (the node cost at any step from quiet_from on),
  // kept by the caller, as the charges are. The table is built in full
  // (`worker`, if any, takes half the rows of each layer, as in update()).
  CoarseCostToGo(const World& world, int goal, const CoarseCharges& charges, const StaticCostToGo& background_to_go,
                 const LoadState& load, PairWorker* worker = nullptr, int split_min = kSplitBlocks);

  int goal() const { return goal_; }
  int block_of(int node) const { return charges_.block_of(node); }

  // Brings the aligned layers that serve steps >= `from` up to the charges
  // after bookings whose steps all lie before `changed_until`, with `worker`
  // (if any) taking half of the rows of each layer of at least `split_min` blocks.
  void update(const LoadState& load, int from, int changed_until, PairWorker* worker = nullptr,
              int split_min = kSplitBlocks);
  // Layers of fewer blocks are not split by default (the hand-over would cost more).
  static constexpr int kSplitBlocks = 4096;

  // h^(p, t) <= J(p, t) (see above).
  double at(int node, int t) const;
  // A block at least K from the goal never takes the terminal charge, so
  // at(p, t) = with_background(block_part(B, t), background_to_go(p)) for
  // every p of it: what the nodes of a block share at t (its macro sum, the
  // aligned layer; -inf where the table is past quiet_from).
  bool uniform(int block) const { return dmin_[static_cast<std::size_t>(block)] >= k_; }
  double block_part(int block, int t) const;
  static double with_background(double part, double bg) { return std::max(part, bg); }
  // The exact static cost to go under background load: H_bg(p) <= J(p, t) for every t.
  double background_to_go(int node) const { return h_bg_.cost[static_cast<std::size_t>(node)]; }
  // The table's own arrays (not the charges, not H_bg).
  double bytes() const;

 private:
  void layer(int a, PairWorker* worker, int split_min);
  // Rows [j0, j1) of layer a: its values from layer a + 1, then their minima along rows.
  void layer_rows(int a, int j0, int j1);
  // Rows [j0, j1) of near_ for layer a, from the row minima.
  void neighbourhood_rows(int a, int j0, int j1);
  void row_minima(int a, int j0, int j1);
  void neighbourhood(int a);
  double terminal(int b, int t, int d) const;

  const World& world_;
  const CoarseCharges& charges_;
  int goal_, goal_i_, goal_j_;
  int k_, blocks_, layers_;
  int quiet_layer_ = 0;  // first aligned layer a with aK >= quiet_from
  const StaticCostToGo& h_bg_;
  std::vector<float> base_;     // per block: min over its nodes of H_bg
  std::vector<int> dmin_;       // per block: min Chebyshev distance of its nodes to the goal
  std::vector<int> near_goal_;  // blocks with dmin < K
  std::vector<float> row_min_;  // scratch: minima along rows
  std::vector<float> j_;        // [a][block]
  std::vector<float> near_;     // [a][block]: min over N(B) of J^_a
};

}  // namespace stwo
