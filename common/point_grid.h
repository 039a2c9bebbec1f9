#pragma once
/// @file
/// The one spatial index over a fixed point set: a uniform grid of cubic cells over the points'
/// bounding box, with exact searches (radius visits, nearest within a radius with or without a
/// mask, k nearest, nearest per bit, any within, count within, any in a box). Cells are searched
/// in growing cubic shells and a search stops once no unvisited cell can hold a closer point;
/// optionally each cell of a dense grid also knows its chessboard distance (in cells) to the
/// nearest non-empty cell, so a query starts at the first shell that can hold a point and one
/// far from every point ends at once. Perception (clustering, normals, FPFH, ICP fitness), the
/// decision step (millions of queries per action selection) and the object-database tools all use
/// it: a small hand-written structure instead of PCL's precompiled kd-tree, which opens an OpenMP
/// region per query.
///
/// Every search's answer is a function of the point set alone (ties go to the lower index), not
/// of the cell size; only ForEachWithin's visiting order (cells in z, y, x order, then indices
/// ascending) depends on the cells, so its callers that sum floating-point values keep one cell
/// size.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace vantage::common {

/// The least cell length a grid takes (1 nm, below any sensor's resolution): the inverse of a
/// cell and the cell counts stay finite.
inline constexpr double kMinGridCellM = 1e-9;

/// The cells of a uniform grid over a box with lower corner at its origin and the given
/// extent: the cell size (`cell_m`, grown by 1.5× until at most `max_cells` cells are needed)
/// and the cell counts per axis (floor(extent / cell) + 1).
struct GridShape {
  double cell_m = 1.0;
  double inv_cell = 1.0;
  int nx = 0, ny = 0, nz = 0;
  std::size_t cells() const { return static_cast<std::size_t>(nx) * ny * nz; }
};
/// @throws std::invalid_argument when `cell_m` is not finite or below kMinGridCellM, `extent`
/// is not finite and non-negative, or `max_cells` is below 1 (each would make the cell counts
/// infinite or NaN, or the growth loop endless).
GridShape ShapeGrid(const Eigen::Vector3d& extent, double cell_m, double max_cells = 2.0e6);

/// How a PointGrid lays out its cells.
struct PointGridOptions {
  /// > 0: grow the cell by 1.5× until a dense grid of at most this many cells covers the points
  /// (for callers that make only the exact searches, whose answers do not depend on the cell).
  /// 0: keep `cell_m` (unless an axis would need more than 2 million cells); a grid that would
  /// need more than 4 million cells is then stored sparse (occupied cells only, found by binary
  /// search).
  double max_cells = 0.0;
  /// > 0 (dense grids): also mark the cells that have a point within reach_m of some place in
  /// them, so that a search with a radius ≤ reach_m ends at once elsewhere (exact; costs one
  /// pass over the points' neighbourhoods, for grids that are queried many times).
  double reach_m = 0.0;
  /// Dense grids: also keep, per cell, the chessboard distance (in cells) to the nearest
  /// occupied cell, so that a search from empty space starts at the first shell that can hold
  /// a point (two passes over the cells: for grids queried many times).
  bool empty_shells = false;
};

/// The layout for exact searches asked many times (the decision step's grids): cells grown
/// until at most 2 million cover the points, with the empty-shell distances.
inline constexpr PointGridOptions kManyQueries{
    .max_cells = 2.0e6, .reach_m = 0.0, .empty_shells = true};

class PointGrid {
 public:
  struct Hit {
    int index = -1;  ///< into the points given to the constructor; −1 when nothing is in range
    double distance_m = 0.0;
  };

  PointGrid() = default;
  /// Indexes `points` in cubic cells of `cell_m` (a non-positive or non-finite size means 1 m; a
  /// positive one below kMinGridCellM means kMinGridCellM). Non-finite points are kept in
  /// points() but never found.
  /// @throws std::invalid_argument when the finite points span more than a double holds
  /// (coordinates near ±1.8e308 of both signs): no grid covers them.
  PointGrid(std::vector<Eigen::Vector3d> points, double cell_m, PointGridOptions options = {});

  /// The points as given to the constructor, in their order.
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  std::size_t size() const { return points_.size(); }
  double cell_m() const { return cell_m_; }

  /// Calls f(index, squared_distance) for every point within `radius_m` of q, cell by cell (z,
  /// then y, then x) and by ascending index within a cell.
  template <typename F>
  void ForEachWithin(const Eigen::Vector3d& q, double radius_m, F&& f) const {
    if (!q.allFinite() || !(radius_m >= 0.0)) return;
    const double r2 = radius_m * radius_m;
    ForEachInCells(q - Eigen::Vector3d::Constant(radius_m), q + Eigen::Vector3d::Constant(radius_m),
                   [&](std::int32_t s) {
                     const double d2 = (sorted_[s] - q).squaredNorm();
                     if (d2 <= r2) f(index_[s], d2);
                     return false;
                   });
  }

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

  /// The number of points within `radius_m` of `q`.
  int CountWithin(const Eigen::Vector3d& q, double radius_m) const;

  /// Up to `k` nearest points within `radius_m`, nearest first (ties: lower index first),
  /// written to `out`; returns how many.
  int KNearest(const Eigen::Vector3d& q, double radius_m, int k, Hit* out) const;

  /// Whether any point lies inside the box {X_GB·p_B : lo ≤ p_B ≤ hi} (X_GB maps the box's
  /// coordinates into the grid's frame G).
  bool AnyInBox(const Eigen::Isometry3d& X_GB, const Eigen::Vector3d& lo,
                const Eigen::Vector3d& hi) const;

 private:
  Eigen::Array3i CellOf(const Eigen::Vector3d& p) const;
  std::pair<std::int32_t, std::int32_t> CellRange(int x, int y, int z) const;
  // Calls visit(slot) for the points of every cell overlapping the box [lo, hi], in z, y, x
  // order; stops when visit returns true.
  template <typename Visit>
  void ForEachInCells(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit&& visit) const {
    if (sorted_.empty()) return;
    const Eigen::Array3i a = CellOf(lo).max(0);
    const Eigen::Array3i b = CellOf(hi).min(dims_ - 1);
    for (int z = a.z(); z <= b.z(); ++z) {
      for (int y = a.y(); y <= b.y(); ++y) {
        for (int x = a.x(); x <= b.x(); ++x) {
          const auto [begin, end] = CellRange(x, y, z);
          for (std::int32_t s = begin; s < end; ++s) {
            if (visit(s)) return;
          }
        }
      }
    }
  }
  // Calls visit(slot, d2) for candidate points shell by shell; `visit` returns the current
  // squared search bound (it shrinks as better points are found).
  template <typename Visit>
  void Search(const Eigen::Vector3d& q, double radius_m, Visit&& visit) const;

  std::vector<Eigen::Vector3d> points_;  ///< as given
  double cell_m_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  ///< corner of cell (0, 0, 0)
  Eigen::Array3i dims_ = Eigen::Array3i::Zero();
  bool dense_ = true;
  std::vector<std::int32_t> cell_start_;   ///< dense: points of cell c are [start[c], start[c+1])
  std::vector<std::int64_t> keys_;         ///< sparse: occupied cell keys, ascending
  std::vector<std::int32_t> key_start_;    ///< sparse: offsets per occupied cell (+1)
  std::vector<std::uint8_t> empty_rings_;  ///< empty_shells: shells about a cell holding no point
  double reach_m_ = 0.0;
  std::vector<std::uint8_t> reach_;      ///< dense, reach_m > 0: a point within reach of the cell
  std::vector<Eigen::Vector3d> sorted_;  ///< finite points grouped by cell
  std::vector<int> index_;               ///< original index of sorted_[i]
};

}  // namespace vantage::common
