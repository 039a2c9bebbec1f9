#include "common/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "common/check.h"

namespace vantage::common {
namespace {

// Every index exactly once, for any thread count, including more threads than indices.
TEST(ParallelFor, EachIndexOnceForAnyThreadCount) {
  for (const int n : {0, 1, 7, 1000}) {
    for (const int threads : {0, 1, 2, 3, 16}) {
      std::vector<std::atomic<int>> hits(static_cast<size_t>(n));
      ParallelFor(n, threads, [&](int i) { ++hits[static_cast<size_t>(i)]; });
      for (int i = 0; i < n; ++i) EXPECT_EQ(hits[static_cast<size_t>(i)], 1) << n << " " << threads;
    }
  }
}

// Each index writing its own slot gives the same output on 1 and 2 threads.
TEST(ParallelFor, OwnSlotsAreThreadCountIndependent) {
  const auto run = [](int threads) {
    std::vector<double> out(257);
    ParallelFor(257, threads, [&](int i) {
      double s = 0.0;
      for (int k = 0; k <= i * 10; ++k) s += 1.0 / (1.0 + k);  // uneven work
      out[static_cast<size_t>(i)] = s;
    });
    return out;
  };
  EXPECT_EQ(run(1), run(2));
}

TEST(VantageCheck, PassesTrueAndAbortsOnFalse) {
  VANTAGE_CHECK(1 + 1 == 2);
  EXPECT_DEATH(VANTAGE_CHECK(1 + 1 == 3), "check failed: 1 \\+ 1 == 3");
}

}  // namespace
}  // namespace vantage::common
