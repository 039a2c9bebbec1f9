#include "planner/perception/near_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vantage::planner::perception {

NearTable::NearTable(const common::PointGrid& grid, double cell_m, double reach_m)
    : cell_m_(cell_m) {
  if (!(cell_m > 0.0)) throw std::invalid_argument("NearTable: cell size must be > 0");
  if (grid.size() == 0) return;
  Eigen::Vector3d lo = grid.points().front(), hi = lo;
  for (const auto& p : grid.points()) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo -= Eigen::Vector3d::Constant(reach_m);
  hi += Eigen::Vector3d::Constant(reach_m);
  origin_ = lo;
  const Eigen::Array3d extent = ((hi - lo) / cell_m).array().ceil().max(1.0);
  if (extent.prod() > 2.0e7) throw std::invalid_argument("NearTable: too many cells");
  dims_ = extent.cast<int>();
  index_.assign(static_cast<std::size_t>(extent.prod()), -1);
  // Splat every point into the cells whose centre lies within reach of it, keeping the
  // nearest point per cell (ties: the lower index, so the table does not depend on order).
  std::vector<float> best(index_.size(), std::numeric_limits<float>::infinity());
  const int span = static_cast<int>(std::ceil(reach_m / cell_m)) + 1;
  const double r2 = reach_m * reach_m;
  for (int i = 0; i < static_cast<int>(grid.size()); ++i) {
    const Eigen::Vector3d& p = grid.points()[i];
    const Eigen::Array3i c = ((p - origin_) / cell_m).array().floor().cast<int>();
    for (int z = std::max(c.z() - span, 0); z <= std::min(c.z() + span, dims_.z() - 1); ++z) {
      for (int y = std::max(c.y() - span, 0); y <= std::min(c.y() + span, dims_.y() - 1); ++y) {
        const double dy = origin_.y() + cell_m * (y + 0.5) - p.y();
        const double dz = origin_.z() + cell_m * (z + 0.5) - p.z();
        if (r2 - dy * dy - dz * dz < 0.0) continue;  // the row misses the sphere
        // The whole span: the test below decides, and a short branch-free row costs less
        // than finding its chord.
        const int x_lo = std::max(c.x() - span, 0);
        const int x_hi = std::min(c.x() + span, dims_.x() - 1);
        // (centre − p).squaredNorm() term by term in Eigen's order, (x² + y²) + z², with the
        // row's y and z terms computed once; the update without branches (which point a cell
        // keeps is noise to a branch predictor).
        const double dy2 = dy * dy;
        const double dz2 = dz * dz;
        const std::size_t row = (static_cast<std::size_t>(z) * dims_.y() + y) * dims_.x();
        float* const best_row = best.data() + row;
        std::int32_t* const index_row = index_.data() + row;
        for (int x = x_lo; x <= x_hi; ++x) {
          const double dx = origin_.x() + cell_m * (x + 0.5) - p.x();
          const double d2 = (dx * dx + dy2) + dz2;
          const float f2 =
              d2 <= r2 ? static_cast<float>(d2) : std::numeric_limits<float>::infinity();
          const bool nearer = f2 < best_row[x];
          best_row[x] = nearer ? f2 : best_row[x];
          index_row[x] = nearer ? i : index_row[x];
        }
      }
    }
  }
}

}  // namespace vantage::planner::perception
