// Perception on real depth-sensor clouds from PCL's test data (../shared/data/pcl, see
// SOURCES.md for the known answers). Skips when ../shared is absent.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "planner/perception/cloud_ops.h"
#include "planner/perception/pcd_io.h"
#include "planner/perception/perception.h"
#include "planner/perception/primitives.h"
#include "tests/test_support.h"

namespace vantage::planner {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Scan ToScan(const std::vector<Eigen::Vector3d>& p_C, const Eigen::Isometry3d& X_WC) {
  Scan scan;
  for (const auto& p : p_C) scan.p_W.push_back(X_WC * p);
  scan.origin_W.assign(scan.p_W.size(), X_WC.translation());
  return scan;
}

TEST(RealData, MugSceneTablePlaneAndCylinder) {
  VANTAGE_REQUIRE_SHARED(shared);
  const auto p_C = LoadPcdPoints(shared / "data/pcl/table_scene_mug_stereo_textured.pcd");
  const PerceptionParams params;
  const UpFrame up = EstimateUpFrame(p_C, Eigen::Vector3d::Zero(), std::nullopt, params);
  ASSERT_EQ(up.status, PerceptionStatus::kOk) << up.message;
  // PCL's reference plane (SOURCES.md), compared up to sign.
  Eigen::Vector4d ref(-0.0161854, 0.837724, 0.545855, -0.528787);
  ref /= ref.head<3>().norm();
  if (ref.head<3>().dot(up.plane_C.head<3>()) < 0) ref = -ref;
  const double angle = std::acos(std::min(1.0, ref.head<3>().dot(up.plane_C.head<3>())));
  std::cout << "table plane: " << up.plane_C.transpose() << ", " << angle / kDeg << " deg and "
            << std::abs(up.plane_C(3) - ref(3)) * 1000 << " mm from PCL's\n";
  EXPECT_LT(angle, 1.0 * kDeg);
  EXPECT_LT(std::abs(up.plane_C(3) - ref(3)), 0.005);

  // The mug: segment with a hint at PCL's cylinder reference point, fit its primitive.
  const Eigen::Vector3d hint_W = up.X_WC * Eigen::Vector3d(0.0452105, 0.0924601, 0.790215);
  const Segmentation seg = Segment(ToScan(p_C, up.X_WC), hint_W, params);
  ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
  const auto& target = seg.observation.target_W;
  const auto normals = perception::EstimateNormals(target, params.normal_radius_m,
                                                   {seg.observation.sensor_origin_W});
  const Eigen::Vector3d n = seg.observation.table_plane_W.head<3>();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : target) c += p;
  c /= static_cast<double>(target.size());
  const double table_z =
      -(seg.observation.table_plane_W(3) + n.x() * c.x() + n.y() * c.y()) / n.z();
  const PrimitiveFit fit = FitObstaclePrimitive(target, normals, table_z, params, 1);
  std::cout << "mug: " << target.size() << " points, cylinder share "
            << fit.cylinder_inlier_fraction << ", radius " << fit.primitive.radius_m * 1000
            << " mm (PCL: 39.6 mm)\n";
  ASSERT_EQ(fit.primitive.kind, ObstaclePrimitive::Kind::kCylinder);
  EXPECT_NEAR(fit.primitive.radius_m, 0.0396354, 0.003);
  // The mug stands on the table: its axis is near W's z. (PCL's reference axis is itself 14°
  // from its table normal; ours is within 10°.)
  EXPECT_GT(std::abs(fit.primitive.axis_W.z()), std::cos(10 * kDeg));
}

TEST(RealData, MilkCartonRegistersBackAfterPlanarMoves) {
  VANTAGE_REQUIRE_SHARED(shared);
  const auto scene_C = LoadPcdPoints(shared / "data/pcl/milk_cartoon_all_small_clorox.pcd");
  const auto milk_C = LoadPcdPoints(shared / "data/pcl/milk.pcd");
  PerceptionParams params;
  const UpFrame up = EstimateUpFrame(scene_C, Eigen::Vector3d::Zero(), std::nullopt, params);
  ASSERT_EQ(up.status, PerceptionStatus::kOk) << up.message;

  // The class: the carton's model cloud in W (O = W: the table is z = 0 there, so the stable
  // pose is the identity and the model's pose in the scene is X_WO = I).
  ObjectClass milk;
  milk.name = "milk";
  std::vector<Eigen::Vector3d> model_W;
  for (const auto& p : milk_C) {
    if (p.allFinite()) model_W.push_back(up.X_WC * p);
  }
  milk.cloud.p_O = perception::VoxelCentroids(model_W, 0.003);
  milk.cloud.n_O =
      perception::EstimateNormals(milk.cloud.p_O, params.normal_radius_m, {up.X_WC.translation()});
  milk.cloud.label.assign(milk.cloud.p_O.size(), 0);
  milk.symmetries.push_back(SymmetryDef{});
  milk.stable_poses.push_back(StablePose{});
  const std::vector<ObjectClass> classes = {milk};
  const PreparedDatabase prepared = PrepareDatabase(classes, params);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : milk.cloud.p_O) centroid += p;
  centroid /= static_cast<double>(milk.cloud.p_O.size());

  // The scene's carton, segmented with a hint at the model's centroid.
  const Segmentation seg = Segment(ToScan(scene_C, up.X_WC), centroid, params);
  ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;

  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> uxy(-0.1, 0.1), uyaw(-std::numbers::pi, std::numbers::pi);
  int good = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const PlanarPose move{uxy(rng), uxy(rng), uyaw(rng)};
    // Move the carton's copy about its own centroid by (yaw), then by (x, y).
    const Eigen::Isometry3d X =
        ToIsometry({centroid.x() + move.x_m, centroid.y() + move.y_m, move.yaw_rad}) *
        ToIsometry({-centroid.x(), -centroid.y(), 0.0});
    Observation obs = seg.observation;
    for (auto& p : obs.target_W) p = X * p;
    obs.sensor_origin_W = X * obs.sensor_origin_W;
    const HypothesisSet set = GenerateHypotheses(obs, classes, prepared, params);
    ASSERT_EQ(set.status, PerceptionStatus::kOk) << set.message;
    ASSERT_FALSE(set.registrations.empty());
    const Eigen::Isometry3d& X_WO = set.registrations[0].X_WO;
    const double t_err = (X_WO * centroid - X * centroid).norm();
    const double yaw_err = std::abs(AngleDifference(YawOf(X_WO.linear()), YawOf(X.linear())));
    std::cout << "trial " << trial << ": fitness " << set.registrations[0].fitness_m * 1000
              << " mm, error " << t_err * 1000 << " mm, " << yaw_err / kDeg << " deg\n";
    good += (t_err < 0.005 && yaw_err < 2 * kDeg) ? 1 : 0;
  }
  EXPECT_GE(good, 9);
}

TEST(RealData, MissingFileNamesIt) {
  try {
    LoadPcdPoints("/nonexistent/cloud.pcd");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/cloud.pcd"), std::string::npos);
  }
}

}  // namespace
}  // namespace vantage::planner
