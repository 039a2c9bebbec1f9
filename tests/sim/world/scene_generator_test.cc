#include "sim/world/scene_generator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "planner/core/pose.h"
#include "planner/decision/actions.h"
#include "tests/sim/world/world_fixtures.h"

namespace vantage::sim {
namespace {

using ::testing::HasSubstr;

using testing::Pr2;
using testing::Shapes;

std::string GenerateError(const RandomSceneSpec& spec, const WorldOptions& options = {}) {
  try {
    GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 1, options);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneGeneratorTest, DrawsSettlesAndPicksAVisibleTarget) {
  RandomSceneSpec spec;
  spec.seed = 5;
  spec.objects = 4;
  const GeneratedScene a = GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 1);
  ASSERT_EQ(a.scene.objects.size(), 4U);
  for (const SceneObject& object : a.scene.objects) EXPECT_TRUE(object.X_WO) << object.name;
  EXPECT_EQ(a.scene.objects[2].name, a.scene.objects[2].class_name + "_2");
  EXPECT_FALSE(a.scene.target.empty());
  EXPECT_GT(a.target_points, 0);
  EXPECT_GE(a.target_points_alone, a.target_points);
  EXPECT_DOUBLE_EQ(a.visible_fraction,
                   static_cast<double>(a.target_points) / a.target_points_alone);
  EXPECT_GT(a.settle.steps, 0);
  // A function of the spec alone.
  const GeneratedScene b = GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 2);
  EXPECT_EQ(SceneToYaml(a.scene), SceneToYaml(b.scene));
}

TEST(SceneGeneratorTest, ABaseSceneKeepsItsObjectsAndTarget) {
  Scene base;
  base.seed = 9;
  base.table.shape = TableSpec::Shape::kRectangular;
  SceneObject box{"crate", "test_box", Eigen::Isometry3d::Identity(), std::nullopt};
  box.X_WO->translation() = Eigen::Vector3d(0.1, 0.0, 0.751);
  base.objects.push_back(box);
  base.target = "crate";
  RandomSceneSpec spec;
  spec.seed = base.seed;
  spec.base = base;
  spec.objects = 2;
  spec.target_choice = RandomSceneSpec::TargetChoice::kAny;
  const GeneratedScene generated = GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 1);
  ASSERT_EQ(generated.scene.objects.size(), 3U);
  EXPECT_EQ(generated.scene.objects[0].name, "crate");
  EXPECT_EQ(generated.scene.objects[1].name, generated.scene.objects[1].class_name + "_1");
  EXPECT_EQ(generated.scene.table.shape, TableSpec::Shape::kRectangular);
  EXPECT_EQ(generated.scene.target, "crate");
  EXPECT_EQ(generated.scene.seed, 9U);
  // Nothing to add: the base scene is settled as it is.
  spec.objects = 0;
  EXPECT_EQ(GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 1).scene.objects.size(), 1U);
}

TEST(SceneGeneratorTest, UnsettledDrawsAreRedrawnThenReported) {
  RandomSceneSpec spec;
  spec.objects = 5;
  spec.max_draws = 3;
  WorldOptions hurry;
  hurry.settle_timeout_s = 0.01;
  const std::string error = GenerateError(spec, hurry);
  EXPECT_THAT(error, HasSubstr("no scene in 3 draws was accepted (3 did not settle"));
  EXPECT_THAT(error, HasSubstr("last: scene did not settle within 0.01 s"));
}

TEST(SceneGeneratorTest, ATargetConditionSkipsRefusedTargetsAndNamesWhyWhenNoneIsLeft) {
  RandomSceneSpec spec;
  spec.seed = 5;
  spec.objects = 4;
  const GeneratedScene plain = GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 1);
  // Refusing the target the plain draw picked: another visible object of the same draw wins.
  std::vector<std::string> asked;
  spec.target_condition = [&](const World& world, const std::string& target) {
    EXPECT_FALSE(world.Objects().empty());
    asked.push_back(target);
    return target == plain.scene.target ? std::string("refused for the test") : std::string();
  };
  const GeneratedScene other = GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 1);
  EXPECT_EQ(other.scene.seed, plain.scene.seed);
  EXPECT_NE(other.scene.target, plain.scene.target);
  EXPECT_FALSE(other.scene.target.empty());
  ASSERT_EQ(asked.size(), 2U);
  EXPECT_EQ(asked.front(), plain.scene.target);
  EXPECT_EQ(asked.back(), other.scene.target);
  // Refusing every object redraws, then reports the refusal.
  spec.max_draws = 2;
  spec.target_condition = [](const World&, const std::string& target) {
    return "no grasp of " + target;
  };
  const std::string error = GenerateError(spec);
  EXPECT_THAT(error, HasSubstr("2 had no object the target condition accepted"));
  EXPECT_THAT(error, HasSubstr("last refusal: no grasp of"));
  // kAny asks the condition too.
  spec.target_choice = RandomSceneSpec::TargetChoice::kAny;
  EXPECT_THAT(GenerateError(spec), HasSubstr("2 had no object the target condition accepted"));
}

TEST(SceneGeneratorTest, BadInputFailsAtOnce) {
  RandomSceneSpec spec;
  spec.objects = 2;
  spec.classes = {"teapot"};
  EXPECT_THAT(GenerateError(spec), HasSubstr("unknown object class 'teapot'"));
  spec.classes.clear();
  spec.objects = 0;
  EXPECT_THAT(GenerateError(spec), HasSubstr("at least one object"));
  Scene tight;
  tight.drop.region_radius_m = 0.01;
  tight.drop.height_range_m = 0.0;
  spec.base = tight;
  spec.objects = 10;
  EXPECT_THAT(GenerateError(spec), HasSubstr("drop region too small for 10 objects"));
}

TEST(CheckVisibleBand, RefusesBandsNoSceneCanMeet) {
  EXPECT_EQ(CheckVisibleBand({0.2, 0.7}, 4), "");
  EXPECT_EQ(CheckVisibleBand({1.0, 1.0}, 1), "");  // the fully visible point
  EXPECT_EQ(CheckVisibleBand({0.9, 1.0}, 1), "");
  EXPECT_THAT(CheckVisibleBand({0.2, 0.7}, 1), HasSubstr("with 1 object nothing can hide"));
  EXPECT_THAT(CheckVisibleBand({0.0, 0.0}, 5), HasSubstr("at least one visible point"));
  EXPECT_THAT(CheckVisibleBand({0.5, 0.52}, 5), HasSubstr("narrower than 0.05"));
  EXPECT_THAT(CheckVisibleBand({-0.1, 0.5}, 5), HasSubstr("must lie within 0..1"));
  EXPECT_THAT(CheckVisibleBand({0.5, 1.5}, 5), HasSubstr("must lie within 0..1"));
}

TEST(SceneGeneratorTest, AnImpossibleBandIsRefusedBeforeAnyDraw) {
  RandomSceneSpec spec;
  spec.objects = 1;
  spec.visible = std::make_pair(0.2, 0.7);
  WorldOptions never;
  never.settle_timeout_s = 0.0001;  // a draw would fail differently
  const std::string error = GenerateError(spec, never);
  EXPECT_THAT(error, HasSubstr("visible band: with 1 object nothing can hide the target"));
}

// An ordinary band request: some start view of some draw shows a target in the band, and the
// scene the episode rebuilds from the file gives the same visibility from its start view.
TEST(SceneGeneratorTest, ABandRequestFindsATargetInTheBand) {
  for (std::uint64_t seed : {1U, 2U, 3U}) {
    RandomSceneSpec spec;
    spec.seed = seed;
    spec.objects = 5;
    spec.visible = std::make_pair(0.2, 0.7);
    const GeneratedScene g = GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 2);
    EXPECT_GE(g.visible_fraction, 0.2) << seed;
    EXPECT_LE(g.visible_fraction, 0.7) << seed;
    EXPECT_GE(g.rejections.views, 1);
    EXPECT_GE(g.rejections.draws, 1);
    const World world = World::Build(g.scene, Shapes(), Pr2());
    EXPECT_NEAR(world.view().base_angle_rad, g.scene.start_view.base_angle_rad, 1e-12);
    const auto [hits, alone] = TargetVisibility(world, g.scene.target, LaserPreset("pr2"), 1);
    EXPECT_EQ(hits, g.target_points) << seed;
    EXPECT_EQ(alone, g.target_points_alone) << seed;
    for (const planner::ViewPose& v :
         planner::MakeActionGrid(planner::ActionGridParams{}, g.scene.start_view)) {
      EXPECT_TRUE(world.RobotCollisions(v).empty()) << seed;
    }
  }
}

// A table with a can on it and a box on the floor where the robot stands at base angle 0 (the
// default ring, 0.884 m): every view within about 0.4 rad of 0 touches it.
Scene PostScene(double start_angle_rad) {
  Scene scene;
  scene.seed = 4;
  scene.start_view = {start_angle_rad, 0.1};
  SceneObject can{"can", "test_cylinder", Eigen::Isometry3d::Identity(), std::nullopt};
  can.X_WO->translation() = Eigen::Vector3d(0.0, 0.0, 0.75);
  SceneObject post{"post", "test_box", Eigen::Isometry3d::Identity(), std::nullopt};
  post.X_WO->translation() = Eigen::Vector3d(DefaultRingRadius(scene.table), 0.0, 0.0);
  scene.objects = {can, post};
  scene.target = "can";
  return scene;
}

TEST(SceneGeneratorTest, AStartViewWhoseRingTouchesAnObjectIsRefusedForAnother) {
  RandomSceneSpec spec;
  spec.seed = 4;
  spec.objects = 0;
  spec.base = PostScene(0.9);  // free itself; its ring (0.9 ± 1.2 rad) passes the post
  spec.start_angles = 2;       // then 0.9 + π
  const GeneratedScene g = GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 1);
  EXPECT_NEAR(g.scene.start_view.base_angle_rad, planner::WrapAngle(0.9 + std::numbers::pi), 1e-12);
  EXPECT_EQ(g.rejections.views, 2);
  EXPECT_EQ(g.rejections.ring_collisions, 1);
  EXPECT_EQ(g.rejections.start_view_collisions, 0);
  EXPECT_EQ(g.scene.target, "can");
  EXPECT_GT(g.target_points, 0);
  const World world = World::Build(g.scene, Shapes(), Pr2());
  for (const planner::ViewPose& v :
       planner::MakeActionGrid(planner::ActionGridParams{}, g.scene.start_view)) {
    EXPECT_TRUE(world.RobotCollisions(v).empty()) << v.base_angle_rad << " " << v.torso_m;
  }
  // The start view alone, or without the ring check, is kept.
  spec.ring.reset();
  EXPECT_NEAR(
      GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 1).scene.start_view.base_angle_rad,
      0.9, 1e-12);
  spec.ring = planner::ActionGridParams{};
  spec.start_angles = 1;
  spec.max_draws = 1;
  const std::string error = GenerateError(spec);
  EXPECT_THAT(error, HasSubstr("1 had the robot touch an object at every start view tried"));
  EXPECT_THAT(error, HasSubstr("the robot at the ring view"));
  EXPECT_THAT(error, HasSubstr("touches post"));
}

TEST(SceneGeneratorTest, AStartViewWhereTheRobotTouchesAnObjectIsRefused) {
  // The robot at the post: PlaceRobotAt refuses and leaves it where it was.
  World world = World::Build(PostScene(std::numbers::pi), Shapes(), Pr2());
  EXPECT_EQ(world.PlaceRobotAt({0.0, 0.1}), std::vector<std::string>{"post"});
  EXPECT_NEAR(world.view().base_angle_rad, std::numbers::pi, 1e-12);
  EXPECT_TRUE(world.PlaceRobotAt({2.0, 0.1}).empty());
  EXPECT_NEAR(world.view().base_angle_rad, 2.0, 1e-12);

  RandomSceneSpec spec;
  spec.seed = 4;
  spec.objects = 0;
  spec.base = PostScene(std::numbers::pi);
  planner::ActionGridParams ring;  // views π and π ± π: the first start view's ring meets the post
  ring.base_step_rad = std::numbers::pi;
  ring.base_steps_each_side = 1;
  ring.torso_levels_m = {0.1};
  spec.ring = ring;
  spec.start_angles = 2;  // then π + π: the post's own place
  spec.max_draws = 1;
  const std::string error = GenerateError(spec);
  EXPECT_THAT(error, HasSubstr("1 had the robot touch an object at every start view tried"));
  EXPECT_THAT(error, HasSubstr("2 start views tried: 1 with the robot touching an object, 1 "
                               "with a view of its ring touching one"));
  EXPECT_THAT(error, HasSubstr("touches post"));
  // The ring check, once with a small step, accepts the first start view.
  ring.base_step_rad = 0.2;
  spec.ring = ring;
  const GeneratedScene g = GenerateScene(spec, Shapes(), Pr2(), LaserPreset("pr2"), 1);
  EXPECT_NEAR(g.scene.start_view.base_angle_rad, planner::WrapAngle(std::numbers::pi), 1e-12);
  EXPECT_EQ(g.rejections.views, 1);
}

}  // namespace
}  // namespace vantage::sim
