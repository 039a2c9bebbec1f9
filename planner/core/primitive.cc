#include "planner/core/primitive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vantage::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A closed interval of ray parameters; empty when lo > hi.
struct Interval {
  double lo = -kInf;
  double hi = kInf;
  bool empty() const { return !(lo <= hi); }
};

Interval Intersect(const Interval& a, const Interval& b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

// The t for which o + t·d lies between the two horizontal planes z_min ≤ z ≤ z_max.
Interval SlabInterval(double o, double d, double lo, double hi) {
  if (d == 0.0) {
    if (o >= lo && o <= hi) return {};
    return {kInf, -kInf};
  }
  double t0 = (lo - o) / d;
  double t1 = (hi - o) / d;
  if (t0 > t1) std::swap(t0, t1);
  return {t0, t1};
}

// Roots of a t² + b t + c ≤ 0 with a > 0 as an interval; empty when the discriminant is negative.
Interval QuadraticInterval(double a, double b, double c) {
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return {kInf, -kInf};
  const double sq = std::sqrt(disc);
  // Numerically stable roots (no cancellation between -b and sq).
  const double q = -0.5 * (b + std::copysign(sq, b));
  double t0 = q / a;
  double t1 = q != 0.0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  return {t0, t1};
}

// The t at which o + t·d lies inside the primitive (ignoring [0, t_max]).
Interval RayInterval(const ObstaclePrimitive& primitive, const Eigen::Vector3d& o,
                     const Eigen::Vector3d& d) {
  switch (primitive.kind) {
    case ObstaclePrimitive::Kind::kSphere: {
      const Eigen::Vector3d oc = o - primitive.center_W;
      const double r = primitive.radius_m;
      const Interval ball =
          QuadraticInterval(d.squaredNorm(), 2.0 * oc.dot(d), oc.squaredNorm() - r * r);
      return Intersect(ball, SlabInterval(o.z(), d.z(), primitive.z_min_m, primitive.z_max_m));
    }
    case ObstaclePrimitive::Kind::kCylinder: {
      const Eigen::Vector3d axis = primitive.axis_W.normalized();
      const Eigen::Vector3d oc = o - primitive.center_W;
      // Components perpendicular to the axis.
      const Eigen::Vector3d d_perp = d - d.dot(axis) * axis;
      const Eigen::Vector3d oc_perp = oc - oc.dot(axis) * axis;
      const double r = primitive.radius_m;
      const double a = d_perp.squaredNorm();
      const double c = oc_perp.squaredNorm() - r * r;
      Interval tube;
      if (a == 0.0) {
        // Parallel to the axis: inside the tube for every t or for none.
        tube = c <= 0.0 ? Interval{} : Interval{kInf, -kInf};
      } else {
        tube = QuadraticInterval(a, 2.0 * oc_perp.dot(d_perp), c);
      }
      return Intersect(tube, SlabInterval(o.z(), d.z(), primitive.z_min_m, primitive.z_max_m));
    }
    case ObstaclePrimitive::Kind::kBox: {
      const Eigen::Isometry3d X_BW = primitive.X_WB.inverse();
      const Eigen::Vector3d o_B = X_BW * o;
      const Eigen::Vector3d d_B = X_BW.linear() * d;
      Interval box;
      for (int i = 0; i < 3; ++i) {
        const double h = primitive.half_extents_m[i];
        box = Intersect(box, SlabInterval(o_B[i], d_B[i], -h, h));
        if (box.empty()) break;
      }
      return box;
    }
  }
  return {kInf, -kInf};
}

}  // namespace

bool Contains(const ObstaclePrimitive& primitive, const Eigen::Vector3d& p_W) {
  switch (primitive.kind) {
    case ObstaclePrimitive::Kind::kSphere:
      return p_W.z() >= primitive.z_min_m && p_W.z() <= primitive.z_max_m &&
             (p_W - primitive.center_W).squaredNorm() <= primitive.radius_m * primitive.radius_m;
    case ObstaclePrimitive::Kind::kCylinder: {
      if (p_W.z() < primitive.z_min_m || p_W.z() > primitive.z_max_m) return false;
      const Eigen::Vector3d axis = primitive.axis_W.normalized();
      const Eigen::Vector3d v = p_W - primitive.center_W;
      return (v - v.dot(axis) * axis).squaredNorm() <= primitive.radius_m * primitive.radius_m;
    }
    case ObstaclePrimitive::Kind::kBox: {
      const Eigen::Vector3d p_B = primitive.X_WB.inverse() * p_W;
      return (p_B.array().abs() <= primitive.half_extents_m.array()).all();
    }
  }
  return false;
}

std::optional<double> IntersectRay(const ObstaclePrimitive& primitive,
                                   const Eigen::Vector3d& origin_W,
                                   const Eigen::Vector3d& direction_W, double t_max) {
  if (!(t_max >= 0.0)) return std::nullopt;
  if (direction_W.squaredNorm() == 0.0) {
    if (Contains(primitive, origin_W)) return 0.0;
    return std::nullopt;
  }
  const Interval hit = Intersect(RayInterval(primitive, origin_W, direction_W), {0.0, t_max});
  if (hit.empty()) return std::nullopt;
  return hit.lo;
}

}  // namespace vantage::planner
