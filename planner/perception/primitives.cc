#include "planner/perception/primitives.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "common/parallel.h"
#include "planner/perception/cloud_ops.h"

namespace vantage::planner {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

struct Model {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // sphere centre / point on cylinder axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // cylinder only
  double radius = 0.0;
};

struct Context {
  const std::vector<Eigen::Vector3d>& p;
  const std::vector<Eigen::Vector3d>& n;
  double z_max;
  double dist;
  double cos_normal;
};

// Whether point i lies on the bounded sphere's surface (or its flat top).
bool SphereInlier(const Context& c, const Model& m, std::size_t i) {
  const Eigen::Vector3d d = c.p[i] - m.center;
  const double len = d.norm();
  if (len > 1e-12 && std::abs(len - m.radius) < c.dist &&
      std::abs(c.n[i].dot(d)) / len > c.cos_normal) {
    return true;
  }
  // Flat top: the plane z = z_max cuts the sphere in a disc.
  const double dz = c.z_max - m.center.z();
  if (std::abs(c.p[i].z() - c.z_max) < c.dist && c.n[i].z() > c.cos_normal &&
      std::abs(dz) < m.radius) {
    const double disc = std::sqrt(m.radius * m.radius - dz * dz);
    return (c.p[i] - m.center).head<2>().norm() <= disc + c.dist;
  }
  return false;
}

bool CylinderInlier(const Context& c, const Model& m, std::size_t i) {
  const Eigen::Vector3d d = c.p[i] - m.center;
  const Eigen::Vector3d radial = d - d.dot(m.axis) * m.axis;
  const double rho = radial.norm();
  if (rho > 1e-12 && std::abs(rho - m.radius) < c.dist &&
      std::abs(c.n[i].dot(radial)) / rho > c.cos_normal) {
    return true;
  }
  // Flat top of an upright cylinder.
  if (std::abs(m.axis.z()) > std::cos(20.0 * kDegToRad) &&
      std::abs(c.p[i].z() - c.z_max) < c.dist && c.n[i].z() > c.cos_normal) {
    return rho <= m.radius + c.dist;
  }
  return false;
}

template <typename Inlier>
std::vector<int> Inliers(const Context& c, const Model& m, Inlier inlier) {
  std::vector<int> out;
  for (std::size_t i = 0; i < c.p.size(); ++i) {
    if (inlier(c, m, i)) out.push_back(static_cast<int>(i));
  }
  return out;
}

// Geometric circle fit (Gauss–Newton on |q − c| − r) from an algebraic (Kåsa) start.
bool FitCircle(const std::vector<Eigen::Vector2d>& q, Eigen::Vector2d* center, double* radius) {
  if (q.size() < 3) return false;
  Eigen::MatrixXd A(q.size(), 3);
  Eigen::VectorXd b(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    A.row(i) << 2.0 * q[i].x(), 2.0 * q[i].y(), 1.0;
    b(i) = q[i].squaredNorm();
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  Eigen::Vector2d c = s.head<2>();
  double r2 = s(2) + c.squaredNorm();
  if (!(r2 > 0.0)) return false;
  double r = std::sqrt(r2);
  for (int iter = 0; iter < 20; ++iter) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (const auto& qi : q) {
      const Eigen::Vector2d d = qi - c;
      const double len = std::max(d.norm(), 1e-12);
      const Eigen::Vector3d J(-d.x() / len, -d.y() / len, -1.0);
      const double res = len - r;
      JtJ += J * J.transpose();
      Jtr += J * res;
    }
    const Eigen::Vector3d step = JtJ.ldlt().solve(-Jtr);
    if (!step.allFinite()) break;
    c += step.head<2>();
    r += step(2);
    if (step.norm() < 1e-9) break;
  }
  if (!(r > 0.0) || !c.allFinite()) return false;
  *center = c;
  *radius = r;
  return true;
}

bool RefineCylinder(const Context& ctx, const std::vector<int>& inliers, Model* m) {
  if (inliers.size() < 6) return false;
  // The normals of a cylinder are perpendicular to its axis: the axis is the direction of least
  // normal spread.
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (const int i : inliers) M += ctx.n[i] * ctx.n[i].transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
  Eigen::Vector3d axis = eig.eigenvectors().col(0).normalized();
  if (axis.dot(m->axis) < 0.0) axis = -axis;
  const Eigen::Vector3d u = axis.unitOrthogonal();
  const Eigen::Vector3d v = axis.cross(u);
  std::vector<Eigen::Vector2d> q;
  q.reserve(inliers.size());
  for (const int i : inliers) {
    // Flat-top points are not on the mantle.
    const Eigen::Vector3d d = ctx.p[i] - m->center;
    const Eigen::Vector3d radial = d - d.dot(m->axis) * m->axis;
    if (radial.norm() > 1e-12 && std::abs(ctx.n[i].dot(radial.normalized())) > ctx.cos_normal) {
      q.emplace_back(ctx.p[i].dot(u), ctx.p[i].dot(v));
    }
  }
  Eigen::Vector2d c2;
  double r = 0.0;
  if (!FitCircle(q, &c2, &r)) return false;
  m->axis = axis;
  m->center = c2.x() * u + c2.y() * v;
  m->radius = r;
  return true;
}

bool RefineSphere(const Context& ctx, const std::vector<int>& inliers, Model* m) {
  if (inliers.size() < 6) return false;
  Eigen::Vector3d c = m->center;
  double r = m->radius;
  for (int iter = 0; iter < 20; ++iter) {
    Eigen::Matrix4d JtJ = Eigen::Matrix4d::Zero();
    Eigen::Vector4d Jtr = Eigen::Vector4d::Zero();
    for (const int i : inliers) {
      const Eigen::Vector3d d = ctx.p[i] - c;
      const double len = std::max(d.norm(), 1e-12);
      if (std::abs(ctx.n[i].dot(d)) / len <= ctx.cos_normal) continue;  // flat-top points
      Eigen::Vector4d J;
      J << -d / len, -1.0;
      JtJ += J * J.transpose();
      Jtr += J * (len - r);
    }
    const Eigen::Vector4d step = JtJ.ldlt().solve(-Jtr);
    if (!step.allFinite()) return false;
    c += step.head<3>();
    r += step(3);
    if (step.norm() < 1e-9) break;
  }
  if (!(r > 0.0)) return false;
  m->center = c;
  m->radius = r;
  return true;
}

struct Best {
  Model model;
  double fraction = 0.0;
  bool found = false;
};

template <typename Sample, typename Inlier, typename Refine>
Best Ransac(const Context& ctx, const PerceptionParams& params, std::mt19937_64& rng, Sample sample,
            Inlier inlier, Refine refine) {
  Best best;
  const std::size_t n = ctx.p.size();
  if (n < 6) return best;
  // The samples are drawn in sequence, scored in parallel, and the first best one wins: the
  // same model for any thread count.
  const int iterations = std::max(params.primitive_iterations, 0);
  std::vector<std::pair<std::size_t, std::size_t>> samples(static_cast<std::size_t>(iterations));
  for (auto& [i, j] : samples) {
    i = rng() % n;
    j = rng() % n;
  }
  std::vector<Model> models(samples.size());
  std::vector<std::size_t> support(samples.size(), 0);
  std::vector<char> valid(samples.size(), 0);
  common::ParallelFor(iterations, params.threads, [&](int it) {
    const auto [i, j] = samples[it];
    if (i == j) return;
    Model m;
    if (!sample(i, j, &m)) return;
    if (m.radius < params.primitive_min_radius_m || m.radius > params.primitive_max_radius_m) {
      return;
    }
    std::size_t count = 0;
    for (std::size_t k = 0; k < n; ++k) count += inlier(ctx, m, k) ? 1 : 0;
    models[it] = m;
    support[it] = count;
    valid[it] = 1;
  });
  std::size_t best_count = 0;
  for (int it = 0; it < iterations; ++it) {
    if (valid[it] && support[it] > best_count) {
      best_count = support[it];
      best.model = models[it];
      best.found = true;
    }
  }
  if (!best.found) return best;
  // Least-squares refinement on the inliers, twice (the inlier set moves with the model).
  for (int pass = 0; pass < 2; ++pass) {
    Model refined = best.model;
    if (!refine(ctx, Inliers(ctx, best.model, inlier), &refined)) break;
    if (refined.radius < params.primitive_min_radius_m ||
        refined.radius > params.primitive_max_radius_m ||
        std::abs(refined.axis.z()) < std::cos(params.primitive_max_axis_tilt_deg * kDegToRad)) {
      break;  // (a sphere's axis stays +z)
    }
    const std::size_t count = Inliers(ctx, refined, inlier).size();
    if (count + n / 100 < best_count) break;  // refinement must not lose support
    best.model = refined;
    best_count = count;
  }
  best.fraction = static_cast<double>(best_count) / static_cast<double>(n);
  return best;
}

}  // namespace

PrimitiveFit FitObstaclePrimitive(const std::vector<Eigen::Vector3d>& points_W,
                                  const std::vector<Eigen::Vector3d>& normals_W, double table_z_m,
                                  const PerceptionParams& params, std::uint64_t seed) {
  PrimitiveFit fit;
  if (points_W.empty()) return fit;
  double z_max = -std::numeric_limits<double>::infinity();
  for (const auto& p : points_W) z_max = std::max(z_max, p.z());
  const double z_min = std::min(table_z_m, z_max);
  const Context ctx{points_W, normals_W, z_max, params.primitive_distance_m,
                    std::cos(params.primitive_normal_deg * kDegToRad)};
  std::mt19937_64 rng(seed);
  const double max_tilt_cos = std::cos(params.primitive_max_axis_tilt_deg * kDegToRad);

  // Sphere from two oriented points: the centre lies at c = p_i − r·n_i and |p_j − c| = r.
  const auto sample_sphere = [&](std::size_t i, std::size_t j, Model* m) {
    const Eigen::Vector3d d = points_W[j] - points_W[i];
    const double dn = d.dot(normals_W[i]);
    if (dn > -1e-9) return false;
    m->radius = -d.squaredNorm() / (2.0 * dn);
    m->center = points_W[i] - m->radius * normals_W[i];
    return true;
  };
  // Cylinder from two oriented points: axis ⟂ both normals; the centre is where the two normal
  // lines meet in the plane perpendicular to the axis.
  const auto sample_cylinder = [&](std::size_t i, std::size_t j, Model* m) {
    Eigen::Vector3d axis = normals_W[i].cross(normals_W[j]);
    if (axis.norm() < 0.1) return false;  // normals nearly parallel: axis undetermined
    axis.normalize();
    if (std::abs(axis.z()) < max_tilt_cos) return false;  // only upright cylinders (params.h)
    const Eigen::Vector3d u = axis.unitOrthogonal();
    const Eigen::Vector3d v = axis.cross(u);
    const Eigen::Vector2d pi(points_W[i].dot(u), points_W[i].dot(v));
    const Eigen::Vector2d pj(points_W[j].dot(u), points_W[j].dot(v));
    const Eigen::Vector2d ni = Eigen::Vector2d(normals_W[i].dot(u), normals_W[i].dot(v));
    const Eigen::Vector2d nj = Eigen::Vector2d(normals_W[j].dot(u), normals_W[j].dot(v));
    // pi − s·ni = pj − t·nj
    Eigen::Matrix2d A;
    A << -ni, nj;
    if (std::abs(A.determinant()) < 1e-9) return false;
    const Eigen::Vector2d st = A.inverse() * (pj - pi);
    if (st(0) <= 0.0 || st(1) <= 0.0) return false;  // normals must point away from the axis
    const Eigen::Vector2d c2 = pi - st(0) * ni;
    m->axis = axis.z() < 0.0 ? -axis : axis;
    m->center = c2.x() * u + c2.y() * v;
    m->radius = 0.5 * ((pi - c2).norm() + (pj - c2).norm());
    return true;
  };

  // The footprint's minimum-area rectangle: the box fallback, and the bound on the radius a
  // curved fit may claim (a fragment cannot support a primitive much wider than itself).
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(points_W.size());
  for (const auto& p : points_W) xy.push_back(p.head<2>());
  const perception::Rectangle2d rect = perception::MinAreaRectangle(xy);
  PerceptionParams bounded = params;
  if (params.primitive_max_radius_per_width > 0.0) {
    const double width = 2.0 * std::max(rect.half_extents.x(), rect.half_extents.y());
    bounded.primitive_max_radius_m =
        std::min(params.primitive_max_radius_m, params.primitive_max_radius_per_width * width);
  }
  const Best sphere = Ransac(ctx, bounded, rng, sample_sphere, SphereInlier, RefineSphere);
  const Best cylinder = Ransac(ctx, bounded, rng, sample_cylinder, CylinderInlier, RefineCylinder);
  fit.sphere_inlier_fraction = sphere.found ? sphere.fraction : 0.0;
  fit.cylinder_inlier_fraction = cylinder.found ? cylinder.fraction : 0.0;

  const double threshold = params.primitive_min_inlier_fraction;
  ObstaclePrimitive& out = fit.primitive;
  out.z_min_m = z_min;
  out.z_max_m = z_max;
  if (sphere.found && sphere.fraction >= threshold && sphere.fraction >= cylinder.fraction) {
    out.kind = ObstaclePrimitive::Kind::kSphere;
    out.center_W = sphere.model.center;
    out.radius_m = sphere.model.radius;
    return fit;
  }
  if (cylinder.found && cylinder.fraction >= threshold) {
    out.kind = ObstaclePrimitive::Kind::kCylinder;
    out.axis_W = cylinder.model.axis;
    out.radius_m = cylinder.model.radius;
    // The reported axis point: at mid-slab height when the axis is not horizontal.
    const Eigen::Vector3d& c = cylinder.model.center;
    const Eigen::Vector3d& a = cylinder.model.axis;
    const double z_mid = 0.5 * (z_min + z_max);
    out.center_W = std::abs(a.z()) > 1e-6 ? Eigen::Vector3d(c + (z_mid - c.z()) / a.z() * a) : c;
    return fit;
  }
  // Oriented box from the table to the top: the minimum-area rectangle of the footprint.
  out.kind = ObstaclePrimitive::Kind::kBox;
  out.X_WB = Eigen::Isometry3d::Identity();
  out.X_WB.linear() =
      Eigen::AngleAxisd(rect.angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.X_WB.translation() = Eigen::Vector3d(rect.center.x(), rect.center.y(), 0.5 * (z_min + z_max));
  out.half_extents_m =
      Eigen::Vector3d(rect.half_extents.x(), rect.half_extents.y(), 0.5 * (z_max - z_min));
  return fit;
}

}  // namespace vantage::planner
