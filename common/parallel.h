#pragma once
/// @file
/// The one deterministic parallel-for: fn(i) for every i in [0, n), each exactly once, on up to
/// `num_threads` workers that take the next index as they finish (uneven work spreads). fn must
/// write only its own outputs, so results never depend on the thread count or the schedule.

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace vantage::common {

template <typename Fn>
void ParallelFor(int n, int num_threads, Fn&& fn) {
  const int workers = std::clamp(num_threads, 1, std::max(n, 1));
  if (workers == 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int i = next++; i < n; i = next++) fn(i);
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(workers - 1));
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();  // the calling thread is a worker too
  for (auto& t : pool) t.join();
}

}  // namespace vantage::common
