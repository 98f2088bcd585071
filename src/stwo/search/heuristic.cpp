#include "stwo/search/heuristic.hpp"

#include <algorithm>
#include <cstdlib>
#include <new>

#include <sys/mman.h>
#include <utility>

#include "stwo/model/optical.hpp"
#include "stwo/model/parallel.hpp"

namespace stwo {

double CostToGoTable::bytes_for(const World& world, int layers, bool float_layers) {
  return (static_cast<double>(world.width()) + 2) * (static_cast<double>(world.height()) + 2) *
         static_cast<double>(layers) * (float_layers ? sizeof(float) : sizeof(double));
}

double CostToGoTable::fixed_bytes_for(const World& world) {
  // Flat part and a diagonal mask per cell, one cell index per node.
  return bytes_for(world, 1) + bytes_for(world, 1) / sizeof(double) + 4.0 * world.node_count();
}

int CostToGoTable::layers_for(const LoadState& load) { return std::min(load.quiet_from(), load.time_steps() - 1); }

SlotTerms::SlotTerms(const World& world, double term_scale) {
  const std::size_t stride = static_cast<std::size_t>(world.width()) + 2;
  cells = stride * (static_cast<std::size_t>(world.height()) + 2);
  slots = world.max_eligible();
  // BS-major (slot b = BS b, +inf where b is not eligible) when it costs at
  // most twice the slots: a few BSs, or most of them eligible somewhere.
  bs_major = world.bs_count() <= 2 * std::max(1, slots);
  if (bs_major) slots = world.bs_count();
  term.assign(static_cast<std::size_t>(slots) * cells, std::numeric_limits<double>::infinity());
  if (!bs_major) bs.assign(term.size(), 0);  // BS-major slots are their BS
  row_slots.assign(cells / stride, 0);
  segments_per_row = (stride + kSegment - 1) / kSegment;
  seg_slots.assign(cells / stride * segments_per_row, 0);
  for (int p = 0; p < world.node_count(); ++p) {
    if (!world.passable(p)) continue;
    const std::size_t row = static_cast<std::size_t>(world.node_j(p)) + 1;
    const std::size_t cell = row * stride + static_cast<std::size_t>(world.node_i(p)) + 1;
    const auto list = world.eligible(p);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::size_t slot = bs_major ? list[k] : k;
      term[slot * cells + cell] = term_scale * world.eligible_csig(p, k);
      if (!bs_major) bs[slot * cells + cell] = list[k];
    }
    row_slots[row] = std::max<std::uint16_t>(
        row_slots[row], static_cast<std::uint16_t>(bs_major ? slots : static_cast<int>(list.size())));
    std::uint16_t& seg = seg_slots[row * segments_per_row + (cell - row * stride) / kSegment];
    seg = std::max<std::uint16_t>(seg, static_cast<std::uint16_t>(bs_major ? slots : static_cast<int>(list.size())));
  }
}

CostToGoTable::CostToGoTable(const World& world, int goal, std::shared_ptr<const SlotTerms> terms, double gamma,
                             const LoadState& load, int threads, std::size_t parallel_min_cells, int max_layers,
                             bool float_layers)
    : goal_(goal),
      width_(world.width()),
      height_(world.height()),
      stride_(static_cast<std::size_t>(world.width()) + 2),
      cells_((static_cast<std::size_t>(world.width()) + 2) * (static_cast<std::size_t>(world.height()) + 2)),
      bs_count_(world.bs_count()),
      terms_(std::move(terms)),
      gamma_(gamma),
      allow_wait_(world.scenario().motion.allow_wait),
      threads_(std::max(1, threads)),
      parallel_min_cells_(parallel_min_cells),
      max_layers_(std::max(0, max_layers)),
      float_layers_(float_layers),
      value_bytes_(float_layers ? sizeof(float) : sizeof(double)) {
  // About 8 MiB a chunk, at most 64 layers (small grids), at least one.
  chunk_layers_ = static_cast<int>(std::clamp<std::size_t>((8u << 20) / (cells_ * value_bytes_), 1, 64));
  const double inf = std::numeric_limits<double>::infinity();
  const double alpha = world.scenario().cost.alpha;
  alen_straight_ = alpha * world.move_length(0);
  alen_diagonal_ = alpha * world.move_length(4);
  const int n = world.node_count();
  diag_blocked_.assign(cells_, 0xF);
  for (int p = 0; p < n; ++p)
    for (int m = 4; m < kMoveCount; ++m)
      if (world.move_mask(p) & (1u << m)) diag_blocked_[padded(p)] &= static_cast<std::uint8_t>(~(1u << (m - 4)));
  // A segment needs the mask where a passable cell may not take a diagonal
  // whose target is a passable node: elsewhere the forbidden candidates are
  // +inf already (the target's w is), and impassable cells' values are never
  // read (no move enters them).
  segments_per_row_ = (stride_ + kMaskSegment - 1) / kMaskSegment;
  segment_masked_.assign(cells_ / stride_ * segments_per_row_, 0);
  for (int p = 0; p < n; ++p) {
    if (!world.passable(p)) continue;
    for (int m = 4; m < kMoveCount; ++m) {
      if (world.move_mask(p) & (1u << m)) continue;
      const int i = world.node_i(p) + kMoveDi[m], j = world.node_j(p) + kMoveDj[m];
      if (i < 0 || j < 0 || i >= width_ || j >= height_ || !world.passable(world.node(i, j))) continue;
      const std::size_t cell = padded(p);
      segment_masked_[cell / stride_ * segments_per_row_ + cell % stride_ / kMaskSegment] = 1;
    }
  }
  cell_of_.resize(n);
  for (int p = 0; p < n; ++p) cell_of_[p] = static_cast<std::uint32_t>(padded(p));

  // Flat part: the static cost to go under background load only.
  std::vector<double> oc(static_cast<std::size_t>(bs_count_));
  const std::vector<double>& bg = load.background_c_opt();
  for (int b = 0; b < bs_count_; ++b) oc[b] = gamma_ * bg[b];
  const double oc_floor = gamma_ * *std::min_element(bg.begin(), bg.end());
  std::vector<double> w_background(n, inf), row(stride_);
  for (int j = 0; j < height_; ++j) {
    node_costs(static_cast<std::size_t>(j) + 1, 0, stride_, oc.data(), oc_floor, row.data());
    for (int i = 0; i < width_; ++i) w_background[world.node(i, j)] = row[static_cast<std::size_t>(i) + 1];
  }
  const std::vector<double> h = static_cost_to_go(world, goal, w_background, alpha).cost;
  flat_.assign(cells_, inf);
  for (int p = 0; p < n; ++p) flat_[padded(p)] = h[p];
  update(load, std::numeric_limits<int>::max());
}

// w(p) = min over eligible b of term(b, p) + oc[b], slot by slot. Early
// exit, exact: terms are non-decreasing along the slots and oc[b] >= oc_floor,
// so once term(slot k) + oc_floor >= w for every cell of the row, no later
// slot can lower any w (the same proof as StwoPolicy::serve); the minimum of
// the rest is the full minimum.
constexpr int kSlotsWithoutExitCheck = 6;
constexpr std::size_t kHugePage = 2u << 20;

void CostToGoTable::node_costs(std::size_t r, std::size_t lo, std::size_t hi, const double* oc, double oc_floor,
                               double* w) const {
  const double inf = std::numeric_limits<double>::infinity();
  std::fill(w + lo, w + hi, inf);
  const SlotTerms& st = *terms_;
  const std::size_t base = r * stride_;
  const int depth = st.row_slots[r];
  if (st.bs_major) {
    for (int k = 0; k < depth; ++k) {
      const double* term = &st.term[static_cast<std::size_t>(k) * st.cells + base];
      const double c = oc[k];
      for (std::size_t i = lo; i < hi; ++i) {
        const double v = term[i] + c;
        w[i] = v < w[i] ? v : w[i];
      }
    }
    return;
  }
  // Segment by segment of the row, each only as deep as its own deepest
  // cell (cells past their eligible count hold +inf, so the min is the same).
  const std::size_t segments = st.segments_per_row;
  for (std::size_t g = lo / SlotTerms::kSegment; g < segments && g * SlotTerms::kSegment < hi; ++g) {
    const std::size_t i0 = std::max(lo, g * SlotTerms::kSegment);
    const std::size_t i1 = std::min({stride_, hi, g * SlotTerms::kSegment + SlotTerms::kSegment});
    const int seg_depth = std::min<int>(depth, st.seg_slots[r * segments + g]);
    // The first slots cell by cell, the running minimum in a register (a pass
    // per slot would store and reload w each time); the min over the same
    // values in the same order, so the same w.
    const int first = std::min(seg_depth, kSlotsWithoutExitCheck);
    {
      const double* term = &st.term[base];
      const std::uint16_t* bs = &st.bs[base];
      for (std::size_t i = i0; i < i1; ++i) {
        double best = inf;
        for (int k = 0; k < first; ++k) {
          const std::size_t at = static_cast<std::size_t>(k) * st.cells + i;
          const double v = term[at] + oc[bs[at]];
          best = v < best ? v : best;
        }
        w[i] = best;
      }
    }
    for (int k = first; k < seg_depth; ++k) {
      const double* term = &st.term[static_cast<std::size_t>(k) * st.cells + base];
      const std::uint16_t* bs = &st.bs[static_cast<std::size_t>(k) * st.cells + base];
      // The check costs about a pass itself: worth it only for deep segments.
      {
        bool improvable = false;
        for (std::size_t i = i0; i < i1; ++i) improvable |= term[i] + oc_floor < w[i];
        if (!improvable) break;
      }
      for (std::size_t i = i0; i < i1; ++i) {
        const double v = term[i] + oc[bs[i]];
        w[i] = v < w[i] ? v : w[i];
      }
    }
  }
}

namespace {

struct MoveRows {
  const double *a_md, *a_up, *a_dn, *d_up, *d_dn;
  const std::uint8_t* blocked;
  double* out;
};

// out[i] = the least of the eight move candidates, for i in [i0, i1). With
// kMasked the diagonals the corner rule forbids are +inf; without, none is
// looked up (segments where every forbidden diagonal's candidate is +inf anyway).
template <bool kMasked>
void min_of_moves(const MoveRows& m, std::size_t i0, std::size_t i1) {
  [[maybe_unused]] const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = i0; i < i1; ++i) {
    double best = m.a_md[i + 1];
    best = m.a_md[i - 1] < best ? m.a_md[i - 1] : best;
    best = m.a_up[i] < best ? m.a_up[i] : best;
    best = m.a_dn[i] < best ? m.a_dn[i] : best;
    double d0 = m.d_up[i + 1], d1 = m.d_dn[i + 1], d2 = m.d_up[i - 1], d3 = m.d_dn[i - 1];
    if constexpr (kMasked) {
      const unsigned bl = m.blocked[i];
      d0 = bl & 1u ? inf : d0;  // (+1, +1)
      d1 = bl & 2u ? inf : d1;  // (+1, -1)
      d2 = bl & 4u ? inf : d2;  // (-1, +1)
      d3 = bl & 8u ? inf : d3;  // (-1, -1)
    }
    best = d0 < best ? d0 : best;
    best = d1 < best ? d1 : best;
    best = d2 < best ? d2 : best;
    best = d3 < best ? d3 : best;
    m.out[i] = best;
  }
}

}  // namespace

// Interior rows [r0, r1) of one backward layer: J(p, t) = min over moves of
// (alpha*len + w(q, t+1)) + J(q, t+1). The straight and diagonal candidates
// of three rows live in a small rolling buffer (9 * stride doubles at
// `buffers`) that stays in cache; the move loops are branch-free.
void CostToGoTable::rows(std::size_t r0, std::size_t r1, std::size_t c0, std::size_t c1, const double* oc,
                         double oc_floor, const double* j_next, double* j_out, double* buffers) const {
  const std::size_t s = stride_;
  double* w_ = buffers;
  double* a_ = buffers + 3 * s;
  double* d_ = buffers + 6 * s;
  // Columns c0 - 1 .. c1 of the candidates: what cells [c0, c1) read.
  const std::size_t lo = c0 - 1, hi = c1 + 1;
  auto fill_row = [&](std::size_t r) {
    double* w = &w_[(r % 3) * s];
    double* a = &a_[(r % 3) * s];
    double* d = &d_[(r % 3) * s];
    node_costs(r, lo, hi, oc, oc_floor, w);
    const double* jn = &j_next[r * s];
    for (std::size_t i = lo; i < hi; ++i) {
      a[i] = (alen_straight_ + w[i]) + jn[i];
      d[i] = (alen_diagonal_ + w[i]) + jn[i];
    }
  };
  const double inf = std::numeric_limits<double>::infinity();
  fill_row(r0 - 1);
  fill_row(r0);
  for (std::size_t r = r0; r < r1; ++r) {
    fill_row(r + 1);
    const double* a_dn = &a_[((r - 1) % 3) * s];
    const double* a_md = &a_[(r % 3) * s];
    const double* a_up = &a_[((r + 1) % 3) * s];
    const double* d_dn = &d_[((r - 1) % 3) * s];
    const double* d_up = &d_[((r + 1) % 3) * s];
    const std::size_t base = r * s;
    const std::uint8_t* blocked = &diag_blocked_[base];
    double* out = &j_out[base];
    out[0] = inf;
    out[s - 1] = inf;
    const MoveRows m{a_md, a_up, a_dn, d_up, d_dn, blocked, out};
    for (std::size_t g = c0 / kMaskSegment; g < segments_per_row_ && g * kMaskSegment < c1; ++g) {
      const std::size_t i0 = std::max(c0, g * kMaskSegment);
      const std::size_t i1 = std::min(c1, (g + 1) * kMaskSegment);
      if (segment_masked_[r * segments_per_row_ + g])
        min_of_moves<true>(m, i0, i1);
      else
        min_of_moves<false>(m, i0, i1);
    }
    if (allow_wait_) {
      const double* w_md = &w_[(r % 3) * s];
      const double* jn = &j_next[base];
      for (std::size_t i = c0; i < c1; ++i) {
        const double stay = (0.0 + w_md[i]) + jn[i];
        out[i] = stay < out[i] ? stay : out[i];
      }
    }
  }
}

void CostToGoTable::layer(const LoadState& load, int t, const double* j_next, double* j_out, const Rect& on) const {
  const std::size_t s = stride_;
  const std::size_t n_rows = cells_ / s;
  const double* copt = load.c_opt_row(t + 1);
  std::vector<double> oc(static_cast<std::size_t>(bs_count_));
  for (int b = 0; b < bs_count_; ++b) oc[b] = gamma_ * copt[b];
  const double oc_floor = gamma_ * load.min_c_opt(t + 1);
  const double inf = std::numeric_limits<double>::infinity();
  std::fill_n(j_out, s, inf);
  std::fill_n(j_out + (n_rows - 1) * s, s, inf);
  const std::size_t area = static_cast<std::size_t>(on.r1 - on.r0) * static_cast<std::size_t>(on.c1 - on.c0);
  const int parts = area >= parallel_min_cells_ ? threads_ : 1;
  std::vector<double> buffers(static_cast<std::size_t>(parts) * 9 * s);
  parallel_slices(on.r1 - on.r0, parts, [&](long long begin, long long end, int part) {
    if (begin < end)
      rows(static_cast<std::size_t>(on.r0 + begin), static_cast<std::size_t>(on.r0 + end),
           static_cast<std::size_t>(on.c0), static_cast<std::size_t>(on.c1), oc.data(), oc_floor, j_next, j_out,
           &buffers[static_cast<std::size_t>(part) * 9 * s]);
  });
  j_out[padded(goal_)] = 0.0;
}

CostToGoTable::Rect CostToGoTable::cover(const Rect& a, const Rect& b) const {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.r0, b.r0), std::max(a.r1, b.r1), std::min(a.c0, b.c0), std::max(a.c1, b.c1)};
}

std::vector<CostToGoTable::Rect> CostToGoTable::needed(int bottom, int from, int start) const {
  const Rect all = interior();
  std::vector<Rect> out(static_cast<std::size_t>(std::max(0, t_flat_ - bottom)));
  Rect below;  // the rectangle of layer t - 1
  for (int t = bottom; t < t_flat_; ++t) {
    Rect want = all;
    if (start >= 0) {
      const int r = std::max(0, t - from), row = start / width_ + 1, col = start % width_ + 1;
      want = {std::max(all.r0, row - r), std::min(all.r1, row + r + 1), std::max(all.c0, col - r),
              std::min(all.c1, col + r + 1)};
    }
    if (!below.empty())
      below = {std::max(all.r0, below.r0 - 1), std::min(all.r1, below.r1 + 1), std::max(all.c0, below.c0 - 1),
               std::min(all.c1, below.c1 + 1)};
    below = cover(cover(want, exact_[static_cast<std::size_t>(t)]), below);
    out[static_cast<std::size_t>(t - bottom)] = below;
  }
  return out;
}

void CostToGoTable::update(const LoadState& load, int changed_until, int from, int start) {
  const int new_flat = std::min(layers_for(load), max_layers_);
  // New layers replace what was flat there, so every layer below them is
  // recomputed too (top-down from the flat part), before any is read.
  const bool grew = new_flat > t_flat_;
  const int old_flat = t_flat_;
  while (static_cast<int>(layers_.size()) < new_flat) {
    const std::size_t layer_bytes = cells_ * value_bytes_;
    const std::size_t bytes =
        (static_cast<std::size_t>(chunk_layers_) * layer_bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* memory = std::aligned_alloc(kHugePage, bytes);
    if (!memory) throw std::bad_alloc();
    madvise(memory, bytes, MADV_HUGEPAGE);  // a hint; without it, plain pages
    chunks_.emplace_back(static_cast<std::byte*>(memory));
    for (int k = 0; k < chunk_layers_; ++k)
      layers_.push_back(chunks_.back().get() + static_cast<std::size_t>(k) * layer_bytes);
  }
  t_flat_ = std::max(t_flat_, new_flat);
  exact_.resize(static_cast<std::size_t>(t_flat_));
  // Layers the new traffic can change (all, when layers were added) hold
  // values of an older load from here on: exact nowhere.
  const int dirty = grew ? t_flat_ : std::min(changed_until, t_flat_);
  for (int t = 0; t < dirty; ++t) exact_[static_cast<std::size_t>(t)] = Rect{};
  const int bottom = std::clamp(from, 0, t_flat_);
  // New layers start as the flat part, a consistent lower bound in its own
  // right (H_flat <= J everywhere), except where they are computed in full.
  auto doubles = [&](int t) { return reinterpret_cast<double*>(layers_[static_cast<std::size_t>(t)]); };
  auto floats = [&](int t) { return reinterpret_cast<float*>(layers_[static_cast<std::size_t>(t)]); };
  const std::vector<Rect> want = needed(bottom, from, float_layers_ ? -1 : start);
  for (int t = old_flat; t < t_flat_; ++t) {
    if (float_layers_)
      std::transform(flat_.begin(), flat_.end(), floats(t), round_down_to_float);
    else if (t < bottom || !(want[static_cast<std::size_t>(t - bottom)] == interior()))
      std::copy(flat_.begin(), flat_.end(), doubles(t));
  }
  if (!float_layers_) {
    for (int t = t_flat_ - 1; t >= bottom; --t) {
      const Rect& on = want[static_cast<std::size_t>(t - bottom)];
      Rect& have = exact_[static_cast<std::size_t>(t)];
      if (on == have) continue;  // exact there already, whatever the layer above did
      layer(load, t, t + 1 >= t_flat_ ? flat_.data() : doubles(t + 1), doubles(t), on);
      have = on;
    }
    return;
  }
  // Float layers (every cell): the pass runs in double on two rolling layers
  // and stores each layer rounded down, so the rounding never accumulates
  // down a pass. The layers not exact everywhere are a run below the rest.
  int top = bottom;
  for (int t = bottom; t < t_flat_; ++t)
    if (!(exact_[static_cast<std::size_t>(t)] == interior())) top = t + 1;
  if (top <= bottom) return;
  std::vector<double> next(cells_), current(cells_);
  if (top >= t_flat_)
    next = flat_;
  else
    std::copy(floats(top), floats(top) + cells_, next.begin());
  for (int t = top - 1; t >= bottom; --t) {
    layer(load, t, next.data(), current.data(), interior());
    std::transform(current.begin(), current.end(), floats(t), round_down_to_float);
    exact_[static_cast<std::size_t>(t)] = interior();
    std::swap(next, current);
  }
}

void CostToGoTable::FreeChunk::operator()(std::byte* p) const { std::free(p); }

}  // namespace stwo
