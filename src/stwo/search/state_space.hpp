// The state spaces space_time_astar (search.hpp) runs over: what a state is
// besides (node, tau), what a step costs beyond the policy's node cost, and
// which states a step reaches. The search core reads no scenario field; the
// space carries the weights it needs (plan_search builds it from the scenario).
//
// The contract (the StateSpace concept below checks the non-template members;
// start_slot, state_h and expand are checked where the search instantiates them):
//   slots()                     states per (node, tau): 1, or the widest eligible list
//   start_slot(policy, node, t) the start state's slot
//   bs_of(node, slot)           the serving BS a state names (-1: not part of the state)
//   state_h(h, h0, node, t, slot)  the state's bound from h0 = h(node, t)
//   dominated(table, stamp, node, tau, slot, g)  a popped state that is never needed
//   expand(policy, table, stamp, node, slot, g, move_length, next, tau_next, t_next, h, h_next, relax)
//                               calls relax(next_slot, g_next, h_state) for each state the step
//                               from (node, slot) with g into `next` reaches
//
// NodeTimeSpace is Eq. (1)'s graph: states (node, tau), the serving BS the
// policy's rule, step cost alpha * length + node cost.
//
// HandoverSpace (docs/BEYOND.md, cost.handover_cost = H > 0): the state is
// (node, tau, serving BS) and the policy's for_each_choice lists the BSs the
// method may serve from at (p, t) with their node costs (every eligible BS for
// the load-aware methods, the strongest for the others); a step whose BS
// differs from the state's pays H more. The start state's BS is the method's
// rule (serve()). h stays consistent: it is a lower bound of the cost without
// H under the cheapest choice at every step, and H >= 0 only adds.
// Dominance, exact: a state (p, t, b) with g_b >= g_c + H for another slot c at
// (p, t) is never needed. Any continuation from it pays at most H less on its
// first step than the same continuation from c (e(c, b'') <= e(b, b'') + H, the
// steps after are the same), so c's best completion costs no more than b's.
#pragma once

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <limits>
#include <vector>

#include "stwo/model/world.hpp"
#include "stwo/search/cost_policy.hpp"
#include "stwo/search/state_table.hpp"

namespace stwo {

template <class S>
concept StateSpace = requires(const S& s, StateTable& table, std::uint32_t stamp, int i, double g) {
  { S::kServingInState } -> std::convertible_to<bool>;
  { s.slots() } -> std::convertible_to<int>;
  { s.bs_of(i, i) } -> std::convertible_to<int>;
  { s.dominated(table, stamp, i, i, i, g) } -> std::convertible_to<bool>;
};

class NodeTimeSpace {
 public:
  explicit NodeTimeSpace(double alpha) : alpha_(alpha) {}
  static constexpr bool kServingInState = false;
  int slots() const { return 1; }
  template <class Policy>
  int start_slot(const Policy&, int, int) const {
    return 0;
  }
  int bs_of(int, int) const { return -1; }
  template <class H>
  double state_h(const H&, double h0, int, int, int) const {
    return h0;
  }
  bool dominated(StateTable&, std::uint32_t, int, int, int, double) const { return false; }
  template <class Policy, class H, class Relax>
  void expand(const Policy& policy, StateTable&, std::uint32_t, int, int, double g, double move_length, int next, int,
              int t_next, const H&, double h_next, Relax&& relax) const {
    const Serving s = policy.serve(next, t_next);
    relax(0, g + (alpha_ * move_length + s.cost), h_next);
  }

 private:
  double alpha_;
};

class HandoverSpace {
 public:
  HandoverSpace(const World& world, double alpha, double handover)
      : world_(&world),
        alpha_(alpha),
        handover_(handover),
        slots_(std::max(1, world.max_eligible())),
        choices_(static_cast<std::size_t>(slots_)) {}
  static constexpr bool kServingInState = true;
  int slots() const { return slots_; }
  template <class Policy>
  int start_slot(const Policy& policy, int node, int t) const {
    const auto list = world_->eligible(node);
    const int bs = policy.serve(node, t).bs;
    return static_cast<int>(std::find(list.begin(), list.end(), bs) - list.begin());
  }
  int bs_of(int node, int slot) const { return world_->eligible(node)[static_cast<std::size_t>(slot)]; }
  template <class H>
  double state_h(const H& h, double h0, int node, int t, int slot) const {
    return h.serving(h0, node, t, bs_of(node, slot));
  }
  // Dominated since it was pushed (see expand): not expanded.
  bool dominated(StateTable& table, std::uint32_t stamp, int node, int tau, int slot, double g) const {
    for (int c = 0; c < slots_; ++c) {
      const auto& e = table.at(node, tau, c);
      // Differences, not sums: an H below an ulp of g must not vanish in g + H.
      if (c != slot && e.stamp == stamp && g - e.g >= handover_) return true;
    }
    return false;
  }
  template <class Policy, class H, class Relax>
  void expand(const Policy& policy, StateTable& table, std::uint32_t stamp, int node, int slot, double g,
              double move_length, int next, int tau_next, int t_next, const H& h, double h_next, Relax&& relax) const {
    const int serving_bs = bs_of(node, slot);
    int count = 0;
    double least = std::numeric_limits<double>::infinity();
    for (int c = 0; c < slots_; ++c) {
      const auto& e = table.at(next, tau_next, c);
      if (e.stamp == stamp) least = std::min(least, e.g);
    }
    policy.for_each_choice(next, t_next, [&](int next_slot, int bs, double node_cost) {
      const double extra = bs == serving_bs ? 0.0 : handover_;
      const double g_next = g + (alpha_ * move_length + (node_cost + extra));
      choices_[static_cast<std::size_t>(count++)] = {next_slot, bs, g_next};
      least = std::min(least, g_next);
    });
    for (int c = 0; c < count; ++c) {
      const Choice& choice = choices_[static_cast<std::size_t>(c)];
      if (choice.g - least < handover_) relax(choice.slot, choice.g, h.serving(h_next, next, t_next, choice.bs));
    }
  }

 private:
  struct Choice {
    int slot, bs;
    double g;
  };
  const World* world_;
  double alpha_, handover_;
  int slots_;
  mutable std::vector<Choice> choices_;  // scratch of expand
};

static_assert(StateSpace<NodeTimeSpace> && StateSpace<HandoverSpace>);

}  // namespace stwo
