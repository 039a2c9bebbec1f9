#include "planner/core/primitive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace vantage::planner {
namespace {

ObstaclePrimitive Sphere(const Eigen::Vector3d& c, double r, double z_min, double z_max) {
  ObstaclePrimitive p;
  p.kind = ObstaclePrimitive::Kind::kSphere;
  p.center_W = c;
  p.radius_m = r;
  p.z_min_m = z_min;
  p.z_max_m = z_max;
  return p;
}

ObstaclePrimitive Cylinder(const Eigen::Vector3d& c, const Eigen::Vector3d& axis, double r,
                           double z_min, double z_max) {
  ObstaclePrimitive p;
  p.kind = ObstaclePrimitive::Kind::kCylinder;
  p.center_W = c;
  p.axis_W = axis;
  p.radius_m = r;
  p.z_min_m = z_min;
  p.z_max_m = z_max;
  return p;
}

ObstaclePrimitive Box(const Eigen::Vector3d& t, double yaw, const Eigen::Vector3d& half) {
  ObstaclePrimitive p;
  p.kind = ObstaclePrimitive::Kind::kBox;
  p.X_WB = Eigen::Isometry3d::Identity();
  p.X_WB.translation() = t;
  p.X_WB.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.half_extents_m = half;
  return p;
}

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

// Tolerances: the answers below are exact in real arithmetic; 1e-12 covers double rounding in
// the quadratic and the box transform.
constexpr double kTol = 1e-12;

TEST(SphereRay, HitsAtTheNearSurface) {
  const auto s = Sphere({0, 0, 0}, 1.0, -10, 10);
  EXPECT_NEAR(*IntersectRay(s, {-3, 0, 0}, kX, 10.0), 2.0, kTol);
  // t is in units of the direction's length.
  EXPECT_NEAR(*IntersectRay(s, {-3, 0, 0}, 2.0 * kX, 10.0), 1.0, kTol);
  // Tangent ray grazes at (0, 1, 0).
  EXPECT_NEAR(*IntersectRay(s, {-3, 1, 0}, kX, 10.0), 3.0, kTol);
  EXPECT_FALSE(IntersectRay(s, {-3, 1.5, 0}, kX, 10.0));
  // The segment ends before the sphere.
  EXPECT_FALSE(IntersectRay(s, {-3, 0, 0}, kX, 1.5));
  // Pointing away.
  EXPECT_FALSE(IntersectRay(s, {-3, 0, 0}, -kX, 10.0));
  // Starting inside hits at 0.
  EXPECT_EQ(*IntersectRay(s, {0.2, 0.1, 0}, kX, 10.0), 0.0);
}

TEST(SphereRay, IsCutByTheTwoPlanes) {
  const auto s = Sphere({0, 0, 0}, 1.0, -0.5, 0.5);
  // From above: the top plane z = 0.5 is met before the sphere's pole.
  EXPECT_NEAR(*IntersectRay(s, {0, 0, 3}, -kZ, 10.0), 2.5, kTol);
  // A horizontal ray above the slab misses although it crosses the ball.
  EXPECT_FALSE(IntersectRay(s, {-3, 0, 0.7}, kX, 10.0));
  EXPECT_TRUE(Contains(s, {0, 0, 0.4}));
  EXPECT_FALSE(Contains(s, {0, 0, 0.8}));
  EXPECT_TRUE(Contains(s, {0, 0, 0.5}));  // boundary counts as inside
}

TEST(CylinderRay, VerticalAxisWithCaps) {
  const auto c = Cylinder({1, 2, 0}, kZ, 0.5, 0.0, 1.0);
  EXPECT_NEAR(*IntersectRay(c, {1, -1, 0.5}, kY, 10.0), 2.5, kTol);
  EXPECT_NEAR(*IntersectRay(c, {1, 2, 3}, -kZ, 10.0), 2.0, kTol);
  EXPECT_FALSE(IntersectRay(c, {1, -1, 1.5}, kY, 10.0));
  // Diagonal ray: enters the tube at y = 1.5 where z = 0.5 is inside the slab.
  EXPECT_NEAR(*IntersectRay(c, {1, 0, -1}, Eigen::Vector3d(0, 1, 1), 10.0), 1.5, kTol);
  // Diagonal ray entering through the bottom cap: tube from t = 1.5, slab from t = 2.
  EXPECT_NEAR(*IntersectRay(c, {1, 0, -2}, Eigen::Vector3d(0, 1, 1), 10.0), 2.0, kTol);
  // Along the axis from below: inside the tube throughout, enters at the bottom plane.
  EXPECT_NEAR(*IntersectRay(c, {1, 2, -2}, kZ, 10.0), 2.0, kTol);
  // Parallel to the axis outside the radius: never.
  EXPECT_FALSE(IntersectRay(c, {1.6, 2, -2}, kZ, 10.0));
  EXPECT_TRUE(Contains(c, {1.3, 2.3, 0.9}));
  EXPECT_FALSE(Contains(c, {1.4, 2.4, 0.5}));  // 0.566 from the axis
  EXPECT_FALSE(Contains(c, {1, 2, 1.1}));
}

TEST(CylinderRay, LyingAxis) {
  // A lying can: axis x through (0, 0, 0.5), radius 0.25; the slab [0, 1] does not cut it.
  const auto c = Cylinder({0, 0, 0.5}, 2.0 * kX, 0.25, 0.0, 1.0);  // axis need not be unit
  EXPECT_NEAR(*IntersectRay(c, {5, 0, 3}, -kZ, 10.0), 2.25, kTol);
  EXPECT_NEAR(*IntersectRay(c, {5, -1, 0.5}, kY, 10.0), 0.75, kTol);
  EXPECT_TRUE(Contains(c, {100, 0.1, 0.6}));
  // The slab does cut it when it is narrower than the tube.
  const auto cut = Cylinder({0, 0, 0.5}, kX, 0.25, 0.4, 0.6);
  EXPECT_NEAR(*IntersectRay(cut, {5, 0, 3}, -kZ, 10.0), 2.4, kTol);
}

TEST(BoxRay, OrientedBox) {
  const double s2 = std::sqrt(2.0);
  const auto b = Box({1, 0, 0}, std::numbers::pi / 4, {0.5, 0.5, 0.5});
  // The rotated square's corner lies at x = 1 − 0.5√2 on the x axis.
  EXPECT_NEAR(*IntersectRay(b, {-2, 0, 0}, kX, 10.0), 3.0 - 0.5 * s2, kTol);
  EXPECT_NEAR(*IntersectRay(b, {1, 0, 5}, -kZ, 10.0), 4.5, kTol);
  EXPECT_FALSE(IntersectRay(b, {-2, 0, 0.6}, kX, 10.0));
  EXPECT_EQ(*IntersectRay(b, {1, 0, 0}, kX, 10.0), 0.0);
  EXPECT_TRUE(Contains(b, {1, 0.6, 0}));
  EXPECT_TRUE(Contains(b, {1.7, 0, 0}));    // 0.495 from the centre along each box axis
  EXPECT_FALSE(Contains(b, {1.72, 0, 0}));  // 0.509
}

TEST(PrimitiveRay, DegenerateInputs) {
  const auto s = Sphere({0, 0, 0}, 1.0, -1, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(*IntersectRay(s, {0, 0, 0}, Eigen::Vector3d::Zero(), 1.0), 0.0);
  EXPECT_FALSE(IntersectRay(s, {3, 0, 0}, Eigen::Vector3d::Zero(), 1.0));
  EXPECT_FALSE(IntersectRay(s, {-3, 0, 0}, kX, -1.0));
  EXPECT_FALSE(IntersectRay(s, {nan, 0, 0}, kX, 10.0));
  EXPECT_FALSE(IntersectRay(s, {-3, 0, 0}, kX, nan));
  EXPECT_FALSE(Contains(s, {nan, 0, 0}));
}

// For random rays: the reported t lies on the boundary (inside at t, outside just before it),
// and a miss means no sampled point of the segment is inside.
TEST(PrimitiveRay, AgreesWithContainsOnRandomRays) {
  const ObstaclePrimitive prims[] = {
      Sphere({0.1, -0.2, 0.3}, 0.4, 0.1, 0.6),
      Cylinder({0.0, 0.1, 0.2}, kZ, 0.3, 0.0, 0.5),
      Cylinder({0.0, 0.0, 0.3}, Eigen::Vector3d(1, 1, 0.5), 0.2, 0.05, 0.6),
      Box({0.2, 0.1, 0.25}, 0.7, {0.3, 0.1, 0.2}),
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (const auto& prim : prims) {
    int hits = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      const Eigen::Vector3d o(u(rng), u(rng), u(rng));
      // Half the segments aim near the primitive so that there are hits to check.
      Eigen::Vector3d d(u(rng), u(rng), u(rng));
      if (trial % 2 == 0) d = Eigen::Vector3d(0.2 * u(rng), 0.2 * u(rng), 0.3 + 0.2 * u(rng)) - o;
      const auto t = IntersectRay(prim, o, d, 1.0);
      if (t) {
        ++hits;
        ASSERT_GE(*t, 0.0);
        ASSERT_LE(*t, 1.0);
        EXPECT_TRUE(Contains(prim, o + (*t + 1e-9) * d) || Contains(prim, o + *t * d));
        if (*t > 1e-6) {
          EXPECT_FALSE(Contains(prim, o + (*t - 1e-6) * d));
        }
      } else {
        for (int k = 0; k <= 200; ++k) {
          ASSERT_FALSE(Contains(prim, o + (k / 200.0) * d)) << "trial " << trial;
        }
      }
    }
    EXPECT_GT(hits, 200);
  }
}

}  // namespace
}  // namespace vantage::planner
