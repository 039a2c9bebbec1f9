#include "planner/perception/cloud_ops.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "common/parallel.h"
#include "common/point_grid.h"

namespace vantage::planner::perception {
namespace {

// A voxel's integer coordinates. The double is clamped before the conversion: a point at 1e30 m
// (or a tiny voxel) made the former cast to int64 overflow, which is undefined behaviour. 2^52
// voxels from the origin is beyond any cloud a sensor gives; points beyond share the edge voxel.
std::int64_t VoxelIndex(double coordinate_m, double voxel_m) {
  constexpr double kLimit = 4503599627370496.0;  // 2^52
  return static_cast<std::int64_t>(std::clamp(std::floor(coordinate_m / voxel_m), -kLimit, kLimit));
}

// Voxel keys sorted, with the points of each voxel contiguous: (key, index) pairs, ordered by
// (z, y, x) voxel coordinates. The key packs the coordinates relative to the cloud's lowest
// voxel into 21 bits each when the cloud spans fewer than 2^21 voxels per axis (8 km at 4 mm),
// as every scene does; a wider cloud is ranked by its (z, y, x) triples instead, in the same order.
// Either way distinct voxels keep distinct keys (a fixed 2^20 span let a cloud 2 km across at
// 4 mm wrap around and merge voxels metres apart).
std::vector<std::pair<std::int64_t, int>> SortedVoxelKeys(
    const std::vector<Eigen::Vector3d>& points, double voxel_m) {
  if (!(voxel_m > 0.0) || !std::isfinite(voxel_m)) {
    throw std::invalid_argument("voxel filter: voxel_m must be finite and > 0");
  }
  const std::size_t n = points.size();
  std::vector<std::array<std::int64_t, 3>> cells(n);
  std::array<std::int64_t, 3> lo{}, hi{};
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      // NaN compares false: it lands in voxel 0 rather than converting undefinedly.
      const double v = std::isnan(points[i][a]) ? 0.0 : points[i][a];
      cells[i][static_cast<std::size_t>(a)] = VoxelIndex(v, voxel_m);
    }
    for (std::size_t a = 0; a < 3; ++a) {
      lo[a] = i == 0 ? cells[i][a] : std::min(lo[a], cells[i][a]);
      hi[a] = i == 0 ? cells[i][a] : std::max(hi[a], cells[i][a]);
    }
  }
  constexpr std::int64_t kBits = 21;
  constexpr std::int64_t kSpan = std::int64_t{1} << kBits;
  const bool packed =
      n == 0 || (hi[0] - lo[0] < kSpan && hi[1] - lo[1] < kSpan && hi[2] - lo[2] < kSpan);
  std::vector<std::pair<std::int64_t, int>> keys;
  keys.reserve(n);
  if (packed) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t x = cells[i][0] - lo[0], y = cells[i][1] - lo[1], z = cells[i][2] - lo[2];
      keys.emplace_back((z << (2 * kBits)) | (y << kBits) | x, static_cast<int>(i));
    }
    std::sort(keys.begin(), keys.end());
    return keys;
  }
  // Wide clouds: sort indices by (z, y, x, index), then number the distinct voxels in order.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& ca = cells[static_cast<std::size_t>(a)];
    const auto& cb = cells[static_cast<std::size_t>(b)];
    if (ca[2] != cb[2]) return ca[2] < cb[2];
    if (ca[1] != cb[1]) return ca[1] < cb[1];
    if (ca[0] != cb[0]) return ca[0] < cb[0];
    return a < b;
  });
  std::int64_t rank = -1;
  for (std::size_t k = 0; k < n; ++k) {
    if (k == 0 ||
        cells[static_cast<std::size_t>(order[k])] != cells[static_cast<std::size_t>(order[k - 1])])
      ++rank;
    keys.emplace_back(rank, order[k]);
  }
  return keys;
}

}  // namespace

std::vector<Eigen::Vector3d> VoxelCentroids(const std::vector<Eigen::Vector3d>& points,
                                            double voxel_m) {
  if (voxel_m <= 0.0) return points;
  const auto keys = SortedVoxelKeys(points, voxel_m);
  std::vector<Eigen::Vector3d> out;
  for (std::size_t a = 0; a < keys.size();) {
    std::size_t b = a;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    while (b < keys.size() && keys[b].first == keys[a].first) sum += points[keys[b++].second];
    out.push_back(sum / static_cast<double>(b - a));
    a = b;
  }
  return out;
}

std::vector<int> VoxelRepresentatives(const std::vector<Eigen::Vector3d>& points, double voxel_m) {
  std::vector<int> out;
  if (voxel_m <= 0.0) {
    out.resize(points.size());
    std::iota(out.begin(), out.end(), 0);
    return out;
  }
  const auto keys = SortedVoxelKeys(points, voxel_m);
  for (std::size_t a = 0; a < keys.size();) {
    std::size_t b = a;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    while (b < keys.size() && keys[b].first == keys[a].first) sum += points[keys[b++].second];
    const Eigen::Vector3d centroid = sum / static_cast<double>(b - a);
    int best = keys[a].second;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t k = a; k < b; ++k) {
      const double d2 = (points[keys[k].second] - centroid).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = keys[k].second;
      }
    }
    out.push_back(best);
    a = b;
  }
  return out;
}

std::vector<Eigen::Vector3d> EstimateNormals(const std::vector<Eigen::Vector3d>& points,
                                             double radius_m,
                                             const std::vector<Eigen::Vector3d>& viewpoints,
                                             std::vector<double>* surface_variation, int threads) {
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::UnitZ());
  if (surface_variation != nullptr) surface_variation->assign(points.size(), 0.0);
  if (points.empty()) return normals;
  const common::PointGrid grid(points, radius_m);
  // Blocks of points per task: one point is too little work to hand out alone.
  constexpr std::size_t kBlock = 256;
  const int blocks = static_cast<int>((points.size() + kBlock - 1) / kBlock);
  common::ParallelFor(blocks, threads, [&](int block) {
    const std::size_t end = std::min(points.size(), (static_cast<std::size_t>(block) + 1) * kBlock);
    for (std::size_t i = static_cast<std::size_t>(block) * kBlock; i < end; ++i) {
      const Eigen::Vector3d& view = viewpoints.size() == 1 ? viewpoints[0] : viewpoints[i];
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
      int count = 0;
      grid.ForEachWithin(points[i], radius_m, [&](int j, double) {
        const Eigen::Vector3d d = points[j] - points[i];  // centred on p_i for precision
        sum += d;
        outer += d * d.transpose();
        ++count;
      });
      Eigen::Vector3d n;
      if (count < 3) {
        n = (view - points[i]).normalized();
      } else {
        const Eigen::Vector3d mean = sum / count;
        const Eigen::Matrix3d cov = outer / count - mean * mean.transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
        eig.computeDirect(cov);
        n = eig.eigenvectors().col(0).normalized();
        const double total = eig.eigenvalues().sum();
        if (surface_variation != nullptr && total > 0.0) {
          (*surface_variation)[i] = std::max(0.0, eig.eigenvalues()(0)) / total;
        }
      }
      if (n.dot(view - points[i]) < 0.0) n = -n;
      if (!n.allFinite()) n = Eigen::Vector3d::UnitZ();
      normals[i] = n;
    }
  });
  return normals;
}

Eigen::Vector4d FitPlane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(std::max<std::size_t>(points.size(), 1));
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d n = eig.eigenvectors().col(0).normalized();
  return Eigen::Vector4d(n.x(), n.y(), n.z(), -n.dot(mean));
}

std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 1e-12) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 1e-12) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

double SignedDistanceToConvexPolygon(const std::vector<Eigen::Vector2d>& hull,
                                     const Eigen::Vector2d& q) {
  if (hull.empty()) return std::numeric_limits<double>::infinity();
  if (hull.size() == 1) return (q - hull[0]).norm();
  double max_signed = -std::numeric_limits<double>::infinity();
  double min_edge = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d e = b - a;
    const Eigen::Vector2d outward(e.y(), -e.x());
    max_signed = std::max(max_signed, outward.normalized().dot(q - a));
    const double t = std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    min_edge = std::min(min_edge, (a + t * e - q).norm());
  }
  return max_signed <= 0.0 ? -min_edge : min_edge;
}

Rectangle2d MinAreaRectangle(const std::vector<Eigen::Vector2d>& points) {
  Rectangle2d best;
  const std::vector<Eigen::Vector2d> hull = ConvexHull(points);
  if (hull.empty()) return best;
  if (hull.size() == 1) {
    best.center = hull[0];
    return best;
  }
  double best_area = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d e = (hull[(i + 1) % hull.size()] - hull[i]).normalized();
    const Eigen::Vector2d f(-e.y(), e.x());
    double lo_e = std::numeric_limits<double>::infinity(), hi_e = -lo_e, lo_f = lo_e, hi_f = -lo_e;
    for (const auto& p : hull) {
      lo_e = std::min(lo_e, p.dot(e));
      hi_e = std::max(hi_e, p.dot(e));
      lo_f = std::min(lo_f, p.dot(f));
      hi_f = std::max(hi_f, p.dot(f));
    }
    const double area = (hi_e - lo_e) * (hi_f - lo_f);
    if (area < best_area - 1e-15) {
      best_area = area;
      best.angle_rad = std::atan2(e.y(), e.x());
      best.center = 0.5 * (lo_e + hi_e) * e + 0.5 * (lo_f + hi_f) * f;
      best.half_extents = Eigen::Vector2d(0.5 * (hi_e - lo_e), 0.5 * (hi_f - lo_f));
    }
  }
  return best;
}

}  // namespace vantage::planner::perception
