#pragma once
/// @file
/// A deterministic parallel-for: indices [0, n) split into contiguous chunks, one per thread.
/// Each index is processed exactly once by a function that writes only its own outputs, so the
/// results do not depend on the thread count.

#include <algorithm>
#include <thread>
#include <vector>

namespace vantage::planner::decision {

template <typename Fn>
void ParallelFor(int n, int num_threads, Fn&& fn) {
  const int threads = std::clamp(num_threads, 1, std::max(n, 1));
  if (threads <= 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(threads - 1));
  // Interleaved assignment balances uneven work; each index is still done by one thread.
  for (int t = 1; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (int i = t; i < n; i += threads) fn(i);
    });
  }
  for (int i = 0; i < n; i += threads) fn(i);
  for (auto& th : pool) th.join();
}

}  // namespace vantage::planner::decision
