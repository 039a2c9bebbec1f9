// Obstacle primitives on synthetic partial views with known answers.
#include "planner/perception/primitives.h"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/planner/perception/synthetic.h"

namespace vantage::planner {
namespace {

using testing::MakeBox;
using testing::MakeCup;

// The front of a template at X_WO from a sensor, with the matching normals.
void View(const ObjectClass& c, const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& sensor,
          double sigma, std::vector<Eigen::Vector3d>* p, std::vector<Eigen::Vector3d>* n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  for (std::size_t i = 0; i < c.cloud.p_O.size(); ++i) {
    const Eigen::Vector3d q = X_WO * c.cloud.p_O[i];
    const Eigen::Vector3d m = X_WO.linear() * c.cloud.n_O[i];
    if (m.dot(sensor - q) <= 0) continue;
    p->push_back(q + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    n->push_back(m);
  }
}

TEST(FitObstaclePrimitive, UprightCylinderFromItsVisibleHalf) {
  const ObjectClass can = MakeCup("can", 0.035, 0.12, false);
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = Eigen::Vector3d(0.1, -0.05, 0.7);
  std::vector<Eigen::Vector3d> p, n;
  View(can, X_WO, Eigen::Vector3d(-1, 0, 1.4), 0.001, &p, &n);
  const PrimitiveFit fit = FitObstaclePrimitive(p, n, 0.7, PerceptionParams{}, 3);
  ASSERT_EQ(fit.primitive.kind, ObstaclePrimitive::Kind::kCylinder)
      << "sphere " << fit.sphere_inlier_fraction << " cylinder " << fit.cylinder_inlier_fraction;
  EXPECT_NEAR(fit.primitive.radius_m, 0.035, 0.002);
  EXPECT_GT(std::abs(fit.primitive.axis_W.z()), std::cos(2.0 * std::numbers::pi / 180));
  EXPECT_NEAR(fit.primitive.center_W.x(), 0.1, 0.002);
  EXPECT_NEAR(fit.primitive.center_W.y(), -0.05, 0.002);
  EXPECT_NEAR(fit.primitive.z_min_m, 0.7, 1e-12);
  EXPECT_NEAR(fit.primitive.z_max_m, 0.82, 0.004);
  EXPECT_GT(fit.cylinder_inlier_fraction, 0.9);
}

// A small patch of a large sphere (a 3 cm piece of a 10 cm radius, as a handle seen alone
// fits): the fit may not claim a radius much wider than the patch, so it falls back to a box
// instead of a sphere that would swallow its neighbours. With the bound off it is the sphere.
TEST(FitObstaclePrimitive, ASmallPatchCannotClaimAWidePrimitive) {
  std::vector<Eigen::Vector3d> p, n;
  const Eigen::Vector3d centre(0.0, 0.0, 0.7);
  for (double a = -0.15; a <= 0.15; a += 0.03) {
    for (double b = -0.15; b <= 0.15; b += 0.03) {
      const Eigen::Vector3d dir =
          Eigen::Vector3d(std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b))
              .normalized();
      p.push_back(centre + 0.1 * dir);
      n.push_back(dir);
    }
  }
  PerceptionParams unbounded;
  unbounded.primitive_max_radius_per_width = 0.0;
  const PrimitiveFit wide = FitObstaclePrimitive(p, n, 0.65, unbounded, 3);
  ASSERT_EQ(wide.primitive.kind, ObstaclePrimitive::Kind::kSphere);
  EXPECT_NEAR(wide.primitive.radius_m, 0.1, 0.005);
  const PrimitiveFit fit = FitObstaclePrimitive(p, n, 0.65, PerceptionParams{}, 3);
  EXPECT_EQ(fit.primitive.kind, ObstaclePrimitive::Kind::kBox)
      << "radius " << fit.primitive.radius_m;
}

// A cylinder lying on its side is not fitted as one (the slab bounds only an upright one).
TEST(FitObstaclePrimitive, ATiltedCylinderFallsBackToABox) {
  const ObjectClass can = MakeCup("can", 0.035, 0.12, false);
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X_WO.translation() = Eigen::Vector3d(0.1, -0.05, 0.735);
  std::vector<Eigen::Vector3d> p, n;
  View(can, X_WO, Eigen::Vector3d(0.1, -1.0, 1.4), 0.0005, &p, &n);
  const PrimitiveFit fit = FitObstaclePrimitive(p, n, 0.7, PerceptionParams{}, 3);
  EXPECT_NE(fit.primitive.kind, ObstaclePrimitive::Kind::kCylinder);
  PerceptionParams any_tilt;
  any_tilt.primitive_max_axis_tilt_deg = 90.0;
  EXPECT_EQ(FitObstaclePrimitive(p, n, 0.7, any_tilt, 3).primitive.kind,
            ObstaclePrimitive::Kind::kCylinder);
}

TEST(FitObstaclePrimitive, SphereFromItsVisibleHalf) {
  ObjectClass ball;
  // A sphere of radius 5 cm centred 5 cm above the table.
  const double r = 0.05;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 120; ++j) {
      const double th = std::numbers::pi * (i + 0.5) / 60, ph = 2 * std::numbers::pi * j / 120;
      const Eigen::Vector3d d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                              std::cos(th));
      testing::AddPoint(&ball, r * d + Eigen::Vector3d(0, 0, r), d, 0);
    }
  }
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = Eigen::Vector3d(0.2, 0.1, 0.7);
  std::vector<Eigen::Vector3d> p, n;
  View(ball, X_WO, Eigen::Vector3d(-1, 0, 1.4), 0.001, &p, &n);
  const PrimitiveFit fit = FitObstaclePrimitive(p, n, 0.7, PerceptionParams{}, 3);
  ASSERT_EQ(fit.primitive.kind, ObstaclePrimitive::Kind::kSphere);
  EXPECT_NEAR(fit.primitive.radius_m, r, 0.002);
  EXPECT_LT((fit.primitive.center_W - Eigen::Vector3d(0.2, 0.1, 0.75)).norm(), 0.003);
}

TEST(FitObstaclePrimitive, BoxFallsBackToTheOrientedBoundingBox) {
  const ObjectClass box = MakeBox("box", 0.16, 0.08, 0.1);
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WO.translation() = Eigen::Vector3d(0.0, 0.2, 0.7);
  std::vector<Eigen::Vector3d> p, n;
  View(box, X_WO, Eigen::Vector3d(-1, -0.3, 1.5), 0.0005, &p, &n);
  const PrimitiveFit fit = FitObstaclePrimitive(p, n, 0.7, PerceptionParams{}, 3);
  ASSERT_EQ(fit.primitive.kind, ObstaclePrimitive::Kind::kBox);
  EXPECT_LT(fit.cylinder_inlier_fraction, PerceptionParams{}.primitive_min_inlier_fraction);
  // Seen from one side the footprint is the visible two faces: the box covers them and lies
  // within the true box grown by the noise.
  const Eigen::Isometry3d X_BW = fit.primitive.X_WB.inverse();
  for (const auto& q : p) {
    const Eigen::Vector3d b = X_BW * q;
    EXPECT_LE(std::abs(b.x()), fit.primitive.half_extents_m.x() + 1e-9);
    EXPECT_LE(std::abs(b.y()), fit.primitive.half_extents_m.y() + 1e-9);
  }
  EXPECT_NEAR(fit.primitive.X_WB.translation().z(), 0.75, 0.003);
  EXPECT_NEAR(fit.primitive.half_extents_m.z(), 0.05, 0.003);
  EXPECT_LE(fit.primitive.half_extents_m.head<2>().maxCoeff(), 0.08 + 0.003);
}

TEST(FitObstaclePrimitive, DeterministicAndSafeOnTinyInput) {
  const ObjectClass can = MakeCup("can", 0.035, 0.12, false);
  std::vector<Eigen::Vector3d> p, n;
  View(can, Eigen::Isometry3d::Identity(), Eigen::Vector3d(-1, 0, 1.4), 0.001, &p, &n);
  const PrimitiveFit a = FitObstaclePrimitive(p, n, 0.0, PerceptionParams{}, 11);
  const PrimitiveFit b = FitObstaclePrimitive(p, n, 0.0, PerceptionParams{}, 11);
  EXPECT_EQ(a.primitive.radius_m, b.primitive.radius_m);
  EXPECT_EQ(a.primitive.center_W, b.primitive.center_W);
  // The samples are scored on `threads` workers: the same fit, to the bit, for any count.
  for (const int threads : {1, 2, 5}) {
    for (const auto& [name, shape] : {std::pair{"can", MakeCup("can", 0.035, 0.12, false)},
                                      std::pair{"box", MakeBox("box", 0.1, 0.06, 0.08)}}) {
      std::vector<Eigen::Vector3d> q, m;
      View(shape, Eigen::Isometry3d::Identity(), Eigen::Vector3d(-1, 0.3, 1.4), 0.001, &q, &m);
      PerceptionParams one_thread, many;
      one_thread.threads = 1;
      many.threads = threads;
      const PrimitiveFit x = FitObstaclePrimitive(q, m, 0.0, one_thread, 5);
      const PrimitiveFit y = FitObstaclePrimitive(q, m, 0.0, many, 5);
      EXPECT_EQ(x.primitive.kind, y.primitive.kind) << name << " " << threads;
      EXPECT_EQ(x.primitive.center_W, y.primitive.center_W) << name << " " << threads;
      EXPECT_EQ(x.primitive.radius_m, y.primitive.radius_m) << name << " " << threads;
      EXPECT_EQ(x.sphere_inlier_fraction, y.sphere_inlier_fraction) << name << " " << threads;
      EXPECT_EQ(x.cylinder_inlier_fraction, y.cylinder_inlier_fraction) << name << " " << threads;
    }
  }
  const PrimitiveFit empty = FitObstaclePrimitive({}, {}, 0.0, PerceptionParams{}, 1);
  EXPECT_EQ(empty.primitive.kind, ObstaclePrimitive::Kind::kBox);
  const PrimitiveFit one =
      FitObstaclePrimitive({{1, 2, 3}}, {{0, 0, 1}}, 2.5, PerceptionParams{}, 1);
  EXPECT_EQ(one.primitive.kind, ObstaclePrimitive::Kind::kBox);
  EXPECT_NEAR(one.primitive.half_extents_m.z(), 0.25, 1e-12);
}

}  // namespace
}  // namespace vantage::planner
