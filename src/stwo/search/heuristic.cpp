#include "stwo/search/heuristic.hpp"

#include <algorithm>

#include "stwo/model/optical.hpp"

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
    const std::uint8_t mask = world.move_mask(q);
    for (int m = 0; m < kMoveCount; ++m) {
      if (!(mask & (1u << m))) continue;
      const int p = world.move_target(q, m);
      // Summed as the search sums: (alpha*len + node cost) + cost to go.
      const double c = (alpha * world.move_length(m) + node_cost[q]) + h;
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

double CostToGoTable::bytes_for(const World& world, int layers) {
  return (static_cast<double>(world.width()) + 2) * (static_cast<double>(world.height()) + 2) *
         static_cast<double>(layers) * sizeof(double);
}

int CostToGoTable::layers_for(const LoadState& load) {
  return std::min(load.quiet_from(), load.time_steps() - 1);
}

CostToGoTable::CostToGoTable(const World& world, int goal, const std::vector<double>& terms,
                             double gamma, const LoadState& load, std::size_t max_layers_reserved)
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
  // Room for every layer the load can need (within the caller's budget), so
  // growing never copies.
  layers_.reserve(std::min<std::size_t>(load.time_steps(), max_layers_reserved) * cells_);
  w_.assign(3 * stride_, inf);
  a_.assign(3 * stride_, inf);
  d_.assign(3 * stride_, inf);

  // Flat part: the static cost to go under background load only.
  std::vector<double> w_background(n, inf);
  const std::vector<double>& bg = load.background_c_opt();
  for (int b = 0; b < bs_count_; ++b) {
    const double oc = gamma_ * bg[b];
    for (int p = 0; p < n; ++p)
      w_background[p] = std::min(w_background[p], terms[static_cast<std::size_t>(b) * n + p] + oc);
  }
  const std::vector<double> h = static_cost_to_go(world, goal, w_background, alpha).cost;
  flat_.assign(cells_, inf);
  for (int p = 0; p < n; ++p) flat_[padded(p)] = h[p];
  update(load, std::numeric_limits<int>::max());
}

// One backward layer: J(p, t) = min over moves of (alpha*len + w(q, t+1)) + J(q, t+1),
// w(q, t+1) = min_b (term(b, q) + gamma*C_opt(b, t+1)). Row by row, with the
// straight and diagonal candidates of three rows in a small rolling buffer
// that stays in L1, and branch-free loops that the compiler vectorises.
void CostToGoTable::layer(const LoadState& load, int t, const double* j_next, double* j_out) const {
  const std::size_t s = stride_;
  const std::size_t rows = cells_ / s;
  const double* copt = load.c_opt_row(t + 1);
  double oc[kMaxBsInline];
  std::vector<double> oc_heap;
  double* ocp = oc;
  if (bs_count_ > kMaxBsInline) {
    oc_heap.resize(bs_count_);
    ocp = oc_heap.data();
  }
  for (int b = 0; b < bs_count_; ++b) ocp[b] = gamma_ * copt[b];
  // Rows r-1, r, r+1 of a (straight) and d (diagonal) live in slots (r % 3).
  auto fill_row = [&](std::size_t r) {
    double* w = &w_[(r % 3) * s];
    double* a = &a_[(r % 3) * s];
    double* d = &d_[(r % 3) * s];
    const std::size_t base = r * s;
    const double* term0 = &terms_[base];
    for (std::size_t i = 0; i < s; ++i) w[i] = term0[i] + ocp[0];
    for (int b = 1; b < bs_count_; ++b) {
      const double* term = &terms_[static_cast<std::size_t>(b) * cells_ + base];
      const double o = ocp[b];
      for (std::size_t i = 0; i < s; ++i) {
        const double v = term[i] + o;
        w[i] = v < w[i] ? v : w[i];
      }
    }
    const double* jn = &j_next[base];
    for (std::size_t i = 0; i < s; ++i) {
      a[i] = (alen_straight_ + w[i]) + jn[i];
      d[i] = (alen_diagonal_ + w[i]) + jn[i];
    }
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::fill_n(j_out, s, inf);
  std::fill_n(j_out + (rows - 1) * s, s, inf);
  fill_row(0);
  fill_row(1);
  for (std::size_t r = 1; r + 1 < rows; ++r) {
    fill_row(r + 1);
    const double* a_dn = &a_[((r - 1) % 3) * s];
    const double* a_md = &a_[(r % 3) * s];
    const double* a_up = &a_[((r + 1) % 3) * s];
    const double* d_dn = &d_[((r - 1) % 3) * s];
    const double* d_up = &d_[((r + 1) % 3) * s];
    const std::size_t base = r * s;
    const double* pen0 = &diag_penalty_[base];               // (+1, +1)
    const double* pen1 = &diag_penalty_[cells_ + base];      // (+1, -1)
    const double* pen2 = &diag_penalty_[2 * cells_ + base];  // (-1, +1)
    const double* pen3 = &diag_penalty_[3 * cells_ + base];  // (-1, -1)
    double* out = &j_out[base];
    out[0] = inf;
    out[s - 1] = inf;
    for (std::size_t i = 1; i + 1 < s; ++i) {
      double best = a_md[i + 1];
      best = a_md[i - 1] < best ? a_md[i - 1] : best;
      best = a_up[i] < best ? a_up[i] : best;
      best = a_dn[i] < best ? a_dn[i] : best;
      const double d0 = d_up[i + 1] + pen0[i];
      const double d1 = d_dn[i + 1] + pen1[i];
      const double d2 = d_up[i - 1] + pen2[i];
      const double d3 = d_dn[i - 1] + pen3[i];
      best = d0 < best ? d0 : best;
      best = d1 < best ? d1 : best;
      best = d2 < best ? d2 : best;
      best = d3 < best ? d3 : best;
      out[i] = best;
    }
    if (allow_wait_) {
      const double* w_md = &w_[(r % 3) * s];
      const double* jn = &j_next[base];
      for (std::size_t i = 1; i + 1 < s; ++i) {
        const double stay = (0.0 + w_md[i]) + jn[i];
        out[i] = stay < out[i] ? stay : out[i];
      }
    }
  }
  j_out[padded(goal_)] = 0.0;
}

void CostToGoTable::update(const LoadState& load, int changed_until) {
  const int new_flat = layers_for(load);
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
