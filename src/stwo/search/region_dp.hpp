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
// Lowering U on the way. U' may drop at any layer to any real path's cost
// c (times the same slack): the optimal path's states have g* + h <= C* <= c,
// so (1) still holds for the later layers, and the states of the layer in
// hand with g + h above the new U' are dropped (they are not P*'s). Such a c
// comes from a beam run from the layer in hand (q.tighten_width > 0): its
// best states by g + h, with their g, which are real prefixes. A beam from
// an exact layer starts on P*'s prefix, which is why it often reaches C*
// where a beam from the start overshoots. The j-th such beam is 2^j times
// q.tighten_width wide and runs once the states entered since the last one
// was applied (or the start) reach four times its expected states (the first's is
// q.tighten_cost, each later one's twice its predecessor's): the beams on
// the way cost at most about a quarter of the exact states, and a UAV whose
// region is small never runs one. A beam's c lowers U' once the programme
// has entered its expected states more (any layer may lower U', so this sets
// only the work): with two threads and no split layers the beam runs on the
// worker meanwhile, calling h with part 1; with one it runs at once and its
// result waits for that layer too (so one thread keeps the states two do).
// The layer is set by a count of states, not by time, so it is the same for
// any thread count. Whatever the beam throws is rethrown on the caller.
//
// Two threads. A large layer (q.parallel_min states or more; by default none) is split into
// its first and second half, each expanded with its own per-node stamps into
// its touched nodes (in first-touch order, each with its least g), and the
// halves merged: a node keeps the first half's g unless the second half
// offers a strictly lower one, and the nodes only the second half touched
// follow the first half's in their own order. That is exactly what one
// thread does (it expands the first half before the second, keeps the
// earliest of equal g and lists each node when first touched); the test
// g + h <= U' then runs once per node on the merged layer, so the layer, its
// order, every tie and the least failed g + h (a minimum over nodes' least g:
// the argument of (1)-(2) needs only P*'s states) are the same for any
// thread count. The merge and the test run on the two threads too, each over
// its own half's touched nodes (keep_passing_half): the first half's nodes
// with both halves' least g, then the nodes only the second half touched;
// concatenated, that is the one-thread layer in its order.
//
// Work and memory are the visited states (8 bytes each for the path, plus
// g for the two layers in hand), released or reused after the UAV; per layer
// one dense stamp per node holds each touched node's w, h and least g, so no
// hashing, and an offer is a select, not a branch.
#pragma once

#include <algorithm>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <vector>

#include "stwo/model/parallel.hpp"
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
  // Layers of at least `parallel_min` states are expanded on `threads` (1 or
  // 2). By default none is: on this project's 2-core VM a split layer's
  // hand-over and its halves' cross-core merge cost more than the second
  // thread saves (docs/PERFORMANCE.md, "Tuning constants"); tests split every layer.
  int threads = 1;
  static constexpr std::size_t kNeverSplit = std::numeric_limits<std::size_t>::max();
  std::size_t parallel_min = kNeverSplit;
  // > 0: give up (capped, nothing proven) once this many states were entered.
  std::size_t max_states = 0;
  // > 0 (exact runs): the first width and expected states of the beams that
  // lower U on the way (see "Lowering U on the way" above).
  std::size_t tighten_width = 0;
  std::size_t tighten_cost = 0;
  // h is called with part (0 or 1 when layers split) + guide_part: 1 for a
  // beam running on the worker beside the programme that launched it.
  int guide_part = 0;
};

struct RegionDpResult {
  bool found = false;
  double cost = 0.0;
  double next_upper = std::numeric_limits<double>::infinity();  // not found: C* >= this
  std::vector<int> nodes;                                       // departure .. arrival
  std::size_t states = 0;                                       // states entered in all layers
  bool capped = false;                                          // stopped at q.max_states
  std::size_t tighten_states = 0;                               // of the beams run on the way
  int tightenings = 0;                                          // of them, those that lowered U
};

class RegionDp {
 public:
  // h(node, t, part) must be an admissible bound of the cost to go under the
  // policy's costs; `to_goal.steps` gives the fewest steps to the goal. With
  // q.threads > 1, h and the policy are called from two threads at once, h
  // with part 0 on one and 1 on the other (scratch of its own per part).
  template <class Policy, class Bound>
  RegionDpResult run(const World& world, const Policy& policy, const Bound& h, const StaticCostToGo& to_goal,
                     const RegionDpQuery& q);
  // The second thread of split layers: `shared` (kept by the caller, idle
  // between runs), or one of its own, started on the first split layer.
  void share_worker(PairWorker* shared) { worker_ = shared; }

 private:
  // A state kept for the path: its node and its predecessor's index (-1: the start).
  struct Link {
    std::int32_t node;
    std::int32_t parent;
  };
  struct Candidate {
    double g;
    std::int32_t node;
    std::int32_t parent;
  };
  // Every layer's links in fixed chunks, kept across UAVs: growing never
  // copies, so the peak is the states themselves (a vector's doubling held
  // up to three times them while it moved).
  class Links {
   public:
    Link& operator[](std::size_t i) { return chunks_[i >> kBits][i & (kChunk - 1)]; }
    std::size_t size() const { return size_; }
    void clear() { size_ = 0; }
    void shrink(std::size_t n) { size_ = std::min(size_, n); }
    void push_back(const Link& e) {
      if ((size_ >> kBits) == chunks_.size()) chunks_.push_back(std::unique_ptr<Link[]>(new Link[kChunk]));
      (*this)[size_++] = e;
    }

   private:
    static constexpr std::size_t kBits = 16, kChunk = std::size_t{1} << kBits;
    std::vector<std::unique_ptr<Link[]>> chunks_;
    std::size_t size_ = 0;
  };
  // Per node, for the layer being filled: its w and h there and the least g
  // offered so far, with the state that offered it.
  struct Touch {
    std::uint32_t stamp;  // == Part::current when set for this layer
    std::int32_t parent;
    double g, w, h;
  };
  // What one slice of a layer offers the next layer: the nodes it touched,
  // in the order it first touched them, each with its least g.
  struct Part {
    std::vector<Touch> touch;
    std::uint32_t current = 0;
    std::vector<std::int32_t> touched;
    std::vector<Candidate> next;  // the layer's states that pass the test (part 1: those only it touched)
    void begin_layer(std::size_t n_nodes);
  };
  template <class Policy, class Bound>
  void expand(const World& world, const Policy& policy, const Bound& h, const StaticCostToGo& to_goal,
              const RegionDpQuery& q, int tau, std::size_t begin, std::size_t end, int k);
  template <class Policy, class Bound>
  RegionDpResult run_layers(const World& world, const Policy& policy, const Bound& h, const StaticCostToGo& to_goal,
                            const RegionDpQuery& q);
  template <class Policy, class Bound>
  void launch_beam(const World& world, const Policy& policy, const Bound& h, const StaticCostToGo& to_goal,
                   const RegionDpQuery& q, int layer, std::size_t width, double limit, bool async);
  std::size_t apply_beam(double& limit, RegionDpResult& out, bool async);
  void finish_beam(RegionDpResult& out, bool async, bool& pending);
  void take_beam(bool async);
  void drop_above(double limit);
  double keep_passing(double limit);
  double keep_passing_half(int k, double limit);
  // Node n (touch x) joins `next` when its g + h <= limit; else `least_failed` takes its g + h.
  static void pass_test(const Touch& x, std::int32_t n, double limit, std::vector<Candidate>& next,
                        double& least_failed) {
    const double f = x.g + x.h;
    if (f <= limit)
      next.push_back({x.g, n, x.parent});
    else
      least_failed = std::min(least_failed, f);
  }
  void keep_least_f(std::vector<Candidate>& states, std::size_t m) const;
  // The next layer's states after the current one's: their links, and their g by position.
  void append_layer(const std::vector<Candidate>& states) {
    for (const Candidate& c : states) {
      links_.push_back({c.node, c.parent});
      g_.push_back(c.g);
    }
  }

  Links links_;
  std::vector<double> g_;  // the current layer's g, by position in it
  std::size_t begin_ = 0;  // the current layer's first link
  Part parts_[2];
  PairWorker& worker() {
    if (worker_ == nullptr) own_worker_ = std::make_unique<PairWorker>(), worker_ = own_worker_.get();
    return *worker_;
  }
  PairWorker* worker_ = nullptr;
  std::unique_ptr<PairWorker> own_worker_;
  std::unique_ptr<RegionDp> sub_;  // runs the beams that lower U (on the same worker)
  RegionDpResult beam_result_;     // the last launched beam's
  std::exception_ptr beam_error_;  // what it threw on the worker, if anything
};

template <class Policy, class Bound>
void RegionDp::expand(const World& world, const Policy& policy, const Bound& h, const StaticCostToGo& to_goal,
                      const RegionDpQuery& q, int tau, std::size_t begin, std::size_t end, int k) {
  Part& part = parts_[k];
  const double alpha = world.scenario().cost.alpha;
  const int last_move = q.allow_wait ? kWait : kMoveCount - 1;
  const int t_next = q.departure + tau + 1;
  for (std::size_t e = begin; e < end; ++e) {
    const int p = links_[e].node;
    if (p == q.goal) continue;  // arrived: terminal
    const double g0 = g_[e - begin_];
    const std::uint8_t mask = world.move_mask(p);
    for (int m = 0; m <= last_move; ++m) {
      if (m < kMoveCount && !(mask & (1u << m))) continue;
      const int n = world.move_target(p, m);
      const std::size_t nq = static_cast<std::size_t>(n);
      Touch& x = part.touch[nq];
      if (x.stamp != part.current) {  // first offer this layer: w, and h (+inf when it cannot arrive in time)
        x.stamp = part.current;
        x.parent = -1;
        x.g = std::numeric_limits<double>::infinity();
        const bool in_time = tau + 1 + to_goal.steps[nq] <= q.horizon;
        x.w = in_time ? policy.serve(n, t_next).cost : 0.0;
        x.h = !in_time ? std::numeric_limits<double>::infinity() : n == q.goal ? 0.0 : h(n, t_next, k + q.guide_part);
        part.touched.push_back(n);
      }
      // The least g, the earliest offer among equals (a select, not a branch).
      const double g = g0 + (alpha * world.move_length(m) + x.w);
      const bool better = g < x.g;
      x.g = better ? g : x.g;
      x.parent = better ? static_cast<std::int32_t>(e) : x.parent;
    }
  }
}

template <class Policy, class Bound>
RegionDpResult RegionDp::run(const World& world, const Policy& policy, const Bound& h, const StaticCostToGo& to_goal,
                             const RegionDpQuery& q) {
  if (q.start == q.goal) {
    RegionDpResult out;
    out.found = true;
    out.nodes = {q.start};
    out.states = 1;
    return out;
  }
  links_.clear();
  links_.push_back({q.start, -1});
  g_.assign(1, 0.0);
  return run_layers(world, policy, h, to_goal, q);
}

// The programme from the layer in links_ (parents -1) and g_, at q.departure.
template <class Policy, class Bound>
RegionDpResult RegionDp::run_layers(const World& world, const Policy& policy, const Bound& h,
                                    const StaticCostToGo& to_goal, const RegionDpQuery& q) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n_nodes = static_cast<std::size_t>(world.node_count());
  RegionDpResult out;
  double limit = q.upper * (1.0 + 1e-9) + 1e-9;
  begin_ = 0;
  std::size_t end = links_.size();  // the current layer is [begin_, end)
  std::int32_t best = -1;
  double best_cost = kInf;
  double least_failed = kInf;
  std::size_t width = q.tighten_width, expected = q.tighten_cost;  // the next beam on the way
  std::size_t next_tighten = 4 * expected;
  std::size_t dropped = 0;
  // A launched beam is applied once the programme entered its expected states
  // more (on two threads it runs beside them), at the same layer for any thread count.
  const bool async = q.threads > 1 && q.parallel_min == RegionDpQuery::kNeverSplit;
  bool pending = false;
  std::size_t apply_at = 0;
  // Should anything throw, a running beam is waited for before the references it holds go.
  struct Join {
    RegionDp& dp;
    const bool& pending;
    bool async;
    ~Join() {
      if (pending && async) dp.worker().wait();
    }
  } join{*this, pending, async};
  Part& a = parts_[0];
  for (int tau = 0; tau < q.horizon && begin_ < end; ++tau) {
    a.begin_layer(n_nodes);
    const bool split = q.threads > 1 && end - begin_ >= std::max<std::size_t>(q.parallel_min, 2);
    Part& b = parts_[1];
    if (split) {
      b.begin_layer(n_nodes);
      const std::size_t mid = begin_ + (end - begin_) / 2;
      double failed[2];
      worker().run([&](int k) {
        if (k == 0)
          expand(world, policy, h, to_goal, q, tau, begin_, mid, 0);
        else
          expand(world, policy, h, to_goal, q, tau, mid, end, 1);
      });
      worker().run([&](int k) { failed[k] = keep_passing_half(k, limit); });
      least_failed = std::min({least_failed, failed[0], failed[1]});
    } else {
      expand(world, policy, h, to_goal, q, tau, begin_, end, 0);
      least_failed = std::min(least_failed, keep_passing(limit));
    }
    const Touch& goal = a.touch[static_cast<std::size_t>(q.goal)];
    if (goal.stamp == a.current && goal.g <= limit && goal.g < best_cost) {
      best = goal.parent;  // previous layers never move
      best_cost = goal.g;
      limit = std::min(limit, best_cost);
    }
    if (split && q.beam > 0) {  // the beam selects over the whole layer
      a.next.insert(a.next.end(), b.next.begin(), b.next.end());
      b.next.clear();
    }
    if (q.beam > 0) keep_least_f(a.next, q.beam);
    begin_ = end;
    g_.clear();
    append_layer(a.next);
    if (split) append_layer(b.next);
    end = links_.size();
    if (q.max_states > 0 && end > q.max_states) {
      finish_beam(out, async, pending);
      out.states = end;
      out.capped = true;
      return out;
    }
    if (pending && end >= apply_at) {
      const std::size_t before = links_.size();
      expected = 2 * apply_beam(limit, out, async);
      pending = false;
      end = links_.size();
      dropped += before - end;
      width *= 2;
      next_tighten = end + 4 * expected;
    }
    if (!pending && width > 0 && q.beam == 0 && begin_ < end && end >= next_tighten && tau + 1 < q.horizon) {
      launch_beam(world, policy, h, to_goal, q, tau + 1, width, limit, async);
      pending = true;
      apply_at = end + expected;
    }
  }
  finish_beam(out, async, pending);  // the programme ended first: only the beam's states count
  out.states = links_.size() + dropped;
  if (!(best_cost < kInf)) {
    out.next_upper = least_failed;
    return out;
  }
  out.found = true;
  out.cost = best_cost;
  std::vector<int> reversed{q.goal};
  for (std::int32_t e = best; e >= 0; e = links_[static_cast<std::size_t>(e)].parent)
    reversed.push_back(links_[static_cast<std::size_t>(e)].node);
  out.nodes.assign(reversed.rbegin(), reversed.rend());
  return out;
}

}  // namespace stwo

#include "stwo/search/region_dp_beams.hpp"   // the beams' members (they use the class above)
#include "stwo/search/region_dp_layers.hpp"  // a layer's stamps and its g + h test
