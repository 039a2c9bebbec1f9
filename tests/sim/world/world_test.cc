#include "sim/world/world.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <optional>

#include "tests/sim/world/world_fixtures.h"

namespace vantage::sim {
namespace {

using ::testing::HasSubstr;

using testing::Pr2;
using testing::Shapes;

Scene DropScene(int count, std::uint64_t seed) {
  Scene scene;
  scene.seed = seed;
  const std::vector<std::string> classes = Shapes().names();
  for (int i = 0; i < count; ++i) {
    SceneObject object;
    object.class_name = classes[static_cast<std::size_t>(i) % classes.size()];
    object.name = object.class_name + "_" + std::to_string(i);
    scene.objects.push_back(object);
  }
  return scene;
}

std::string BuildError(const Scene& scene, const WorldOptions& options = {}) {
  try {
    World::Build(scene, Shapes(), Pr2(), options);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

// Lowest point of an object's mesh in W.
double LowestZ(const BodyGeometry& body) {
  double z = 1e9;
  for (const Eigen::Vector3d& p : body.mesh->vertices_M) z = std::min(z, (body.X_WB * p).z());
  return z;
}

TEST(WorldTest, TenDroppedObjectsSettleAtRestOnTheTableTop) {
  const World world = World::Build(DropScene(10, 3), Shapes(), Pr2());
  EXPECT_TRUE(world.AtRest());
  EXPECT_GT(world.build_report().steps, 0);
  EXPECT_TRUE(world.build_report().off_table.empty());
  const std::vector<ObjectState> objects = world.Objects();
  ASSERT_EQ(objects.size(), 10U);
  for (const ObjectState& object : objects) {
    EXPECT_TRUE(object.on_table) << object.name;  // centre of mass over the top, above it
  }
  // Every object rests on the top or on another object: none floats, none sinks in.
  int on_top = 0;
  for (const BodyGeometry& body : world.Geometry().bodies) {
    if (body.kind != BodyKind::kObject) continue;
    const double z = LowestZ(body);
    EXPECT_GT(z, 0.75 - 0.002) << body.name;  // the 1 mm hull margin lifts, never sinks
    on_top += z < 0.75 + 0.003;
  }
  EXPECT_GE(on_top, 8);
}

// The angle between world up seen in O and the up of the nearest of the class's stable poses.
double StablePoseError(const ObjectState& object, const ObjectCatalog& catalog) {
  const Eigen::Vector3d up_O = object.X_WO.linear().transpose() * Eigen::Vector3d::UnitZ();
  double best = 10.0;
  for (const planner::StablePose& pose : catalog.Find(object.class_name).stable_poses) {
    const Eigen::Vector3d pose_up_O = pose.R_PO.transpose() * Eigen::Vector3d::UnitZ();
    best = std::min(best, std::acos(std::clamp(up_O.dot(pose_up_O), -1.0, 1.0)));
  }
  return best;
}

TEST(WorldTest, ObjectsAreSpawnedAndComeToRestInStablePoses) {
  for (const std::uint64_t seed : {1U, 2U, 3U}) {
    const World world = World::Build(DropScene(8, seed), Shapes(), Pr2());
    EXPECT_EQ(world.build_report().tilted, 0) << seed;
    EXPECT_EQ(world.build_report().stacked, 0) << seed;  // eight small shapes fit side by side
    // Released 2 mm above the table and at rest within a second of simulated time.
    EXPECT_LT(world.build_report().simulated_s, 1.0) << seed;
    for (const ObjectState& object : world.Objects()) {
      EXPECT_TRUE(object.on_table) << object.name;
      EXPECT_LT(StablePoseError(object, Shapes()), 0.02) << object.name << " seed " << seed;
    }
    // Every object rests on the table top itself: its lowest point 1 mm (the margin) above it.
    for (const BodyGeometry& body : world.Geometry().bodies) {
      if (body.kind == BodyKind::kObject) {
        EXPECT_NEAR(LowestZ(body), 0.751, 5e-4) << body.name;
      }
    }
  }
}

TEST(WorldTest, CrowdedObjectsAreStackedOrRefused) {
  Scene scene;
  scene.seed = 4;
  for (int i = 0; i < 3; ++i) {
    scene.objects.push_back(
        {"flat_" + std::to_string(i), "test_flat_box", std::nullopt, Eigen::Vector2d(0.0, 0.0)});
  }
  // Three flat boxes dropped at one point end up in a pile.
  const World world = World::Build(scene, Shapes(), Pr2());
  EXPECT_EQ(world.build_report().stacked, 2);
  EXPECT_TRUE(world.AtRest());
  std::vector<double> heights;
  for (const ObjectState& object : world.Objects())
    heights.push_back(object.X_WO.translation().z());
  std::sort(heights.begin(), heights.end());
  EXPECT_NEAR(heights[0], 0.751, 2e-3);
  EXPECT_GT(heights[2], heights[1] + 0.02);
  // With no height allowed above the table, the second box has nowhere to go.
  scene.drop.height_range_m = 0.0;
  EXPECT_THAT(BuildError(scene), HasSubstr("drop region too small for 3 objects: placed 1"));
}

TEST(WorldTest, RandomOrientationDropsRemainAnOption) {
  Scene scene = DropScene(10, 3);
  scene.drop.orientation = DropSpec::Orientation::kRandom;
  const World a = World::Build(scene, Shapes(), Pr2());
  const World b = World::Build(scene, Shapes(), Pr2());
  EXPECT_TRUE(a.AtRest());
  EXPECT_EQ(a.build_report().tilted, 0);  // counted for stable spawns only
  const auto pa = a.Objects();
  const auto pb = b.Objects();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_TRUE(pa[i].on_table) << pa[i].name;
    EXPECT_EQ(
        std::memcmp(pa[i].X_WO.matrix().data(), pb[i].X_WO.matrix().data(), sizeof(double) * 16), 0)
        << pa[i].name;
  }
  // Free falls from up to 0.35 m take longer to settle than releases 2 mm above the table.
  const World stable = World::Build(DropScene(10, 3), Shapes(), Pr2());
  EXPECT_GT(a.build_report().steps, stable.build_report().steps);
}

TEST(WorldTest, SameSceneAndSeedGiveBitwiseIdenticalPoses) {
  const World a = World::Build(DropScene(10, 11), Shapes(), Pr2());
  const World b = World::Build(DropScene(10, 11), Shapes(), Pr2());
  const World c = World::Build(DropScene(10, 12), Shapes(), Pr2());
  const auto pa = a.Objects();
  const auto pb = b.Objects();
  const auto pc = c.Objects();
  bool all_same_as_c = true;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(
        std::memcmp(pa[i].X_WO.matrix().data(), pb[i].X_WO.matrix().data(), sizeof(double) * 16), 0)
        << pa[i].name;
    all_same_as_c = all_same_as_c && pa[i].X_WO.translation() == pc[i].X_WO.translation();
  }
  EXPECT_FALSE(all_same_as_c);
  EXPECT_EQ(a.build_report().steps, b.build_report().steps);
  EXPECT_EQ(SceneToYaml(a.SettledScene()), SceneToYaml(b.SettledScene()));
}

TEST(WorldTest, ReloadedSettledSceneStaysPut) {
  const World settled = World::Build(DropScene(10, 5), Shapes(), Pr2());
  const Scene scene = ParseScene(SceneToYaml(settled.SettledScene()), "settled.yaml");
  for (const SceneObject& object : scene.objects) ASSERT_TRUE(object.X_WO);
  World world = World::Build(scene, Shapes(), Pr2());
  EXPECT_EQ(world.build_report().steps, 0);  // nothing to drop
  const auto before = world.Objects();
  world.Step(1.0);
  EXPECT_NEAR(world.time_s(), 1.0, 1e-9);
  const auto after = world.Objects();
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_LT((after[i].X_WO.translation() - before[i].X_WO.translation()).norm(), 1e-3)
        << before[i].name;
    const Eigen::AngleAxisd turn(before[i].X_WO.linear().transpose() * after[i].X_WO.linear());
    EXPECT_LT(std::abs(turn.angle()), 0.02) << before[i].name;
  }
}

TEST(WorldTest, DatabaseObjectsSettleAndReloadAtRest) {
  const std::filesystem::path dir = planner::DefaultObjectDatabaseDir();
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no object database at " << dir;
  const ObjectCatalog catalog = ObjectCatalog::FromDatabase(planner::ObjectDatabase::Load(dir));
  const std::vector<std::string> classes = catalog.names();
  int settled = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    // Ten kitchen objects on the default table: some end up stacked.
    Scene scene;
    scene.seed = seed;
    for (std::size_t i = 0; i < 10; ++i) {
      scene.objects.push_back({classes[i % classes.size()] + "_" + std::to_string(i),
                               classes[i % classes.size()], std::nullopt, std::nullopt});
    }
    std::optional<World> world;
    try {
      world.emplace(World::Build(scene, catalog, Pr2()));
    } catch (const SettleError&) {
      continue;  // the bench measures how often; here the settled ones must stay put
    }
    ++settled;
    const SettleReport& report = world->build_report();
    int off_pose = 0;
    for (const ObjectState& object : world->Objects()) {
      EXPECT_TRUE(object.on_table) << object.name << " seed " << seed;
      off_pose += StablePoseError(object, catalog) > 0.1 ? 1 : 0;
    }
    // Only objects that came to rest on another one may be out of their stable poses.
    EXPECT_LE(off_pose, report.stacked) << "seed " << seed;
    World reloaded = World::Build(ParseScene(SceneToYaml(world->SettledScene())), catalog, Pr2());
    const auto before = reloaded.Objects();
    reloaded.Step(1.0);
    const auto after = reloaded.Objects();
    for (std::size_t i = 0; i < before.size(); ++i) {
      EXPECT_LT((after[i].X_WO.translation() - before[i].X_WO.translation()).norm(), 1e-3)
          << before[i].name << " seed " << seed;
    }
  }
  EXPECT_GE(settled, 2);
}

TEST(WorldTest, AnObjectPlacedOnTheTableRestsOnItsBase) {
  Scene scene;
  SceneObject box{"box", "test_box", Eigen::Isometry3d::Identity(), std::nullopt};
  box.X_WO->translation() = Eigen::Vector3d(0.1, 0.2, 0.75 + 0.01);
  scene.objects.push_back(box);
  SceneObject dropped{"drop", "test_cylinder", std::nullopt, Eigen::Vector2d(-0.2, 0.0)};
  scene.objects.push_back(dropped);
  World world = World::Build(scene, Shapes(), Pr2());
  world.Step(0.5);
  const auto objects = world.Objects();
  // The box falls 1 cm and rests upright with O 1 mm (the hull margin) above the top.
  EXPECT_NEAR(objects[0].X_WO.translation().z(), 0.751, 5e-4);
  EXPECT_NEAR(objects[0].X_WO.translation().x(), 0.1, 1e-3);
  EXPECT_GT(objects[0].X_WO.linear()(2, 2), 0.9999);
  EXPECT_NEAR(objects[1].X_WO.translation().head<2>().norm(), 0.2, 0.1);
}

TEST(WorldTest, GeometryHoldsEveryBody) {
  Scene scene = DropScene(3, 1);
  scene.start_view = {0.3, 0.1};
  const World world = World::Build(scene, Shapes(), Pr2());
  const WorldGeometry geometry = world.Geometry();
  int floors = 0, tables = 0, objects = 0, robot = 0;
  for (std::size_t i = 0; i < geometry.bodies.size(); ++i) {
    const BodyGeometry& body = geometry.bodies[i];
    EXPECT_EQ(body.body_id, static_cast<int>(i));
    ASSERT_TRUE(body.mesh);
    EXPECT_FALSE(body.mesh->empty());
    switch (body.kind) {
      case BodyKind::kFloor:
        ++floors;
        break;
      case BodyKind::kTable: {
        ++tables;
        const auto [lo, hi] = BoundingBox(*body.mesh);
        EXPECT_NEAR(hi.z(), 0.75, 1e-12);
        EXPECT_NEAR(hi.x(), 0.5, 1e-12);
        EXPECT_NEAR(lo.z(), 0.0, 1e-12);
        break;
      }
      case BodyKind::kObject:
        ++objects;
        EXPECT_FALSE(body.class_name.empty());
        break;
      case BodyKind::kRobot:
        ++robot;
        if (body.name == "base_link") {
          const double R = world.ring_radius_m();
          EXPECT_TRUE(body.X_WB.translation().isApprox(
              Eigen::Vector3d(R * std::cos(0.3), R * std::sin(0.3), 0.051), 1e-9));
          // The base faces the table centre.
          EXPECT_TRUE(body.X_WB.linear().col(0).isApprox(
              -Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0), 1e-9));
        }
        break;
    }
  }
  EXPECT_EQ(floors, 1);
  EXPECT_EQ(tables, 1);
  EXPECT_EQ(objects, 3);
  EXPECT_GT(robot, 30);
}

TEST(WorldTest, LaserPoseFollowsTheViewPose) {
  const World world = World::Build(Scene(), Shapes(), Pr2());
  const double R = world.ring_radius_m();
  EXPECT_NEAR(R, 0.5 + 0.334 + 0.05, 1e-12);
  for (const double theta : {0.0, 1.0, -2.5}) {
    const Eigen::Isometry3d X_WL_down = world.LaserPose({theta, 0.0}, 0.0);
    const Eigen::Isometry3d X_WL_up = world.LaserPose({theta, 0.33}, 0.0);
    EXPECT_NEAR(X_WL_down.translation().z(), 1.0477, 1e-3);
    EXPECT_NEAR(X_WL_up.translation().z(), 1.3777, 1e-3);
    // 0.0489 m in front of the base centre, towards the table centre, looking at it.
    EXPECT_NEAR(X_WL_down.translation().head<2>().norm(), R - 0.0489, 1e-3);
    EXPECT_TRUE(X_WL_down.linear().col(0).isApprox(
        -Eigen::Vector3d(std::cos(theta), std::sin(theta), 0), 1e-9));
    EXPECT_TRUE(X_WL_down.isApprox(LaserPose(Pr2(), R, {theta, 0.0}, 0.0)));
  }
  // Tilting down by 0.5 rad points the laser's x axis 0.5 rad below the horizon.
  EXPECT_NEAR(world.LaserPose({0.0, 0.0}, 0.5).linear().col(0).z(), -std::sin(0.5), 1e-12);
}

TEST(WorldTest, MovesFollowTheArcAtPr2Speeds) {
  World world = World::Build(Scene(), Shapes(), Pr2());
  const double R = world.ring_radius_m();
  MoveResult move = world.MoveTo({std::numbers::pi / 2, 0.0});
  ASSERT_TRUE(move.ok) << move.reason;
  EXPECT_NEAR(move.arc_m, R * std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(move.duration_s, std::max(R * std::numbers::pi / 2 / 0.5, std::numbers::pi / 2 / 1.0),
              1e-12);
  EXPECT_EQ(world.view().base_angle_rad, std::numbers::pi / 2);
  // The torso at 0.013 m/s dominates a short base move.
  move = world.MoveTo({std::numbers::pi / 2 + 0.1, 0.33});
  ASSERT_TRUE(move.ok) << move.reason;
  EXPECT_NEAR(move.duration_s, 0.33 / 0.013, 1e-9);
  // The shorter way round: from 3.0 to -3.0 rad is 0.283 rad through ±π.
  world.MoveTo({3.0, 0.33});
  move = world.CheckMove({-3.0, 0.33});
  ASSERT_TRUE(move.ok);
  EXPECT_NEAR(move.arc_m, R * (2 * std::numbers::pi - 6.0), 1e-9);
  // Impossible targets are refused, with a reason, and the robot stays.
  move = world.MoveTo({0.0, 0.4});
  EXPECT_FALSE(move.ok);
  EXPECT_THAT(move.reason, HasSubstr("torso height 0.4 m lies outside [0, 0.33]"));
  EXPECT_EQ(world.view().base_angle_rad, 3.0);
}

TEST(WorldTest, MovesThatWouldCollideAreRefused) {
  // A box standing on the floor, on the ring at θ = -π/2.
  Scene scene;
  const double R = DefaultRingRadius(scene.table);
  SceneObject box{"crate", "test_box", Eigen::Isometry3d::Identity(), std::nullopt};
  box.X_WO->translation() = Eigen::Vector3d(0.0, -R, 0.0);
  scene.objects.push_back(box);
  World world = World::Build(scene, Shapes(), Pr2());
  EXPECT_TRUE(world.CheckMove({-1.0, 0.0}).ok);
  const MoveResult move = world.MoveTo({-2.0, 0.0});
  EXPECT_FALSE(move.ok);
  EXPECT_THAT(move.reason, HasSubstr("the robot would collide with crate"));
  EXPECT_DOUBLE_EQ(move.duration_s, 0.0);
  EXPECT_EQ(world.view().base_angle_rad, 0.0);
  EXPECT_TRUE(world.CheckMove({2.0, 0.0}).ok);  // the other way round is free
  EXPECT_THAT(world.RobotCollisions({-std::numbers::pi / 2, 0.0}), ::testing::ElementsAre("crate"));
  // A ring too small puts the torso into the table top.
  scene.objects.clear();
  scene.ring_radius_m = 0.6;
  EXPECT_THAT(BuildError(scene), HasSubstr("collides with table"));
}

TEST(WorldTest, BadScenesGiveClearErrors) {
  Scene unknown = DropScene(1, 0);
  unknown.objects[0].class_name = "teapot";
  EXPECT_THAT(BuildError(unknown), HasSubstr("unknown object class 'teapot' (known: test_box"));

  Scene crowded = DropScene(10, 0);
  crowded.drop.region_radius_m = 0.02;
  crowded.drop.height_range_m = 0.0;
  EXPECT_THAT(BuildError(crowded), HasSubstr("drop region too small for 10 objects"));

  WorldOptions hurry;
  hurry.settle_timeout_s = 0.05;
  EXPECT_THAT(BuildError(DropScene(10, 0), hurry), HasSubstr("did not settle within 0.05 s"));
  EXPECT_THROW(World::Build(DropScene(10, 0), Shapes(), Pr2(), hurry), SettleError);

  Scene off = DropScene(1, 0);
  off.objects[0].drop_xy_m = Eigen::Vector2d(0.7, 0.0);  // beyond the edge: it lands on the floor
  off.drop.off_table = DropSpec::OffTable::kReject;
  EXPECT_THAT(BuildError(off), HasSubstr("objects left the table top: test_box_0"));
  off.drop.off_table = DropSpec::OffTable::kRedrop;
  off.drop.max_redrops = 2;
  EXPECT_THAT(BuildError(off), HasSubstr("still off the table top after 2 redrops: test_box_0"));
}

}  // namespace
}  // namespace vantage::sim
