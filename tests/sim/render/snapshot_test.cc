#include "sim/render/snapshot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "sim/laser/laser.h"
#include "tests/sim/laser/test_scenes.h"

namespace vantage::sim {
namespace {

constexpr std::array<float, 4> kWood{0.62F, 0.45F, 0.28F, 1.0F};

WorldGeometry Coloured(WorldGeometry geometry) {
  for (BodyGeometry& body : geometry.bodies) {
    if (body.kind == BodyKind::kTable) body.rgba = kWood;
    if (body.kind == BodyKind::kFloor) body.rgba = {0.55F, 0.55F, 0.55F, 1.0F};
    if (body.kind == BodyKind::kRobot) body.rgba = {0.85F, 0.85F, 0.88F, 1.0F};
  }
  return geometry;
}

bool IsBackground(const std::array<std::uint8_t, 3>& px) {
  return px[0] == kBackgroundRgb[0] && px[1] == kBackgroundRgb[1] && px[2] == kBackgroundRgb[2];
}

int CountDifferent(const Image& a, const Image& b) {
  int n = 0;
  for (int y = 0; y < a.height_px; ++y) {
    for (int x = 0; x < a.width_px; ++x) n += a.At(x, y) != b.At(x, y) ? 1 : 0;
  }
  return n;
}

// Where the tests leave their pictures for people to look at.
std::filesystem::path OutputDir() {
  const std::filesystem::path dir = std::filesystem::path(VANTAGE_BINARY_DIR) / "test_output";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Snapshot, BareTableRendersHeadlessWithTheTableUnderTheCentre) {
  SnapshotRenderer renderer(640, 480);
  EXPECT_FALSE(renderer.renderer_name().empty());
  const WorldGeometry geometry = Coloured(testing::BareTable());
  const Image image = renderer.Render(geometry, OverviewCamera(geometry));
  ASSERT_EQ(image.width_px, 640);
  ASSERT_EQ(image.height_px, 480);
  ASSERT_EQ(image.rgb.size(), 640U * 480U * 3U);
  // The top rows look over the floor's far edge: background.
  EXPECT_TRUE(IsBackground(image.At(320, 2)));
  EXPECT_TRUE(IsBackground(image.At(5, 5)));
  // The centre of the image is on the table top: a lit shade of the wood colour, whose channel
  // ratios lighting does not change (white light, no specular).
  const auto px = image.At(320, 240);
  ASSERT_FALSE(IsBackground(px));
  EXPECT_NEAR(static_cast<double>(px[1]) / px[0], kWood[1] / kWood[0], 0.03);
  EXPECT_NEAR(static_cast<double>(px[2]) / px[0], kWood[2] / kWood[0], 0.03);
  WritePng(OutputDir() / "snapshot_bare_table.png", image);
}

TEST(Snapshot, EveryObjectHasAVisibleSilhouette) {
  SnapshotRenderer renderer(640, 480);
  const WorldGeometry full = Coloured(testing::ClutteredTable(10));
  const Camera camera = OverviewCamera(full);
  const Image with_all = renderer.Render(full, camera);
  for (std::size_t k = 0; k < full.bodies.size(); ++k) {
    if (full.bodies[k].kind != BodyKind::kObject) continue;
    WorldGeometry without = full;
    without.bodies.erase(without.bodies.begin() + static_cast<std::ptrdiff_t>(k));
    const Image image = renderer.Render(without, camera);
    EXPECT_GT(CountDifferent(with_all, image), 0) << full.bodies[k].name;
  }
}

TEST(Snapshot, ObjectsOfOneClassShareAColourAndClassesDiffer) {
  EXPECT_EQ(ClassColour("mug"), ClassColour("mug"));
  EXPECT_NE(ClassColour("mug"), ClassColour("box"));
  EXPECT_NE(ClassColour("box"), ClassColour("ball"));
  BodyGeometry table;
  table.kind = BodyKind::kTable;
  table.rgba = kWood;
  EXPECT_EQ(BodyColour(table), kWood);
}

TEST(Snapshot, LaserPointsTargetYellowOthersGreyAndSameBytesTwice) {
  WorldGeometry geometry = Coloured(testing::ClutteredTable(10));
  const Eigen::Isometry3d X_WBase = testing::BasePose(-0.6, 1.1);
  testing::AddRobot(geometry, X_WBase, 100);
  geometry = Coloured(geometry);
  const LaserParams params;
  const auto poses = testing::LaserPoses(X_WBase, 0.15, TiltAngles(params));
  const SweepResult sweep = Sweep(geometry, params, poses, 1, 2);
  SnapshotOverlays overlays;
  overlays.points_W = sweep.scan.p_W;
  for (int id : sweep.hit_body_id) overlays.point_is_target.push_back(id == 10);
  overlays.sensor_origins_W = {poses.front().translation()};

  SnapshotRenderer renderer(640, 480);
  const Image plain = renderer.Render(geometry, OverviewCamera(geometry));
  const Image with_points = renderer.Render(geometry, OverviewCamera(geometry), overlays);
  int yellow = 0;
  for (int y = 0; y < with_points.height_px; ++y) {
    for (int x = 0; x < with_points.width_px; ++x) {
      const auto px = with_points.At(x, y);
      yellow += (px[0] > 240 && px[1] > 200 && px[1] < 235 && px[2] < 20) ? 1 : 0;
    }
  }
  EXPECT_GT(yellow, 100);
  EXPECT_GT(CountDifferent(plain, with_points), 5000);
  // Same input, same pixels and PNG bytes: again on this renderer, and on a fresh one.
  const Image again = renderer.Render(geometry, OverviewCamera(geometry), overlays);
  EXPECT_EQ(CountDifferent(with_points, again), 0);
  EXPECT_TRUE(EncodePng(with_points) == EncodePng(again));
  SnapshotRenderer other(640, 480);
  const Image fresh = other.Render(geometry, OverviewCamera(geometry), overlays);
  EXPECT_EQ(CountDifferent(with_points, fresh), 0);
  EXPECT_TRUE(EncodePng(fresh) == EncodePng(with_points));
  WritePng(OutputDir() / "snapshot_overview_points.png", with_points);
  const Image eye = renderer.Render(geometry, RobotCamera(poses.front()), overlays);
  WritePng(OutputDir() / "snapshot_robot_points.png", eye);
  // Round trip through the file.
  const Image back = ReadPng(OutputDir() / "snapshot_overview_points.png");
  EXPECT_EQ(back.rgb, with_points.rgb);
}

TEST(Snapshot, LaserPointsAreTwoPixelSquaresDepthTestedAgainstTheWorld) {
  const WorldGeometry geometry = Coloured(testing::BareTable());
  SnapshotRenderer renderer(640, 480);
  const Camera camera = OverviewCamera(geometry);
  const Image plain = renderer.Render(geometry, camera);
  // On the table top: a 2×2 px grey square. Inside the table slab (2 mm under its top, so 8 mm
  // under it after the 1 cm nudge towards the eye): hidden.
  SnapshotOverlays on_top;
  on_top.points_W = {{0.05, 0.02, testing::kTableTop}};
  SnapshotOverlays inside;
  inside.points_W = {{0.05, 0.02, testing::kTableTop - 0.018}};
  const Image seen = renderer.Render(geometry, camera, on_top);
  EXPECT_EQ(CountDifferent(plain, seen), 4);
  for (int y = 0; y < seen.height_px; ++y) {
    for (int x = 0; x < seen.width_px; ++x) {
      if (seen.At(x, y) != plain.At(x, y)) {
        EXPECT_EQ(seen.At(x, y), (std::array<std::uint8_t, 3>{89, 89, 97}));
      }
    }
  }
  EXPECT_EQ(CountDifferent(plain, renderer.Render(geometry, camera, inside)), 0);
  // A later point at the same place wins (as GL_POINTS with GL_LEQUAL): yellow.
  on_top.points_W.push_back(on_top.points_W.front());
  on_top.point_is_target = {false, true};
  const Image both = renderer.Render(geometry, camera, on_top);
  int yellow = 0;
  for (int y = 0; y < both.height_px; ++y) {
    for (int x = 0; x < both.width_px; ++x) {
      yellow += both.At(x, y) == std::array<std::uint8_t, 3>{255, 219, 0} ? 1 : 0;
    }
  }
  EXPECT_EQ(yellow, 4);
}

TEST(Snapshot, OverlaysHypothesesAndObstaclePrimitives) {
  WorldGeometry geometry = Coloured(testing::ClutteredTable(4));
  SnapshotOverlays overlays;
  for (int i = 0; i < 3; ++i) {
    HypothesisOverlay h;
    h.hypothesis.class_name = "mug";
    h.hypothesis.p = 0.2 + 0.4 * i;
    h.hypothesis.X_WO = testing::Translation(-0.2 + 0.2 * i, -0.3, testing::kTableTop + 0.06);
    h.mesh_O = std::make_shared<const TriangleMesh>(MakeCylinderMesh(0.05, 0.12, 32));
    overlays.hypotheses.push_back(h);
  }
  HypothesisOverlay cloud_only;
  cloud_only.hypothesis.p = 1.0;
  for (int i = 0; i < 200; ++i) {
    cloud_only.hypothesis.cloud_W.emplace_back(0.3, -0.05 + 0.0005 * i, testing::kTableTop + 0.1);
  }
  overlays.hypotheses.push_back(cloud_only);
  planner::ObstaclePrimitive sphere;
  sphere.kind = planner::ObstaclePrimitive::Kind::kSphere;
  sphere.center_W = {-0.2, 0.15, testing::kTableTop + 0.05};
  sphere.radius_m = 0.06;
  sphere.z_min_m = testing::kTableTop;
  sphere.z_max_m = testing::kTableTop + 0.11;
  planner::ObstaclePrimitive cylinder;
  cylinder.kind = planner::ObstaclePrimitive::Kind::kCylinder;
  cylinder.center_W = {0.1, -0.25, testing::kTableTop};
  cylinder.radius_m = 0.045;
  cylinder.z_min_m = testing::kTableTop;
  cylinder.z_max_m = testing::kTableTop + 0.16;
  planner::ObstaclePrimitive box;
  box.kind = planner::ObstaclePrimitive::Kind::kBox;
  box.X_WB = testing::Translation(0.2, 0.1, testing::kTableTop + 0.1);
  box.half_extents_m = {0.05, 0.07, 0.11};
  overlays.obstacles = {sphere, cylinder, box};

  SnapshotRenderer renderer(640, 480);
  const Image plain = renderer.Render(geometry, OverviewCamera(geometry));
  const Image image = renderer.Render(geometry, OverviewCamera(geometry), overlays);
  int magenta = 0;
  for (int y = 0; y < image.height_px; ++y) {
    for (int x = 0; x < image.width_px; ++x) {
      const auto px = image.At(x, y);
      magenta += (px[0] > 200 && px[1] < 20 && px[2] > 200) ? 1 : 0;
    }
  }
  EXPECT_GT(magenta, 300);
  EXPECT_GT(CountDifferent(plain, image), 1500);
  WritePng(OutputDir() / "snapshot_overlays.png", image);
  // Probability colours run from blue to red.
  EXPECT_GT(ProbabilityColour(0.0)[2], 0.9F);
  EXPECT_GT(ProbabilityColour(1.0)[0], 0.9F);
  EXPECT_LT(ProbabilityColour(0.5)[0], 0.1F);
}

TEST(Snapshot, RejectsABadSizeAndAnUnwritablePath) {
  EXPECT_THROW(SnapshotRenderer(0, 480), std::runtime_error);
  Image image;
  EXPECT_THROW(EncodePng(image), std::invalid_argument);
  image.width_px = 2;
  image.height_px = 2;
  image.rgb.assign(12, 0);
  EXPECT_THROW(WritePng("/nonexistent-dir/x.png", image), std::runtime_error);
  EXPECT_THROW(ReadPng("/nonexistent-dir/x.png"), std::runtime_error);
}

}  // namespace
}  // namespace vantage::sim
