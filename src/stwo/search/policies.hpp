// The paper's methods as cost policies (the contract is cost_policy.hpp):
// docs/MODEL.md's table of serving-BS rules and node costs, and with_policy(),
// the one place that maps a Method to its policy.
#pragma once

#include <cassert>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "stwo/model/optical.hpp"
#include "stwo/model/world.hpp"
#include "stwo/search/cost_policy.hpp"
#include "stwo/search/heuristic.hpp"
#include "stwo/search/method_registry.hpp"

namespace stwo {

// Serving-BS rules and node costs of docs/MODEL.md's table. All scan the eligible BSs
// in RSRP order with a strict "<", which applies the tie rule (higher RSRP,
// then lower index).
class VanillaPolicy {
 public:
  explicit VanillaPolicy(const World& w) : world_(w) {}
  Serving serve(int node, int /*t*/) const { return {world_.best_rsrp_bs(node), 0.0}; }
  // The serving BSs a handover-aware search may pick (search.hpp): the rule's only.
  template <class F>
  void for_each_choice(int node, int t, F&& f) const {
    f(0, serve(node, t).bs, 0.0);
  }
  // The choices' node costs split into static_b(p) + time_b(t) (stay_bound.hpp).
  template <class F>
  void for_each_static_choice(int node, F&& f) const {
    f(world_.best_rsrp_bs(node), 0.0);
  }
  double choice_time(int /*bs*/, int /*t*/) const { return 0.0; }
  double static_lower_bound(int) const { return 0.0; }
  double time_lower_bound(int) const { return 0.0; }

 private:
  const World& world_;
};

class SignalPolicy {
 public:
  explicit SignalPolicy(const World& w) : world_(w), beta_(w.scenario().cost.beta) {}
  Serving serve(int node, int /*t*/) const {
    const int b = world_.best_rsrp_bs(node);
    return {b, beta_ * world_.csig(node, b)};
  }
  template <class F>
  void for_each_choice(int node, int t, F&& f) const {
    const Serving s = serve(node, t);
    f(0, s.bs, s.cost);  // slot 0: the strongest BS
  }
  template <class F>
  void for_each_static_choice(int node, F&& f) const {
    const Serving s = serve(node, 0);
    f(s.bs, s.cost);
  }
  double choice_time(int /*bs*/, int /*t*/) const { return 0.0; }
  double static_lower_bound(int node) const { return beta_ * world_.min_csig(node); }
  double time_lower_bound(int) const { return 0.0; }

 private:
  const World& world_;
  double beta_;
};

// Load-aware policies also describe their node cost as
//   w(p, t) = min over eligible b of (bs_term(p, b) + gamma * C_opt(b, t)),
// so that whole time layers of w can be filled in one vectorisable pass for
// the exact cost-to-go tables (heuristic.hpp). The values are bit-identical to serve().
class OpticalPolicy {
 public:
  OpticalPolicy(const World& w, const LoadState& load) : world_(w), load_(load), gamma_(w.scenario().cost.gamma) {}
  Serving serve(int node, int t) const {
    const double* copt = load_.c_opt_row(t);
    const double least = load_.min_c_opt(t);
    int best = -1;
    double best_c = 0.0;
    for (int b : world_.eligible(node)) {
      if (best >= 0 && best_c <= least) break;  // nothing can be strictly lower: exact
      if (best < 0 || copt[b] < best_c) best = b, best_c = copt[b];
    }
    return {best, gamma_ * best_c};
  }
  // Every eligible BS, with the node cost serve() gives it.
  template <class F>
  void for_each_choice(int node, int t, F&& f) const {
    const double* copt = load_.c_opt_row(t);
    const auto list = world_.eligible(node);
    for (std::size_t k = 0; k < list.size(); ++k)
      f(static_cast<int>(k), static_cast<int>(list[k]), gamma_ * copt[list[k]]);
  }
  template <class F>
  void for_each_static_choice(int node, F&& f) const {
    for (int b : world_.eligible(node)) f(b, 0.0);
  }
  double choice_time(int bs, int t) const { return gamma_ * load_.c_opt(bs, t); }
  double static_lower_bound(int) const { return 0.0; }
  double time_lower_bound(int t) const { return gamma_ * load_.min_c_opt(t); }
  double bs_term(int /*node*/, int /*bs*/) const { return 0.0; }
  // bs_term(p, b) = term_scale() * C_sig(p, b) (0 * C_sig = 0: C_sig is finite).
  double term_scale() const { return 0.0; }
  const LoadState& load() const { return load_; }
  double gamma() const { return gamma_; }

 private:
  const World& world_;
  const LoadState& load_;
  double gamma_;
};

class StwoPolicy {
 public:
  StwoPolicy(const World& w, const LoadState& load)
      : world_(w), load_(load), beta_(w.scenario().cost.beta), gamma_(w.scenario().cost.gamma) {}
  // Eq. (8): b* = argmin_b beta*C_sig(p, b) + gamma*C_opt(b, t); its value is
  // the node part of Eq. (7).
  //
  // Exact early exit: along eligible(node) C_sig is non-decreasing (RSRP
  // descending, and x -> max(0, target - x) is monotone in floating point too),
  // and gamma*C_opt(b, t) >= gamma*min_b' C_opt(b', t) = floor. Rounded
  // products and sums are monotone, so once beta*C_sig(b) + floor >= best, every
  // later BS's cost is >= best and none is strictly lower: the strict "<" scan
  // would never have changed best. The result (BS and value) is the full scan's.
  Serving serve(int node, int t) const {
    const double* copt = load_.c_opt_row(t);
    const double floor = gamma_ * load_.min_c_opt(t);
    const auto list = world_.eligible(node);
    int best = -1;
    double best_c = 0.0;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const double sig = beta_ * world_.eligible_csig(node, k);
      // The early exit's premise: C_sig never falls along the list.
      assert(k == 0 || world_.eligible_csig(node, k) >= world_.eligible_csig(node, k - 1));
      if (best >= 0 && sig + floor >= best_c) break;
      const double c = sig + gamma_ * copt[list[k]];
      if (best < 0 || c < best_c) best = list[k], best_c = c;
    }
    return {best, best_c};
  }
  // Every eligible BS, with the node cost serve() gives it (the same expression).
  template <class F>
  void for_each_choice(int node, int t, F&& f) const {
    const double* copt = load_.c_opt_row(t);
    const auto list = world_.eligible(node);
    for (std::size_t k = 0; k < list.size(); ++k)
      f(static_cast<int>(k), static_cast<int>(list[k]), beta_ * world_.eligible_csig(node, k) + gamma_ * copt[list[k]]);
  }
  template <class F>
  void for_each_static_choice(int node, F&& f) const {
    const auto list = world_.eligible(node);
    for (std::size_t k = 0; k < list.size(); ++k) f(static_cast<int>(list[k]), beta_ * world_.eligible_csig(node, k));
  }
  double choice_time(int bs, int t) const { return gamma_ * load_.c_opt(bs, t); }
  double static_lower_bound(int node) const { return beta_ * world_.min_csig(node); }
  double time_lower_bound(int t) const { return gamma_ * load_.min_c_opt(t); }
  double bs_term(int node, int bs) const { return beta_ * world_.csig(node, bs); }
  double term_scale() const { return beta_; }
  const LoadState& load() const { return load_; }
  double gamma() const { return gamma_; }

 private:
  const World& world_;
  const LoadState& load_;
  double beta_, gamma_;
};

static_assert(BoundedPolicy<VanillaPolicy>);
static_assert(BoundedPolicy<SignalPolicy>);
static_assert(LoadAwarePolicy<OpticalPolicy>);
static_assert(LoadAwarePolicy<StwoPolicy>);
static_assert(!LoadAwarePolicy<VanillaPolicy> && !LoadAwarePolicy<SignalPolicy>);

// The bounds plan() derives from a policy (cost_policy.hpp): per node the
// static part's lower bound, and M(t), the prefix sums of the time part's.
template <BoundedPolicy Policy>
std::vector<double> static_lower_bounds(const World& world, const Policy& policy) {
  std::vector<double> s(static_cast<std::size_t>(world.node_count()));
  for (int n = 0; n < world.node_count(); ++n) s[static_cast<std::size_t>(n)] = policy.static_lower_bound(n);
  return s;
}

template <BoundedPolicy Policy>
std::vector<double> time_prefix(const Policy& policy, int steps) {
  std::vector<double> per_step(static_cast<std::size_t>(steps));
  for (int t = 0; t < steps; ++t) per_step[static_cast<std::size_t>(t)] = policy.time_lower_bound(t);
  return prefix_sums(per_step);
}

// f(policy), where the registry's reads_load for M must say whether the policy is load-aware.
template <Method M, class Policy, class F>
decltype(auto) call_with(Policy&& policy, F&& f) {
  static_assert(method_info(M).reads_load == LoadAwarePolicy<std::remove_cvref_t<Policy>>,
                "kMethods: reads_load must be true exactly for the methods whose policy is a LoadAwarePolicy");
  return f(policy);
}

// Calls f with the cost policy of `method`.
template <class F>
decltype(auto) with_policy(Method method, const World& world, const LoadState& load, F&& f) {
  switch (method) {
    case Method::Vanilla:
      return call_with<Method::Vanilla>(VanillaPolicy(world), f);
    case Method::Signal:
      return call_with<Method::Signal>(SignalPolicy(world), f);
    case Method::Optical:
      return call_with<Method::Optical>(OpticalPolicy(world, load), f);
    case Method::Stwo:
      return call_with<Method::Stwo>(StwoPolicy(world, load), f);
    // NC's searches run in negotiated.cpp; elsewhere (tools, tests) its base cost is STWO's.
    case Method::Nc:
      return call_with<Method::Nc>(StwoPolicy(world, load), f);
    // STWO's policy; without load feedback the load it reads stays the background.
    case Method::StwoStatic:
      return call_with<Method::StwoStatic>(StwoPolicy(world, load), f);
  }
  throw std::logic_error("unknown method");
}

}  // namespace stwo
