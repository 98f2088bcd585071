// Lower bounds on the cost to go, used as the A* heuristic h(n) of Eq. (9).
//
// Why h is consistent. Every step into (p', t+1) costs
//   alpha*C_dist + [static node part at p'] + [time part at t+1]
// and each method's step cost is bounded below by
//   alpha*C_dist + s(p') + m(t+1),
// with s(p) = beta*min_b C_sig(p, b) (0 for the distance-only and optical-only
// methods) and m(t) = gamma*min_b C_opt(b, t) (0 for the load-blind methods):
// min_b (x_b + y_b) >= min_b x_b + min_b y_b. We use
//   h(p, t) = H(p) + M(t + d(p)) - M(t),   M(t) = sum_{tau=1..t} m(tau),
// where H is the exact static cost to go (backward Dijkstra with entry cost
// alpha*C_dist + s) and d(p) the fewest steps to the goal (BFS).
// Consistency, h(p,t) <= c((p,t),(p',t+1)) + h(p',t+1):
//   H(p) <= alpha*C_dist + s(p') + H(p')          (H is a shortest-path distance)
//   M(t+d(p)) - M(t) <= m(t+1) + M(t+1+d(p')) - M(t+1)
//                     = M(t+1+d(p')) - M(t)         (d(p) <= d(p')+1, m >= 0)
// and h = 0 at the goal. A wait step is the case p' = p. States with
// t + d(p) beyond the horizon cannot reach the goal in time and are pruned.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "stwo/model/world.hpp"

namespace stwo {

inline constexpr int kUnreachable = std::numeric_limits<int>::max() / 4;

struct StaticCostToGo {
  int goal = -1;
  std::vector<double> cost;  // H(p); +inf where the goal cannot be reached
  std::vector<int> steps;    // d(p); kUnreachable where the goal cannot be reached
};

// Backward Dijkstra from the goal over the legal moves, entering node q costs
// alpha * C_dist + node_cost[q]; and BFS for the fewest steps.
StaticCostToGo static_cost_to_go(const World& world, int goal, const std::vector<double>& node_cost, double alpha);

// M(t) for t = 0..T-1 from the per-step lower bound m(t), m(0) unused.
std::vector<double> prefix_sums(const std::vector<double>& per_step);

}  // namespace stwo

namespace stwo {

class LoadState;

// The largest float <= v (+inf stays +inf; a finite v beyond the float range
// gives the largest finite float). The step down is on the bit pattern (a
// libm nextafter per cell cost more than the layer pass itself).
inline float round_down_to_float(double v) {
  const float f = static_cast<float>(v);
  if (!(static_cast<double>(f) > v)) return f;
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
  if (f > 0) return std::bit_cast<float>(bits - 1);  // +inf -> the largest float
  if (f == 0) return -std::numeric_limits<float>::denorm_min();
  return std::bit_cast<float>(bits + 1);  // more negative
}

// The exact cost to go J(p, t) of the load-aware node cost
//   w(p, t) = min over eligible b of (term(b, p) + gamma * C_opt(b, t)),
// by a backward dynamic programme over time layers (no deadline):
//   J(goal, t) = 0,  J(p, t) = min_m [(alpha*len_m + w(q, t+1)) + J(q, t+1)],
// and for t >= t_flat, where only background load remains, J(p, t) = H_flat(p)
// (a static Dijkstra). The sums are formed exactly as the search forms its
// step costs, so J(p,t) <= c + J(p',t+1) holds in floating point too.
//
// Why a table may be reused. Sequential planning only ever adds load, so C_opt
// and w never decrease; a table built under an earlier load state stays a
// lower bound of every later cost to go and stays consistent:
//   J_old(p,t) <= c_old + J_old(p',t+1) <= c_new + J_old(p',t+1).
// The search takes max(h, J_old), itself consistent. And since w changed only
// at the steps the new UAVs flew, layers at or after their last arrival are
// unchanged: update() recomputes only the layers below it.
//
// Layout: layers of a padded (width+2) x (height+2) grid whose border and
// impassable cells hold +inf, so each layer is a few branch-free passes;
// each layer is its own allocation (growing never copies the table). The
// node cost reads the World's sparse radio lists (only eligible BSs) with
// the same exact early exit as StwoPolicy::serve, so there is no B x cells
// array. Rows of a layer are split over `threads` threads; each cell's value
// does not depend on the split.
// The static part of the node cost, term(b, p) = term_scale * C_sig(p, b),
// in "slots": slot k of a padded cell holds its k-th eligible BS (serving
// order, so terms are non-decreasing in k) and that BS's term; +inf past the
// cell's eligible count and in border and impassable cells. One layer of w is
// then a few branch-free passes over slots, like a dense BS-major array but
// only as deep as the most BSs eligible anywhere (rows stop at their own
// deepest cell), and the passes stop early once no cell can still improve.
// Shared by every goal's table.
//
// Float layers (the --suboptimality mode): an update runs its pass in double
// as above and stores each layer rounded down to a float. Half the memory.
// Admissible: a pass reads only its own double layer or stored values, all
// <= the cost to go by induction, and rounding down only lowers. Consistent
// only up to one float rounding of J, which weighted A* does not need: its
// (1 + EPS) guarantee and certified bound rest on admissibility, with closed
// states reopened (search.hpp). The exact mode keeps double layers: there the
// rounding noise splits exactly tied grid paths and the search fans out over
// them (measured 4.5 x the expansions, docs/PERFORMANCE.md).
// When the BS count is at most twice the deepest cell's, slot k holds BS k
// instead (bs_major; +inf where k is not eligible): the min over the same
// finite values, so the same w, but one broadcast C_opt per slot instead of a
// gather (vectorised), and no early exit (terms are not sorted then).
struct SlotTerms {
  SlotTerms(const World& world, double term_scale);
  std::size_t cells = 0;
  int slots = 0;
  bool bs_major = false;
  std::vector<double> term;                    // [slot][cell]
  std::vector<std::uint16_t> bs;               // [slot][cell]
  std::vector<std::uint16_t> row_slots;        // per padded row: the deepest cell's count
  static constexpr std::size_t kSegment = 64;  // cells of a row segment
  std::size_t segments_per_row = 0;
  std::vector<std::uint16_t> seg_slots;  // per row segment: its deepest cell's count
  double bytes() const {
    return static_cast<double>(term.size()) * sizeof(double) + static_cast<double>(bs.size()) * sizeof(std::uint16_t);
  }
};

class CostToGoTable {
 public:
  // The node cost is w(p, t) = min over eligible b of
  //   term_scale * C_sig(p, b) + gamma * C_opt(b, t)
  // (term_scale = beta for STWO, 0 for Optical-only), its terms in `terms`.
  // Layers are computed on `threads` threads when the grid has at least
  // `parallel_min_cells` cells. At most `max_layers` layers are kept (memory):
  // from there on the flat part serves. Still exact: the flat part H_flat is
  // the static cost to go under background load, a lower bound of every later
  // cost to go (load only adds), consistent on its own (a shortest-path
  // distance under step costs <= the real ones), and the last layer is
  // computed from it by the same recurrence, so h stays consistent across
  // the cut.
  CostToGoTable(const World& world, int goal, std::shared_ptr<const SlotTerms> terms, double gamma,
                const LoadState& load, int threads = 1, std::size_t parallel_min_cells = kParallelMinCells,
                int max_layers = std::numeric_limits<int>::max(), bool float_layers = false);

  static constexpr std::size_t kParallelMinCells = 1u << 17;

  // Bytes the layers take for `layers` time steps on this world's grid.
  static double bytes_for(const World& world, int layers, bool float_layers = false);
  // Bytes of one table beyond its layers (flat part, penalties, indices).
  static double fixed_bytes_for(const World& world);
  // Layers the table holds after an update under `load`.
  static int layers_for(const LoadState& load);

  int goal() const { return goal_; }
  bool float_layers() const { return float_layers_; }
  int t_flat() const { return t_flat_; }

  // Brings the layers t >= `from` (with `start`: the cells a search from
  // there can reach, below) to `load` after UAVs whose steps all lie
  // before `changed_until` added traffic (pass a large value for a full
  // rebuild). Layers below `from` may stay stale: built under less load they
  // are still lower bounds and still consistent with the fresh layers above
  // (the recurrence is monotone in w and load only adds, so a stale J is <= the
  // fresh one: J_old(p,t) <= c_old + J_old(q,t+1) <= c_new + J_new(q,t+1));
  // a later update with a lower `from` recomputes them.
  //
  // With `start` (a node; -1: every cell), only the cells a search from
  // (start, from) can reach are made exact: layer t on the square of
  // Chebyshev radius t - from around start (clipped to the grid), the only
  // cells at step t that a path departing there can stand on. Exact there:
  // a cell of layer t reads layer t+1 at its eight neighbours and itself, all
  // within radius t + 1 - from, and each layer keeps the rectangle where it
  // is exact under the current load (a change up to step `arrival` empties
  // the rectangles of layers t <= arrival: J(., t) reads w only at steps
  // > t, so one layer more than needed); an update grows each layer's
  // rectangle to cover the square, its old rectangle and the rectangle
  // below it dilated by one cell, so the rectangle a layer is computed on
  // always lies, dilated, inside the exact rectangle of the layer above
  // (recomputing an exact cell gives the same value, so growing a rectangle
  // never spoils the layer below). Outside its rectangle a cell keeps a value
  // from an earlier load, or the flat part. The search this update serves
  // never reads it; a stale-first search (cost_to_go_cache.hpp) may, and needs
  // the table consistent, which it stays while load only grows: a cell is
  // only ever overwritten by a value at least as large (exact under a load
  // at least as large, new layers start as the flat part, the least of all),
  // so a cell computed from layer t+1 under an earlier load keeps
  // J(p,t) <= c_then + J_then(q,t+1) <= c_now + J_now(q,t+1). A caller whose
  // load also falls (STWO-NC, the service) passes the start of every search
  // it serves and runs no stale search. Float layers (--suboptimality) are
  // always computed over every cell.
  void update(const LoadState& load, int changed_until, int from = 0, int start = -1);

  double at(int node, int t) const {
    const std::size_t cell = cell_of_[node];
    if (t >= t_flat_) return flat_[cell];
    const std::byte* layer = layers_[static_cast<std::size_t>(t)];
    return float_layers_ ? reinterpret_cast<const float*>(layer)[cell] : reinterpret_cast<const double*>(layer)[cell];
  }

 private:
  // Rows [r0, r1) x columns [c0, c1) of padded cells.
  struct Rect {
    int r0 = 0, r1 = 0, c0 = 0, c1 = 0;
    bool empty() const { return r0 >= r1 || c0 >= c1; }
    bool operator==(const Rect&) const = default;
  };
  Rect interior() const { return {1, height_ + 1, 1, width_ + 1}; }
  Rect cover(const Rect& a, const Rect& b) const;  // the bounding box of both
  std::size_t padded(int node) const {
    return static_cast<std::size_t>(node / width_ + 1) * stride_ + static_cast<std::size_t>(node % width_ + 1);
  }
  // w(p) for the cells [lo, hi) of padded row r (border and impassable cells +inf).
  void node_costs(std::size_t r, std::size_t lo, std::size_t hi, const double* oc, double oc_floor, double* w) const;
  // Layer t from layer t+1 on `on` (a rectangle of interior cells).
  void layer(const LoadState& load, int t, const double* j_next, double* j_out, const Rect& on) const;
  void rows(std::size_t r0, std::size_t r1, std::size_t c0, std::size_t c1, const double* oc, double oc_floor,
            const double* j_next, double* j_out, double* buffers) const;
  // The rectangles each layer t in [bottom, t_flat_) must be exact on after an update.
  std::vector<Rect> needed(int bottom, int from, int start) const;

  int goal_;
  int width_, height_;
  std::size_t stride_, cells_;
  int t_flat_ = 0;
  // Per layer t < t_flat_: the rectangle where it is exact under the latest load (update()).
  std::vector<Rect> exact_;
  int bs_count_;
  std::shared_ptr<const SlotTerms> terms_;
  double gamma_;
  bool allow_wait_;
  int threads_;
  std::size_t parallel_min_cells_;
  int max_layers_;
  bool float_layers_;
  std::size_t value_bytes_;
  double alen_straight_, alen_diagonal_;
  std::vector<std::uint8_t> diag_blocked_;  // per cell: bit m-4 set where diagonal m is no move
  static constexpr std::size_t kMaskSegment = 64;
  std::size_t segments_per_row_ = 0;
  std::vector<std::uint8_t> segment_masked_;  // per row segment: 1 where diag_blocked_ matters
  std::vector<double> flat_;                  // H_flat per cell
  // Layers live in chunks of several (huge pages where the kernel offers
  // them: first-touch page faults of gigabytes of layers cost more than
  // filling them); growing adds a chunk and never copies.
  struct FreeChunk {
    void operator()(std::byte* p) const;
  };
  std::vector<std::unique_ptr<std::byte, FreeChunk>> chunks_;
  int chunk_layers_ = 1;
  std::vector<std::byte*> layers_;      // [t][cell] of double (or float), t < t_flat_
  std::vector<std::uint32_t> cell_of_;  // node -> padded cell
};

}  // namespace stwo
