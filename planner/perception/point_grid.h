#pragma once
/// @file
/// A uniform-grid spatial index over a fixed point set: exact radius search and exact nearest
/// neighbour within a radius. Header-only search loops (they are the hot path of clustering,
/// normals, FPFH and ICP); no OpenMP, no allocation per query. Used instead of PCL's
/// precompiled kd-tree, which opens an OpenMP region per query (issue 6: 4–9× slower).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vantage::planner::perception {

class PointGrid {
 public:
  PointGrid() = default;
  /// Indexes `points` (copied) in cubic cells of `cell_m` (> 0). With `reach_m` > 0 (and a
  /// dense grid) it also marks the cells that have a point within reach_m of some place in
  /// them, so that Nearest with a radius ≤ reach_m answers -1 at once elsewhere (exact; costs
  /// one pass over the points' neighbourhoods, for grids that are queried many times).
  PointGrid(std::vector<Eigen::Vector3d> points, double cell_m, double reach_m = 0.0);

  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  int size() const { return static_cast<int>(points_.size()); }
  double cell_m() const { return cell_m_; }

  /// Calls f(index, squared_distance) for every point within `radius_m` of q (any radius).
  template <typename F>
  void ForEachWithin(const Eigen::Vector3d& q, double radius_m, F&& f) const {
    if (points_.empty()) return;
    const double r2 = radius_m * radius_m;
    const Eigen::Array3i lo = CellOf(q - Eigen::Vector3d::Constant(radius_m));
    const Eigen::Array3i hi = CellOf(q + Eigen::Vector3d::Constant(radius_m));
    for (int z = std::max(lo.z(), 0); z <= std::min(hi.z(), dims_.z() - 1); ++z) {
      for (int y = std::max(lo.y(), 0); y <= std::min(hi.y(), dims_.y() - 1); ++y) {
        for (int x = std::max(lo.x(), 0); x <= std::min(hi.x(), dims_.x() - 1); ++x) {
          const auto [begin, end] = CellRange(x, y, z);
          for (std::uint32_t k = begin; k < end; ++k) {
            const int i = static_cast<int>(order_[k]);
            const double d2 = (points_[i] - q).squaredNorm();
            if (d2 <= r2) f(i, d2);
          }
        }
      }
    }
  }

  /// The index of the point nearest q if it lies within `radius_m`, else -1. Exact: cells are
  /// searched in growing cubic shells until no unvisited cell can hold a closer point.
  int Nearest(const Eigen::Vector3d& q, double radius_m, double* distance_m = nullptr) const {
    int best = -1;
    double best_d2 = radius_m * radius_m;
    if (points_.empty()) return -1;
    // Exact shortcuts for queries far from every point (most of SAC-IA's and ICP's queries on
    // a wrong pose): outside the bounding box grown by the radius, or in a cell whose reach
    // mask says no point lies within reach_m of it.
    if ((q - q.cwiseMax(lo_).cwiseMin(hi_)).squaredNorm() > best_d2) return -1;
    const Eigen::Array3i c = CellOf(q);
    if (!reach_.empty() && radius_m <= reach_m_ && (c >= 0).all() && (c < dims_).all() &&
        !reach_[(static_cast<std::size_t>(c.z()) * dims_.y() + c.y()) * dims_.x() + c.x()]) {
      return -1;
    }
    const int max_ring = static_cast<int>(std::ceil(radius_m / cell_m_)) + 1;
    for (int ring = 0; ring <= max_ring; ++ring) {
      // A point in a cell `ring` cells away (Chebyshev) from q's cell is at least
      // (ring − 1)·cell from q; stop once that bound exceeds the best distance.
      if (ring >= 1) {
        const double bound = (ring - 1) * cell_m_;
        if (best >= 0 && bound * bound > best_d2) break;
        if (bound > radius_m) break;
      }
      for (int z = c.z() - ring; z <= c.z() + ring; ++z) {
        if (z < 0 || z >= dims_.z()) continue;
        const bool z_face = (z == c.z() - ring || z == c.z() + ring);
        for (int y = c.y() - ring; y <= c.y() + ring; ++y) {
          if (y < 0 || y >= dims_.y()) continue;
          const bool y_face = z_face || y == c.y() - ring || y == c.y() + ring;
          const int step = y_face ? 1 : 2 * ring;
          for (int x = c.x() - ring; x <= c.x() + ring; x += (step == 0 ? 1 : step)) {
            if (x < 0 || x >= dims_.x()) continue;
            const auto [begin, end] = CellRange(x, y, z);
            for (std::uint32_t k = begin; k < end; ++k) {
              const int i = static_cast<int>(order_[k]);
              const double d2 = (points_[i] - q).squaredNorm();
              if (d2 <= best_d2) {
                best_d2 = d2;
                best = i;
              }
            }
          }
        }
      }
    }
    if (best >= 0 && distance_m != nullptr) *distance_m = std::sqrt(best_d2);
    return best;
  }

 private:
  Eigen::Array3i CellOf(const Eigen::Vector3d& p) const {
    const Eigen::Array3d f = ((p - origin_) / cell_m_).array().floor();
    // Clamp far-away queries to a range that cannot overflow int.
    const Eigen::Array3d clamped = f.max(-1.0e6).min(1.0e6);
    return clamped.cast<int>();
  }
  std::pair<std::uint32_t, std::uint32_t> CellRange(int x, int y, int z) const {
    const std::int64_t key =
        (static_cast<std::int64_t>(z) * dims_.y() + y) * static_cast<std::int64_t>(dims_.x()) + x;
    if (dense_) {
      return {cell_start_[static_cast<std::size_t>(key)],
              cell_start_[static_cast<std::size_t>(key) + 1]};
    }
    const auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
    if (it == keys_.end() || *it != key) return {0, 0};
    const std::size_t slot = static_cast<std::size_t>(it - keys_.begin());
    return {key_start_[slot], key_start_[slot + 1]};
  }

  std::vector<Eigen::Vector3d> points_;
  double cell_m_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero(), hi_ = Eigen::Vector3d::Zero();  // bounding box
  double reach_m_ = 0.0;
  std::vector<char> reach_;  // dense grids: per cell, whether a point lies within reach_m_
  Eigen::Array3i dims_ = Eigen::Array3i::Zero();
  std::vector<std::uint32_t> order_;  // point indices sorted by cell
  bool dense_ = true;
  std::vector<std::uint32_t> cell_start_;  // dense: CSR offsets per cell (size cells + 1)
  std::vector<std::int64_t> keys_;         // sparse: occupied cell keys, sorted
  std::vector<std::uint32_t> key_start_;   // sparse: offsets per occupied cell (+1)
};

/// A dense lookup table over a point set: for every cubic cell (of `cell_m`) within `reach_m`
/// of some point, the point nearest the cell's centre. Lookup(q) is then one array read: a
/// point *near* q (within about a cell of the nearest), not always the nearest. Meant for
/// point-to-plane ICP and for ranking SAC-IA samples, which do not need the exact neighbour;
/// fitness is measured with PointGrid::Nearest.
class NearTable {
 public:
  NearTable() = default;
  NearTable(const PointGrid& grid, double cell_m, double reach_m);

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
