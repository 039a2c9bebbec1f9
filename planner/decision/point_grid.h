#pragma once
/// @file
/// A uniform voxel hash over a fixed point set for radius-bounded nearest-neighbour queries,
/// optionally restricted to a subset (a mask). The decision step asks tens of millions of such
/// queries per action selection, so this is a small hand-written structure instead of PCL's
/// precompiled kd-tree (which opens an OpenMP region per query).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace vantage::planner::decision {

class PointGrid {
 public:
  struct Hit {
    int index = -1;  ///< into the points given to the constructor; −1 when nothing is in range
    double distance_m = 0.0;
  };

  PointGrid() = default;
  /// Indexes `points` (copied) in cubic cells of `cell_m` > 0. Queries accept radii ≤ cell_m.
  PointGrid(const std::vector<Eigen::Vector3d>& points, double cell_m);

  /// The nearest point within `radius_m` (clamped to cell_m) of `q`, considering only points i
  /// with mask[i] != 0 when `mask` is not null. Ties go to the lower index.
  Hit Nearest(const Eigen::Vector3d& q, double radius_m, const std::uint8_t* mask = nullptr) const;

  /// Up to `k` nearest points within `radius_m` (clamped to cell_m), nearest first (ties: lower
  /// index first), written to `out`; returns how many.
  int KNearest(const Eigen::Vector3d& q, double radius_m, int k, Hit* out) const;

  std::size_t size() const { return index_.size(); }
  double cell_m() const { return cell_m_; }

 private:
  struct Bucket {
    std::int64_t key = 0;
    std::int32_t begin = 0;
    std::int32_t end = 0;  ///< begin == end: empty slot
  };
  std::int64_t KeyOf(const Eigen::Vector3d& p) const;
  const Bucket* Find(std::int64_t key) const;

  template <typename Visit>
  void ForEachNear(const Eigen::Vector3d& q, Visit&& visit) const;

  double cell_m_ = 1.0;
  double inv_cell_ = 1.0;
  std::vector<Eigen::Vector3d> sorted_;  ///< points grouped by cell
  std::vector<int> index_;               ///< original index of sorted_[i]
  std::vector<Bucket> table_;            ///< open addressing, size a power of two
  std::uint64_t mask_ = 0;
};

}  // namespace vantage::planner::decision
