// Splitting index ranges over worker threads. Every caller writes each
// index's result to its own slot, so the results do not depend on the
// thread count (tested: 1 and 2 threads give byte-identical plans).
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace stwo {

// Worker threads for a request: the request, or every core for 0.
inline int resolve_threads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// Calls f(begin, end, part) on `parts` contiguous slices of [0, count), part 0
// on the calling thread. Exceptions must not escape f.
template <class F>
void parallel_slices(long long count, int parts, F&& f) {
  parts = static_cast<int>(std::clamp<long long>(parts, 1, std::max(1LL, count)));
  if (parts == 1) {
    f(0LL, count, 0);
    return;
  }
  std::vector<std::thread> workers;
  auto bound = [&](int k) { return count * k / parts; };
  for (int k = 1; k < parts; ++k) workers.emplace_back([&, k] { f(bound(k), bound(k + 1), k); });
  f(bound(0), bound(1), 0);
  for (auto& w : workers) w.join();
}

}  // namespace stwo
