// The region DP's layer bookkeeping (region_dp.hpp, "Two threads", where
// the argument for the merged order is): a layer's per-node stamps, and the
// test g + h <= U' that turns a layer's touched nodes into the next layer,
// on one thread or on the two halves of a split layer.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "stwo/search/region_dp.hpp"

namespace stwo {

inline void RegionDp::Part::begin_layer(std::size_t n_nodes) {
  if (touch.size() != n_nodes) {
    touch.assign(n_nodes, Touch{0, -1, 0.0, 0.0, 0.0});
    current = 0;
  }
  if (++current == 0) {  // stamps wrapped: clear them once
    for (Touch& x : touch) x.stamp = 0;
    current = 1;
  }
  touched.clear();
  next.clear();
}

// The next layer of a split layer, each half on its own thread: the nodes
// the first half touched with the least g of both halves (the first's unless
// the second offers a strictly lower one), then the nodes only the second
// half touched, in its order, copied into the first half's touches (their
// w and h are read there later). One thread touches in exactly this order.
// Each thread writes only its own nodes' entries and reads the other's
// stamps and values, which the layer's expansion left fixed. Returns the
// least g + h of the nodes that fail g + h <= limit.
inline double RegionDp::keep_passing_half(int k, double limit) {
  Part& a = parts_[0];
  Part& b = parts_[1];
  double least_failed = std::numeric_limits<double>::infinity();
  if (k == 0) {
    for (const std::int32_t n : a.touched) {
      Touch& x = a.touch[static_cast<std::size_t>(n)];
      const Touch& y = b.touch[static_cast<std::size_t>(n)];
      if (y.stamp == b.current && y.g < x.g) x.g = y.g, x.parent = y.parent;
      pass_test(x, n, limit, a.next, least_failed);
    }
    return least_failed;
  }
  for (const std::int32_t n : b.touched) {
    Touch& x = a.touch[static_cast<std::size_t>(n)];
    if (x.stamp == a.current) continue;  // the first half's node: its thread decides it
    x = b.touch[static_cast<std::size_t>(n)];
    x.stamp = a.current;
    pass_test(x, n, limit, b.next, least_failed);
  }
  return least_failed;
}

// The next layer: the touched nodes whose least g passes g + h <= limit, in
// touch order. Returns the least g + h of those that fail.
inline double RegionDp::keep_passing(double limit) {
  Part& a = parts_[0];
  double least_failed = std::numeric_limits<double>::infinity();
  for (const std::int32_t n : a.touched)
    pass_test(a.touch[static_cast<std::size_t>(n)], n, limit, a.next, least_failed);
  return least_failed;
}

}  // namespace stwo
