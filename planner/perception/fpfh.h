#pragma once
/// @file
/// Fast Point Feature Histograms (Rusu et al., ICRA 2009): for each point, the 3 × 11-bin
/// histogram of the Darboux-frame angles (θ, α, φ) to its neighbours (SPFH), plus the
/// distance-weighted mean of the neighbours' SPFH. Each 11-bin part sums to 100 (as in PCL).
/// Invariant to rigid motion; computed on our grid, not PCL's precompiled kd-tree.

#include <Eigen/Core>
#include <vector>

namespace vantage::planner::perception {

inline constexpr int kFpfhBins = 11;
using Fpfh = Eigen::Matrix<float, 3 * kFpfhBins, 1>;

/// The FPFH of every point of `points` (unit `normals`, same size), using the neighbours within
/// `radius_m` among the same points. A point with no neighbour gets an all-zero histogram.
std::vector<Fpfh> ComputeFpfh(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<Eigen::Vector3d>& normals, double radius_m);

/// The pair features (θ = f1 ∈ [−π, π], α = f2 ∈ [−1, 1], φ = f3 ∈ [−1, 1]) of two oriented
/// points, with the source chosen as the point whose normal is closer to the connecting line.
/// Returns false for coincident points or a degenerate frame.
bool PairFeatures(const Eigen::Vector3d& p1, const Eigen::Vector3d& n1, const Eigen::Vector3d& p2,
                  const Eigen::Vector3d& n2, double* theta, double* alpha, double* phi);

}  // namespace vantage::planner::perception
