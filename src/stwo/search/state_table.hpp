// The search's dense state storage: g, parent move and closed flag per state in
// lazily allocated pages with generation stamps (reused across UAVs, so no
// per-UAV clearing and no hash maps in the inner loop), and its open list.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "stwo/model/world.hpp"

namespace stwo {

// g, parent move and closed flag per state (node, tau[, slot]), stored in lazily
// allocated pages so that only touched regions cost memory. A page is a
// space-time tile of 8 x 8 nodes x 4 steps: a path crosses about one page per
// few steps, where rows of consecutive node ids cost a page or more per step
// on wide grids (first-touch page faults and cache misses dominated the
// load-blind searches on 400 x 400 grids). With a handover cost a state also
// names its serving BS (a slot of the node's eligible list): `slots` entries
// per (node, tau), side by side.
class StateTable {
 public:
  struct Entry {
    double g;
    std::uint32_t stamp;  // valid for the current search iff == stamp_
    std::uint8_t move;    // move that reached this state
    std::uint8_t closed;
    std::uint8_t parent_slot = 0;  // serving slot of the state it was reached from
  };

  void reset(const World& world, int layers, int slots = 1) {
    if (world.width() != width_ || world.height() != height_ || slots != slots_) {
      slots_ = slots;
      width_ = world.width();
      height_ = world.height();
      const int tiles_x = (width_ + kTile - 1) / kTile;
      tiles_per_layer_ =
          static_cast<std::uint64_t>(tiles_x) * static_cast<std::uint64_t>((height_ + kTile - 1) / kTile);
      tile_of_.resize(static_cast<std::size_t>(world.node_count()));
      in_tile_.resize(tile_of_.size());
      for (int n = 0; n < world.node_count(); ++n) {
        const int i = world.node_i(n), j = world.node_j(n);
        tile_of_[n] = static_cast<std::uint32_t>((j / kTile) * tiles_x + i / kTile);
        in_tile_[n] = static_cast<std::uint8_t>((j % kTile) * kTile + i % kTile);
      }
      pages_.clear();
    }
    const std::size_t pages =
        static_cast<std::size_t>((static_cast<std::uint64_t>(layers) / kSteps + 1) * tiles_per_layer_);
    if (pages_.size() < pages) pages_.resize(pages);
    ++stamp_;
  }
  std::uint32_t stamp() const { return stamp_; }
  Entry& at(int node, int tau, int slot = 0) {
    const std::uint64_t t = static_cast<std::uint64_t>(tau);
    auto& page = pages_[(t / kSteps) * tiles_per_layer_ + tile_of_[static_cast<std::size_t>(node)]];
    const std::uint64_t slots = static_cast<std::uint64_t>(slots_);
    if (!page) page.reset(new Entry[kPageSize * slots]());  // zeroed: stamp 0 is never current
    return page[((t % kSteps) * kTile * kTile + in_tile_[static_cast<std::size_t>(node)]) * slots +
                static_cast<std::uint64_t>(slot)];
  }

 private:
  static constexpr int kTile = 8;                                     // nodes along x and y
  static constexpr std::uint64_t kSteps = 4;                          // time steps
  static constexpr std::uint64_t kPageSize = kTile * kTile * kSteps;  // 256 entries, 4 KiB
  int width_ = -1, height_ = -1;
  int slots_ = 1;
  std::uint64_t tiles_per_layer_ = 0;
  std::vector<std::uint32_t> tile_of_;
  std::vector<std::uint8_t> in_tile_;
  std::vector<std::unique_ptr<Entry[]>> pages_;
  std::uint32_t stamp_ = 0;
};

// Binary min-heap on f, ties to larger g (deeper first), then smaller state id,
// so the search order, and hence the returned path, is deterministic. f is
// ordered by an integer key, f quantised to a quantum set per search (1e-11 of
// h(start)): along an optimal path g + h is the same number up to rounding
// noise of the two sums, and without the quantum that noise, not g, would
// break the ties and the search would wander across plateaus of equally good
// states. Entries for one state within one bucket could then close it with a
// g up to a quantum too high, so a closed state whose g improves is reopened
// (see the search); the goal is then popped with f <= C* + quantum (1e-11
// relative), far below what the rounding of the sums themselves allows.
class OpenList {
 public:
  struct Item {
    double key;  // an integral number of quanta (a double: no overflow, +inf sorts last)
    double g;
    std::uint64_t state;
  };
  void clear() { heap_.clear(); }
  template <class F>
  void for_each(F&& f) const {
    for (const Item& item : heap_) f(item);
  }
  bool empty() const { return heap_.empty(); }
  void push(const Item& item) {
    heap_.push_back(item);
    std::size_t i = heap_.size() - 1;
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (!before(heap_[i], heap_[parent])) break;
      std::swap(heap_[i], heap_[parent]);
      i = parent;
    }
  }
  Item pop() {
    const Item top = heap_.front();
    heap_.front() = heap_.back();
    heap_.pop_back();
    std::size_t i = 0;
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t l = 2 * i + 1, r = l + 1;
      std::size_t best = i;
      if (l < n && before(heap_[l], heap_[best])) best = l;
      if (r < n && before(heap_[r], heap_[best])) best = r;
      if (best == i) break;
      std::swap(heap_[i], heap_[best]);
      i = best;
    }
    return top;
  }

 private:
  static bool before(const Item& a, const Item& b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.g != b.g) return a.g > b.g;
    return a.state < b.state;
  }
  std::vector<Item> heap_;
};

struct SearchArena {
  StateTable table;
  OpenList open;
};

}  // namespace stwo
