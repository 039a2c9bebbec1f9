// Segment / SegmentWithLabels on synthetic table scenes with known answers, including touching
// objects and every bad-input status.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "planner/perception/cloud_ops.h"
#include "planner/perception/perception.h"
#include "tests/planner/perception/synthetic.h"

namespace vantage::planner {
namespace {

using testing::MakeBox;
using testing::MakeCup;
using testing::MakeScan;
using testing::PartialView;

const Eigen::Vector3d kSensor(-0.9, 0.1, 1.5);

Eigen::Isometry3d At(double x, double y, double yaw, double z = 0.7) {
  return ToIsometry(PlanarPose{x, y, yaw}, z);
}

Eigen::Vector3d Centroid(const std::vector<Eigen::Vector3d>& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& q : p) c += q;
  return c / static_cast<double>(p.size());
}

TEST(Segment, TableTargetAndObstacleWithPrimitive) {
  const ObjectClass cup = MakeCup("cup", 0.04, 0.1, true);
  const ObjectClass box = MakeBox("box", 0.12, 0.08, 0.15);
  // The handle turned sideways so the view links it to the body (a handle seen only behind
  // the body is a separate cluster in any Euclidean segmentation).
  auto pts = PartialView(cup, At(0.05, 0.0, std::numbers::pi * 0.75), kSensor, 0.001, 1);
  const auto box_pts = PartialView(box, At(0.05, 0.2, 0.0), kSensor, 0.001, 2);
  pts.insert(pts.end(), box_pts.begin(), box_pts.end());
  const Scan scan = MakeScan(pts, kSensor);
  const Segmentation seg = Segment(scan, Eigen::Vector3d(0.05, 0.0, 0.75), PerceptionParams{});
  ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
  EXPECT_EQ(seg.dropped_nonfinite, 0);
  const Observation& obs = seg.observation;
  // Object points just above the table (inside the RANSAC band) pull the fit by well under 0.1 mm.
  EXPECT_NEAR(obs.table_plane_W.z(), 1.0, 1e-6);
  EXPECT_NEAR(obs.table_plane_W(3), -0.7, 1e-4);
  EXPECT_GT(obs.table_W.size(), 10000u);
  ASSERT_EQ(obs.obstacle_clusters.size(), 1u);
  ASSERT_EQ(obs.primitives.size(), 1u);
  EXPECT_EQ(obs.primitives[0].kind, ObstaclePrimitive::Kind::kBox);
  // The target is the cup: its centroid is near the cup, and every target point is a cup point.
  const Eigen::Vector3d c = Centroid(obs.target_W);
  EXPECT_LT((c.head<2>() - Eigen::Vector2d(0.05, 0.0)).norm(), 0.03);
  for (const auto& p : obs.target_W) EXPECT_LT(p.y(), 0.12);
  for (const auto& p : obs.obstacle_W) EXPECT_GT(p.y(), 0.1);
  EXPECT_NEAR(obs.sensor_origin_W.x(), kSensor.x(), 1e-12);
}

// The table's RANSAC and the normals run on `threads` workers: the same segmentation for any
// count, to the last bit.
TEST(Segment, IdenticalForAnyThreadCount) {
  const ObjectClass cup = MakeCup("cup", 0.04, 0.1, true);
  const ObjectClass box = MakeBox("box", 0.12, 0.08, 0.15);
  auto pts = PartialView(cup, At(0.05, 0.0, 1.0), kSensor, 0.001, 3);
  const auto box_pts = PartialView(box, At(0.05, 0.2, 0.3), kSensor, 0.001, 4);
  pts.insert(pts.end(), box_pts.begin(), box_pts.end());
  const Scan scan = MakeScan(pts, kSensor);
  PerceptionParams params;
  params.threads = 1;
  const Segmentation one = Segment(scan, Eigen::Vector3d(0.05, 0.0, 0.75), params);
  ASSERT_EQ(one.status, PerceptionStatus::kOk) << one.message;
  std::vector<double> variation_one, variation_many;
  const auto normals_one = perception::EstimateNormals(scan.p_W, 0.01, {kSensor}, &variation_one);
  for (const int threads : {2, 3, 7}) {
    EXPECT_EQ(perception::EstimateNormals(scan.p_W, 0.01, {kSensor}, &variation_many, threads),
              normals_one)
        << threads;
    EXPECT_EQ(variation_many, variation_one) << threads;
    params.threads = threads;
    const Segmentation many = Segment(scan, Eigen::Vector3d(0.05, 0.0, 0.75), params);
    ASSERT_EQ(many.status, PerceptionStatus::kOk) << many.message;
    EXPECT_EQ(many.observation.table_plane_W, one.observation.table_plane_W) << threads;
    EXPECT_EQ(many.observation.table_W, one.observation.table_W) << threads;
    EXPECT_EQ(many.observation.target_W, one.observation.target_W) << threads;
    EXPECT_EQ(many.observation.obstacle_W, one.observation.obstacle_W) << threads;
  }
}

// Touching objects: two upright cans side by side in contact. Their tops are coplanar and
// adjacent, so Euclidean clustering alone joins them; the footprint split parts them.
// (Known limit, see README: boxes touching face to face with coplanar visible faces stay one.)
TEST(Segment, TouchingObjectsAreKeptApart) {
  const ObjectClass can = MakeCup("can", 0.035, 0.12, false);
  struct Case {
    const char* name;
    std::vector<Eigen::Vector3d> a, b;
  };
  std::vector<Case> cases;
  {
    // Axes 7.0 cm apart: the mantles touch along a vertical line facing the sensor's side.
    Case k{"can-can", PartialView(can, At(0.0, -0.035, 0), kSensor, 0.0007, 3),
           PartialView(can, At(0.0, 0.035, 0), kSensor, 0.0007, 4)};
    cases.push_back(k);
  }
  for (const Case& k : cases) {
    std::vector<Eigen::Vector3d> pts = k.a;
    pts.insert(pts.end(), k.b.begin(), k.b.end());
    const Segmentation seg = Segment(MakeScan(pts, kSensor), Centroid(k.a), PerceptionParams{});
    ASSERT_EQ(seg.status, PerceptionStatus::kOk) << k.name << ": " << seg.message;
    EXPECT_EQ(seg.observation.obstacle_clusters.size(), 1u) << k.name;
    // The target holds only the first object's points: y < 0 (the contact is y = 0), up to
    // the footprint's 5 mm cells, which the split follows (each cell goes to the basin it
    // drains into): none beyond one cell, and under 1.5 % in the cell past the contact
    // (measured 11 of 1236, 4.8 mm at most).
    int wrong = 0, beyond_cell = 0;
    for (const auto& p : seg.observation.target_W) {
      wrong += p.y() > 0.004 ? 1 : 0;
      beyond_cell += p.y() > 0.005 ? 1 : 0;
    }
    EXPECT_EQ(beyond_cell, 0) << k.name;
    EXPECT_LT(wrong, 0.015 * seg.observation.target_W.size())
        << k.name << ": " << wrong << " of " << seg.observation.target_W.size();
    EXPECT_GT(seg.observation.target_W.size(), 100u) << k.name;
  }
}

TEST(Segment, AMugKeepsItsHandle) {
  const ObjectClass mug = MakeCup("mug", 0.04, 0.1, true);
  // The handle (+x in O) turned towards the sensor's side so it is in view.
  const auto pts = PartialView(mug, At(0.0, 0.0, std::numbers::pi * 0.75), kSensor, 0.0007, 8);
  const Segmentation seg = Segment(MakeScan(pts, kSensor), Centroid(pts), PerceptionParams{});
  ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
  EXPECT_TRUE(seg.observation.obstacle_clusters.empty());
  int handle = 0;
  for (const auto& p : seg.observation.target_W) handle += p.head<2>().norm() > 0.045 ? 1 : 0;
  EXPECT_GT(handle, 10);
}

TEST(Segment, BadInputGivesAStatus) {
  const PerceptionParams params;
  Scan empty;
  EXPECT_EQ(Segment(empty, Eigen::Vector3d::Zero(), params).status, PerceptionStatus::kEmptyCloud);

  Scan nan;
  nan.p_W.assign(5, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  nan.origin_W.assign(5, Eigen::Vector3d::Zero());
  const Segmentation s_nan = Segment(nan, Eigen::Vector3d::Zero(), params);
  EXPECT_EQ(s_nan.status, PerceptionStatus::kEmptyCloud);
  EXPECT_EQ(s_nan.dropped_nonfinite, 5);

  // Only a vertical wall: no table.
  Scan wall;
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 100; ++j) wall.p_W.emplace_back(0.5, 0.005 * i, 0.005 * j);
  }
  wall.origin_W.assign(wall.p_W.size(), Eigen::Vector3d::Zero());
  EXPECT_EQ(Segment(wall, Eigen::Vector3d(0.4, 0.2, 0.2), params).status,
            PerceptionStatus::kNoTablePlane);

  const ObjectClass can = MakeCup("can", 0.035, 0.12, false);
  auto pts = PartialView(can, At(0.0, 0.0, 0), kSensor, 0.0007, 9);
  Scan scan = MakeScan(pts, kSensor);
  // NaN and inf points are dropped and counted, never propagated.
  scan.p_W.push_back(Eigen::Vector3d(0, 0, std::numeric_limits<double>::infinity()));
  scan.origin_W.push_back(kSensor);
  scan.p_W.push_back(Eigen::Vector3d(0, 0, 0.75));
  scan.origin_W.push_back(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  const Segmentation ok = Segment(scan, Eigen::Vector3d(0, 0, 0.75), params);
  EXPECT_EQ(ok.status, PerceptionStatus::kOk) << ok.message;
  EXPECT_EQ(ok.dropped_nonfinite, 2);
  for (const auto& p : ok.observation.target_W) EXPECT_TRUE(p.allFinite());

  const Segmentation far = Segment(scan, Eigen::Vector3d(0.3, 0.3, 0.75), params);
  EXPECT_EQ(far.status, PerceptionStatus::kNoTargetCluster);
  EXPECT_NE(far.message.find("hint"), std::string::npos);

  PerceptionParams strict = params;
  strict.min_target_points = 100000;
  EXPECT_EQ(Segment(scan, Eigen::Vector3d(0, 0, 0.75), strict).status,
            PerceptionStatus::kTargetTooSmall);
}

TEST(Segment, ChoosesTheTableNotTheFloorBelowIt) {
  const ObjectClass can = MakeCup("can", 0.035, 0.12, false);
  const auto pts = PartialView(can, At(0.0, 0.0, 0), kSensor, 0.0007, 10);
  Scan scan = MakeScan(pts, kSensor, 0.7, 0.3);
  // A larger floor at z = 0.
  for (double x = -1.0; x <= 1.0; x += 0.01) {
    for (double y = -1.0; y <= 1.0; y += 0.01) {
      if (std::abs(x) > 0.35 || std::abs(y) > 0.35) scan.p_W.emplace_back(x, y, 0.0);
    }
  }
  scan.origin_W.assign(scan.p_W.size(), kSensor);
  const Segmentation seg = Segment(scan, Eigen::Vector3d(0, 0, 0.76), PerceptionParams{});
  ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
  EXPECT_NEAR(seg.observation.table_plane_W(3), -0.7, 1e-4);
}

// A pan-like ring (a 12 cm wall, 5 cm high, open at the top) behind a can, seen as the laser
// sees the frying pan behind a cup: the can's shadow hides part of the near wall, and on the
// other side a 1.7 cm gap (grazing incidence) separates the near wall from the far wall in the
// footprint (5 mm cells, closed by one: gaps of three cells stay open). The inside is enclosed
// by the walls and the shadow: unseen, not seen empty, so the ring is one cluster. Twice: with
// cluster_tolerance_m 2.5 cm the Euclidean links cross the gap, and the hole fill of the one
// cluster's footprint keeps it whole; at the default 1.6 cm the near wall is a cluster of its
// own, which joins the target because together they enclose the inside (JoinAcrossShadows).
// Without the can the same gap is unexplained (seen empty) and the ring comes apart at it.
TEST(Segment, AShadowDoesNotOpenAContainersInside) {
  const Eigen::Vector2d centre(0.15, 0.0), can_xy(-0.029, 0.063);
  constexpr double kRadius = 0.12, kWall = 0.05, kCanRadius = 0.035, kCanHeight = 0.12;
  const ObjectClass can = MakeCup("can", kCanRadius, kCanHeight, false);
  const auto can_pts = PartialView(can, At(can_xy.x(), can_xy.y(), 0), kSensor, 0.0007, 11);
  // Whether the can (a solid cylinder on the table at z = 0.7) hides p from the sensor.
  const auto hidden = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - kSensor;
    const Eigen::Vector2d s = kSensor.head<2>() - can_xy;
    const double a = d.head<2>().squaredNorm(), b = 2 * s.dot(d.head<2>());
    const double disc = b * b - 4 * a * (s.squaredNorm() - kCanRadius * kCanRadius);
    if (disc < 0) return false;
    const double t1 = (-b - std::sqrt(disc)) / (2 * a), t2 = (-b + std::sqrt(disc)) / (2 * a);
    const double t_top = (0.7 + kCanHeight - kSensor.z()) / d.z();  // where z drops to the top
    return std::max(t1, t_top) <= std::min(t2, 1.0);
  };
  std::mt19937_64 rng(12);
  std::normal_distribution<double> noise(0.0, 0.0007);
  std::vector<Eigen::Vector3d> ring;
  const double step = 0.003;
  for (double phi = 0; phi < 2 * std::numbers::pi; phi += step / kRadius) {
    // The grazing gap: 1.7 cm of arc about phi = 270°, the ring's side.
    if (std::abs(phi - 1.5 * std::numbers::pi) * kRadius < 0.0085) continue;
    for (double z = 0.705; z <= 0.7 + kWall + 1e-9; z += step) {
      const Eigen::Vector3d p(centre.x() + kRadius * std::cos(phi),
                              centre.y() + kRadius * std::sin(phi), z);
      if (!hidden(p)) ring.push_back(p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    }
  }
  const auto ring_points_in = [&](const std::vector<Eigen::Vector3d>& cloud) {
    int n = 0;
    for (const auto& p : cloud) {
      n += std::abs((p.head<2>() - centre).norm() - kRadius) < 0.005 ? 1 : 0;
    }
    return n;
  };
  // The hint: the far wall's middle.
  const Eigen::Vector3d hint(centre.x() + kRadius, centre.y(), 0.73);
  for (const double tolerance : {0.025, PerceptionParams{}.cluster_tolerance_m}) {
    SCOPED_TRACE("cluster_tolerance_m " + std::to_string(tolerance));
    PerceptionParams params;
    params.cluster_tolerance_m = tolerance;
    std::vector<Eigen::Vector3d> pts = ring;
    pts.insert(pts.end(), can_pts.begin(), can_pts.end());
    const Segmentation seg = Segment(MakeScan(pts, kSensor), hint, params);
    ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
    const Observation& obs = seg.observation;
    // Measured: every ring point in the target, the can alone in the one obstacle.
    EXPECT_EQ(obs.obstacle_clusters.size(), 1u);
    const int in_target = ring_points_in(obs.target_W);
    const int in_obstacles = ring_points_in(obs.obstacle_W);
    EXPECT_GT(in_target, 500);
    EXPECT_EQ(in_obstacles, 0);
    for (const auto& p : obs.target_W) EXPECT_GT((p.head<2>() - can_xy).norm(), 0.05);

    const Segmentation alone = Segment(MakeScan(ring, kSensor), hint, params);
    ASSERT_EQ(alone.status, PerceptionStatus::kOk) << alone.message;
    const int alone_in_target = ring_points_in(alone.observation.target_W);
    const int alone_in_obstacles = ring_points_in(alone.observation.obstacle_W);
    EXPECT_EQ(alone.observation.obstacle_clusters.size(), 1u);
    EXPECT_GT(alone_in_obstacles, 0.2 * (alone_in_target + alone_in_obstacles))
        << alone_in_target << " in the target, " << alone_in_obstacles << " in obstacles";
  }
}

TEST(SegmentWithLabels, OracleLabelsDefineTargetAndObstacles) {
  const ObjectClass can = MakeCup("can", 0.035, 0.12, false);
  const auto a = PartialView(can, At(0.0, -0.035, 0), kSensor, 0.0007, 3);
  const auto b = PartialView(can, At(0.0, 0.035, 0), kSensor, 0.0007, 4);
  std::vector<Eigen::Vector3d> pts = a;
  pts.insert(pts.end(), b.begin(), b.end());
  const Scan scan = MakeScan(pts, kSensor);
  std::vector<int> labels(scan.p_W.size(), 0);
  const std::size_t first = scan.p_W.size() - pts.size();
  for (std::size_t i = 0; i < a.size(); ++i) labels[first + i] = 1;
  for (std::size_t i = 0; i < b.size(); ++i) labels[first + a.size() + i] = 2;
  const Segmentation seg = SegmentWithLabels(scan, labels, PerceptionParams{});
  ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
  ASSERT_EQ(seg.observation.obstacle_clusters.size(), 1u);
  // Labels are exact; the contact is at y = 0 and the noise σ = 0.7 mm.
  for (const auto& p : seg.observation.target_W) EXPECT_LT(p.y(), 0.004);
  for (const auto& p : seg.observation.obstacle_W) EXPECT_GT(p.y(), -0.004);
  EXPECT_EQ(seg.observation.primitives[0].kind, ObstaclePrimitive::Kind::kCylinder);

  std::vector<int> none(scan.p_W.size(), 0);
  EXPECT_EQ(SegmentWithLabels(scan, none, PerceptionParams{}).status,
            PerceptionStatus::kNoTargetCluster);
  EXPECT_THROW(SegmentWithLabels(scan, {1, 2}, PerceptionParams{}), std::invalid_argument);
}

// Before: a small plane (an isolated object's face) was taken for the table (status ok).
TEST(Segment, APlaneTooSmallToBeATableIsNoTablePlane) {
  const ObjectClass can = MakeCup("can", 0.035, 0.12, false);
  const auto pts = PartialView(can, At(0.0, 0.0, 0), kSensor, 0.0007, 9);
  // A 0.12 m square "table": 0.0144 m², under table_min_area_m2 = 0.04.
  const Scan small = MakeScan(pts, kSensor, 0.7, 0.06, 0.004);
  PerceptionParams params;
  params.table_min_points = 100;
  const Segmentation seg = Segment(small, Eigen::Vector3d(0, 0, 0.75), params);
  EXPECT_EQ(seg.status, PerceptionStatus::kNoTablePlane) << seg.message;
  EXPECT_NE(seg.message.find("too small to be a table"), std::string::npos) << seg.message;
  params.table_min_area_m2 = 0.0;  // the check off: the patch counts as a table again
  EXPECT_EQ(Segment(small, Eigen::Vector3d(0, 0, 0.75), params).status, PerceptionStatus::kOk);
  // The default table (0.8 m square) passes.
  EXPECT_EQ(Segment(MakeScan(pts, kSensor), Eigen::Vector3d(0, 0, 0.75), PerceptionParams{}).status,
            PerceptionStatus::kOk);
}

// Before: a point at 1e30 m overflowed the voxel index (signed integer overflow in cloud_ops).
TEST(Segment, PointsFarOutAreDroppedAndCounted) {
  const ObjectClass can = MakeCup("can", 0.035, 0.12, false);
  Scan scan = MakeScan(PartialView(can, At(0.0, 0.0, 0), kSensor, 0.0007, 9), kSensor);
  const Segmentation before = Segment(scan, Eigen::Vector3d(0, 0, 0.75), PerceptionParams{});
  scan.p_W.emplace_back(1e30, 0.0, 0.75);
  scan.origin_W.push_back(kSensor);
  scan.p_W.emplace_back(0.0, 0.0, 0.75);
  scan.origin_W.emplace_back(0.0, -2e4, 1.0);
  const Segmentation seg = Segment(scan, Eigen::Vector3d(0, 0, 0.75), PerceptionParams{});
  ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
  EXPECT_EQ(seg.dropped_far, 2);
  EXPECT_EQ(seg.dropped_nonfinite, 0);
  EXPECT_EQ(seg.observation.target_W.size(), before.observation.target_W.size());
}

}  // namespace
}  // namespace vantage::planner
