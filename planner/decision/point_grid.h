#pragma once
/// @file
/// A dense uniform grid over a fixed point set's bounding box for exact radius-bounded
/// nearest-neighbour queries, optionally restricted to a subset (a mask). Cells are searched in
/// growing cubic shells and the search stops once no unvisited cell can hold a closer point, so
/// a query costs a few cells when a neighbour is near and never leaves the box. Each cell also
/// knows its chessboard distance (in cells) to the nearest non-empty cell, so a query starts at
/// the first shell that can hold a point and one far from every point ends at once. The decision
/// step asks millions of such queries per action selection, so this is a small hand-written
/// structure instead of PCL's precompiled kd-tree (which opens an OpenMP region per query).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace vantage::planner::decision {

/// The cells of a uniform grid over a box with lower corner at its origin and the given
/// extent: the cell size (`cell_m`, grown by 1.5× until at most `max_cells` cells are needed)
/// and the cell counts per axis (floor(extent / cell) + 1).
struct GridShape {
  double cell_m = 1.0;
  double inv_cell = 1.0;
  int nx = 0, ny = 0, nz = 0;
  size_t cells() const { return static_cast<size_t>(nx) * ny * nz; }
};
GridShape ShapeGrid(const Eigen::Vector3d& extent, double cell_m, double max_cells = 2.0e6);

class PointGrid {
 public:
  struct Hit {
    int index = -1;  ///< into the points given to the constructor; −1 when nothing is in range
    double distance_m = 0.0;
  };

  PointGrid() = default;
  /// Indexes `points` (copied) in cubic cells of `cell_m` > 0 (grown if the box would need more
  /// than ~2 million cells). Non-finite points are left out.
  PointGrid(const std::vector<Eigen::Vector3d>& points, double cell_m);

  /// The nearest point within `radius_m` of `q`, considering only points i with mask[i] != 0
  /// when `mask` is not null. Ties go to the lower index.
  Hit Nearest(const Eigen::Vector3d& q, double radius_m, const std::uint8_t* mask = nullptr) const;

  /// Nearest for many masks at once: for every bit b set in `want`, the least squared distance
  /// within `radius_m` of `q` of a point i with bit b set in `bits[i]`, written to best_d2[b]
  /// (exactly Nearest(q, radius_m, mask_b).distance_m squared before the root). Returns the bits
  /// of `want` for which a point was found; best_d2 of the others is left unchanged.
  std::uint64_t NearestPerBit(const Eigen::Vector3d& q, double radius_m, const std::uint64_t* bits,
                              std::uint64_t want, double* best_d2) const;

  /// Whether any point lies within `radius_m` of `q` (Nearest(q, radius_m).index >= 0, but the
  /// search stops at the first such point).
  bool AnyWithin(const Eigen::Vector3d& q, double radius_m) const;

  /// Up to `k` nearest points within `radius_m`, nearest first (ties: lower index first),
  /// written to `out`; returns how many.
  int KNearest(const Eigen::Vector3d& q, double radius_m, int k, Hit* out) const;

  std::size_t size() const { return index_.size(); }
  double cell_m() const { return cell_m_; }

 private:
  template <typename Visit>
  void Search(const Eigen::Vector3d& q, double radius_m, Visit&& visit) const;

  double cell_m_ = 1.0;
  double inv_cell_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  ///< corner of cell (0, 0, 0)
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::int32_t> cell_start_;   ///< CSR: points of cell c are [start[c], start[c+1])
  std::vector<std::uint8_t> empty_rings_;  ///< per cell: shells around it holding no point (≤ 255)
  std::vector<Eigen::Vector3d> sorted_;    ///< points grouped by cell
  std::vector<int> index_;                 ///< original index of sorted_[i]
};

}  // namespace vantage::planner::decision
