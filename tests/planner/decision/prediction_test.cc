#include "planner/decision/prediction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/planner/decision/decision_fixtures.h"

namespace vantage::planner {
namespace {

using testing::kPi;

// Points on a sphere (Fibonacci lattice) with outward normals.
Hypothesis Ball(const Eigen::Vector3d& c, double r, int n) {
  Hypothesis h;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double rho = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d d(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
    h.cloud_W.push_back(c + r * d);
    h.normals_W.push_back(d);
  }
  h.p = 1.0;
  return h;
}

// A square patch in the plane x = x0 with normals −x, spacing `step`.
void AddPatch(Hypothesis& h, double x0, double half, double step) {
  const int n = static_cast<int>(std::round(2 * half / step));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      h.cloud_W.emplace_back(x0, -half + i * step, -half + j * step);
      h.normals_W.emplace_back(-1, 0, 0);
    }
  }
}

TEST(PredictVisible, ConvexBodyShowsExactlyItsFacingPoints) {
  const BeliefParams params;
  const Hypothesis ball = Ball({0, 0, 1}, 0.05, 600);
  const HypothesisGeometry g = MakeHypothesisGeometry(ball, params);
  const Eigen::Vector3d sensor(-1.0, 0.2, 1.3);
  int count = 0;
  const auto mask = PredictVisible(ball, g, sensor, PrimitiveSet({}), params, &count);
  int facing = 0;
  for (size_t i = 0; i < ball.cloud_W.size(); ++i) {
    const Eigen::Vector3d dir = (sensor - ball.cloud_W[i]).normalized();
    const bool f = ball.normals_W[i].dot(dir) >= std::cos(params.max_incidence_rad);
    facing += f;
    EXPECT_EQ(mask[i] != 0, f) << i;
  }
  EXPECT_EQ(count, facing);
  EXPECT_GT(facing, 150);
  EXPECT_LT(facing, 300);  // a bit less than half (75° incidence limit)
}

TEST(PredictVisible, NearSurfaceHidesWhatIsBehindIt) {
  const BeliefParams params;
  Hypothesis h;
  AddPatch(h, -0.05, 0.03, 0.01);  // front, 7 × 7
  const size_t front = h.cloud_W.size();
  AddPatch(h, 0.0, 0.06, 0.01);  // rear, 13 × 13, 5 cm behind
  h.p = 1.0;
  const HypothesisGeometry g = MakeHypothesisGeometry(h, params);
  const Eigen::Vector3d sensor(-1.0, 0.0, 0.0);
  const auto mask = PredictVisible(h, g, sensor, PrimitiveSet({}), params);
  for (size_t i = 0; i < front; ++i) EXPECT_TRUE(mask[i]) << "front point " << i;
  for (size_t i = front; i < h.cloud_W.size(); ++i) {
    const Eigen::Vector3d& p = h.cloud_W[i];
    // The front patch's shadow on the rear plane is |y|, |z| ≤ 0.03 · 1.0 / 0.95 ≈ 0.0316;
    // the 3 × 3 splat grows it by up to two z-buffer cells (1 cm each), so: 1 cell of slack
    // inside, 3 outside.
    const double m = std::max(std::abs(p.y()), std::abs(p.z()));
    if (m <= 0.02) {
      EXPECT_FALSE(mask[i]) << p.transpose();
    }
    if (m >= 0.06) {
      EXPECT_TRUE(mask[i]) << p.transpose();
    }
  }
}

TEST(PredictVisible, PrimitivesOccludeVirtually) {
  const BeliefParams params;
  Hypothesis h;
  AddPatch(h, 0.0, 0.05, 0.01);
  h.p = 1.0;
  const HypothesisGeometry g = MakeHypothesisGeometry(h, params);
  // A box between the sensor and the patch's y > 0 half.
  const auto box = testing::BoxPrimitive({-0.5, 0.05, 0.0}, 0.0, {0.05, 0.025, 0.2});
  const Eigen::Vector3d sensor(-1.0, 0.0, 0.0);
  const auto mask = PredictVisible(h, g, sensor, PrimitiveSet({box}), params);
  for (size_t i = 0; i < h.cloud_W.size(); ++i) {
    const Eigen::Vector3d& p = h.cloud_W[i];
    // The ray from p to the sensor crosses x = −0.5 at y = p.y / 2, inside the box for
    // p.y ∈ [0.05, 0.15] (and the box's faces at x = −0.45 / −0.55 widen that a little).
    if (p.y() >= 0.06) {
      EXPECT_FALSE(mask[i]) << p.transpose();
    }
    if (p.y() <= 0.03) {
      EXPECT_TRUE(mask[i]) << p.transpose();
    }
  }
}

TEST(PredictVisible, MugHandleBehindTheBodyIsHidden) {
  const BeliefParams params;
  const testing::Template mug = testing::MugTemplate();
  const Eigen::Vector3d sensor = SensorOrigin({kPi, 0.0}, SensorRigParams{});
  for (double yaw : {0.0, kPi}) {
    const Hypothesis h =
        testing::MakeHypothesis("mug", 1, mug, testing::PoseOnTable(0, 0, yaw), 0, 1.0);
    const HypothesisGeometry g = MakeHypothesisGeometry(h, params);
    const auto mask = PredictVisible(h, g, sensor, PrimitiveSet({}), params);
    int handle_visible = 0;
    for (size_t i = 0; i < mug.p_O.size(); ++i) {
      if (mug.p_O[i].x() > testing::kHandleX0 + 1e-9 && std::abs(mug.p_O[i].y()) < 0.007) {
        handle_visible += mask[i];
      }
    }
    if (yaw == 0.0) {
      EXPECT_EQ(handle_visible, 0);  // the handle points away from the sensor
    } else {
      EXPECT_GE(handle_visible, 20);  // the handle faces the sensor
    }
  }
}

TEST(PrimitiveSet, BoundsDoNotChangeAnswers) {
  const auto box = testing::BoxPrimitive({0.2, 0.0, 0.8}, 0.3, {0.05, 0.1, 0.05});
  ObstaclePrimitive cyl;
  cyl.kind = ObstaclePrimitive::Kind::kCylinder;
  cyl.center_W = {-0.1, 0.2, 0.0};
  cyl.radius_m = 0.05;
  cyl.z_min_m = 0.75;
  cyl.z_max_m = 0.9;
  const PrimitiveSet set({box, cyl});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d a(u(rng), u(rng), 0.8 + u(rng));
    const Eigen::Vector3d b(u(rng), u(rng), 0.8 + u(rng));
    const bool expected = IntersectRay(box, a, b - a, 1.0).has_value() ||
                          IntersectRay(cyl, a, b - a, 1.0).has_value();
    ASSERT_EQ(set.Blocks(a, b), expected);
  }
}

// The direction index may visit more points than lie in the cone, never fewer: checked against
// brute force for cones all around the sensor, near the poles and across azimuth ±π.
TEST(DirectionIndex, VisitsEveryPointInTheCone) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d sensor(0.2, -0.1, 1.3);
  std::vector<Eigen::Vector3d> a, b;
  for (int i = 0; i < 4000; ++i) {
    (i % 2 ? a : b).push_back(sensor + Eigen::Vector3d(u(rng), u(rng), u(rng)));
  }
  a.push_back(Eigen::Vector3d(std::nan(""), 0, 0));  // left out
  a.push_back(sensor);                               // no direction: left out
  const DirectionIndex index(sensor, {&a, &b});
  EXPECT_EQ(index.size(), 4000u);
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 200; ++i) axes.push_back(Eigen::Vector3d(u(rng), u(rng), u(rng)));
  axes.push_back(Eigen::Vector3d(-1, 1e-9, 0.1));  // azimuth π
  axes.push_back(Eigen::Vector3d(-1, -1e-9, 0.1));
  axes.push_back(Eigen::Vector3d(0.01, 0, 1));  // near the zenith
  axes.push_back(Eigen::Vector3d(0, 0.01, -1));
  for (size_t t = 0; t < axes.size(); ++t) {
    const Eigen::Vector3d axis = axes[t].normalized();
    const double angle = 0.02 + 0.5 * static_cast<double>(t % 7) / 6.0;
    size_t expected = 0;
    for (const auto* set : {&a, &b}) {
      for (const auto& p : *set) {
        if (!p.allFinite() || p == sensor) continue;
        if ((p - sensor).normalized().dot(axis) >= std::cos(angle)) ++expected;
      }
    }
    size_t inside = 0, visited = 0;
    index.ForEachNear(axis, angle, [&](const Eigen::Vector3d& p) {
      ++visited;
      if ((p - sensor).normalized().dot(axis) >= std::cos(angle)) ++inside;
    });
    ASSERT_EQ(inside, expected) << "axis " << t;
    EXPECT_LE(visited, index.size());
  }
}

// The cells the depth image keeps per template point are the cells CellOf gives them.
TEST(DepthImage, PointCellsAreCellOfTheTemplatePoints) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const BeliefParams params;
  int inside = 0, outside = 0;
  for (const Hypothesis& h : testing::CupVsMugBelief()) {
    const HypothesisGeometry g = MakeHypothesisGeometry(h, params);
    for (int k = 0; k < 6; ++k) {
      // Sensors far and near (inside the bounding sphere: an invalid image).
      const double reach = k == 5 ? 0.02 : 0.5 + 0.5 * std::abs(u(rng));
      const Eigen::Vector3d sensor =
          g.center_W +
          reach * Eigen::Vector3d(u(rng), u(rng), 0.5 + 0.5 * std::abs(u(rng))).normalized();
      const DepthImage image(h, g, sensor);
      EXPECT_EQ(image.valid(), k != 5);
      for (size_t i = 0; i < h.cloud_W.size(); ++i) {
        ASSERT_EQ(image.PointCell(i), image.CellOf(h.cloud_W[i])) << "point " << i;
        (image.PointCell(i) >= 0 ? inside : outside) += 1;
      }
      EXPECT_EQ(image.PointCell(h.cloud_W.size()), -1);
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 100);
}

}  // namespace
}  // namespace vantage::planner
