#include "planner/perception/point_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace vantage::planner::perception {

PointGrid::PointGrid(std::vector<Eigen::Vector3d> points, double cell_m, double reach_m)
    : points_(std::move(points)), cell_m_(cell_m) {
  if (!(cell_m > 0.0)) throw std::invalid_argument("PointGrid: cell size must be > 0");
  if (points_.empty()) return;
  Eigen::Vector3d lo = points_.front(), hi = points_.front();
  for (const auto& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  origin_ = lo;
  lo_ = lo;
  hi_ = hi;
  const Eigen::Array3d extent = ((hi - lo) / cell_m_).array().floor() + 1.0;
  const Eigen::Array3d limited = extent.min(2.0e6);
  dims_ = limited.cast<int>();
  const double cells = limited.prod();
  dense_ = cells <= 4.0e6;

  std::vector<std::int64_t> key_of(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Array3i c = CellOf(points_[i]).min(dims_ - 1).max(0);
    key_of[i] = (static_cast<std::int64_t>(c.z()) * dims_.y() + c.y()) *
                    static_cast<std::int64_t>(dims_.x()) +
                c.x();
  }
  order_.resize(points_.size());
  std::iota(order_.begin(), order_.end(), 0u);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key_of[a] < key_of[b]; });
  if (dense_) {
    cell_start_.assign(static_cast<std::size_t>(cells) + 1, 0);
    for (const std::int64_t key : key_of) ++cell_start_[static_cast<std::size_t>(key) + 1];
    std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  } else {
    for (std::size_t k = 0; k < order_.size(); ++k) {
      const std::int64_t key = key_of[order_[k]];
      if (keys_.empty() || keys_.back() != key) {
        keys_.push_back(key);
        key_start_.push_back(static_cast<std::uint32_t>(k));
      }
    }
    key_start_.push_back(static_cast<std::uint32_t>(order_.size()));
  }
  if (reach_m > 0.0 && dense_) {
    // A cell is marked when its box comes within reach_m of a point: for each point, the
    // cells of the cube of half-size reach_m about it, tested by box distance.
    reach_m_ = reach_m;
    reach_.assign(static_cast<std::size_t>(cells), 0);
    const double r2 = reach_m * reach_m;
    const int span = static_cast<int>(std::ceil(reach_m / cell_m_)) + 1;
    for (const Eigen::Vector3d& p : points_) {
      const Eigen::Array3i c = CellOf(p).min(dims_ - 1).max(0);
      for (int z = std::max(c.z() - span, 0); z <= std::min(c.z() + span, dims_.z() - 1); ++z) {
        for (int y = std::max(c.y() - span, 0); y <= std::min(c.y() + span, dims_.y() - 1); ++y) {
          for (int x = std::max(c.x() - span, 0); x <= std::min(c.x() + span, dims_.x() - 1); ++x) {
            const std::size_t key = (static_cast<std::size_t>(z) * dims_.y() + y) * dims_.x() + x;
            if (reach_[key]) continue;
            const Eigen::Vector3d box_lo = origin_ + cell_m_ * Eigen::Vector3d(x, y, z);
            const Eigen::Vector3d box_hi = box_lo + Eigen::Vector3d::Constant(cell_m_);
            if ((p - p.cwiseMax(box_lo).cwiseMin(box_hi)).squaredNorm() <= r2) reach_[key] = 1;
          }
        }
      }
    }
  }
}

NearTable::NearTable(const PointGrid& grid, double cell_m, double reach_m) : cell_m_(cell_m) {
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
  for (int i = 0; i < grid.size(); ++i) {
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
