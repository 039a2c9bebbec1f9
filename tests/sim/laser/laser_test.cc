#include "sim/laser/laser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "sim/robot/pr2.h"
#include "tests/sim/laser/test_scenes.h"

namespace vantage::sim {
namespace {

using testing::BasePose;
using testing::LaserPoses;

LaserParams Exact(LaserParams params) {
  params.noise_sigma_m = 0.0;
  return params;
}

TEST(LaserParams, PresetsAndTilts) {
  const LaserParams pr2 = LaserPreset("pr2");
  EXPECT_EQ(pr2.beams, 640);
  EXPECT_DOUBLE_EQ(pr2.fov_max_rad, 1.3962634);
  EXPECT_DOUBLE_EQ(pr2.range_min_m, 0.08);
  EXPECT_DOUBLE_EQ(pr2.range_max_m, 10.0);
  EXPECT_DOUBLE_EQ(pr2.noise_sigma_m, 0.005);
  const LaserParams utm = LaserPreset("utm30lx");
  EXPECT_EQ(utm.beams, 1081);
  EXPECT_NEAR(utm.fov_max_rad - utm.fov_min_rad, 270.0 * std::numbers::pi / 180.0, 1e-12);
  // 0.25° between beams.
  EXPECT_NEAR(std::acos(BeamDirection_L(utm, 0).dot(BeamDirection_L(utm, 1))),
              0.25 * std::numbers::pi / 180.0, 1e-9);
  EXPECT_THROW(LaserPreset("velodyne"), std::invalid_argument);

  const std::vector<double> tilts = TiltAngles(pr2);
  ASSERT_EQ(tilts.size(), 400U);
  EXPECT_DOUBLE_EQ(tilts.front(), pr2.tilt_min_rad);
  EXPECT_DOUBLE_EQ(tilts.back(), pr2.tilt_max_rad);
  EXPECT_DOUBLE_EQ(pr2.SweepDuration_s(), 10.0);
  EXPECT_NO_THROW(Validate(pr2));
  EXPECT_NO_THROW(Validate(utm));
}

TEST(LaserParams, RejectsTiltsOutsideTheJointLimitsAndNonsense) {
  LaserParams p;
  p.tilt_min_rad = -1.0;
  EXPECT_THROW(Validate(p), std::invalid_argument);
  p = LaserParams{};
  p.tilt_max_rad = 1.6;
  EXPECT_THROW(Validate(p), std::invalid_argument);
  p = LaserParams{};
  p.tilt_min_rad = 0.5;
  p.tilt_max_rad = 0.4;
  EXPECT_THROW(Validate(p), std::invalid_argument);
  p = LaserParams{};
  p.lines = 0;
  EXPECT_THROW(Validate(p), std::invalid_argument);
  p = LaserParams{};
  p.range_max_m = 0.05;
  EXPECT_THROW(Validate(p), std::invalid_argument);
  p = LaserParams{};
  p.noise_sigma_m = -1.0;
  EXPECT_THROW(Validate(p), std::invalid_argument);
  try {
    p = LaserParams{};
    p.tilt_max_rad = 2.0;
    Validate(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tilt_max_rad"), std::string::npos) << e.what();
  }
}

TEST(Sweep, BareTableReturnsTheTablePlaneAtTheRightHeight) {
  const WorldGeometry geometry = testing::BareTable();
  const LaserParams params = Exact(LaserParams{});
  const SweepResult sweep =
      Sweep(geometry, params, LaserPoses(BasePose(0.3, 1.1), 0.1, TiltAngles(params)), 1, 1);
  ASSERT_EQ(sweep.scan.p_W.size(), sweep.scan.origin_W.size());
  ASSERT_EQ(sweep.scan.p_W.size(), sweep.hit_body_id.size());
  EXPECT_EQ(sweep.rays, 640 * 400);
  EXPECT_EQ(sweep.self_hits, 0);
  EXPECT_EQ(static_cast<int>(sweep.scan.p_W.size()) + sweep.misses, sweep.rays);
  int on_top = 0;
  for (std::size_t i = 0; i < sweep.scan.p_W.size(); ++i) {
    const Eigen::Vector3d& p = sweep.scan.p_W[i];
    if (sweep.hit_body_id[i] == 1) {
      // The laser is above the table: it sees the top and the rim, never the underside.
      EXPECT_LE(p.z(), testing::kTableTop + 1e-4);
      EXPECT_LE(std::hypot(p.x(), p.y()), testing::kTableRadius + 1e-4);
      if (std::hypot(p.x(), p.y()) < testing::kTableRadius - 1e-3) {
        ++on_top;
        EXPECT_NEAR(p.z(), testing::kTableTop, 1e-4);
      }
    }
    if (sweep.hit_body_id[i] == 0) {
      EXPECT_NEAR(p.z(), 0.0, 1e-4);
    }
  }
  // The sweep covers the table: thousands of points on the top, spread across it.
  EXPECT_GT(on_top, 5000);
}

TEST(Sweep, DefaultSweepSeesTheTargetAndTheTableFromEveryViewHeight) {
  WorldGeometry geometry = testing::ClutteredTable(10);
  for (double torso : {0.0, 0.31}) {
    for (double radius : {0.884, 1.4}) {
      const LaserParams params;
      const SweepResult sweep = Sweep(
          geometry, params, LaserPoses(BasePose(1.0, radius), torso, TiltAngles(params)), 3, 1);
      int target = 0, table_top = 0;
      for (std::size_t i = 0; i < sweep.scan.p_W.size(); ++i) {
        target += sweep.hit_body_id[i] == 10 ? 1 : 0;
        table_top += sweep.hit_body_id[i] == 1 ? 1 : 0;
      }
      EXPECT_GT(target, 50) << "torso " << torso << " radius " << radius;
      EXPECT_GT(table_top, 2000) << "torso " << torso << " radius " << radius;
      // Every object of the clutter, the far side's included, is seen.
      std::set<int> seen(sweep.hit_body_id.begin(), sweep.hit_body_id.end());
      int objects_seen = 0;
      for (int id = 10; id < 20; ++id) objects_seen += seen.count(id) > 0 ? 1 : 0;
      EXPECT_GE(objects_seen, 7) << "torso " << torso << " radius " << radius;
      // The sweep reaches the table's rim nearest the robot and its far rim.
      const Eigen::Vector3d near_rim(0.5 * std::cos(1.0), 0.5 * std::sin(1.0), testing::kTableTop);
      double nearest = 1e9, farthest = 0.0;
      for (std::size_t i = 0; i < sweep.scan.p_W.size(); ++i) {
        if (sweep.hit_body_id[i] != 1) continue;
        const double d = (sweep.scan.p_W[i] - near_rim).norm();
        nearest = std::min(nearest, d);
        farthest = std::max(farthest, d);
      }
      EXPECT_LT(nearest, 0.03) << "torso " << torso << " radius " << radius;
      EXPECT_GT(farthest, 0.95) << "torso " << torso << " radius " << radius;
    }
  }
}

TEST(Sweep, FiltersAndCountsSelfHits) {
  WorldGeometry geometry = testing::BareTable();
  const Eigen::Isometry3d X_WBase = BasePose(0.0, 1.1);
  LaserParams params = Exact(Utm30lxLaserParams());  // 270°: sees its own shoulders
  params.lines = 50;
  const auto poses = LaserPoses(X_WBase, 0.0, TiltAngles(params));
  const SweepResult bare = Sweep(geometry, params, poses, 1, 1);
  EXPECT_EQ(bare.self_hits, 0);
  testing::AddRobot(geometry, X_WBase, 100);
  const SweepResult with_robot = Sweep(geometry, params, poses, 1, 1);
  EXPECT_GT(with_robot.self_hits, 100);
  for (int id : with_robot.hit_body_id) EXPECT_LT(id, 100);
  EXPECT_EQ(static_cast<int>(with_robot.scan.p_W.size()) + with_robot.self_hits + with_robot.misses,
            with_robot.rays);
}

// The PR2's laser housing (laser_tilt_mount_link, the tilt joint's child) as the project's URDF
// has it: a box whose top lies 2 cm below the scan plane. The test laser frame L is the joint's
// frame (LaserPose turns about L's own origin), so the link frame is J and the box sits in it.
BodyGeometry Housing(const Eigen::Isometry3d& X_WJ) {
  return testing::Body(
      50, BodyKind::kRobot, "laser_tilt_mount_link", "",
      Transformed(MakeBoxMesh({0.122, 0.162, 0.068}), testing::Translation(-0.003, 0.0, -0.054)),
      X_WJ);
}

TEST(Sweep, TheHousingTiltsWithTheLaserAndStaysOutOfTheScanPlane) {
  WorldGeometry geometry = testing::BareTable();
  const Eigen::Isometry3d X_WBase = BasePose(0.0, 1.1);
  LaserParams params = Exact(LaserParams{});
  params.lines = 60;
  const auto poses = LaserPoses(X_WBase, 0.0, TiltAngles(params));
  const SweepResult open = Sweep(geometry, params, poses, 1, 1);
  // The world poses the housing at tilt 0.
  geometry.bodies.push_back(Housing(testing::LaserPose(X_WBase, 0.0, 0.0)));
  const SweepResult housed = Sweep(geometry, params, poses, 1, 1);
  EXPECT_EQ(housed.self_hits, 0);
  EXPECT_EQ(housed.hit_body_id, open.hit_body_id);
  EXPECT_EQ(housed.scan.p_W, open.scan.p_W);
  // Left where the world put it (at tilt 0) while the beams tilt, the box blinds the laser:
  // this was the cause of the 22 % self-hits, not the URDF.
  params.tilting_bodies.clear();
  const SweepResult stale = Sweep(geometry, params, poses, 1, 1);
  EXPECT_GT(stale.self_hits, params.rays_per_sweep() / 10);
}

TEST(Sweep, ThePr2UrdfsHousingLiesBelowTheScanPlaneAndTiltsAboutY) {
  // What LaserParams' defaults assume of robots/pr2/pr2.urdf: laser_tilt_mount_link is the
  // child of the revolute tilt joint (axis y of its frame), laser_tilt_link hangs rigidly off
  // it, and the link's collision geometry stays clear of L's scan plane (z_L = 0).
  const Pr2Model pr2 = Pr2Model::LoadDefault();
  const RobotModel& robot = pr2.robot();
  const LaserParams params;
  const int mount = robot.LinkIndex(params.tilt_joint_body);
  const RobotJoint& joint = robot.joints()[robot.links()[mount].parent_joint];
  EXPECT_EQ(joint.name, "laser_tilt_mount_joint");
  EXPECT_EQ(joint.axis_J, Eigen::Vector3d::UnitY());
  EXPECT_EQ(robot.joints()[robot.links()[pr2.laser_link()].parent_joint].type, JointType::kFixed);
  const Eigen::Isometry3d X_LM =
      robot.RelativePose(mount, pr2.laser_link(), pr2.Configuration(0.0, 0.0)).inverse();
  ASSERT_FALSE(robot.links()[mount].collisions.empty());
  double top_m = -1.0;
  for (const LinkShape& shape : robot.links()[mount].collisions) {
    for (const Eigen::Vector3d& v_S : shape.mesh->vertices_M) {
      top_m = std::max(top_m, (X_LM * shape.X_LS * v_S).z());
    }
  }
  EXPECT_NEAR(top_m, -0.020, 1e-9);  // box top at z 0.010 in the link, L at z 0.030
}

TEST(Sweep, ALinkInTheScanPlaneIsSeenAtTheSameBeamsOnEveryLine) {
  // A 2 cm thick plate 0.49 m ahead of the laser, 10 cm wide and tall, carried by the tilt joint:
  // every line's beams with |0.49 tan α| < 0.05 hit it, whatever the tilt.
  WorldGeometry geometry = testing::BareTable();
  const Eigen::Isometry3d X_WBase = BasePose(0.0, 1.1);
  LaserParams params = Exact(LaserParams{});
  params.lines = 40;
  params.tilting_bodies = {"laser_tilt_mount_link", "sensor_flag"};
  const Eigen::Isometry3d X_WJ = testing::LaserPose(X_WBase, 0.0, 0.0);
  geometry.bodies.push_back(Housing(X_WJ));
  geometry.bodies.push_back(testing::Body(51, BodyKind::kRobot, "sensor_flag", "",
                                          MakeBoxMesh({0.02, 0.1, 0.1}),
                                          X_WJ * testing::Translation(0.5, 0.0, 0.0)));
  int per_line = 0;
  for (int i = 0; i < params.beams; ++i) {
    const Eigen::Vector3d d = BeamDirection_L(params, i);
    per_line += d.x() > 0.0 && std::abs(0.49 * d.y() / d.x()) < 0.05 ? 1 : 0;
  }
  ASSERT_GT(per_line, 10);
  const auto poses = LaserPoses(X_WBase, 0.0, TiltAngles(params));
  const SweepResult sweep = Sweep(geometry, params, poses, 1, 2);
  EXPECT_EQ(sweep.self_hits, per_line * params.lines);
  // Posed at tilt 0 only, it would be missed by every line but the few near tilt 0.
  params.tilting_bodies = {"laser_tilt_mount_link"};
  EXPECT_LT(Sweep(geometry, params, poses, 1, 2).self_hits, per_line * params.lines / 4);
}

TEST(Sweep, OneThreadEqualsTwoBitForBitWithNoise) {
  WorldGeometry geometry = testing::ClutteredTable(10);
  testing::AddRobot(geometry, BasePose(2.0, 1.1), 100);
  const LaserParams params;
  const auto poses = LaserPoses(BasePose(2.0, 1.1), 0.2, TiltAngles(params));
  for (RayBackend backend : {RayBackend::kBvh, RayBackend::kBullet}) {
    const RayScene scene(geometry, backend);
    const SweepResult one = Sweep(scene, geometry, params, poses, 99, 1);
    const SweepResult two = Sweep(scene, geometry, params, poses, 99, 2);
    const SweepResult three = Sweep(scene, geometry, params, poses, 99, 3);
    ASSERT_EQ(one.scan.p_W.size(), two.scan.p_W.size());
    ASSERT_EQ(one.scan.p_W.size(), three.scan.p_W.size());
    EXPECT_GT(one.scan.p_W.size(), 10000U);
    for (std::size_t i = 0; i < one.scan.p_W.size(); ++i) {
      ASSERT_EQ(one.scan.p_W[i], two.scan.p_W[i]) << i;
      ASSERT_EQ(one.scan.p_W[i], three.scan.p_W[i]) << i;
      ASSERT_EQ(one.scan.origin_W[i], two.scan.origin_W[i]) << i;
      ASSERT_EQ(one.hit_body_id[i], two.hit_body_id[i]) << i;
    }
    EXPECT_EQ(one.self_hits, two.self_hits);
    EXPECT_EQ(one.misses, two.misses);
    // A different seed changes the noise but not which rays hit what.
    const SweepResult other = Sweep(scene, geometry, params, poses, 100, 2);
    EXPECT_EQ(other.hit_body_id, one.hit_body_id);
    EXPECT_NE(other.scan.p_W, one.scan.p_W);
  }
}

TEST(Sweep, NoiseStatisticsMatchSigma) {
  // Each point's noise is its measured range minus the exact range along the same ray.
  const WorldGeometry geometry = testing::ClutteredTable(10);
  LaserParams noisy;
  noisy.noise_sigma_m = 0.005;
  const auto poses = LaserPoses(BasePose(0.5, 1.2), 0.1, TiltAngles(noisy));
  const SweepResult measured = Sweep(geometry, noisy, poses, 5, 2);
  const SweepResult exact = Sweep(geometry, Exact(noisy), poses, 5, 2);
  ASSERT_EQ(measured.scan.p_W.size(), exact.scan.p_W.size());
  double sum = 0.0, sum2 = 0.0;
  const auto n = static_cast<double>(measured.scan.p_W.size());
  ASSERT_GT(n, 50000);
  for (std::size_t i = 0; i < measured.scan.p_W.size(); ++i) {
    const double e = (measured.scan.p_W[i] - measured.scan.origin_W[i]).norm() -
                     (exact.scan.p_W[i] - exact.scan.origin_W[i]).norm();
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  // Standard errors: σ/√n ≈ 2e-5 for the mean and σ/√(2n) ≈ 1.4e-5 for σ; allow five of them.
  EXPECT_NEAR(mean, 0.0, 5 * 0.005 / std::sqrt(n));
  EXPECT_NEAR(sigma, 0.005, 5 * 0.005 / std::sqrt(2 * n));
}

TEST(Sweep, PointsLieAlongTheirRaysAndOriginsMatchTheLines) {
  const WorldGeometry geometry = testing::ClutteredTable(3);
  LaserParams params;
  params.lines = 20;
  const auto poses = LaserPoses(BasePose(0.0, 1.0), 0.0, TiltAngles(params));
  const SweepResult sweep = Sweep(geometry, params, poses, 1, 1);
  for (std::size_t i = 0; i < sweep.scan.p_W.size(); ++i) {
    EXPECT_EQ(sweep.scan.origin_W[i], poses[sweep.line_index[i]].translation());
    const double r = (sweep.scan.p_W[i] - sweep.scan.origin_W[i]).norm();
    EXPECT_GE(r, params.range_min_m - 0.05);
    EXPECT_LE(r, params.range_max_m + 0.05);
  }
}

TEST(Sweep, RejectsBadInput) {
  const WorldGeometry geometry = testing::BareTable();
  LaserParams params;
  params.lines = 3;
  const std::vector<Eigen::Isometry3d> two_poses(2, Eigen::Isometry3d::Identity());
  EXPECT_THROW(Sweep(geometry, params, two_poses, 1, 1), std::invalid_argument);
  const std::vector<Eigen::Isometry3d> three_poses(3, Eigen::Isometry3d::Identity());
  EXPECT_THROW(Sweep(geometry, params, three_poses, 1, 0), std::invalid_argument);
  params.tilt_max_rad = 3.0;
  EXPECT_THROW(Sweep(geometry, params, three_poses, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace vantage::sim
