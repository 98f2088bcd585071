// The region DP's beams (region_dp.hpp, "The beam" and "Lowering U on the
// way", where their argument is): the selection of a layer's states of least
// g + h, and the beams run from the exact layer in hand that lower U.
#pragma once

#include <algorithm>
#include <exception>
#include <memory>
#include <utility>
#include <vector>

#include "stwo/search/region_dp.hpp"

namespace stwo {

// Keeps the m states of least g + h (h of the layer just built), if more.
inline void RegionDp::keep_least_f(std::vector<Candidate>& states, std::size_t m) const {
  if (states.size() <= m) return;
  const Part& a = parts_[0];
  auto f_of = [&](const Candidate& x) { return x.g + a.touch[static_cast<std::size_t>(x.node)].h; };
  std::nth_element(states.begin(), states.begin() + static_cast<std::ptrdiff_t>(m), states.end(),
                   [&](const Candidate& x, const Candidate& y) { return f_of(x) < f_of(y); });
  states.resize(m);
}

// The current layer [begin_, links_.size()) keeps its states of g + h <= limit, in order.
inline void RegionDp::drop_above(double limit) {
  const Part& a = parts_[0];
  std::size_t kept = 0;
  for (std::size_t k = 0; begin_ + k < links_.size(); ++k) {
    const Link e = links_[begin_ + k];
    if (!(g_[k] + a.touch[static_cast<std::size_t>(e.node)].h <= limit)) continue;
    links_[begin_ + kept] = e;
    g_[kept++] = g_[k];
  }
  links_.shrink(begin_ + kept);
  g_.resize(kept);
}

// A beam of `width` from the layer in hand (time step `layer` of the run):
// its best states by g + h, with their g, under the limit in hand. With
// `async` it runs on the worker (calling h with part 1) while the caller's
// programme goes on; apply_beam() takes its result.
template <class Policy, class Bound>
void RegionDp::launch_beam(const World& world, const Policy& policy, const Bound& h, const StaticCostToGo& to_goal,
                           const RegionDpQuery& q, int layer, std::size_t width, double limit, bool async) {
  std::vector<Candidate> top;
  top.reserve(links_.size() - begin_);
  for (std::size_t e = begin_; e < links_.size(); ++e) top.push_back({g_[e - begin_], links_[e].node, -1});
  keep_least_f(top, width);
  if (!sub_) {
    sub_ = std::make_unique<RegionDp>();
    if (q.threads > 1) sub_->share_worker(&worker());
  }
  sub_->links_.clear();
  sub_->g_.clear();
  for (const Candidate& c : top) {
    sub_->links_.push_back({c.node, -1});
    sub_->g_.push_back(c.g);
  }
  RegionDpQuery b = q;
  b.start = -1;
  b.departure = q.departure + layer;
  b.horizon = q.horizon - layer;
  b.upper = limit;
  b.beam = width;
  b.tighten_width = 0;
  b.max_states = 0;
  if (!async) {
    beam_result_ = sub_->run_layers(world, policy, h, to_goal, b);
    return;
  }
  b.threads = 1;  // the beam keeps to the worker
  b.guide_part = 1;
  beam_error_ = nullptr;
  worker().start([this, &world, &policy, &h, &to_goal, b](int) {
    try {  // the worker must not throw: the caller rethrows it (take_beam)
      beam_result_ = sub_->run_layers(world, policy, h, to_goal, b);
    } catch (...) {
      beam_error_ = std::current_exception();
    }
  });
}

// Waits for a launched beam (if `pending`) whose result is no longer wanted, counting its states.
inline void RegionDp::finish_beam(RegionDpResult& out, bool async, bool& pending) {
  if (!pending) return;
  pending = false;
  take_beam(async);
  out.tighten_states += beam_result_.states;
}

// Waits for a beam on the worker, and rethrows what it threw.
inline void RegionDp::take_beam(bool async) {
  if (!async) return;
  worker().wait();
  if (beam_error_) std::rethrow_exception(std::exchange(beam_error_, nullptr));
}

// The launched beam's result: a path it found of cost c below the limit
// lowers the limit to c with the run's slack, and the current layer drops
// its states above it. Returns the beam's states.
inline std::size_t RegionDp::apply_beam(double& limit, RegionDpResult& out, bool async) {
  take_beam(async);
  const RegionDpResult& r = beam_result_;
  out.tighten_states += r.states;
  const double lowered = r.cost * (1.0 + 1e-9) + 1e-9;
  if (r.found && lowered < limit) {
    limit = lowered;
    ++out.tightenings;
    drop_above(limit);
  }
  return r.states;
}

}  // namespace stwo
