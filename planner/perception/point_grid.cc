#include "planner/perception/point_grid.h"

#include <numeric>
#include <stdexcept>

namespace vantage::planner::perception {

PointGrid::PointGrid(std::vector<Eigen::Vector3d> points, double cell_m)
    : points_(std::move(points)), cell_m_(cell_m) {
  if (!(cell_m > 0.0)) throw std::invalid_argument("PointGrid: cell size must be > 0");
  if (points_.empty()) return;
  Eigen::Vector3d lo = points_.front(), hi = points_.front();
  for (const auto& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  origin_ = lo;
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
}

}  // namespace vantage::planner::perception
