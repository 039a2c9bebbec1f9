#include "common/point_grid.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vantage::common {
namespace {

// Grids of more cells than this are stored sparse (occupied cells only).
constexpr double kMaxDenseCells = 4.0e6;
// Cells per axis at the most (a far-flung point set at a fine cell).
constexpr double kMaxCellsPerAxis = 2.0e6;

// Chessboard distance transform of a grid's occupancy, in place: d = 0 on occupied cells and
// the least max(|dx|, |dy|, |dz|) to one elsewhere, capped at 255. Two raster passes over the
// 26-neighbourhood with unit steps are exact for this metric (every neighbour is one step).
void ChessboardDistance(std::vector<std::uint8_t>& d, int nx, int ny, int nz) {
  auto at = [&](int x, int y, int z) -> std::uint8_t& {
    return d[(static_cast<std::size_t>(z) * ny + y) * nx + x];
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

std::string Number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Cells per axis a query's coordinates are pulled to, at most, outside the grid (keeps every
// cell index far inside an int).
constexpr double kFarCells = 1 << 24;

}  // namespace

GridShape ShapeGrid(const Eigen::Vector3d& extent, double cell_m, double max_cells) {
  if (!std::isfinite(cell_m) || !(cell_m >= kMinGridCellM)) {
    throw std::invalid_argument("grid cell_m = " + Number(cell_m) +
                                " m: must be finite and at least " + Number(kMinGridCellM) + " m");
  }
  if (!extent.allFinite() || (extent.array() < 0.0).any()) {
    throw std::invalid_argument("grid extent (" + Number(extent.x()) + ", " + Number(extent.y()) +
                                ", " + Number(extent.z()) + ") m: must be finite and non-negative");
  }
  if (!(max_cells >= 1.0)) {
    throw std::invalid_argument("grid max_cells = " + Number(max_cells) + ": must be at least 1");
  }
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

PointGrid::PointGrid(std::vector<Eigen::Vector3d> points, double cell_m, PointGridOptions options)
    : points_(std::move(points)),
      cell_m_(cell_m > 0.0 && std::isfinite(cell_m) ? std::max(cell_m, kMinGridCellM) : 1.0) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  std::vector<int> finite;
  finite.reserve(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite()) continue;
    finite.push_back(static_cast<int>(i));
    lo = lo.cwiseMin(points_[i]);
    hi = hi.cwiseMax(points_[i]);
  }
  if (finite.empty()) return;
  // Points ±1e308 apart: their span is infinite and no cell count is finite.
  if (!(hi - lo).allFinite()) {
    throw std::invalid_argument("PointGrid: the points' extent (" + Number(hi.x() - lo.x()) + ", " +
                                Number(hi.y() - lo.y()) + ", " + Number(hi.z() - lo.z()) +
                                ") m is more than a double holds");
  }
  origin_ = lo;
  double cells = 0.0;
  if (options.max_cells > 0.0) {
    const GridShape shape = ShapeGrid(hi - lo, cell_m_, options.max_cells);
    cell_m_ = shape.cell_m;
    dims_ = Eigen::Array3i(shape.nx, shape.ny, shape.nz);
    cells = static_cast<double>(shape.cells());
  } else {
    // The given cell, unless an axis would need more than kMaxCellsPerAxis cells (a point set
    // kilometres wide at a millimetre cell): then grown until none does.
    Eigen::Array3d extent = ((hi - lo) / cell_m_).array().floor() + 1.0;
    while (extent.maxCoeff() > kMaxCellsPerAxis) {
      cell_m_ *= 1.5;
      extent = ((hi - lo) / cell_m_).array().floor() + 1.0;
    }
    dims_ = extent.cast<int>();
    cells = extent.prod();
  }
  dense_ = cells <= kMaxDenseCells;

  // Each point's cell, as a key z·ny·nx + y·nx + x.
  std::vector<std::int64_t> key_of(finite.size());
  for (std::size_t j = 0; j < finite.size(); ++j) {
    const Eigen::Array3i c = CellOf(points_[finite[j]]).min(dims_ - 1).max(0);
    key_of[j] = (static_cast<std::int64_t>(c.z()) * dims_.y() + c.y()) *
                    static_cast<std::int64_t>(dims_.x()) +
                c.x();
  }
  // Points grouped by cell; within a cell indices ascend (a stable order).
  std::vector<std::int32_t> order(finite.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int32_t a, std::int32_t b) { return key_of[a] < key_of[b]; });
  sorted_.resize(finite.size());
  index_.resize(finite.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted_[k] = points_[finite[order[k]]];
    index_[k] = finite[order[k]];
  }
  if (dense_) {
    const auto n = static_cast<std::size_t>(cells);
    cell_start_.assign(n + 1, 0);
    for (const std::int64_t key : key_of) ++cell_start_[static_cast<std::size_t>(key) + 1];
    if (options.empty_shells) {
      empty_rings_.assign(n, 255);
      for (std::size_t c = 0; c < n; ++c) {
        if (cell_start_[c + 1] > 0) empty_rings_[c] = 0;
      }
      ChessboardDistance(empty_rings_, dims_.x(), dims_.y(), dims_.z());
    }
    std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  } else {
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::int64_t key = key_of[order[k]];
      if (keys_.empty() || keys_.back() != key) {
        keys_.push_back(key);
        key_start_.push_back(static_cast<std::int32_t>(k));
      }
    }
    key_start_.push_back(static_cast<std::int32_t>(order.size()));
  }
  if (options.reach_m > 0.0 && dense_) {
    // A cell is marked when its box comes within reach_m of a point: for each point, the
    // cells of the cube of half-size reach_m about it, tested by box distance.
    reach_m_ = options.reach_m;
    reach_.assign(static_cast<std::size_t>(cells), 0);
    const double r2 = reach_m_ * reach_m_;
    const int span = static_cast<int>(std::ceil(reach_m_ / cell_m_)) + 1;
    for (const Eigen::Vector3d& p : sorted_) {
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

Eigen::Array3i PointGrid::CellOf(const Eigen::Vector3d& p) const {
  const Eigen::Array3d f = ((p - origin_) / cell_m_).array().floor();
  // Clamp far-away queries to a range that cannot overflow int (and holds every cell); a NaN
  // coordinate goes to the low end, so a box with one holds no cell.
  Eigen::Array3i cell;
  for (int a = 0; a < 3; ++a) {
    cell[a] = f[a] >= -1.0e7 ? static_cast<int>(std::min(f[a], 1.0e7)) : -10000000;
  }
  return cell;
}

std::pair<std::int32_t, std::int32_t> PointGrid::CellRange(int x, int y, int z) const {
  const std::int64_t key =
      (static_cast<std::int64_t>(z) * dims_.y() + y) * static_cast<std::int64_t>(dims_.x()) + x;
  if (dense_) {
    return {cell_start_[static_cast<std::size_t>(key)],
            cell_start_[static_cast<std::size_t>(key) + 1]};
  }
  const auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
  if (it == keys_.end() || *it != key) return {0, 0};
  const auto slot = static_cast<std::size_t>(it - keys_.begin());
  return {key_start_[slot], key_start_[slot + 1]};
}

template <typename Visit>
void PointGrid::Search(const Eigen::Vector3d& q, double radius_m, Visit&& visit) const {
  if (sorted_.empty() || !q.allFinite() || !(radius_m >= 0.0)) return;
  double bound2 = radius_m * radius_m;
  // Farther than the radius from the grid's box: nothing to find.
  const Eigen::Vector3d box_hi = origin_ + cell_m_ * dims_.cast<double>().matrix();
  const Eigen::Vector3d outside =
      (origin_ - q).cwiseMax(q - box_hi).cwiseMax(Eigen::Vector3d::Zero());
  if (outside.squaredNorm() > bound2) return;
  // q's cell coordinates, each pulled to within kFarCells cells of the grid: that moves q
  // towards the box along each axis without entering it, so its distance to every grid point
  // only shrinks and the shell bounds below stay lower bounds for q, while the cell indices stay
  // far inside an int (a query 1e12 m from a grid of 1e-4 m cells overflowed them).
  const int nx = dims_.x(), ny = dims_.y(), nz = dims_.z();
  const Eigen::Vector3d r =
      ((q - origin_) / cell_m_)
          .cwiseMax(Eigen::Vector3d::Constant(-kFarCells))
          .cwiseMin(dims_.cast<double>().matrix() + Eigen::Vector3d::Constant(kFarCells));
  const int cx = static_cast<int>(std::floor(r.x()));
  const int cy = static_cast<int>(std::floor(r.y()));
  const int cz = static_cast<int>(std::floor(r.z()));
  // No shell past the one through the grid's farthest cell holds a cell; the radius may end the
  // search sooner. (A fixed cap on the shells missed points of a long grid.)
  const int last_ring = std::max({cx, nx - 1 - cx, cy, ny - 1 - cy, cz, nz - 1 - cz});
  const int max_ring = static_cast<int>(
      std::min(std::ceil(radius_m / cell_m_) + 1.0, static_cast<double>(last_ring)));
  const bool inside = cx >= 0 && cy >= 0 && cz >= 0 && cx < nx && cy < ny && cz < nz;
  const std::size_t own = inside ? (static_cast<std::size_t>(cz) * ny + cy) * nx + cx : 0;
  // No point within reach of q's cell: none within a radius up to the reach.
  if (inside && !reach_.empty() && radius_m <= reach_m_ && !reach_[own]) return;
  // q's least distance to its own cell's faces, in cells: a cell `ring` shells away is at least
  // (ring − 1 + margin) cells from q.
  const Eigen::Vector3d f = r - Eigen::Vector3d(cx, cy, cz);
  const double margin = std::clamp(f.cwiseMin(Eigen::Vector3d::Ones() - f).minCoeff(), 0.0, 0.5);
  // The shells nearer than the nearest non-empty cell hold nothing; from outside the grid, those
  // nearer than its box hold no cell.
  int first_ring = std::max({-cx, cx - (nx - 1), -cy, cy - (ny - 1), -cz, cz - (nz - 1), 0});
  if (inside && !empty_rings_.empty()) first_ring = empty_rings_[own];
  for (int ring = first_ring; ring <= max_ring; ++ring) {
    // Any point in a cell `ring` shells away is at least (ring − 1 + margin)·cell from q.
    if (ring >= 1) {
      const double gap = (ring - 1 + margin) * cell_m_;
      if (gap * gap > bound2) break;
    }
    const int x0 = std::max(cx - ring, 0), x1 = std::min(cx + ring, nx - 1);
    const int y0 = std::max(cy - ring, 0), y1 = std::min(cy + ring, ny - 1);
    const int z0 = std::max(cz - ring, 0), z1 = std::min(cz + ring, nz - 1);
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
          const auto [begin, end] = CellRange(x, y, z);
          for (std::int32_t s = begin; s < end; ++s) {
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

int PointGrid::CountWithin(const Eigen::Vector3d& q, double radius_m) const {
  int count = 0;
  const double r2 = radius_m * radius_m;
  Search(q, radius_m, [&](std::int32_t, double) {
    ++count;
    return r2;
  });
  return count;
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

bool PointGrid::AnyInBox(const Eigen::Isometry3d& X_GB, const Eigen::Vector3d& lo,
                         const Eigen::Vector3d& hi) const {
  // The box's axis-aligned bounds in G, then each point there tested in the box's frame.
  Eigen::Vector3d g_lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d g_hi = -g_lo;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                                 (c & 4) ? hi.z() : lo.z());
    const Eigen::Vector3d p_G = X_GB * corner;
    g_lo = g_lo.cwiseMin(p_G);
    g_hi = g_hi.cwiseMax(p_G);
  }
  const Eigen::Isometry3d X_BG = X_GB.inverse();
  bool any = false;
  ForEachInCells(g_lo, g_hi, [&](std::int32_t s) {
    const Eigen::Vector3d p_B = X_BG * sorted_[s];
    any = (p_B.array() >= lo.array()).all() && (p_B.array() <= hi.array()).all();
    return any;
  });
  return any;
}

}  // namespace vantage::common
