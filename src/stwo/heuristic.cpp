#include "stwo/heuristic.hpp"

#include <algorithm>

#include "stwo/optical.hpp"

#include <deque>
#include <functional>
#include <queue>

namespace stwo {

StaticCostToGo static_cost_to_go(const World& world, int goal, const std::vector<double>& node_cost,
                                 double alpha) {
  const int n_nodes = world.node_count();
  StaticCostToGo out;
  out.goal = goal;
  out.cost.assign(n_nodes, std::numeric_limits<double>::infinity());
  out.steps.assign(n_nodes, kUnreachable);

  // Moves are symmetric (passability and the corner rule do not depend on the
  // direction), so the predecessors of q are the targets of q's own moves.
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  out.cost[goal] = 0.0;
  open.push({0.0, goal});
  while (!open.empty()) {
    auto [h, q] = open.top();
    open.pop();
    if (h > out.cost[q]) continue;
    const double enter_q = node_cost[q] + h;
    const std::uint8_t mask = world.move_mask(q);
    for (int m = 0; m < kMoveCount; ++m) {
      if (!(mask & (1u << m))) continue;
      const int p = world.move_target(q, m);
      const double c = alpha * world.move_length(m) + enter_q;
      if (c < out.cost[p]) {
        out.cost[p] = c;
        open.push({c, p});
      }
    }
  }

  std::deque<int> frontier{goal};
  out.steps[goal] = 0;
  while (!frontier.empty()) {
    const int q = frontier.front();
    frontier.pop_front();
    const std::uint8_t mask = world.move_mask(q);
    for (int m = 0; m < kMoveCount; ++m) {
      if (!(mask & (1u << m))) continue;
      const int p = world.move_target(q, m);
      if (out.steps[p] == kUnreachable) {
        out.steps[p] = out.steps[q] + 1;
        frontier.push_back(p);
      }
    }
  }
  return out;
}

std::vector<double> prefix_sums(const std::vector<double>& per_step) {
  std::vector<double> prefix(per_step.size(), 0.0);
  for (std::size_t t = 1; t < per_step.size(); ++t) prefix[t] = prefix[t - 1] + per_step[t];
  return prefix;
}

}  // namespace stwo

namespace stwo {

CostToGoTable::CostToGoTable(const World& world, int goal, const std::vector<double>& terms,
                             double gamma, const LoadState& load)
    : goal_(goal),
      width_(world.width()),
      height_(world.height()),
      stride_(static_cast<std::size_t>(world.width()) + 2),
      cells_((static_cast<std::size_t>(world.width()) + 2) * (static_cast<std::size_t>(world.height()) + 2)),
      bs_count_(world.bs_count()),
      gamma_(gamma),
      allow_wait_(world.scenario().motion.allow_wait) {
  const double inf = std::numeric_limits<double>::infinity();
  const double alpha = world.scenario().cost.alpha;
  alen_straight_ = alpha * world.move_length(0);
  alen_diagonal_ = alpha * world.move_length(4);
  const int n = world.node_count();
  terms_.assign(static_cast<std::size_t>(bs_count_) * cells_, inf);
  for (int b = 0; b < bs_count_; ++b)
    for (int p = 0; p < n; ++p)
      terms_[static_cast<std::size_t>(b) * cells_ + padded(p)] = terms[static_cast<std::size_t>(b) * n + p];
  diag_penalty_.assign(4 * cells_, inf);
  for (int p = 0; p < n; ++p)
    for (int m = 4; m < kMoveCount; ++m)
      if (world.move_mask(p) & (1u << m)) diag_penalty_[(m - 4) * cells_ + padded(p)] = 0.0;
  cell_of_.resize(n);
  for (int p = 0; p < n; ++p) cell_of_[p] = static_cast<std::uint32_t>(padded(p));
  // Room for every layer the load can ever need, so growing never copies.
  layers_.reserve(static_cast<std::size_t>(load.time_steps()) * cells_);
  w_.assign(cells_, inf);
  a_.assign(cells_, inf);
  d_.assign(cells_, inf);

  // Flat part: static Dijkstra under background load only.
  std::vector<double> w(cells_, inf);
  {
    const std::vector<double>& bg = load.background_c_opt();
    for (int b = 0; b < bs_count_; ++b) {
      const double oc = gamma_ * bg[b];
      const double* term = &terms_[static_cast<std::size_t>(b) * cells_];
      for (std::size_t c = 0; c < cells_; ++c) w[c] = std::min(w[c], term[c] + oc);
    }
  }
  std::vector<double> h(n, inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  h[goal] = 0.0;
  open.push({0.0, goal});
  while (!open.empty()) {
    auto [hq, q] = open.top();
    open.pop();
    if (hq > h[q]) continue;
    const std::uint8_t mask = world.move_mask(q);
    for (int m = 0; m < kMoveCount; ++m) {
      if (!(mask & (1u << m))) continue;
      const int p = world.move_target(q, m);
      const double c = (alpha * world.move_length(m) + w[padded(q)]) + hq;
      if (c < h[p]) {
        h[p] = c;
        open.push({c, p});
      }
    }
  }
  flat_.assign(cells_, inf);
  for (int p = 0; p < n; ++p) flat_[padded(p)] = h[p];
  update(load, std::numeric_limits<int>::max());
}

// One backward layer: J(p, t) = min over moves of (alpha*len + w(q, t+1)) + J(q, t+1),
// w(q, t+1) = min_b (term(b, q) + gamma*C_opt(b, t+1)), in branch-free passes
// over the padded grid that the compiler vectorises.
void CostToGoTable::layer(const LoadState& load, int t, const double* j_next, double* j_out) const {
  const std::size_t s = stride_;
  double* w = w_.data();
  double* a = a_.data();
  double* d = d_.data();
  const double* copt = load.c_opt_row(t + 1);
  for (int b = 0; b < bs_count_; ++b) {
    const double oc = gamma_ * copt[b];
    const double* term = &terms_[static_cast<std::size_t>(b) * cells_];
    if (b == 0) {
      for (std::size_t c = 0; c < cells_; ++c) w[c] = term[c] + oc;
    } else {
      for (std::size_t c = 0; c < cells_; ++c) {
        const double v = term[c] + oc;
        w[c] = v < w[c] ? v : w[c];
      }
    }
  }
  for (std::size_t c = 0; c < cells_; ++c) {
    a[c] = (alen_straight_ + w[c]) + j_next[c];
    d[c] = (alen_diagonal_ + w[c]) + j_next[c];
  }
  const double* pen0 = &diag_penalty_[0];           // (+1, +1)
  const double* pen1 = &diag_penalty_[cells_];      // (+1, -1)
  const double* pen2 = &diag_penalty_[2 * cells_];  // (-1, +1)
  const double* pen3 = &diag_penalty_[3 * cells_];  // (-1, -1)
  const std::size_t lo = s + 1, hi = cells_ - s - 1;
  for (std::size_t c = lo; c < hi; ++c) {
    double best = a[c + 1];
    best = a[c - 1] < best ? a[c - 1] : best;
    best = a[c + s] < best ? a[c + s] : best;
    best = a[c - s] < best ? a[c - s] : best;
    const double d0 = d[c + s + 1] + pen0[c];
    const double d1 = d[c - s + 1] + pen1[c];
    const double d2 = d[c + s - 1] + pen2[c];
    const double d3 = d[c - s - 1] + pen3[c];
    best = d0 < best ? d0 : best;
    best = d1 < best ? d1 : best;
    best = d2 < best ? d2 : best;
    best = d3 < best ? d3 : best;
    j_out[c] = best;
  }
  if (allow_wait_)
    for (std::size_t c = lo; c < hi; ++c) {
      const double stay = (0.0 + w[c]) + j_next[c];
      j_out[c] = stay < j_out[c] ? stay : j_out[c];
    }
  j_out[padded(goal_)] = 0.0;
}

void CostToGoTable::update(const LoadState& load, int changed_until) {
  const int new_flat = std::min(load.quiet_from(), load.time_steps() - 1);
  if (new_flat > t_flat_)
    layers_.resize(static_cast<std::size_t>(new_flat) * cells_, std::numeric_limits<double>::infinity());
  t_flat_ = std::max(t_flat_, new_flat);
  const int top = std::min(changed_until, t_flat_);
  for (int t = top - 1; t >= 0; --t) {
    const double* j_next = t + 1 >= t_flat_ ? flat_.data() : &layers_[static_cast<std::size_t>(t + 1) * cells_];
    layer(load, t, j_next, &layers_[static_cast<std::size_t>(t) * cells_]);
  }
}

}  // namespace stwo
