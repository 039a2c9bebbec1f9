#pragma once
/// @file
/// An O(1) near-neighbour table over a point set, for the registration's inner loops.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/point_grid.h"

namespace vantage::planner::perception {

/// A dense lookup table over a point set: for every cubic cell (of `cell_m`) within `reach_m`
/// of some point, the point nearest the cell's centre. Lookup(q) is then one array read: a
/// point *near* q (within about a cell of the nearest), not always the nearest. Meant for
/// point-to-plane ICP and for ranking SAC-IA samples, which do not need the exact neighbour;
/// fitness is measured with common::PointGrid::Nearest.
class NearTable {
 public:
  NearTable() = default;
  NearTable(const common::PointGrid& grid, double cell_m, double reach_m);

  /// The index of a point near q, or -1 when q lies farther than reach_m from every point
  /// (up to a cell's half-diagonal either way).
  int Lookup(const Eigen::Vector3d& q) const {
    if (index_.empty()) return -1;
    const Eigen::Array3d f = ((q - origin_) / cell_m_).array().floor();
    if ((f < 0.0).any() || (f >= dims_.cast<double>()).any()) return -1;
    const Eigen::Array3i c = f.cast<int>();
    return index_[(static_cast<std::size_t>(c.z()) * dims_.y() + c.y()) * dims_.x() + c.x()];
  }
  std::size_t cells() const { return index_.size(); }

 private:
  double cell_m_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Array3i dims_ = Eigen::Array3i::Zero();
  std::vector<std::int32_t> index_;
};

}  // namespace vantage::planner::perception
