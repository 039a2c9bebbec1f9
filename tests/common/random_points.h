#pragma once
// Seeded random point sets for the grid and near-table tests.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

namespace vantage::testing {

/// `n` points uniform in [-scale, scale]² × [-0.3·scale, 0.3·scale] (a flattish box, like a
/// table top's clutter), from `seed`.
inline std::vector<Eigen::Vector3d> RandomPoints(int n, double scale, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) out.emplace_back(u(rng), u(rng), 0.3 * u(rng));
  return out;
}

}  // namespace vantage::testing
