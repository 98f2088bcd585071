// Splitting index ranges over worker threads. Every caller writes each
// index's result to its own slot, so the results do not depend on the
// thread count (tested: 1 and 2 threads give byte-identical plans).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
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

// A second thread kept for work split in two many times over (the coarse
// option's charges and tables, and its DP's layers where they split):
// run(f) calls f(1) on it and f(0) on the caller and returns when both are
// done; start(f) and wait() run one f(1) beside the caller (the DP's
// beams). Handing over costs a few microseconds where starting a thread
// costs about 40 (this VM); the worker spins briefly, then sleeps on the
// counter (C++20 atomic wait). f must not throw.
class PairWorker {
 public:
  PairWorker() : thread_([this] { loop(); }) {}
  PairWorker(const PairWorker&) = delete;
  PairWorker& operator=(const PairWorker&) = delete;
  ~PairWorker() {
    stop_.store(true, std::memory_order_relaxed);
    go_.fetch_add(1, std::memory_order_release);
    go_.notify_one();
    thread_.join();
  }
  void run(const std::function<void(int)>& f) {
    task_ = &f;
    const std::uint32_t round = go_.fetch_add(1, std::memory_order_release) + 1;
    go_.notify_one();
    f(0);
    await(done_, round);
  }
  // f(1) on the worker while the caller goes on; wait() returns once it is
  // done. Neither run() nor start() may be called in between.
  void start(std::function<void(int)> f) {
    started_ = std::move(f);
    task_ = &started_;
    round_ = go_.fetch_add(1, std::memory_order_release) + 1;
    go_.notify_one();
  }
  void wait() { await(done_, round_); }

 private:
  static constexpr int kSpins = 20000;
  // Returns once `a` holds `want` (spinning first, then sleeping on it).
  static void await(std::atomic<std::uint32_t>& a, std::uint32_t want) {
    for (int i = 0; i < kSpins; ++i)
      if (a.load(std::memory_order_acquire) == want) return;
    for (std::uint32_t v; (v = a.load(std::memory_order_acquire)) != want;) a.wait(v, std::memory_order_acquire);
  }
  void loop() {
    for (std::uint32_t seen = 0;;) {
      await_change(seen);
      seen = go_.load(std::memory_order_acquire);
      if (stop_.load(std::memory_order_relaxed)) return;
      (*task_)(1);
      done_.store(seen, std::memory_order_release);
      done_.notify_one();
    }
  }
  void await_change(std::uint32_t seen) {
    for (int i = 0; i < kSpins; ++i)
      if (go_.load(std::memory_order_acquire) != seen) return;
    go_.wait(seen, std::memory_order_acquire);
  }

  std::atomic<std::uint32_t> go_{0}, done_{0};
  std::atomic<bool> stop_{false};
  const std::function<void(int)>* task_ = nullptr;
  std::function<void(int)> started_;  // start()'s task
  std::uint32_t round_ = 0;           // start()'s round
  std::thread thread_;                // last: it starts once the counters exist
};

}  // namespace stwo
