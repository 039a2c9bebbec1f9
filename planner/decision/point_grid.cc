#include "planner/decision/point_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vantage::planner::decision {
namespace {

constexpr double kMaxCells = 2.0e6;

// Chessboard distance transform of a grid's occupancy, in place: d = 0 on occupied cells and
// the least max(|dx|, |dy|, |dz|) to one elsewhere, capped at 255. Two raster passes over the
// 26-neighbourhood with unit steps are exact for this metric (every neighbour is one step).
void ChessboardDistance(std::vector<std::uint8_t>& d, int nx, int ny, int nz) {
  auto at = [&](int x, int y, int z) -> std::uint8_t& {
    return d[(static_cast<size_t>(z) * ny + y) * nx + x];
  };
  auto relax = [&](int x, int y, int z, int sign) {
    std::uint8_t& here = at(x, y, z);
    if (here == 0) return;
    int best = here;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          // The causal half of the neighbourhood: earlier in this pass' raster order.
          const int order = (dz * 3 + dy) * 3 + dx;
          if (sign * order >= 0) continue;
          const int X = x + dx, Y = y + dy, Z = z + dz;
          if (X < 0 || Y < 0 || Z < 0 || X >= nx || Y >= ny || Z >= nz) continue;
          best = std::min(best, at(X, Y, Z) + 1);
        }
      }
    }
    here = static_cast<std::uint8_t>(best);
  };
  for (int z = 0; z < nz; ++z) {
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) relax(x, y, z, +1);
    }
  }
  for (int z = nz - 1; z >= 0; --z) {
    for (int y = ny - 1; y >= 0; --y) {
      for (int x = nx - 1; x >= 0; --x) relax(x, y, z, -1);
    }
  }
}

}  // namespace

GridShape ShapeGrid(const Eigen::Vector3d& extent, double cell_m, double max_cells) {
  GridShape shape;
  shape.cell_m = cell_m;
  auto cells_for = [&](double c) {
    return (std::floor(extent.x() / c) + 1) * (std::floor(extent.y() / c) + 1) *
           (std::floor(extent.z() / c) + 1);
  };
  while (cells_for(shape.cell_m) > max_cells) shape.cell_m *= 1.5;
  shape.inv_cell = 1.0 / shape.cell_m;
  shape.nx = static_cast<int>(std::floor(extent.x() * shape.inv_cell)) + 1;
  shape.ny = static_cast<int>(std::floor(extent.y() * shape.inv_cell)) + 1;
  shape.nz = static_cast<int>(std::floor(extent.z() * shape.inv_cell)) + 1;
  return shape;
}

PointGrid::PointGrid(const std::vector<Eigen::Vector3d>& points, double cell_m)
    : cell_m_(cell_m > 0.0 && std::isfinite(cell_m) ? cell_m : 1.0) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  std::vector<int> finite;
  finite.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    finite.push_back(static_cast<int>(i));
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  if (finite.empty()) return;
  const GridShape shape = ShapeGrid(hi - lo, cell_m_, kMaxCells);
  cell_m_ = shape.cell_m;
  inv_cell_ = shape.inv_cell;
  origin_ = lo;
  nx_ = shape.nx;
  ny_ = shape.ny;
  nz_ = shape.nz;
  const size_t cells = shape.cells();
  std::vector<std::int32_t> cell_of(finite.size());
  cell_start_.assign(cells + 1, 0);
  for (size_t j = 0; j < finite.size(); ++j) {
    const Eigen::Vector3d r = (points[finite[j]] - origin_) * inv_cell_;
    const int x = std::min(static_cast<int>(r.x()), nx_ - 1);
    const int y = std::min(static_cast<int>(r.y()), ny_ - 1);
    const int z = std::min(static_cast<int>(r.z()), nz_ - 1);
    cell_of[j] = (z * ny_ + y) * nx_ + x;
    ++cell_start_[cell_of[j] + 1];
  }
  empty_rings_.assign(cells, 255);
  for (size_t c = 0; c < cells; ++c) {
    if (cell_start_[c + 1] > 0) empty_rings_[c] = 0;
  }
  ChessboardDistance(empty_rings_, nx_, ny_, nz_);
  for (size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  sorted_.resize(finite.size());
  index_.resize(finite.size());
  // Points enter their cell in index order, so within a cell indices ascend.
  for (size_t j = 0; j < finite.size(); ++j) {
    const std::int32_t slot = fill[cell_of[j]]++;
    sorted_[slot] = points[finite[j]];
    index_[slot] = finite[j];
  }
}

// Calls visit(slot, d2) for candidate points shell by shell; `visit` returns the current
// squared search bound (it shrinks as better points are found).
template <typename Visit>
void PointGrid::Search(const Eigen::Vector3d& q, double radius_m, Visit&& visit) const {
  if (index_.empty() || !q.allFinite() || !(radius_m >= 0.0)) return;
  double bound2 = radius_m * radius_m;
  // Farther than the radius from the grid's box: nothing to find.
  const Eigen::Vector3d box_hi = origin_ + cell_m_ * Eigen::Vector3d(nx_, ny_, nz_);
  const Eigen::Vector3d outside =
      (origin_ - q).cwiseMax(q - box_hi).cwiseMax(Eigen::Vector3d::Zero());
  if (outside.squaredNorm() > bound2) return;
  // q is now within radius of the box, so its cell index is within max_ring of the grid.
  const double rings = std::min(std::ceil(radius_m * inv_cell_), 1.0e6);
  const int max_ring = static_cast<int>(rings) + 1;
  const Eigen::Vector3d r = (q - origin_) * inv_cell_;
  const int cx = static_cast<int>(std::floor(r.x()));
  const int cy = static_cast<int>(std::floor(r.y()));
  const int cz = static_cast<int>(std::floor(r.z()));
  // q's least distance to its own cell's faces, in cells: a cell `ring` shells away is at least
  // (ring − 1 + margin) cells from q.
  const Eigen::Vector3d f = r - Eigen::Vector3d(cx, cy, cz);
  const double margin = std::clamp(f.cwiseMin(Eigen::Vector3d::Ones() - f).minCoeff(), 0.0, 0.5);
  // Inside the grid, the shells nearer than the nearest non-empty cell hold nothing.
  int first_ring = 0;
  if (cx >= 0 && cy >= 0 && cz >= 0 && cx < nx_ && cy < ny_ && cz < nz_) {
    first_ring = empty_rings_[(static_cast<size_t>(cz) * ny_ + cy) * nx_ + cx];
  }
  for (int ring = first_ring; ring <= max_ring; ++ring) {
    // Any point in a cell `ring` shells away is at least (ring − 1)·cell from q.
    if (ring >= 1) {
      const double gap = (ring - 1 + margin) * cell_m_;
      if (gap * gap > bound2) break;
    }
    const int x0 = std::max(cx - ring, 0), x1 = std::min(cx + ring, nx_ - 1);
    const int y0 = std::max(cy - ring, 0), y1 = std::min(cy + ring, ny_ - 1);
    const int z0 = std::max(cz - ring, 0), z1 = std::min(cz + ring, nz_ - 1);
    if (x0 > x1 || y0 > y1 || z0 > z1) {
      // The shell lies wholly outside the box; later shells might not (q outside the box).
      continue;
    }
    for (int z = z0; z <= z1; ++z) {
      const bool z_face = z == cz - ring || z == cz + ring;
      for (int y = y0; y <= y1; ++y) {
        const bool yz_face = z_face || y == cy - ring || y == cy + ring;
        // On inner rows only the two end cells belong to the shell.
        const int step = yz_face ? 1 : std::max(2 * ring, 1);
        for (int x = yz_face ? x0 : cx - ring; x <= x1; x += step) {
          if (x < x0) continue;
          const int c = (z * ny_ + y) * nx_ + x;
          for (std::int32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s) {
            const double d2 = (sorted_[s] - q).squaredNorm();
            if (d2 <= bound2) bound2 = visit(s, d2);
          }
        }
      }
    }
  }
}

PointGrid::Hit PointGrid::Nearest(const Eigen::Vector3d& q, double radius_m,
                                  const std::uint8_t* mask) const {
  int best = -1;
  double best_d2 = radius_m * radius_m;
  Search(q, radius_m, [&](std::int32_t s, double d2) {
    const int original = index_[s];
    if (mask != nullptr && mask[original] == 0) return best_d2;
    if (best < 0 || d2 < best_d2 || (d2 == best_d2 && original < best)) {
      best_d2 = d2;
      best = original;
    }
    return best_d2;
  });
  if (best < 0) return {};
  return {best, std::sqrt(best_d2)};
}

std::uint64_t PointGrid::NearestPerBit(const Eigen::Vector3d& q, double radius_m,
                                       const std::uint64_t* bits, std::uint64_t want,
                                       double* best_d2) const {
  std::uint64_t found = 0;
  double bound2 = radius_m * radius_m;
  Search(q, radius_m, [&](std::int32_t s, double d2) {
    std::uint64_t b = bits[index_[s]] & want;
    bool better = false;
    for (; b != 0; b &= b - 1) {
      const int k = __builtin_ctzll(b);
      const std::uint64_t bit = std::uint64_t{1} << k;
      if ((found & bit) == 0 || d2 < best_d2[k]) {
        best_d2[k] = d2;
        found |= bit;
        better = true;
      }
    }
    // Once every mask has a point, a point farther than the worst of them improves none.
    if (better && found == want) {
      bound2 = 0.0;
      for (std::uint64_t f = found; f != 0; f &= f - 1) {
        bound2 = std::max(bound2, best_d2[__builtin_ctzll(f)]);
      }
    }
    return bound2;
  });
  return found;
}

bool PointGrid::AnyWithin(const Eigen::Vector3d& q, double radius_m) const {
  bool found = false;
  // A negative bound ends the search: no later point passes d² ≤ bound, no later shell the gap.
  Search(q, radius_m, [&](std::int32_t, double) {
    found = true;
    return -1.0;
  });
  return found;
}

int PointGrid::KNearest(const Eigen::Vector3d& q, double radius_m, int k, Hit* out) const {
  if (k <= 0) return 0;
  const double r2 = radius_m * radius_m;
  int count = 0;
  // `out` holds squared distances until the end.
  Search(q, radius_m, [&](std::int32_t s, double d2) {
    const int original = index_[s];
    auto before = [&](const Hit& h) {
      return d2 < h.distance_m || (d2 == h.distance_m && original < h.index);
    };
    if (count == k && !before(out[k - 1])) return out[k - 1].distance_m;
    int pos = count < k ? count++ : k - 1;
    while (pos > 0 && before(out[pos - 1])) {
      out[pos] = out[pos - 1];
      --pos;
    }
    out[pos] = {original, d2};
    return count == k ? out[k - 1].distance_m : r2;
  });
  for (int i = 0; i < count; ++i) out[i].distance_m = std::sqrt(out[i].distance_m);
  return count;
}

}  // namespace vantage::planner::decision
