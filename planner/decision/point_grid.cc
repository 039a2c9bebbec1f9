#include "planner/decision/point_grid.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vantage::planner::decision {
namespace {

// 21 bits per axis, offset so that negative cells pack too.
constexpr std::int64_t kOffset = 1 << 20;

std::int64_t Pack(std::int64_t x, std::int64_t y, std::int64_t z) {
  return ((x + kOffset) << 42) | ((y + kOffset) << 21) | (z + kOffset);
}

std::uint64_t Hash(std::int64_t key) {
  std::uint64_t h = static_cast<std::uint64_t>(key);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  return h;
}

std::int64_t Cell(double v, double inv_cell) {
  const double c = std::floor(v * inv_cell);
  return static_cast<std::int64_t>(std::clamp(c, -double(kOffset - 2), double(kOffset - 2)));
}

}  // namespace

PointGrid::PointGrid(const std::vector<Eigen::Vector3d>& points, double cell_m)
    : cell_m_(cell_m > 0.0 ? cell_m : 1.0), inv_cell_(1.0 / cell_m_) {
  std::vector<std::int64_t> keys(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) keys[i] = KeyOf(points[i]);
  index_.resize(points.size());
  std::iota(index_.begin(), index_.end(), 0);
  std::stable_sort(index_.begin(), index_.end(), [&](int a, int b) { return keys[a] < keys[b]; });
  sorted_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) sorted_[i] = points[index_[i]];

  std::size_t cells = 0;
  for (std::size_t i = 0; i < index_.size(); ++i) {
    if (i == 0 || keys[index_[i]] != keys[index_[i - 1]]) ++cells;
  }
  std::size_t size = 16;
  while (size < 2 * cells) size *= 2;
  table_.assign(size, Bucket{});
  mask_ = size - 1;
  for (std::size_t i = 0; i < index_.size();) {
    const std::int64_t key = keys[index_[i]];
    std::size_t j = i;
    while (j < index_.size() && keys[index_[j]] == key) ++j;
    std::uint64_t slot = Hash(key) & mask_;
    while (table_[slot].end != table_[slot].begin) slot = (slot + 1) & mask_;
    table_[slot] = {key, static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)};
    i = j;
  }
}

std::int64_t PointGrid::KeyOf(const Eigen::Vector3d& p) const {
  return Pack(Cell(p.x(), inv_cell_), Cell(p.y(), inv_cell_), Cell(p.z(), inv_cell_));
}

const PointGrid::Bucket* PointGrid::Find(std::int64_t key) const {
  if (table_.empty()) return nullptr;
  std::uint64_t slot = Hash(key) & mask_;
  while (true) {
    const Bucket& b = table_[slot];
    if (b.end == b.begin) return nullptr;
    if (b.key == key) return &b;
    slot = (slot + 1) & mask_;
  }
}

template <typename Visit>
void PointGrid::ForEachNear(const Eigen::Vector3d& q, Visit&& visit) const {
  if (!q.allFinite()) return;
  const std::int64_t cx = Cell(q.x(), inv_cell_);
  const std::int64_t cy = Cell(q.y(), inv_cell_);
  const std::int64_t cz = Cell(q.z(), inv_cell_);
  for (std::int64_t dx = -1; dx <= 1; ++dx) {
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dz = -1; dz <= 1; ++dz) {
        const Bucket* b = Find(Pack(cx + dx, cy + dy, cz + dz));
        if (b == nullptr) continue;
        for (std::int32_t i = b->begin; i < b->end; ++i) visit(i);
      }
    }
  }
}

PointGrid::Hit PointGrid::Nearest(const Eigen::Vector3d& q, double radius_m,
                                  const std::uint8_t* mask) const {
  const double r = std::min(radius_m, cell_m_);
  double best_d2 = r * r;
  int best = -1;
  ForEachNear(q, [&](std::int32_t i) {
    const int original = index_[i];
    if (mask != nullptr && mask[original] == 0) return;
    const double d2 = (sorted_[i] - q).squaredNorm();
    if (d2 < best_d2 || (d2 == best_d2 && (best < 0 || original < best))) {
      best_d2 = d2;
      best = original;
    }
  });
  if (best < 0) return {};
  return {best, std::sqrt(best_d2)};
}

int PointGrid::KNearest(const Eigen::Vector3d& q, double radius_m, int k, Hit* out) const {
  if (k <= 0) return 0;
  const double r = std::min(radius_m, cell_m_);
  const double r2 = r * r;
  int count = 0;
  // `out` doubles as a sorted buffer of squared distances until the end.
  ForEachNear(q, [&](std::int32_t i) {
    const double d2 = (sorted_[i] - q).squaredNorm();
    if (d2 > r2) return;
    const int original = index_[i];
    auto before = [&](const Hit& h) {
      return d2 < h.distance_m || (d2 == h.distance_m && original < h.index);
    };
    if (count == k && !before(out[k - 1])) return;
    int pos = count < k ? count++ : k - 1;
    while (pos > 0 && before(out[pos - 1])) {
      out[pos] = out[pos - 1];
      --pos;
    }
    out[pos] = {original, d2};
  });
  for (int i = 0; i < count; ++i) out[i].distance_m = std::sqrt(out[i].distance_m);
  return count;
}

}  // namespace vantage::planner::decision
