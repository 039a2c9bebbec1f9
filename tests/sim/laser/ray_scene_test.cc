#include "sim/laser/ray_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "tests/sim/laser/test_scenes.h"

namespace vantage::sim {
namespace {

using testing::Body;
using testing::Translation;

// Tolerance of the acceptance criterion, 0.1 mm. Both backends compute in single precision,
// which rounds coordinates of order 1 m to ~1e-7 m, far inside it.
constexpr double kExact = 1e-4;

class BothBackends : public ::testing::TestWithParam<RayBackend> {};

Ray MakeRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max = 10.0) {
  Ray ray;
  ray.origin_W = origin;
  ray.direction_W = direction.normalized();
  ray.t_min = 0.0;
  ray.t_max = t_max;
  return ray;
}

TEST_P(BothBackends, HitsABoxAtTheAnalyticDistance) {
  WorldGeometry geometry;
  Eigen::Isometry3d X_WB = Translation(1.0, 2.0, 0.5);
  X_WB.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  geometry.bodies.push_back(
      Body(7, BodyKind::kObject, "box", "box", MakeBoxMesh({0.2, 0.4, 0.6}), X_WB));
  const RayScene scene(geometry, GetParam());
  // Along the box's -x axis from 1 m away: the face is 0.1 m from the centre.
  const Eigen::Vector3d axis_W = X_WB.linear() * Eigen::Vector3d::UnitX();
  const RayHit hit = scene.Cast(MakeRay(X_WB.translation() + 1.0 * axis_W, -axis_W));
  ASSERT_TRUE(hit.hit());
  EXPECT_EQ(hit.body_index, 0);
  EXPECT_NEAR(hit.distance_m, 0.9, kExact);
  // Obliquely at the +z face (half height 0.3) through a point off-centre on it.
  const Eigen::Vector3d target_W = X_WB * Eigen::Vector3d(0.05, -0.1, 0.3);
  const Eigen::Vector3d from_W = target_W + Eigen::Vector3d(0.3, 0.2, 0.8);
  const RayHit oblique = scene.Cast(MakeRay(from_W, target_W - from_W));
  ASSERT_TRUE(oblique.hit());
  EXPECT_NEAR(oblique.distance_m, (target_W - from_W).norm(), kExact);
}

TEST_P(BothBackends, HitsASphereMeshAtItsRadius) {
  WorldGeometry geometry;
  const double r = 0.1;
  geometry.bodies.push_back(
      Body(3, BodyKind::kObject, "ball", "ball", MakeSphereMesh(r, 12, 24), Translation(0, 0, 1)));
  const RayScene scene(geometry, GetParam());
  // Straight down onto the north pole, a vertex of the mesh: exactly the radius.
  const RayHit pole = scene.Cast(MakeRay({0, 0, 2}, {0, 0, -1}));
  ASSERT_TRUE(pole.hit());
  EXPECT_NEAR(pole.distance_m, 1.0 - r, kExact);
  // Horizontally at the equator through a vertex (azimuth 0, ring 6 of 12 is the equator).
  const RayHit equator = scene.Cast(MakeRay({1, 0, 1}, {-1, 0, 0}));
  ASSERT_TRUE(equator.hit());
  EXPECT_NEAR(equator.distance_m, 1.0 - r, kExact);
  // A ray passing 1 mm outside the radius misses... but the polyhedron is inside the sphere, so
  // aim 1 mm outside the circumscribed sphere.
  EXPECT_FALSE(scene.Cast(MakeRay({1, 0, 1 + r + 0.001}, {-1, 0, 0})).hit());
}

TEST_P(BothBackends, HitsAnArbitraryMeshPlaneExactly) {
  // One big triangle in the plane x + y + z = 1 (a mesh of known geometry).
  TriangleMesh mesh;
  mesh.vertices_M = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 1, 2}};
  WorldGeometry geometry;
  geometry.bodies.push_back(Body(1, BodyKind::kObject, "tri", "tri", mesh, Translation(0, 0, 0)));
  const RayScene scene(geometry, GetParam());
  // From the origin along the normal: distance 1/√3. From the back side too (no culling).
  const RayHit front = scene.Cast(MakeRay({0, 0, 0}, {1, 1, 1}));
  ASSERT_TRUE(front.hit());
  EXPECT_NEAR(front.distance_m, 1.0 / std::sqrt(3.0), kExact);
  const RayHit back = scene.Cast(MakeRay({1, 1, 1}, {-1, -1, -1}));
  ASSERT_TRUE(back.hit());
  EXPECT_NEAR(back.distance_m, std::sqrt(3.0) - 1.0 / std::sqrt(3.0), kExact);
}

TEST_P(BothBackends, RespectsTheSegmentLimits) {
  WorldGeometry geometry;
  geometry.bodies.push_back(
      Body(1, BodyKind::kObject, "box", "box", MakeBoxMesh({1, 1, 1}), Translation(0, 0, 0)));
  const RayScene scene(geometry, GetParam());
  Ray ray = MakeRay({3, 0, 0}, {-1, 0, 0});
  ray.t_max = 2.4;  // the face is at 2.5
  EXPECT_FALSE(scene.Cast(ray).hit());
  ray.t_max = 10.0;
  ray.t_min = 2.6;  // starts inside the box: the far face at 3.5
  const RayHit inside = scene.Cast(ray);
  ASSERT_TRUE(inside.hit());
  EXPECT_NEAR(inside.distance_m, 3.5, kExact);
}

TEST_P(BothBackends, ReportsTheNearestOfSeveralBodies) {
  WorldGeometry geometry = testing::ClutteredTable(10);
  const RayScene scene(geometry, GetParam());
  // Straight down onto the target (mug, 0.12 m tall at the centre): its top at 0.87 m.
  const RayHit hit = scene.Cast(MakeRay({0.01, 0.005, 2.0}, {0, 0, -1}));
  ASSERT_TRUE(hit.hit());
  EXPECT_EQ(geometry.bodies[hit.body_index].name, "target");
  EXPECT_NEAR(hit.distance_m, 2.0 - (testing::kTableTop + 0.12), kExact);
}

TEST_P(BothBackends, BatchedEqualsSingleAndOneThreadEqualsTwo) {
  WorldGeometry geometry = testing::ClutteredTable(10);
  testing::AddRobot(geometry, testing::BasePose(0.0, 1.1), 100);
  const RayScene scene(geometry, GetParam());
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Ray> rays;
  for (int i = 0; i < 3000; ++i) {
    rays.push_back(MakeRay({u(rng), u(rng), 1.2 + 0.3 * u(rng)},
                           Eigen::Vector3d(u(rng), u(rng), -1.0 + 0.5 * u(rng))));
  }
  std::vector<RayHit> one(rays.size()), two(rays.size());
  scene.CastBatch(rays, one, 1);
  scene.CastBatch(rays, two, 2);
  int hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayHit single = scene.Cast(rays[i]);
    ASSERT_EQ(single.body_index, one[i].body_index) << i;
    ASSERT_EQ(single.distance_m, one[i].distance_m) << i;  // bit for bit
    ASSERT_EQ(one[i].body_index, two[i].body_index) << i;
    ASSERT_EQ(one[i].distance_m, two[i].distance_m) << i;
    hits += single.hit() ? 1 : 0;
  }
  EXPECT_GT(hits, 2000);
}

INSTANTIATE_TEST_SUITE_P(RayScene, BothBackends,
                         ::testing::Values(RayBackend::kBvh, RayBackend::kBullet),
                         [](const auto& p) { return std::string(RayBackendName(p.param)); });

TEST(RayScene, BvhAgreesWithBulletTriangleMeshes) {
  WorldGeometry geometry = testing::ClutteredTable(10);
  testing::AddRobot(geometry, testing::BasePose(0.7, 1.1), 100);
  const RayScene bvh(geometry, RayBackend::kBvh);
  const RayScene bullet(geometry, RayBackend::kBullet);
  EXPECT_EQ(bvh.triangle_count(), bullet.triangle_count());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  int disagree = 0;
  for (int i = 0; i < 20000; ++i) {
    const Ray ray = MakeRay({1.5 * u(rng), 1.5 * u(rng), 1.3 + 0.2 * u(rng)},
                            Eigen::Vector3d(u(rng), u(rng), -0.8 + 0.6 * u(rng)));
    const RayHit a = bvh.Cast(ray);
    const RayHit b = bullet.Cast(ray);
    if (a.hit() != b.hit() || a.body_index != b.body_index) {
      ++disagree;  // possible only for rays through a shared edge of two bodies
      continue;
    }
    if (a.hit()) {
      ++compared;
      EXPECT_NEAR(a.distance_m, b.distance_m, kExact) << i;
    }
  }
  EXPECT_GT(compared, 10000);
  EXPECT_LE(disagree, 2);
}

TEST(RayScene, RejectsBadInput) {
  WorldGeometry geometry;
  BodyGeometry body;
  body.name = "nomesh";
  geometry.bodies.push_back(body);
  EXPECT_THROW(RayScene(geometry, RayBackend::kBvh), std::invalid_argument);
  TriangleMesh mesh;
  mesh.vertices_M = {{0, 0, 0}};
  mesh.triangles = {{0, 1, 2}};
  geometry.bodies[0].mesh = std::make_shared<const TriangleMesh>(mesh);
  EXPECT_THROW(RayScene(geometry, RayBackend::kBullet), std::invalid_argument);
  EXPECT_THROW(ParseRayBackend("embree"), std::invalid_argument);
  const RayScene empty(WorldGeometry{}, RayBackend::kBvh);
  EXPECT_FALSE(empty.Cast(MakeRay({0, 0, 0}, {1, 0, 0})).hit());
  std::vector<Ray> rays(2);
  std::vector<RayHit> hits(1);
  EXPECT_THROW(empty.CastBatch(rays, hits, 1), std::invalid_argument);
}

}  // namespace
}  // namespace vantage::sim
