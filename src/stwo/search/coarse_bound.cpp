// Coupled coarse bounds (coarse_bound.hpp: definitions and the admissibility proof).
#include "stwo/search/coarse_bound.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

namespace stwo {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kInfF = std::numeric_limits<float>::infinity();
}  // namespace

CoarseCharges::CoarseCharges(const World& world, int block, double term_scale, double gamma, const LoadState& load,
                             PairWorker* worker)
    : k_(block), gamma_(gamma) {
  if (k_ < 1) throw std::invalid_argument("coarse block size must be >= 1");
  bx_ = (world.width() + k_ - 1) / k_;
  by_ = (world.height() + k_ - 1) / k_;
  steps_ = load.time_steps() + k_;  // J^ reads up to K steps past the last one (background there)
  per_move_ = world.scenario().motion.allow_wait ? 0.0 : world.scenario().cost.alpha * world.move_length(0);
  block_of_.resize(static_cast<std::size_t>(world.node_count()));
  for (int n = 0; n < world.node_count(); ++n)
    block_of_[static_cast<std::size_t>(n)] = (world.node_j(n) / k_) * bx_ + world.node_i(n) / k_;

  // sigma over each block's own passable nodes, then over N(B).
  const int n_bs = world.bs_count();
  const std::size_t n_blocks = static_cast<std::size_t>(block_count());
  std::vector<double> own(n_blocks * static_cast<std::size_t>(n_bs), kInf);
  for (int n = 0; n < world.node_count(); ++n) {
    if (!world.passable(n)) continue;
    double* row = &own[static_cast<std::size_t>(block_of(n)) * static_cast<std::size_t>(n_bs)];
    const auto list = world.eligible(n);
    for (std::size_t k = 0; k < list.size(); ++k)
      row[list[k]] = std::min(row[list[k]], term_scale * world.eligible_csig(n, k));
  }
  start_.assign(n_blocks + 1, 0);
  std::vector<double> around(static_cast<std::size_t>(n_bs));
  std::vector<int> order(static_cast<std::size_t>(n_bs));
  for (int bj = 0; bj < by_; ++bj)
    for (int bi = 0; bi < bx_; ++bi) {
      std::fill(around.begin(), around.end(), kInf);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int i = bi + di, j = bj + dj;
          if (i < 0 || j < 0 || i >= bx_ || j >= by_) continue;
          const double* row = &own[static_cast<std::size_t>(j * bx_ + i) * static_cast<std::size_t>(n_bs)];
          for (int b = 0; b < n_bs; ++b)
            around[static_cast<std::size_t>(b)] = std::min(around[static_cast<std::size_t>(b)], row[b]);
        }
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
        return around[static_cast<std::size_t>(x)] < around[static_cast<std::size_t>(y)];
      });
      for (int b : order) {
        if (around[static_cast<std::size_t>(b)] == kInf) break;
        sigma_.push_back(around[static_cast<std::size_t>(b)]);
        bs_.push_back(static_cast<std::uint16_t>(b));
      }
      start_[static_cast<std::size_t>(bj * bx_ + bi) + 1] = static_cast<std::uint32_t>(sigma_.size());
    }
  bs_count_ = n_bs;
  charge_.assign(n_blocks * static_cast<std::size_t>(steps_), kInfF);
  attained_.assign(charge_.size(), kNoBs);
  seen_.assign(static_cast<std::size_t>(steps_) * static_cast<std::size_t>(n_bs),
               std::numeric_limits<double>::quiet_NaN());
  for (auto& c : changed_) c.assign(static_cast<std::size_t>(n_bs), 0);
  update(load, 0, steps_, worker);
}

// Step t's charges from the C_opt row `copt` (least: its minimum). Only the
// blocks whose charge may have moved are recomputed: where no BS's C_opt
// fell, a block whose attaining BS kept its C_opt keeps its charge (every
// other term of its minimum only rose).
void CoarseCharges::refresh_step(int t, const double* copt, double least, std::vector<char>& changed) {
  const std::size_t n_bs = static_cast<std::size_t>(bs_count_);
  double* seen = &seen_[static_cast<std::size_t>(t) * n_bs];
  bool any = false, all = false;
  for (std::size_t b = 0; b < n_bs; ++b) {
    changed[b] = !(copt[b] == seen[b]);
    any = any || changed[b];
    all = all || !(copt[b] >= seen[b]);  // fell, or never computed (NaN)
  }
  if (!any) return;
  // Exact early exit, as StwoPolicy::serve: sigma ascends, and every
  // charge is >= sigma + gamma * min_b C_opt(b, t).
  const double floor = gamma_ * least;
  const std::size_t blocks = static_cast<std::size_t>(block_count());
  float* row = &charge_[static_cast<std::size_t>(t) * blocks];
  std::uint16_t* attained = &attained_[static_cast<std::size_t>(t) * blocks];
  for (std::size_t b = 0; b < blocks; ++b) {
    if (!all && (attained[b] == kNoBs || !changed[attained[b]])) continue;
    double best = kInf;
    std::uint16_t by = kNoBs;
    for (std::uint32_t k = start_[b]; k < start_[b + 1]; ++k) {
      if (sigma_[k] + floor >= best) break;
      const double c = sigma_[k] + gamma_ * copt[bs_[k]];
      if (c < best) best = c, by = bs_[k];
    }
    row[b] = round_down_to_float(best);
    attained[b] = by;
  }
  std::copy(copt, copt + n_bs, seen);
}

void CoarseCharges::update(const LoadState& load, int t0, int t1, PairWorker* worker) {
  t0 = std::max(t0, 0);
  t1 = std::min(t1, steps_);
  if (t0 >= t1) return;
  const std::vector<double>& background = load.background_c_opt();
  double background_floor = kInf;
  for (double c : background) background_floor = std::min(background_floor, c);
  // From quiet_from on every step sees the background: one value per block.
  const int quiet = std::clamp(load.quiet_from(), t0, t1);
  // Each step writes only its own rows: two halves of the steps on two threads.
  auto steps = [&](int from, int to, int part) {
    for (int t = from; t < to; ++t) refresh_step(t, load.c_opt_row(t), load.min_c_opt(t), changed_[part]);
  };
  const int mid = t0 + (quiet - t0) / 2;
  if (worker != nullptr && quiet - t0 >= kParallelSteps)
    worker->run([&](int part) { part == 0 ? steps(t0, mid, 0) : steps(mid, quiet, 1); });
  else
    steps(t0, quiet, 0);
  if (quiet < t1) {
    refresh_step(quiet, background.data(), background_floor, changed_[0]);
    const std::size_t blocks = static_cast<std::size_t>(block_count()), n_bs = static_cast<std::size_t>(bs_count_);
    const std::size_t q = static_cast<std::size_t>(quiet);
    for (std::size_t t = q + 1; t < static_cast<std::size_t>(t1); ++t) {
      std::copy_n(&charge_[q * blocks], blocks, &charge_[t * blocks]);
      std::copy_n(&attained_[q * blocks], blocks, &attained_[t * blocks]);
      std::copy_n(&seen_[q * n_bs], n_bs, &seen_[t * n_bs]);
    }
  }
}

double CoarseCharges::bytes() const {
  return static_cast<double>(charge_.size()) * (sizeof(float) + sizeof(std::uint16_t)) +
         static_cast<double>(seen_.size()) * sizeof(double) + static_cast<double>(sigma_.size()) * 10.0 +
         static_cast<double>(block_of_.size()) * sizeof(int);
}

CoarseCostToGo::CoarseCostToGo(const World& world, int goal, const CoarseCharges& charges,
                               const StaticCostToGo& background_to_go, const LoadState& load, PairWorker* worker,
                               int split_min)
    : world_(world),
      charges_(charges),
      goal_(goal),
      goal_i_(world.node_i(goal)),
      goal_j_(world.node_j(goal)),
      k_(charges.block()),
      blocks_(charges.block_count()),
      h_bg_(background_to_go) {
  if (h_bg_.goal != goal) throw std::invalid_argument("CoarseCostToGo: H_bg of another goal");
  // Layer A-1 stands at or past the last step of the load: background there.
  layers_ = (load.time_steps() + k_ - 1) / k_ + 1;
  base_.assign(static_cast<std::size_t>(blocks_), kInfF);
  for (int n = 0; n < world.node_count(); ++n) {
    float& b = base_[static_cast<std::size_t>(charges.block_of(n))];
    b = std::min(b, round_down_to_float(h_bg_.cost[static_cast<std::size_t>(n)]));
  }
  const int bx = charges.blocks_x(), by = charges.blocks_y();
  dmin_.resize(static_cast<std::size_t>(blocks_));
  for (int bj = 0; bj < by; ++bj)
    for (int bi = 0; bi < bx; ++bi) {
      const int b = bj * bx + bi;
      const int i0 = bi * k_, i1 = std::min(bi * k_ + k_, world.width()) - 1;
      const int j0 = bj * k_, j1 = std::min(bj * k_ + k_, world.height()) - 1;
      const int di = std::max({0, i0 - goal_i_, goal_i_ - i1});
      const int dj = std::max({0, j0 - goal_j_, goal_j_ - j1});
      dmin_[static_cast<std::size_t>(b)] = std::max(di, dj);
      if (dmin_[static_cast<std::size_t>(b)] < k_) near_goal_.push_back(b);
    }
  j_.resize(static_cast<std::size_t>(layers_) * static_cast<std::size_t>(blocks_));
  near_.resize(j_.size());
  row_min_.resize(static_cast<std::size_t>(blocks_));
  // Every layer starts as the base, with its neighbourhood minima.
  std::copy(base_.begin(), base_.end(), j_.begin());
  neighbourhood(0);
  for (int a = 1; a < layers_; ++a) {
    std::copy(base_.begin(), base_.end(), j_.begin() + static_cast<std::ptrdiff_t>(a) * blocks_);
    std::copy(near_.begin(), near_.begin() + blocks_, near_.begin() + static_cast<std::ptrdiff_t>(a) * blocks_);
  }
  quiet_layer_ = layers_ - 1;
  update(load, 0, load.time_steps() + k_, worker, split_min);
}

double CoarseCostToGo::terminal(int b, int t, int d) const {
  double v = d * charges_.per_move();
  for (int j = 1; j <= d; ++j) v += static_cast<double>(charges_.at(b, t + j));
  return v;
}

// Layer a from layer a + 1, then its neighbourhood minima: two passes over
// rows of blocks (the second needs the first's row minima above and below).
void CoarseCostToGo::layer(int a, PairWorker* worker, int split_min) {
  const int by = charges_.blocks_y(), mid = by / 2;
  if (worker == nullptr || blocks_ < split_min || by < 2) {
    layer_rows(a, 0, by);
    neighbourhood_rows(a, 0, by);
    return;
  }
  worker->run([&](int part) { part == 0 ? layer_rows(a, 0, mid) : layer_rows(a, mid, by); });
  worker->run([&](int part) { part == 0 ? neighbourhood_rows(a, 0, mid) : neighbourhood_rows(a, mid, by); });
}

void CoarseCostToGo::layer_rows(int a, int j0, int j1) {
  const std::size_t n = static_cast<std::size_t>(blocks_);
  const std::size_t b0 = static_cast<std::size_t>(j0) * static_cast<std::size_t>(charges_.blocks_x());
  const std::size_t b1 = static_cast<std::size_t>(j1) * static_cast<std::size_t>(charges_.blocks_x());
  float* out = &j_[static_cast<std::size_t>(a) * n];
  const float* next = &near_[static_cast<std::size_t>(a + 1) * n];
  const int t = a * k_;
  // The macro step's sum, in double, over runs of blocks (vectorised).
  constexpr std::size_t kRun = 256;
  double sum[kRun];
  for (std::size_t r0 = b0; r0 < b1; r0 += kRun) {
    const std::size_t len = std::min(kRun, b1 - r0);
    std::fill_n(sum, len, k_ * charges_.per_move());
    for (int j = 1; j <= k_; ++j) {
      const float* w = charges_.step(t + j) + r0;
      for (std::size_t i = 0; i < len; ++i) sum[i] += static_cast<double>(w[i]);
    }
    for (std::size_t i = 0; i < len; ++i) out[r0 + i] = round_down_to_float(sum[i] + static_cast<double>(next[r0 + i]));
  }
  // Blocks within K - 1 of the goal: the terminal charge; the goal's block: 0.
  for (int b : near_goal_) {
    if (static_cast<std::size_t>(b) < b0 || static_cast<std::size_t>(b) >= b1) continue;
    const int d = dmin_[static_cast<std::size_t>(b)];
    out[b] = d == 0 ? 0.0f : std::min(out[b], round_down_to_float(terminal(b, t, d)));
  }
  row_minima(a, j0, j1);
}

// The minimum of J^_a over N(B), by rows then columns.
void CoarseCostToGo::neighbourhood(int a) {
  row_minima(a, 0, charges_.blocks_y());
  neighbourhood_rows(a, 0, charges_.blocks_y());
}

void CoarseCostToGo::row_minima(int a, int j0, int j1) {
  const std::size_t n = static_cast<std::size_t>(blocks_);
  const float* out = &j_[static_cast<std::size_t>(a) * n];
  const int bx = charges_.blocks_x();
  for (int j = j0; j < j1; ++j) {
    const float* in = out + static_cast<std::size_t>(j) * static_cast<std::size_t>(bx);
    float* r = &row_min_[static_cast<std::size_t>(j) * static_cast<std::size_t>(bx)];
    for (int i = 0; i < bx; ++i) {
      float m = in[i];
      if (i > 0) m = std::min(m, in[i - 1]);
      if (i + 1 < bx) m = std::min(m, in[i + 1]);
      r[i] = m;
    }
  }
}

void CoarseCostToGo::neighbourhood_rows(int a, int j0, int j1) {
  const std::size_t n = static_cast<std::size_t>(blocks_);
  float* nearest = &near_[static_cast<std::size_t>(a) * n];
  const int bx = charges_.blocks_x(), by = charges_.blocks_y();
  for (int j = j0; j < j1; ++j) {
    const float* mid = &row_min_[static_cast<std::size_t>(j) * static_cast<std::size_t>(bx)];
    const float* up = j > 0 ? mid - bx : mid;
    const float* down = j + 1 < by ? mid + bx : mid;
    float* o = nearest + static_cast<std::size_t>(j) * static_cast<std::size_t>(bx);
    for (int i = 0; i < bx; ++i) o[i] = std::min({mid[i], up[i], down[i]});
  }
}

void CoarseCostToGo::update(const LoadState& load, int from, int changed_until, PairWorker* worker, int split_min) {
  // Aligned layers at or past quiet_from see background load only: their
  // value is the base (set at construction; quiet_from only moves later).
  quiet_layer_ = std::min(layers_ - 1, (load.quiet_from() + k_ - 1) / k_);
  const int hi = std::min(quiet_layer_ - 1, changed_until / k_);
  const int lo = std::max(0, from / k_);
  for (int a = hi; a >= lo; --a) layer(a, worker, split_min);
}

double CoarseCostToGo::block_part(int b, int t) const {
  const int a = (t + k_ - 1) / k_;
  if (t < 0 || a >= quiet_layer_) return -std::numeric_limits<double>::infinity();
  const int r = a * k_ - t;
  if (r == 0)
    return static_cast<double>(
        j_[static_cast<std::size_t>(a) * static_cast<std::size_t>(blocks_) + static_cast<std::size_t>(b)]);
  double v = r * charges_.per_move();
  for (int j = 1; j <= r; ++j) v += static_cast<double>(charges_.at(b, t + j));
  return v + static_cast<double>(
                 near_[static_cast<std::size_t>(a) * static_cast<std::size_t>(blocks_) + static_cast<std::size_t>(b)]);
}

double CoarseCostToGo::at(int node, int t) const {
  const int b = charges_.block_of(node);
  double v = block_part(b, t);
  const int a = (t + k_ - 1) / k_, r = a * k_ - t;
  if (t >= 0 && a < quiet_layer_ && r > 0) {
    const int d = std::max(std::abs(world_.node_i(node) - goal_i_), std::abs(world_.node_j(node) - goal_j_));
    if (d < r) v = std::min(v, terminal(b, t, d));
  }
  return with_background(v, background_to_go(node));
}

double CoarseCostToGo::bytes() const {
  return static_cast<double>(j_.size() + near_.size() + base_.size()) * sizeof(float) +
         static_cast<double>(dmin_.size()) * sizeof(int);
}

}  // namespace stwo
