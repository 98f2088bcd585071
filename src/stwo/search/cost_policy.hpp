// The contract between the space-time search and the methods: a cost policy
// says, for a state (node p, step t), who serves it and what the node part of
// its step cost is (Eq. 7 without alpha * C_dist). The search (search.hpp)
// needs a SearchPolicy; plan()'s bounds (heuristic.hpp, stay_bound.hpp) need a
// BoundedPolicy; the exact cost-to-go tables and the coarse option need a
// LoadAwarePolicy. Each policy states which it models with a static_assert
// beside its definition (policies.hpp, negotiated.cpp).
#pragma once

#include <concepts>

#include "stwo/model/optical.hpp"

namespace stwo {

// The node part of a step cost (everything but alpha*C_dist) and who serves.
struct Serving {
  int bs = -1;
  double cost = 0.0;
};

namespace policy_detail {
// Stand-ins for the callbacks the search passes.
struct ChoiceSink {
  void operator()(int /*slot*/, int /*bs*/, double /*cost*/) const {}
};
struct StaticSink {
  void operator()(int /*bs*/, double /*static cost*/) const {}
};
}  // namespace policy_detail

// serve(p, t): the method's serving BS and node cost, the tie rule applied.
// for_each_choice(p, t, f): with a handover cost the serving BS becomes part of
// the state; f(slot, bs, cost) for every BS the method may serve (p, t) from,
// the slot being the BS's index in the node's eligible list. serve()'s choice
// must be among them with the same cost, bit for bit.
template <class P>
concept SearchPolicy = requires(const P& p, int node, int t, policy_detail::ChoiceSink f) {
  { p.serve(node, t) } -> std::same_as<Serving>;
  p.for_each_choice(node, t, f);
};

// The node cost split as cost(p, b, t) >= static(p, b) + time(b, t), with
//   static_lower_bound(p) <= min_b static(p, b)   (for_each_static_choice lists them)
//   time_lower_bound(t)   <= min_b time(b, t)     (choice_time(b, t) gives each)
// so that sums of the two bounds along any path are admissible (heuristic.hpp).
template <class P>
concept BoundedPolicy = SearchPolicy<P> && requires(const P& p, int node, int t, int bs, policy_detail::StaticSink g) {
  p.for_each_static_choice(node, g);
  { p.choice_time(bs, t) } -> std::convertible_to<double>;
  { p.static_lower_bound(node) } -> std::convertible_to<double>;
  { p.time_lower_bound(t) } -> std::convertible_to<double>;
};

// Node costs of the form w(p, t) = min over eligible b of
//   bs_term(p, b) + gamma() * C_opt(b, t),  bs_term(p, b) = term_scale() * C_sig(p, b),
// under load(): whole time layers then fill in one vectorisable pass, with
// values bit-identical to serve() (heuristic.hpp, coarse_bound.hpp).
template <class P>
concept LoadAwarePolicy = BoundedPolicy<P> && requires(const P& p, int node, int bs) {
  { p.bs_term(node, bs) } -> std::convertible_to<double>;
  { p.term_scale() } -> std::convertible_to<double>;
  { p.gamma() } -> std::convertible_to<double>;
  { p.load() } -> std::same_as<const LoadState&>;
};

}  // namespace stwo
