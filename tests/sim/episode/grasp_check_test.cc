#include "sim/episode/grasp_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "planner/decision/grasp.h"
#include "sim/core/triangle_mesh.h"
#include "sim/world/object_catalog.h"
#include "sim/world/world.h"

namespace vantage::sim {
namespace {

// A 1 m table top (top face at z = 0.75) and a 5 × 5 × 10 cm box standing on it at the origin.
WorldGeometry TableAndBox() {
  WorldGeometry geometry;
  BodyGeometry table;
  table.body_id = 0;
  table.kind = BodyKind::kTable;
  table.name = "table";
  table.mesh = std::make_shared<const TriangleMesh>(MakeBoxMesh({1.0, 1.0, 0.04}));
  table.X_WB.translation() = Eigen::Vector3d(0, 0, 0.73);
  geometry.bodies.push_back(table);
  BodyGeometry box;
  box.body_id = 1;
  box.kind = BodyKind::kObject;
  box.name = "target_box";
  box.class_name = "test_box";
  box.mesh = std::make_shared<const TriangleMesh>(MakeBoxMesh({0.05, 0.05, 0.10}));
  box.X_WB.translation() = Eigen::Vector3d(0, 0, 0.80);
  geometry.bodies.push_back(box);
  return geometry;
}

const Pr2Model& Pr2() {
  static const Pr2Model pr2 = Pr2Model::LoadDefault();
  return pr2;
}

// Side grasp: approach along +x, fingers closing along y, tool frame at the box centre.
Eigen::Isometry3d SideGrasp(double z_m) {
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.translation() = Eigen::Vector3d(0, 0, z_m);
  return X_WG;
}

TEST(GraspChecker, OpenGripperAroundTheBoxClosesOnIt) {
  const GraspChecker checker(TableAndBox(), Pr2());
  const GraspCheck check = checker.Check(SideGrasp(0.80), 0.08, "target_box");
  EXPECT_TRUE(check.feasible) << check.reason;
  EXPECT_TRUE(check.collisions.empty());
  EXPECT_TRUE(check.left_finger_contact);
  EXPECT_TRUE(check.right_finger_contact);
  // The fingers meet the 5 cm box at a gap of about 5 cm (2 mm closing steps).
  EXPECT_NEAR(check.contact_opening_m, 0.05, 0.003);
}

TEST(GraspChecker, GripperThroughTheTableIsInfeasible) {
  const GraspChecker checker(TableAndBox(), Pr2());
  const GraspCheck check = checker.Check(SideGrasp(0.755), 0.08, "target_box");
  EXPECT_FALSE(check.feasible);
  ASSERT_FALSE(check.collisions.empty());
  EXPECT_EQ(check.collisions.front(), "table");
}

TEST(GraspChecker, TooNarrowAnOpeningCutsTheTarget) {
  const GraspChecker checker(TableAndBox(), Pr2());
  const GraspCheck check = checker.Check(SideGrasp(0.80), 0.03, "target_box");
  EXPECT_FALSE(check.feasible);
  EXPECT_NE(check.reason.find("target_box"), std::string::npos) << check.reason;
}

TEST(GraspChecker, GripperBesideTheBoxClosesOnNothing) {
  const GraspChecker checker(TableAndBox(), Pr2());
  Eigen::Isometry3d X_WG = SideGrasp(0.80);
  X_WG.translation().y() = 0.2;
  const GraspCheck check = checker.Check(X_WG, 0.08, "target_box");
  EXPECT_FALSE(check.feasible);
  EXPECT_NE(check.reason.find("either finger"), std::string::npos) << check.reason;
}

TEST(GraspChecker, UnknownTargetIsAnError) {
  const GraspChecker checker(TableAndBox(), Pr2());
  EXPECT_THROW(checker.Check(SideGrasp(0.8), 0.08, "nope"), std::invalid_argument);
}

// The oracle on the database's classes, each resting on the table in each stable pose: where
// the table blocks every grasp (no usable grasp in that pose) it finds none, and it finds one
// for an upright mug; max_count bounds what it returns.
TEST(FeasibleTrueGrasps, FindsNoneWhereTheTableBlocksEveryGraspAndOnlyWhatThePlannerWouldTake) {
  const std::filesystem::path dir = planner::DefaultObjectDatabaseDir();
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no object database at " << dir;
  const planner::ObjectDatabase database = planner::ObjectDatabase::Load(dir);
  const ObjectCatalog catalog = ObjectCatalog::FromDatabase(database);
  const planner::GraspParams filter;
  int blocked_poses = 0, graspable_poses = 0;
  for (const planner::ObjectClass& object_class : database.classes()) {
    for (std::size_t s = 0; s < object_class.stable_poses.size(); ++s) {
      Scene scene;
      Eigen::Isometry3d X_WO = object_class.stable_poses[s].X_PO();
      X_WO.translation().z() += scene.table.height_m;
      scene.objects.push_back({"it", object_class.name, X_WO, std::nullopt});
      const World world = World::Build(scene, catalog, Pr2());
      const GraspChecker checker(world.Geometry(), Pr2());
      const std::vector<std::string> all =
          FeasibleTrueGrasps(checker, object_class, X_WO, "it", scene.table.height_m, filter);
      const std::vector<std::string> one =
          FeasibleTrueGrasps(checker, object_class, X_WO, "it", scene.table.height_m, filter, 1);
      ASSERT_LE(one.size(), 1U);
      EXPECT_EQ(one.empty(), all.empty()) << object_class.name << " pose " << s;
      if (!one.empty()) {
        EXPECT_EQ(one.front(), all.front());
      }
      // Out of reach: nothing.
      planner::GraspParams too_high = filter;
      too_high.reach_z_min_m = 2.0;
      too_high.reach_z_max_m = 3.0;
      EXPECT_TRUE(
          FeasibleTrueGrasps(checker, object_class, X_WO, "it", scene.table.height_m, too_high)
              .empty());
      if (object_class.stable_poses[s].grasp_indices.empty()) {
        EXPECT_TRUE(all.empty()) << object_class.name << " pose " << s << ": " << all.size();
        ++blocked_poses;
      }
      // Every grasp found is one the planner's filter passes at the true pose.
      planner::Hypothesis truth;
      truth.X_WO = X_WO;
      planner::Observation table_only;
      table_only.table_plane_W = Eigen::Vector4d(0, 0, 1, -scene.table.height_m);
      const auto candidates = planner::EvaluateGrasps(truth, object_class, table_only, filter);
      for (const std::string& name : all) {
        const auto it = std::find_if(candidates.begin(), candidates.end(),
                                     [&](const auto& c) { return c.name == name; });
        ASSERT_NE(it, candidates.end());
        EXPECT_TRUE(it->feasible) << object_class.name << " pose " << s << " grasp " << name;
      }
      if (object_class.name == "mug" && object_class.stable_poses[s].R_PO.isIdentity(1e-9)) {
        EXPECT_FALSE(all.empty()) << "the upright mug";
      }
      graspable_poses += all.empty() ? 0 : 1;
    }
  }
  EXPECT_GT(blocked_poses, 0);  // e.g. the plate flat, pans upside down
  EXPECT_GT(graspable_poses, 5);
}

}  // namespace
}  // namespace vantage::sim
