#include "sim/world/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

namespace vantage::sim {
namespace {

using ::testing::HasSubstr;

constexpr const char* kScene = R"(format_version: 1
seed: 42
table: {shape: rectangular, size_m: [1.0, 0.7], height_m: 0.72, thickness_m: 0.03}
robot:
  start_view: {base_angle_rad: 0.5, torso_m: 0.1}
  ring_radius_m: 1.1
drop: {orientation: random, region_size_m: [0.5, 0.3], clearance_m: 0.004, height_m: 0.02, height_range_m: 0.2, off_table: reject, max_redrops: 0}
objects:
  - name: a
    class: test_box
    pose: {position: [0.1, -0.2, 0.72], quaternion_wxyz: [0.7071067811865476, 0, 0, 0.7071067811865476]}
  - class: test_cylinder
    drop: {}
  - class: test_cylinder
    drop: {xy_m: [0.05, 0.0]}
  - class: test_box
    drop: random
target: a
)";

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseScene(yaml, "s.yaml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneTest, ParsesEveryField) {
  const Scene scene = ParseScene(kScene, "s.yaml");
  EXPECT_EQ(scene.seed, 42U);
  EXPECT_EQ(scene.table.shape, TableSpec::Shape::kRectangular);
  EXPECT_DOUBLE_EQ(scene.table.size_m.x(), 1.0);
  EXPECT_DOUBLE_EQ(scene.table.height_m, 0.72);
  EXPECT_DOUBLE_EQ(scene.start_view.base_angle_rad, 0.5);
  EXPECT_DOUBLE_EQ(scene.start_view.torso_m, 0.1);
  ASSERT_TRUE(scene.ring_radius_m);
  EXPECT_DOUBLE_EQ(*scene.ring_radius_m, 1.1);
  EXPECT_EQ(scene.drop.off_table, DropSpec::OffTable::kReject);
  EXPECT_EQ(scene.drop.orientation, DropSpec::Orientation::kRandom);
  EXPECT_DOUBLE_EQ(scene.drop.clearance_m, 0.004);
  EXPECT_EQ(ParseScene("seed: 1\n").drop.orientation, DropSpec::Orientation::kStable);
  EXPECT_EQ(scene.drop.max_redrops, 0);
  ASSERT_TRUE(scene.drop.region_size_m);
  ASSERT_EQ(scene.objects.size(), 4U);
  EXPECT_EQ(scene.objects[0].name, "a");
  ASSERT_TRUE(scene.objects[0].X_WO);
  EXPECT_NEAR(scene.objects[0].X_WO->linear()(1, 0), 1.0, 1e-15);
  EXPECT_EQ(scene.objects[1].name, "test_cylinder_1");  // default name: class_index
  EXPECT_FALSE(scene.objects[1].X_WO);
  EXPECT_FALSE(scene.objects[1].drop_xy_m);
  ASSERT_TRUE(scene.objects[2].drop_xy_m);
  EXPECT_DOUBLE_EQ(scene.objects[2].drop_xy_m->x(), 0.05);
  EXPECT_EQ(scene.target, "a");
  EXPECT_DOUBLE_EQ(scene.table.CircumRadius(), 0.5 * std::hypot(1.0, 0.7));
  EXPECT_TRUE(scene.table.Covers(0.49, 0.34));
  EXPECT_FALSE(scene.table.Covers(0.49, 0.34, 0.02));
}

TEST(SceneTest, WritingAndReadingGivesTheSameNumbers) {
  Scene scene = ParseScene(kScene, "s.yaml");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::AngleAxisd(0.123456789, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.1 / 3.0, -2.0 / 7.0, 0.75 + 1e-9);
  scene.objects[1].X_WO = X;
  const std::string yaml = SceneToYaml(scene);
  const Scene again = ParseScene(yaml, "again.yaml");
  // Rotations travel as quaternions: equal to rounding (1e-15), not bit for bit.
  ASSERT_TRUE(again.objects[1].X_WO);
  EXPECT_EQ(again.objects[1].X_WO->translation(), X.translation());  // exact
  EXPECT_TRUE(again.objects[1].X_WO->linear().isApprox(X.linear(), 1e-15));
  EXPECT_EQ(again.seed, scene.seed);
  EXPECT_EQ(again.start_view, scene.start_view);
  EXPECT_EQ(again.objects[2].drop_xy_m, scene.objects[2].drop_xy_m);
  EXPECT_EQ(again.target, "a");
  EXPECT_EQ(again.drop.orientation, DropSpec::Orientation::kRandom);
  EXPECT_EQ(again.drop.clearance_m, 0.004);
}

TEST(SceneTest, UnknownKeysAreErrorsWithFieldAndLine) {
  EXPECT_THAT(ErrorOf("seed: 1\ntabel: {}\n"), HasSubstr("s.yaml:2: tabel: unknown key"));
  EXPECT_THAT(ErrorOf("table: {shape: round, radius: 0.5}\n"),
              HasSubstr("table.radius: unknown key"));
  EXPECT_THAT(ErrorOf("objects:\n  - class: a\n    drop: {}\n    colour: red\n"),
              HasSubstr("s.yaml:4: objects[0].colour: unknown key"));
}

TEST(SceneTest, BadValuesAreErrors) {
  EXPECT_THAT(ErrorOf("seed: [1\n"), HasSubstr("malformed YAML"));
  EXPECT_THAT(ErrorOf("seed: -3\n"), HasSubstr("seed: must be a non-negative integer"));
  EXPECT_THAT(ErrorOf("table: {shape: oval}\n"),
              HasSubstr("table.shape: must be round or rectangular"));
  EXPECT_THAT(ErrorOf("table: {radius_m: -1}\n"), HasSubstr("table.radius_m: must lie in"));
  EXPECT_THAT(ErrorOf("table: {height_m: tall}\n"), HasSubstr("table.height_m: must be a number"));
  EXPECT_THAT(ErrorOf("objects:\n  - drop: {}\n"), HasSubstr("objects[0].class: is required"));
  EXPECT_THAT(ErrorOf("objects:\n  - class: a\n"), HasSubstr("give exactly one of pose and drop"));
  EXPECT_THAT(ErrorOf("objects:\n  - {class: a, drop: {}, pose: {position: [0, 0, 0], "
                      "quaternion_wxyz: [1, 0, 0, 0]}}\n"),
              HasSubstr("give exactly one of pose and drop"));
  EXPECT_THAT(
      ErrorOf(
          "objects:\n  - {class: a, pose: {position: [0, 0], quaternion_wxyz: [1, 0, 0, 0]}}\n"),
      HasSubstr("objects[0].pose.position: must be a list of 3 numbers"));
  EXPECT_THAT(ErrorOf("objects:\n  - {class: a, pose: {position: [0, 0, 0], quaternion_wxyz: [0.5, "
                      "0, 0, 0]}}\n"),
              HasSubstr("must be a unit quaternion"));
  EXPECT_THAT(
      ErrorOf("objects:\n  - {name: x, class: a, drop: {}}\n  - {name: x, class: b, drop: {}}\n"),
      HasSubstr("'x' names two objects"));
  EXPECT_THAT(ErrorOf("objects:\n  - {name: x, class: a, drop: {}}\ntarget: y\n"),
              HasSubstr("target: 'y' names no object"));
  EXPECT_THAT(ErrorOf("format_version: 2\n"), HasSubstr("format_version"));
  EXPECT_THAT(ErrorOf("drop: {off_table: maybe}\n"),
              HasSubstr("drop.off_table: must be redrop or reject"));
  EXPECT_THAT(ErrorOf("drop: {orientation: sideways}\n"),
              HasSubstr("s.yaml:1: drop.orientation: must be stable or random, got sideways"));
  EXPECT_THAT(ErrorOf("drop: {clearance_m: -0.1}\n"), HasSubstr("drop.clearance_m: must lie in"));
}

// Before: an object could be posed 1e5 m away or below the floor (z < 0), and a file could list
// any number of objects.
TEST(SceneTest, PosesStayInsideTheWorldAndCountsAreBounded) {
  const auto posed = [](const std::string& position) {
    return ErrorOf("objects:\n  - {class: a, pose: {position: " + position +
                   ", quaternion_wxyz: [1, 0, 0, 0]}}\n");
  };
  EXPECT_THAT(posed("[0, 0, -0.2]"),
              HasSubstr("s.yaml:2: objects[0].pose.position[2]: must lie in [0, 5], got -0.2"));
  EXPECT_THAT(posed("[1e5, 0, 0.8]"),
              HasSubstr("objects[0].pose.position[0]: must lie in [-20, 20], got 100000"));
  EXPECT_THAT(posed("[0, -25, 0.8]"), HasSubstr("objects[0].pose.position[1]: must lie in"));
  EXPECT_THAT(posed("[0, 0, .nan]"), HasSubstr("objects[0].pose.position[2]: must be a number"));
  EXPECT_EQ(posed("[0.1, -0.2, 0.75]"), "no error");
  EXPECT_THAT(ErrorOf("objects:\n  - {class: a, drop: {xy_m: [30, 0]}}\n"),
              HasSubstr("objects[0].drop.xy_m[0]: must lie in [-20, 20]"));
  std::string many = "objects:\n";
  for (int i = 0; i <= kMaxSceneObjects; ++i) many += "  - {class: a, drop: random}\n";
  EXPECT_THAT(ErrorOf(many), HasSubstr("objects: 101 objects, more than the 100 a scene may hold"));
}

TEST(SceneTest, FilesAreWrittenWholeOrNotAtAll) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vantage_scene_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Scene scene = ParseScene(kScene, "s.yaml");
  SaveScene(scene, dir / "s.yaml");
  const Scene loaded = LoadScene(dir / "s.yaml");
  EXPECT_EQ(loaded.objects.size(), scene.objects.size());
  EXPECT_EQ(loaded.objects[0].X_WO->translation(), scene.objects[0].X_WO->translation());
  EXPECT_EQ(loaded.seed, scene.seed);
  EXPECT_THROW(SaveScene(scene, dir / "missing" / "s.yaml"), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
  try {
    LoadScene(dir / "absent.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("absent.yaml"));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vantage::sim
