#pragma once
/// @file
/// A deterministic parallel-for for perception: f(k) for every k in [0, count), each exactly
/// once, on up to `threads` workers taking the next index as they finish (uneven work spreads).
/// f must write only its own slot, so results never depend on the thread count.

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace vantage::planner::perception {

template <typename F>
void ParallelFor(int count, int threads, F f) {
  const int workers = std::clamp(threads, 1, std::max(count, 1));
  if (workers == 1) {
    for (int k = 0; k < count; ++k) f(k);
    return;
  }
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (int k = next++; k < count; k = next++) f(k);
    });
  }
  for (auto& t : pool) t.join();
}

}  // namespace vantage::planner::perception
