// The exact forward dynamic programme of `--cost-to-go coarse`: one UAV's
// optimal path, computed layer by layer in time over only the states that a
// path of cost <= U can visit, as told by an admissible bound h (coarse_bound.hpp).
//
// The programme. Layer 0 holds the start with g = 0. From each state (p, t)
// of layer tau that is not the goal, every legal move to q gives
//   g' = g + (alpha*len + w(q, t+1))            (summed as the A* of search.hpp sums)
// and (q, t+1) enters layer tau+1 with the least such g' when
//   g' + h(q, t+1) <= U'     (U' = U * (1 + 1e-9) + 1e-9)
// and it can still arrive in time (tau + 1 + d(q) <= horizon). Goal states
// are terminal (a UAV leaves at its first arrival). The answer is the least g
// over goal states of all layers; once one is found, U' drops to it.
//
// Why it is exact. Let C* be the optimum and P* an optimal path.
// (1) If C* <= U', every state s of P* enters its layer with g(s) = g*(s):
// by induction along P*, its predecessor entered with its optimal g, so s is
// offered g*(s) (nothing offers less: every g is a real path's cost), and
// g*(s) + h(s) <= g*(s) + J(s) = C* <= U'. So the goal is reached with C*.
// Lowering U' to a found goal's cost c keeps C* <= c.
// (2) Any goal state found has g = the cost of a real path, so g >= C*.
// Together: when a goal is found its least g is C*, whatever U was; when
// none is found, C* > U'. Then some state of P* was the first to fail the
// test with its optimal g, so C* >= the least g + h among failed states,
// which the caller takes as its next U. The slack 1e-9 (relative) covers the
// rounding of the bounds (coarse_bound.hpp), far below any real cost gap.
//
// The beam (q.beam = M > 0) keeps, after each layer, only its M states of
// least g + h: then nothing above holds, and the goal it finds is merely a
// real path P's cost U_P. That is what it is for: every state s of P has
// g*(s) + h(s) <= g_P(s) + (U_P - g_P(s)) = U_P (h admissible, and P's
// remainder is one path from s), so the exact programme at U = U_P finds a
// goal in one round. A beam always finds one: each layer keeps only states
// that can still arrive in time, and each of those has a move one step
// nearer to the goal.
//
// Work and memory are the visited states (16 bytes each, with the
// parents), released or reused after the UAV; per layer one dense stamp per
// node holds each touched node's w and h, so no hashing.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "stwo/model/world.hpp"
#include "stwo/search/heuristic.hpp"

namespace stwo {

struct RegionDpQuery {
  int start = -1;
  int goal = -1;
  int departure = 0;
  int horizon = 0;
  bool allow_wait = false;
  double upper = std::numeric_limits<double>::infinity();  // U
  // > 0: a beam, keeping only this many states of least g + h per layer. Its
  // goal is then a real path's cost (an upper bound of C*), not C* itself.
  std::size_t beam = 0;
};

struct RegionDpResult {
  bool found = false;
  double cost = 0.0;
  double next_upper = std::numeric_limits<double>::infinity();  // not found: C* >= this
  std::vector<int> nodes;                                       // departure .. arrival
  std::size_t states = 0;                                       // states entered in all layers
};

class RegionDp {
 public:
  // h(node, t) must be an admissible bound of the cost to go under the
  // policy's costs; `to_goal.steps` gives the fewest steps to the goal.
  template <class Policy, class Bound>
  RegionDpResult run(const World& world, const Policy& policy, const Bound& h, const StaticCostToGo& to_goal,
                     const RegionDpQuery& q);

 private:
  struct Entry {
    double g;
    std::int32_t node;
    std::int32_t parent;  // entry index in the previous layer, -1 for the start
  };
  // Every layer's entries in fixed chunks, kept across UAVs: growing never
  // copies, so the peak is the states themselves (a vector's doubling held
  // up to three times them while it moved).
  class Entries {
   public:
    Entry& operator[](std::size_t i) { return chunks_[i >> kBits][i & (kChunk - 1)]; }
    std::size_t size() const { return size_; }
    void clear() { size_ = 0; }
    void shrink_to(std::size_t n) { size_ = n; }
    void push_back(const Entry& e) {
      if ((size_ >> kBits) == chunks_.size()) chunks_.push_back(std::unique_ptr<Entry[]>(new Entry[kChunk]));
      (*this)[size_++] = e;
    }

   private:
    static constexpr std::size_t kBits = 16, kChunk = std::size_t{1} << kBits;
    std::vector<std::unique_ptr<Entry[]>> chunks_;
    std::size_t size_ = 0;
  };
  // Per node, for the layer being filled: its w and h there and its entry.
  struct Touch {
    std::uint32_t stamp;  // == current_ when set for this layer
    std::int32_t index;   // entry in the layer, -1 when none passed the test yet
    double w, h;
  };
  Entries entries_;
  std::vector<Entry> beam_;  // scratch: one layer, cut to the beam
  std::vector<Touch> touch_;
  std::uint32_t current_ = 0;
};

template <class Policy, class Bound>
RegionDpResult RegionDp::run(const World& world, const Policy& policy, const Bound& h, const StaticCostToGo& to_goal,
                             const RegionDpQuery& q) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n_nodes = static_cast<std::size_t>(world.node_count());
  if (touch_.size() != n_nodes) {
    touch_.assign(n_nodes, Touch{0, -1, 0.0, 0.0});
    current_ = 0;
  }
  RegionDpResult out;
  const double alpha = world.scenario().cost.alpha;
  double limit = q.upper * (1.0 + 1e-9) + 1e-9;
  const int last_move = q.allow_wait ? kWait : kMoveCount - 1;
  entries_.clear();
  entries_.push_back({0.0, q.start, -1});
  std::size_t begin = 0, end = 1;  // the current layer's entries
  std::int32_t best = -1;
  double best_cost = kInf;
  double least_failed = kInf;
  if (q.start == q.goal) {
    out.found = true;
    out.nodes = {q.start};
    out.states = 1;
    return out;
  }
  for (int tau = 0; tau < q.horizon && begin < end; ++tau) {
    const int t_next = q.departure + tau + 1;
    if (++current_ == 0) {  // stamps wrapped: clear them once
      for (Touch& x : touch_) x.stamp = 0;
      current_ = 1;
    }
    for (std::size_t e = begin; e < end; ++e) {
      const int p = entries_[e].node;
      if (p == q.goal) continue;  // arrived: terminal
      const double g0 = entries_[e].g;
      const std::uint8_t mask = world.move_mask(p);
      for (int m = 0; m <= last_move; ++m) {
        if (m < kMoveCount && !(mask & (1u << m))) continue;
        const int n = world.move_target(p, m);
        const std::size_t nq = static_cast<std::size_t>(n);
        if (tau + 1 + to_goal.steps[nq] > q.horizon) continue;
        Touch& x = touch_[nq];
        if (x.stamp != current_) {
          x.stamp = current_;
          x.index = -1;
          x.w = policy.serve(n, t_next).cost;
          x.h = n == q.goal ? 0.0 : h(n, t_next);
        }
        const double g = g0 + (alpha * world.move_length(m) + x.w);
        const double f = g + x.h;
        if (!(f <= limit)) {
          least_failed = std::min(least_failed, f);
          continue;
        }
        std::int32_t& at = x.index;
        if (at < 0) {
          at = static_cast<std::int32_t>(entries_.size());
          entries_.push_back({g, n, static_cast<std::int32_t>(e)});
        } else if (g < entries_[static_cast<std::size_t>(at)].g) {
          entries_[static_cast<std::size_t>(at)].g = g;
          entries_[static_cast<std::size_t>(at)].parent = static_cast<std::int32_t>(e);
        }
      }
    }
    const Touch& goal = touch_[static_cast<std::size_t>(q.goal)];
    if (goal.stamp == current_ && goal.index >= 0) {
      const std::int32_t at = goal.index;
      if (entries_[static_cast<std::size_t>(at)].g < best_cost) {
        best = entries_[static_cast<std::size_t>(at)].parent;  // previous layers never move
        best_cost = entries_[static_cast<std::size_t>(at)].g;
        limit = std::min(limit, best_cost);
      }
    }
    begin = end;
    end = entries_.size();
    if (q.beam > 0 && end - begin > q.beam) {
      auto f_of = [&](const Entry& x) { return x.g + touch_[static_cast<std::size_t>(x.node)].h; };
      beam_.clear();
      for (std::size_t e = begin; e < end; ++e) beam_.push_back(entries_[e]);
      std::nth_element(beam_.begin(), beam_.begin() + static_cast<std::ptrdiff_t>(q.beam), beam_.end(),
                       [&](const Entry& x, const Entry& y) { return f_of(x) < f_of(y); });
      for (std::size_t e = 0; e < q.beam; ++e) entries_[begin + e] = beam_[e];
      entries_.shrink_to(begin + q.beam);
      end = entries_.size();
    }
  }
  out.states = entries_.size();
  if (!(best_cost < kInf)) {
    out.next_upper = least_failed;
    return out;
  }
  out.found = true;
  out.cost = best_cost;
  std::vector<int> reversed{q.goal};
  for (std::int32_t e = best; e >= 0; e = entries_[static_cast<std::size_t>(e)].parent)
    reversed.push_back(entries_[static_cast<std::size_t>(e)].node);
  out.nodes.assign(reversed.rbegin(), reversed.rend());
  return out;
}

}  // namespace stwo
