#include "sim/objects/symmetry.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace vantage::sim {
namespace {

// An orthonormal basis (u, v) of the plane perpendicular to unit a.
std::pair<Eigen::Vector3d, Eigen::Vector3d> PlaneBasis(const Eigen::Vector3d& a) {
  Eigen::Vector3d u =
      a.cross(std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  u.normalize();
  return {u, a.cross(u)};
}

}  // namespace

Axis FitRevolutionAxis(const std::vector<Eigen::Vector3d>& points_O,
                       const Eigen::Vector3d& direction) {
  const Eigen::Vector3d a = direction.normalized();
  const auto [u, v] = PlaneBasis(a);
  constexpr double kSlice_m = 0.005;
  std::vector<Eigen::Vector2d> q(points_O.size());
  std::vector<long> slice(points_O.size());
  for (std::size_t i = 0; i < points_O.size(); ++i) {
    q[i] = Eigen::Vector2d(points_O[i].dot(u), points_O[i].dot(v));
    slice[i] = std::lround(std::floor(points_O[i].dot(a) / kSlice_m));
  }
  std::vector<bool> use(points_O.size(), true);
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int round = 0; round < 3; ++round) {
    // Per slice: means of q and |q|²; then 2c·(q − q̄) = |q|² − mean|q|² in least squares.
    std::map<long, std::pair<Eigen::Vector3d, int>> sums;  // (q̄x, q̄y, mean|q|²), count
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (!use[i]) continue;
      auto [it, inserted] = sums.try_emplace(slice[i], Eigen::Vector3d::Zero(), 0);
      auto& s = it->second;
      s.first += Eigen::Vector3d(q[i].x(), q[i].y(), q[i].squaredNorm());
      ++s.second;
    }
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (!use[i]) continue;
      const auto& s = sums[slice[i]];
      if (s.second < 3) continue;
      const Eigen::Vector3d mean = s.first / s.second;
      const Eigen::Vector2d d = q[i] - mean.head<2>();
      const double rhs = q[i].squaredNorm() - mean.z();
      A += 2.0 * d * d.transpose();
      b += d * rhs;
    }
    if (std::abs(A.determinant()) < 1e-18) break;
    c = A.ldlt().solve(b);
    // Drop the points farthest from their slice's median radius (a handle, a spout).
    std::map<long, std::vector<double>> radii;
    for (std::size_t i = 0; i < q.size(); ++i) radii[slice[i]].push_back((q[i] - c).norm());
    std::map<long, double> median;
    for (auto& [k, r] : radii) {
      std::nth_element(r.begin(), r.begin() + static_cast<long>(r.size() / 2), r.end());
      median[k] = r[r.size() / 2];
    }
    std::vector<double> dev(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
      dev[i] = std::abs((q[i] - c).norm() - median[slice[i]]);
    }
    std::vector<double> sorted = dev;
    std::sort(sorted.begin(), sorted.end());
    const double cut = std::max(0.002, 3.0 * sorted[sorted.size() / 2]);
    for (std::size_t i = 0; i < q.size(); ++i) use[i] = dev[i] <= cut;
  }
  // Refine on the outline: per 5° sector about c, the point farthest from the axis. A body of
  // revolution's outline is a circle about its axis whatever its profile, whereas the slices of
  // a nearly flat shape (a plate) are discs that pin the centre down poorly. Sectors whose
  // outline stands out (a handle) are dropped, twice.
  constexpr int kSectors = 72;
  for (int round = 0; round < 3; ++round) {
    std::vector<int> far(kSectors, -1);
    std::vector<double> far_r(kSectors, -1.0);
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Eigen::Vector2d d = q[i] - c;
      const double r = d.norm();
      if (r < 1e-9) continue;
      const double angle = std::atan2(d.y(), d.x()) + std::numbers::pi;
      const int k =
          std::min(kSectors - 1, static_cast<int>(angle / (2 * std::numbers::pi) * kSectors));
      if (r > far_r[k]) {
        far_r[k] = r;
        far[k] = static_cast<int>(i);
      }
    }
    std::vector<double> radii;
    for (int k = 0; k < kSectors; ++k) {
      if (far[k] >= 0) radii.push_back(far_r[k]);
    }
    if (radii.size() < kSectors / 2) break;
    std::nth_element(radii.begin(), radii.begin() + static_cast<long>(radii.size() / 2),
                     radii.end());
    const double median = radii[radii.size() / 2];
    std::vector<double> devs;
    for (int k = 0; k < kSectors; ++k) {
      if (far[k] >= 0) devs.push_back(std::abs(far_r[k] - median));
    }
    std::nth_element(devs.begin(), devs.begin() + static_cast<long>(devs.size() / 2), devs.end());
    const double cut = std::max(0.002, 3.0 * devs[devs.size() / 2]);
    // Kåsa circle fit: x² + y² = 2c·p + k, least squares.
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    int used = 0;
    for (int k = 0; k < kSectors; ++k) {
      if (far[k] < 0 || std::abs(far_r[k] - median) > cut) continue;
      const Eigen::Vector2d& p = q[static_cast<std::size_t>(far[k])];
      const Eigen::Vector3d row(2.0 * p.x(), 2.0 * p.y(), 1.0);
      A += row * row.transpose();
      b += row * p.squaredNorm();
      ++used;
    }
    if (used < kSectors / 2 || std::abs(A.determinant()) < 1e-30) break;
    const Eigen::Vector3d x = A.ldlt().solve(b);
    const Eigen::Vector2d next(x.x(), x.y());
    const bool converged = (next - c).norm() < 1e-6;
    c = next;
    if (converged) break;
  }
  Axis axis;
  axis.axis_O = a;
  axis.point_O = c.x() * u + c.y() * v;
  return axis;
}

std::vector<bool> InvariantPoints(const std::vector<Eigen::Vector3d>& points_O,
                                  const common::PointGrid& surface, const Axis& axis, int order,
                                  double tol_m) {
  std::vector<double> angles;
  int allowed_misses = 0;
  if (order >= 2) {
    for (int k = 1; k < order; ++k) angles.push_back(2.0 * std::numbers::pi * k / order);
  } else {
    // Angles at least 8° away from every multiple of 360°/n for n = 2 … 8, so that an n-fold
    // shape (a box, a hexagonal prism) does not pass for a body of revolution.
    for (const double deg : kRevolutionTestAngles_deg)
      angles.push_back(deg * std::numbers::pi / 180);
    allowed_misses = 1;
  }
  std::vector<Eigen::Matrix3d> rotations;
  for (const double th : angles) {
    rotations.push_back(Eigen::AngleAxisd(th, axis.axis_O.normalized()).toRotationMatrix());
  }
  std::vector<bool> invariant(points_O.size());
  for (std::size_t i = 0; i < points_O.size(); ++i) {
    int misses = 0;
    for (const Eigen::Matrix3d& R : rotations) {
      const Eigen::Vector3d p = axis.point_O + R * (points_O[i] - axis.point_O);
      if (!surface.AnyWithin(p, tol_m)) ++misses;
      if (misses > allowed_misses) break;
    }
    invariant[i] = misses <= allowed_misses;
  }
  return invariant;
}

std::vector<bool> SmoothFlags(const std::vector<Eigen::Vector3d>& points_O,
                              const std::vector<bool>& flags, double radius_m) {
  // A grid of the flagged points and one of all points: count both within the radius.
  std::vector<Eigen::Vector3d> flagged;
  for (std::size_t i = 0; i < points_O.size(); ++i) {
    if (flags[i]) flagged.push_back(points_O[i]);
  }
  const common::PointGrid all_grid(points_O, radius_m);
  const common::PointGrid flagged_grid(flagged, radius_m);
  std::vector<bool> out(points_O.size());
  for (std::size_t i = 0; i < points_O.size(); ++i) {
    const int total = all_grid.CountWithin(points_O[i], radius_m);
    const int yes = flagged_grid.CountWithin(points_O[i], radius_m);
    out[i] = 2 * yes > total || (2 * yes == total && flags[i]);
  }
  return out;
}

DetectedSymmetry DetectSymmetry(const std::vector<Eigen::Vector3d>& points_O,
                                const common::PointGrid& surface, double tol_m,
                                double min_revolution_fraction) {
  if (points_O.size() < 10) return DetectedSymmetry{};
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points_O) mean += p;
  mean /= static_cast<double>(points_O.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points_O) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  std::vector<Eigen::Vector3d> directions{Eigen::Vector3d::UnitZ()};
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d d = eig.eigenvectors().col(k).normalized();
    // One sign per direction, deterministically.
    if (d.z() < 0.0 || (d.z() == 0.0 && (d.y() < 0.0 || (d.y() == 0.0 && d.x() < 0.0)))) d = -d;
    if (std::abs(d.z()) > 1.0 - 1e-3) continue;  // the z axis is already a candidate
    directions.push_back(d);
  }
  const auto fraction = [](const std::vector<bool>& flags) {
    return static_cast<double>(std::count(flags.begin(), flags.end(), true)) /
           static_cast<double>(flags.size());
  };
  std::vector<Axis> axes;
  for (const Eigen::Vector3d& d : directions) axes.push_back(FitRevolutionAxis(points_O, d));
  // Revolution: the z axis (first candidate) wins unless another is clearly better (by 1% of the
  // points): meshes come z up, and near-ties between nearly equal axes should not pick a tilted
  // one.
  DetectedSymmetry revolution;
  std::vector<bool> revolution_flags;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    std::vector<bool> flags = InvariantPoints(points_O, surface, axes[k], 0, tol_m);
    const double f = fraction(flags);
    if (k == 0 || f > revolution.invariant_fraction + 0.01) {
      revolution.invariant_fraction = f;
      revolution.axis = axes[k];
      revolution_flags = std::move(flags);
    }
  }
  revolution.type = planner::SymmetryType::kRevolution;
  // The points that are not invariant under revolution (a handle, two side handles) may still
  // repeat n-fold about the same axis.
  const auto rest_order = [&] {
    std::vector<Eigen::Vector3d> rest;
    for (std::size_t i = 0; i < points_O.size(); ++i) {
      if (!revolution_flags[i]) rest.push_back(points_O[i]);
    }
    if (rest.size() < 10) return 0;
    for (int n = kMaxNFoldOrder; n >= 2; --n) {
      if (fraction(InvariantPoints(rest, surface, revolution.axis, n, tol_m)) >= 0.8) return n;
    }
    return 0;
  };
  if (revolution.invariant_fraction >= kClearRevolutionFraction) {
    revolution.rest_order = rest_order();
    return revolution;
  }
  // n-fold: the largest order n ≤ 8 under which nearly all points are invariant, on any axis.
  DetectedSymmetry nfold;
  for (int n = kMaxNFoldOrder; n >= 2 && nfold.type == planner::SymmetryType::kNone; --n) {
    for (const Axis& axis : axes) {
      const double f = fraction(InvariantPoints(points_O, surface, axis, n, tol_m));
      if (f >= kNFoldFraction) {
        nfold.type = planner::SymmetryType::kNFold;
        nfold.order = n;
        nfold.axis = axis;
        nfold.invariant_fraction = f;
        break;
      }
    }
  }
  // A box's faces hold large invariant patches under revolution (the disc inscribed in a square
  // face), but its n-fold symmetry explains clearly more points.
  if (nfold.type == planner::SymmetryType::kNFold &&
      nfold.invariant_fraction > revolution.invariant_fraction + 0.05) {
    return nfold;
  }
  if (revolution.invariant_fraction >= min_revolution_fraction) {
    revolution.rest_order = rest_order();
    return revolution;
  }
  if (nfold.type == planner::SymmetryType::kNFold) return nfold;
  DetectedSymmetry none = revolution;
  none.type = planner::SymmetryType::kNone;
  return none;
}

}  // namespace vantage::sim
