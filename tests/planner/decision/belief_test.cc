#include "planner/decision/belief.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "tests/planner/decision/decision_fixtures.h"

namespace vantage::planner {
namespace {

// Eq. 13 exactly as the paper writes it: no per-point dead band in the fitness error.
BeliefParams Eq13Params() {
  BeliefParams p;
  p.fitness_tolerance_m = 0.0;
  return p;
}

// A 10 × 10 patch at x = 0, y, z ∈ {0, …, 9} cm, normals −x (towards the sensor at x = −1).
Hypothesis Patch() {
  Hypothesis h;
  h.class_name = "patch";
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      h.cloud_W.emplace_back(0.0, 0.01 * i, 0.01 * j);
      h.normals_W.emplace_back(-1, 0, 0);
    }
  }
  h.p = 0.5;
  return h;
}

// A closed cube of side 0.1 m centred at c, faces sampled every 1 cm, outward normals.
Hypothesis Cube(const Eigen::Vector3d& c) {
  Hypothesis h;
  h.class_name = "cube";
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      for (int i = 0; i <= 10; ++i) {
        for (int j = 0; j <= 10; ++j) {
          Eigen::Vector3d p;
          p[axis] = 0.05 * side;
          p[(axis + 1) % 3] = -0.05 + 0.01 * i;
          p[(axis + 2) % 3] = -0.05 + 0.01 * j;
          Eigen::Vector3d n = Eigen::Vector3d::Zero();
          n[axis] = side;
          h.cloud_W.push_back(c + p);
          h.normals_W.push_back(n);
        }
      }
    }
  }
  h.p = 0.5;
  return h;
}

Observation SensorAt(const Eigen::Vector3d& s) {
  Observation o;
  o.sensor_origin_W = s;
  return o;
}

constexpr double kDeg = std::numbers::pi / 180.0;

// Tolerance: sums of a few hundred doubles.
constexpr double kTol = 1e-12;

TEST(WeighHypothesis, FitnessToleranceIsAPerPointDeadBand) {
  BeliefParams params;  // the default: e_T = 15 mm, tolerance 8 mm
  ASSERT_DOUBLE_EQ(params.fitness_tolerance_m, 0.008);
  const Hypothesis h = Patch();
  // 5 mm off (within the sensor noise): no error at all.
  Observation near = SensorAt({-1.0, 0.045, 0.045});
  for (const auto& p : h.cloud_W) near.target_W.push_back(p + Eigen::Vector3d(-0.005, 0, 0));
  const WeightRecord a = UpdateBelief({h}, near, params).weights[0];
  EXPECT_NEAR(a.fitness_m, 0.0, kTol);
  EXPECT_NEAR(a.weight, 1.0, kTol);
  // 12 mm off: 4 mm of it counts, both ways.
  Observation far = SensorAt({-1.0, 0.045, 0.045});
  for (const auto& p : h.cloud_W) far.target_W.push_back(p + Eigen::Vector3d(-0.012, 0, 0));
  const WeightRecord b = UpdateBelief({h}, far, params).weights[0];
  EXPECT_NEAR(b.fitness_m, 0.004, 1e-9);
  EXPECT_NEAR(b.fitness_weight, 1.0 - 0.004 / 0.015, 1e-9);
}

// The fitness error against the formula evaluated by brute force, on observations whose
// points straddle the dead band (a first search for a neighbour inside the band skips the full
// nearest-neighbour search; it must not change a bit).
TEST(WeighHypothesis, FitnessEqualsTheBruteForceFormula) {
  BeliefParams params;  // tolerance 8 mm, clamp 30 mm
  std::mt19937_64 rng(99);
  std::normal_distribution<double> noise(0.0, 0.008);
  for (const Hypothesis& h : testing::CupVsMugBelief()) {
    const Eigen::Vector3d sensor(-0.8, 0.2, 1.2);
    Observation o = SensorAt(sensor);
    for (size_t i = 0; i < h.cloud_W.size(); i += 3) {
      o.target_W.push_back(h.cloud_W[i] +
                           Eigen::Vector3d(noise(rng), noise(rng), noise(rng)) * (i % 2 ? 1 : 3));
    }
    const HypothesisGeometry g = MakeHypothesisGeometry(h, params);
    const PrimitiveSet primitives(o.primitives);
    const common::PointGrid target_grid(o.target_W, params.visibility_radius_m / 1.5,
                                        common::kManyQueries);
    const common::PointGrid explained_grid(o.target_W, params.visibility_radius_m / 1.5,
                                           common::kManyQueries);
    const DirectionIndex witnesses(sensor, {&o.table_W, &o.obstacle_W});
    const WeightRecord r =
        WeighHypothesis(h, g, o, primitives, target_grid, explained_grid, witnesses, params);
    const std::vector<std::uint8_t> visible = PredictVisible(h, g, sensor, primitives, params);
    auto nearest = [&](const Eigen::Vector3d& q, const std::vector<Eigen::Vector3d>& set,
                       const std::vector<std::uint8_t>* mask) {
      double best2 = params.max_correspondence_m * params.max_correspondence_m;
      bool found = false;
      for (size_t j = 0; j < set.size(); ++j) {
        if (mask != nullptr && !(*mask)[j]) continue;
        const double d2 = (set[j] - q).squaredNorm();
        if (d2 <= best2) {
          best2 = d2;
          found = true;
        }
      }
      return found ? std::sqrt(best2) : params.max_correspondence_m;
    };
    const double tol = params.fitness_tolerance_m;
    double sum_obs = 0.0, sum_pred = 0.0;
    int n_visible = 0;
    for (const auto& q : o.target_W) {
      sum_obs += std::max(nearest(q, h.cloud_W, &visible) - tol, 0.0);
    }
    for (size_t i = 0; i < h.cloud_W.size(); ++i) {
      if (!visible[i]) continue;
      ++n_visible;
      sum_pred += std::max(nearest(h.cloud_W[i], o.target_W, nullptr) - tol, 0.0);
    }
    ASSERT_GT(n_visible, 50);
    const double e = (sum_obs / o.target_W.size() + sum_pred / n_visible) / 2.0;
    EXPECT_EQ(r.fitness_m, e) << h.class_name;
    EXPECT_GT(r.fitness_m, 0.0);
  }
}

TEST(WeighHypothesis, FitnessWeightIsEquation13) {
  const BeliefParams params = Eq13Params();  // e_T = 0.015
  Observation o = SensorAt({-1.0, 0.045, 0.045});
  const Hypothesis h = Patch();
  // Every observed point 5 mm in front of its template point: both directed means are 5 mm.
  for (const auto& p : h.cloud_W) o.target_W.push_back(p + Eigen::Vector3d(-0.005, 0, 0));
  const BeliefUpdate u = UpdateBelief({h}, o, params);
  const WeightRecord& r = u.weights[0];
  EXPECT_EQ(r.predicted_visible, 100);
  EXPECT_EQ(r.observed_points, 100);
  EXPECT_NEAR(r.fitness_m, 0.005, kTol);
  EXPECT_NEAR(r.fitness_weight, 1.0 - 0.005 / 0.015, kTol);
  EXPECT_EQ(r.PenaltyReasons(), "");
  EXPECT_NEAR(r.weight, 2.0 / 3.0, kTol);
  EXPECT_NEAR(u.belief[0].p, 0.5 * 2.0 / 3.0, kTol);
  EXPECT_NEAR(u.utility, 1.0 - 0.5 * 2.0 / 3.0, kTol);
}

TEST(WeighHypothesis, HalfSeenPatchViolatesVisibility) {
  const BeliefParams params = Eq13Params();
  Observation o = SensorAt({-1.0, 0.045, 0.045});
  const Hypothesis h = Patch();
  for (const auto& p : h.cloud_W) {
    if (p.y() < 0.045) o.target_W.push_back(p);  // columns y = 0 … 4 cm
  }
  const WeightRecord r = UpdateBelief({h}, o, params).weights[0];
  // Observed → predicted: 0. Predicted → observed: columns 5 … 9 cm are 1, 2, 3, 4, 5 cm from
  // column 4, clamped at 3 cm: (1 + 2 + 3 + 3 + 3) cm × 10 rows / 100 points = 1.2 cm.
  EXPECT_NEAR(r.fitness_m, 0.5 * 0.012, kTol);
  EXPECT_NEAR(r.fitness_weight, 1.0 - 0.006 / 0.015, kTol);
  // Unexplained: columns 6 … 9 cm (> 1.5 cm from any observed point).
  EXPECT_EQ(r.unexplained_points, 40);
  EXPECT_NEAR(r.unexplained_fraction, 0.4, kTol);
  EXPECT_TRUE(r.visibility);
  EXPECT_FALSE(r.shape);
  EXPECT_EQ(r.PenaltyReasons(), "visibility");
  EXPECT_NEAR(r.weight, params.prior_penalty * 0.6, kTol);
  // The same with the priors off.
  BeliefParams off = params;
  off.use_priors = false;
  const WeightRecord r_off = UpdateBelief({h}, o, off).weights[0];
  EXPECT_FALSE(r_off.visibility);
  EXPECT_NEAR(r_off.weight, 0.6, kTol);
}

TEST(WeighHypothesis, ObservedPointsOffTheSurfaceViolateShape) {
  const BeliefParams params = Eq13Params();
  Observation o = SensorAt({-1.0, 0.045, 0.045});
  const Hypothesis h = Patch();
  o.target_W = h.cloud_W;
  // Ten extra target points 2.5 cm in front of the patch: nothing of φ explains them.
  for (int i = 0; i < 10; ++i) o.target_W.emplace_back(-0.025, 0.01 * i, 0.02);
  const WeightRecord r = UpdateBelief({h}, o, params).weights[0];
  EXPECT_EQ(r.unexplained_target_points, 10);
  EXPECT_NEAR(r.unexplained_target_fraction, 10.0 / 110.0, kTol);
  EXPECT_TRUE(r.shape);
  EXPECT_FALSE(r.visibility);
  // Observed → predicted: 10 points at 2.5 cm over 110; predicted → observed: 0.
  EXPECT_NEAR(r.fitness_m, 0.5 * (10 * 0.025 / 110.0), kTol);
  EXPECT_NEAR(r.weight, params.prior_penalty * (1.0 - r.fitness_m / 0.015), kTol);
}

TEST(WeighHypothesis, ObstaclePointsInsideCollide) {
  const BeliefParams params = Eq13Params();
  const Eigen::Vector3d c(0.0, 0.0, 0.8);
  const Hypothesis h = Cube(c);
  Observation o = SensorAt({-1.0, 0.0, 1.2});
  o.target_W = {c + Eigen::Vector3d(-0.05, 0, 0)};
  // 6 points deep inside, 4 only 5 mm inside (within the margin), 20 outside.
  for (int i = 0; i < 6; ++i) o.obstacle_W.push_back(c + Eigen::Vector3d(0.005 * i, 0.01, -0.01));
  for (int i = 0; i < 4; ++i) o.obstacle_W.push_back(c + Eigen::Vector3d(0.045, 0.01 * i, 0));
  for (int i = 0; i < 20; ++i) o.obstacle_W.push_back(c + Eigen::Vector3d(0.06 + 0.002 * i, 0, 0));
  const WeightRecord r = UpdateBelief({h}, o, params).weights[0];
  EXPECT_EQ(r.collision_points, 6);
  EXPECT_TRUE(r.collision);
  EXPECT_NE(r.PenaltyReasons().find("collision"), std::string::npos);
  // Five deep points would still collide; four would not.
  o.obstacle_W.erase(o.obstacle_W.begin(), o.obstacle_W.begin() + 2);
  EXPECT_FALSE(UpdateBelief({h}, o, params).weights[0].collision);
}

TEST(WeighHypothesis, TableSeenThroughTheBodyViolatesFreeSpace) {
  const BeliefParams params = Eq13Params();
  const Eigen::Vector3d c(0.0, 0.0, 0.8);
  const Hypothesis h = Cube(c);
  const Eigen::Vector3d s(-1.0, 0.0, 1.2);
  Observation o = SensorAt(s);
  const Eigen::Vector3d u = (c - s).normalized();
  const Eigen::Vector3d e1 = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e2 = u.cross(e1);
  // 12 table points straight behind the cube (within its silhouette, 30 cm beyond it) ...
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector3d d =
        (u + 0.01 * (i % 4 - 1.5) * e1 + 0.01 * (i / 4 - 1) * e2).normalized();
    o.table_W.push_back(s + ((c - s).norm() + 0.3) * d);
  }
  // ... and 30 beside it (10 cm outside the silhouette).
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector3d d = (u + (0.16 + 0.001 * i) * e1).normalized();
    o.table_W.push_back(s + ((c - s).norm() + 0.3) * d);
  }
  const WeightRecord r = UpdateBelief({h}, o, params).weights[0];
  EXPECT_EQ(r.free_space_points, 12);
  EXPECT_TRUE(r.free_space);
}

TEST(WeighHypothesis, TableSeenThroughANarrowSlotIsNotSeenThroughTheBody) {
  // A wall (x = 0, facing the sensor at x = −1; points every 1 cm) with one column of points
  // missing: a slot 2 cm wide between the columns at y = ±1 cm. The splat's growth closes it in
  // the depth image, but no template point lies on a ray through it, so table points seen
  // through the slot (as through a handle's loop) are not witnesses; those behind the wall are.
  const BeliefParams params = Eq13Params();
  Hypothesis h;
  h.class_name = "slotted_wall";
  for (int i = -5; i <= 5; ++i) {
    if (i == 0) continue;
    for (int j = 0; j <= 10; ++j) {
      h.cloud_W.emplace_back(0.0, 0.01 * i, 0.75 + 0.01 * j);
      h.normals_W.emplace_back(-1, 0, 0);
    }
  }
  h.p = 0.5;
  const Eigen::Vector3d s(-1.0, 0.0, 0.8);
  Observation o = SensorAt(s);
  for (int k = 0; k < 15; ++k) {
    const double z = 0.77 + 0.004 * k;
    // Through the slot (y = 0 at the wall), 30 cm behind it ...
    const Eigen::Vector3d through(0.0, 0.0, z);
    o.table_W.push_back(s + 1.3 * (through - s));
    // ... and behind the wall's solid part (y = 3 cm at the wall).
    const Eigen::Vector3d behind(0.0, 0.03, z);
    o.table_W.push_back(s + 1.3 * (behind - s));
  }
  const WeightRecord r = UpdateBelief({h}, o, params).weights[0];
  EXPECT_EQ(r.free_space_points, 15);
  EXPECT_TRUE(r.free_space);
  const std::vector<FreeSpaceWitness> listed = FreeSpaceWitnesses(h, o, params);
  ASSERT_EQ(listed.size(), 15u);
  for (const FreeSpaceWitness& w : listed) {
    EXPECT_GT(w.p_W.y(), 0.02);  // only those behind the solid part
    EXPECT_NEAR(w.behind_m, 0.3, 0.02);
    EXPECT_TRUE(w.table);
  }
}

// A mug's symmetric pose 17° from the truth (one of 8, 45° apart) has its handle where the
// sensor saw the table and nothing: its own pose violates priors. It stands for its 45° sector,
// and at a quarter-sector turn towards the truth (−11.25°) the priors hold, so with
// sector_priors it keeps its fitness weight; without them it is penalised. A hypothesis with no
// sector (sector_rad 0) is judged at its own pose either way.
// A wide open cup on the table (z = 0.75): outer wall, rim, inner wall and the inner bottom
// 4 mm above the table, sampled every ~5 mm, outward normals (the inside's face the axis and up).
constexpr double kCupRadius = 0.06, kCupHeight = 0.05;
Hypothesis OpenCup(const Eigen::Vector3d& base) {
  Hypothesis h;
  h.class_name = "open_cup";
  h.class_index = 0;
  const double r_out = kCupRadius, r_in = kCupRadius - 0.004, height = kCupHeight, floor_z = 0.004;
  for (int k = 0; k < 72; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 72.0;
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    for (double z = 0.0025; z < height; z += 0.005) {
      h.cloud_W.push_back(base + r_out * radial + Eigen::Vector3d(0, 0, z));
      h.normals_W.push_back(radial);
      if (z > floor_z) {
        h.cloud_W.push_back(base + r_in * radial + Eigen::Vector3d(0, 0, z));
        h.normals_W.push_back(-radial);
      }
    }
    h.cloud_W.push_back(base + 0.5 * (r_out + r_in) * radial + Eigen::Vector3d(0, 0, height));
    h.normals_W.push_back(Eigen::Vector3d::UnitZ());
  }
  for (double x = -r_in; x <= r_in; x += 0.005) {
    for (double y = -r_in; y <= r_in; y += 0.005) {
      if (std::hypot(x, y) > r_in - 0.002) continue;
      h.cloud_W.push_back(base + Eigen::Vector3d(x, y, floor_z));
      h.normals_W.push_back(Eigen::Vector3d::UnitZ());
    }
  }
  h.p = 0.5;
  return h;
}

TEST(UpdateBelief, ACupsInnerBottomFiledAsTableStillExplainsTheTruePose) {
  // Seen from high above, the laser sees the cup's inside and its bottom; segmentation files
  // the bottom (4 mm above the table, within the table band) as table. The observation is the
  // cup's own predicted-visible points, split that way, plus bare table around it.
  const Eigen::Vector3d base(0.0, 0.0, 0.75);
  const Hypothesis cup = OpenCup(base);
  const Eigen::Vector3d sensor(-0.35, 0.0, 1.6);
  BeliefParams params;
  const HypothesisGeometry g = MakeHypothesisGeometry(cup, params);
  const std::vector<std::uint8_t> visible =
      PredictVisible(cup, g, sensor, PrimitiveSet({}), params, nullptr);
  Observation o = SensorAt(sensor);
  o.table_plane_W = Eigen::Vector4d(0, 0, 1, -0.75);
  int bottom = 0;
  for (size_t i = 0; i < visible.size(); ++i) {
    if (!visible[i]) continue;
    const bool in_band = cup.cloud_W[i].z() < 0.75 + 0.008;
    (in_band ? o.table_W : o.target_W).push_back(cup.cloud_W[i]);
    bottom += in_band;
  }
  // The bare table the sensor sees: not under the cup, not in its shadow.
  for (double x = -0.3; x <= 0.3; x += 0.01) {
    for (double y = -0.3; y <= 0.3; y += 0.01) {
      const Eigen::Vector3d q(x, y, 0.75);
      bool seen = std::hypot(x, y) > kCupRadius + 0.005;
      for (int k = 0; k <= 40 && seen; ++k) {
        const Eigen::Vector3d r = q + (sensor - q) * (k / 40.0);
        seen = !(r.z() < 0.75 + kCupHeight && std::hypot(r.x(), r.y()) < kCupRadius + 0.001);
      }
      if (seen) o.table_W.push_back(q);
    }
  }
  ASSERT_GT(bottom, 20);  // the inner bottom is in view
  const BeliefUpdate now = UpdateBelief({cup}, o, params);
  EXPECT_EQ(now.weights[0].PenaltyReasons(), "");
  EXPECT_GT(now.weights[0].fitness_weight, 0.95);
  // The earlier rule: only target and obstacle points explain, so the bottom is "seen empty".
  BeliefParams before = params;
  before.table_explains = false;
  const BeliefUpdate old = UpdateBelief({cup}, o, before);
  EXPECT_TRUE(old.weights[0].visibility);
  EXPECT_LT(old.weights[0].fitness_weight, now.weights[0].fitness_weight);
  // The rule still removes a wrong pose: the cup 3 cm aside predicts a rim where none was seen
  // and cannot explain the observed rim.
  const BeliefUpdate aside =
      UpdateBelief({OpenCup(base + Eigen::Vector3d(0.0, 0.03, 0.0))}, o, params);
  EXPECT_NE(aside.weights[0].PenaltyReasons(), "");
}

TEST(UpdateBelief, ASymmetricPoseIsJudgedOverItsSector) {
  const double truth = 0.5;
  const Eigen::Isometry3d X_true = testing::PoseOnTable(0.0, 0.0, truth);
  const testing::World world = testing::MugWorld(X_true, true, {});
  const Eigen::Vector3d sensor(0.2, 0.9, 1.2);
  const Observation o = testing::Render(world, sensor, X_true.translation(), 0.003, 0.2);
  const double sector = 2.0 * std::numbers::pi / 8.0;
  Hypothesis h =
      testing::MakeHypothesis("mug", 1, testing::MugTemplate(),
                              testing::PoseOnTable(0.0, 0.0, truth + 17.0 * kDeg), 3, 0.5);
  h.sector_rad = sector;
  h.sector_axis_W = Eigen::Vector3d::UnitZ();
  h.sector_point_W = h.X_WO.translation();
  BeliefParams off;
  off.sector_priors = false;
  const WeightRecord at_pose = UpdateBelief({h}, o, off).weights[0];
  ASSERT_FALSE(at_pose.PenaltyReasons().empty()) << "the pose itself must violate a prior";
  const WeightRecord over_sector = UpdateBelief({h}, o, BeliefParams{}).weights[0];
  EXPECT_LT(over_sector.PenaltyReasons().size(), at_pose.PenaltyReasons().size())
      << at_pose.PenaltyReasons() << " vs " << over_sector.PenaltyReasons();
  EXPECT_NEAR(over_sector.prior_turn_rad, -0.25 * sector, 1e-12);
  EXPECT_EQ(over_sector.fitness_m, at_pose.fitness_m);
  EXPECT_GT(over_sector.weight, at_pose.weight);
  h.sector_rad = 0.0;
  const WeightRecord no_sector = UpdateBelief({h}, o, BeliefParams{}).weights[0];
  EXPECT_EQ(no_sector.PenaltyReasons(), at_pose.PenaltyReasons());
  EXPECT_EQ(no_sector.prior_turn_rad, 0.0);
}

TEST(UpdateBelief, NeverRenormalisesAndIgnoresThreadCount) {
  const BeliefParams params = Eq13Params();
  const auto belief = testing::CupVsMugBelief();
  const testing::World world = testing::MugWorld(testing::PoseOnTable(0, 0, 0.0), true, {});
  const Eigen::Vector3d s = SensorOrigin({testing::kPi, 0.0}, SensorRigParams{});
  const Observation o = testing::Render(world, s, {0, 0, 0.8}, 0.004, 0.12, 0.001, 5);
  const BeliefUpdate one = UpdateBelief(belief, o, params, {}, 1);
  const BeliefUpdate two = UpdateBelief(belief, o, params, {}, 2);
  double mass = 0.0;
  for (size_t i = 0; i < belief.size(); ++i) {
    EXPECT_EQ(one.belief[i].p, two.belief[i].p);
    EXPECT_EQ(one.weights[i].fitness_m, two.weights[i].fitness_m);
    EXPECT_EQ(one.belief[i].p, belief[i].p * one.weights[i].weight);
    EXPECT_GE(one.weights[i].weight, 0.0);
    EXPECT_LE(one.weights[i].weight, 1.0);
    mass += one.belief[i].p;
  }
  EXPECT_DOUBLE_EQ(one.mass_after, mass);
  EXPECT_LT(mass, 1.0);
  EXPECT_DOUBLE_EQ(one.utility, 1.0 - mass);
  // The handle is hidden: the cup and the mug whose handle points away (k = 0) are not
  // penalised; the mugs with the handle towards the sensor (k = 3, 4, 5) are.
  EXPECT_EQ(one.weights[0].PenaltyReasons(), "");
  EXPECT_EQ(one.weights[1].PenaltyReasons(), "");
  for (int k : {3, 4, 5}) {
    EXPECT_NE(one.weights[1 + k].PenaltyReasons(), "") << "mug yaw index " << k;
  }
  EXPECT_GT(one.weights[0].weight, 0.5);
  EXPECT_GT(one.weights[1].weight, 0.5);
}

TEST(UpdateBelief, HypothesesAtZeroAreNotWeighedAndChangeNothingElse) {
  const BeliefParams params = Eq13Params();
  const auto belief = testing::CupVsMugBelief();
  const testing::World world = testing::MugWorld(testing::PoseOnTable(0, 0, 0.0), true, {});
  const Eigen::Vector3d s = SensorOrigin({testing::kPi, 0.0}, SensorRigParams{});
  const Observation o = testing::Render(world, s, {0, 0, 0.8}, 0.004, 0.12, 0.001, 5);
  std::vector<Hypothesis> some_dead = belief;
  some_dead[0].p = 0.0;
  some_dead[2].p = std::numeric_limits<double>::quiet_NaN();
  some_dead[3].p = -1.0;
  const BeliefUpdate all = UpdateBelief(belief, o, params, {}, 2);
  const BeliefUpdate some = UpdateBelief(some_dead, o, params, {}, 2);
  for (size_t i = 0; i < belief.size(); ++i) {
    const WeightRecord& a = all.weights[i];
    const WeightRecord& b = some.weights[i];
    if (i == 0 || i == 2 || i == 3) {
      EXPECT_FALSE(b.weighed) << i;
      EXPECT_EQ(b.weight, 0.0) << i;
      EXPECT_EQ(b.p_after, 0.0) << i;
      EXPECT_EQ(some.belief[i].p, 0.0) << i;
      EXPECT_TRUE(a.weighed) << i;  // weighed when alive
      continue;
    }
    EXPECT_TRUE(b.weighed) << i;
    EXPECT_EQ(a.weight, b.weight) << i;
    EXPECT_EQ(a.fitness_m, b.fitness_m) << i;
    EXPECT_EQ(a.PenaltyReasons(), b.PenaltyReasons()) << i;
    EXPECT_EQ(all.belief[i].p, some.belief[i].p) << i;
  }
  EXPECT_TRUE(std::isfinite(some.mass_after));
}

TEST(Mass, IgnoresNonFiniteAndNegative) {
  std::vector<Hypothesis> b(4);
  b[0].p = 0.25;
  b[1].p = std::nan("");
  b[2].p = -1.0;
  b[3].p = 0.5;
  EXPECT_DOUBLE_EQ(Mass(b), 0.75);
  EXPECT_DOUBLE_EQ(Utility(b), 0.25);
  EXPECT_DOUBLE_EQ(Utility({}), 1.0);
}

// Adaptive monotonicity and diminishing returns of the realised utility on seeded random
// scenes: f never decreases along a sequence of observations, and the gain an observation o
// brings after a sequence A is at least the gain it brings after a longer sequence B ⊇ A.
TEST(UpdateBelief, MonotoneAndDiminishingOnRandomScenes) {
  const BeliefParams params = Eq13Params();
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int scene = 0; scene < 6; ++scene) {
    const double yaw = 2.0 * testing::kPi * u(rng);
    const bool mug = u(rng) < 0.5;
    std::vector<ObstaclePrimitive> obstacles = {testing::BoxPrimitive(
        {-0.12 + 0.05 * u(rng), -0.1 + 0.2 * u(rng), 0.8}, u(rng), {0.02, 0.04, 0.05})};
    const testing::World world = testing::MugWorld(testing::PoseOnTable(0, 0, yaw), mug, obstacles);
    std::vector<Hypothesis> belief = testing::CupVsMugBelief();
    std::vector<Observation> obs;
    for (int k = 0; k < 4; ++k) {
      const ViewPose v{testing::kPi + (u(rng) - 0.5) * 2.4, 0.1 * (k % 3)};
      const Eigen::Vector3d s = SensorOrigin(v, SensorRigParams{});
      obs.push_back(testing::Render(world, s, {0, 0, 0.8}, 0.006, 0.1, 0.001, scene * 10 + k));
    }
    // Monotone along the sequence.
    double f = Utility(belief);
    std::vector<std::vector<Hypothesis>> after = {belief};
    for (const auto& o : obs) {
      belief = UpdateBelief(belief, o, params).belief;
      const double next = Utility(belief);
      EXPECT_GE(next, f - 1e-15);
      f = next;
      after.push_back(belief);
    }
    // Diminishing returns: the last observation's gain after ψ_0 ⊆ ψ_1 ⊆ ψ_2.
    const Observation& last = obs.back();
    double previous_gain = 2.0;
    for (int a = 0; a < 3; ++a) {
      const double gain = Utility(UpdateBelief(after[a], last, params).belief) - Utility(after[a]);
      EXPECT_GE(gain, -1e-15);
      EXPECT_LE(gain, previous_gain + 1e-15) << "scene " << scene << " prefix " << a;
      previous_gain = gain;
    }
  }
}

// The shortcut the update takes for turned copies gives the answer of counting in full: on
// seeded scenes, for hypotheses turned anywhere, every limit, and thresholds near the counts.
TEST(ViolatesFewerPriors, AgreesWithCountingEveryPrior) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int cases = 0, fewer = 0, not_fewer = 0;
  std::vector<int> seen_violations(5, 0);
  for (int scene = 0; scene < 5; ++scene) {
    const double yaw = 2.0 * testing::kPi * u(rng);
    const std::vector<ObstaclePrimitive> obstacles = {testing::BoxPrimitive(
        {-0.12 + 0.05 * u(rng), -0.1 + 0.2 * u(rng), 0.8}, u(rng), {0.02, 0.04, 0.05})};
    const testing::World world =
        testing::MugWorld(testing::PoseOnTable(0, 0, yaw), u(rng) < 0.5, obstacles);
    const ViewPose v{testing::kPi + (u(rng) - 0.5) * 2.0, 0.1 * (scene % 3)};
    const Observation o = testing::Render(world, SensorOrigin(v, SensorRigParams{}), {0, 0, 0.8},
                                          0.006, 0.1, 0.001, scene);
    const PrimitiveSet primitives(o.primitives);
    std::vector<Eigen::Vector3d> explained = o.target_W;
    explained.insert(explained.end(), o.obstacle_W.begin(), o.obstacle_W.end());
    BeliefParams params;
    const common::PointGrid target_grid(o.target_W, params.visibility_radius_m / 1.5,
                                        common::kManyQueries);
    const common::PointGrid explained_grid(explained, params.visibility_radius_m / 1.5,
                                           common::kManyQueries);
    const DirectionIndex witnesses(o.sensor_origin_W, {&o.table_W, &o.obstacle_W});
    for (int variant = 0; variant < 4; ++variant) {
      // Thresholds from the defaults to ones a few points decide.
      params.visibility_min_points = 1 + 4 * variant;
      params.visibility_max_fraction = 0.02 + 0.15 * variant;
      params.collision_min_points = 1 + 2 * variant;
      params.free_space_min_points = 1 + 5 * variant;
      params.use_priors = variant != 3 || scene % 2 == 0;
      for (Hypothesis h : testing::CupVsMugBelief(0.02 * (u(rng) - 0.5), 0.02 * (u(rng) - 0.5))) {
        const double turn = 2.0 * testing::kPi * u(rng);
        Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
        R.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        for (auto& p : h.cloud_W) p = R * p;
        for (auto& n : h.normals_W) n = R.linear() * n;
        const HypothesisGeometry g = MakeHypothesisGeometry(h, params);
        const WeightRecord full = WeighHypothesis(h, g, o, primitives, target_grid, explained_grid,
                                                  witnesses, params, /*with_fitness=*/false);
        const int violations =
            int(full.collision) + int(full.visibility) + int(full.free_space) + int(full.shape);
        ++seen_violations[violations];
        for (int limit = 0; limit <= 5; ++limit) {
          const bool answer =
              ViolatesFewerPriors(h, g, o, primitives, explained_grid, witnesses, params, limit);
          EXPECT_EQ(answer, violations < limit)
              << "scene " << scene << " variant " << variant << " limit " << limit << " ("
              << full.PenaltyReasons() << ")";
          ++cases;
          (answer ? fewer : not_fewer) += 1;
        }
      }
    }
  }
  EXPECT_GT(cases, 500);
  EXPECT_GT(fewer, 50);
  EXPECT_GT(not_fewer, 50);
  // The scenes reach every count from none to three violated priors.
  for (int k = 0; k <= 3; ++k) EXPECT_GT(seen_violations[k], 0) << k << " violations";
}

}  // namespace
}  // namespace vantage::planner
