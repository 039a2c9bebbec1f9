// Registration and hypotheses on synthetic partial views of hand-made classes (a mug with a
// handle, a plain can, a box): the true class is a candidate, one hypothesis is within 2 cm /
// 10° of the truth modulo symmetry, symmetric poses are multiplied out, thread count does not
// change the answer. FPFH pair features are cross-checked against PCL's.
#include "planner/perception/registration.h"

#include <gtest/gtest.h>
#include <pcl/features/pfh_tools.h>

#include <numbers>
#include <random>

#include "planner/perception/fpfh.h"
#include "planner/perception/perception.h"
#include "tests/planner/perception/synthetic.h"

namespace vantage::planner {
namespace {

using testing::MakeBox;
using testing::MakeCup;
using testing::MakeScan;
using testing::PartialView;

const Eigen::Vector3d kSensor(-0.9, 0.1, 1.5);
constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<ObjectClass> Classes() {
  return {MakeCup("mug", 0.04, 0.1, true), MakeCup("can", 0.033, 0.125, false),
          MakeBox("box", 0.14, 0.07, 0.1)};
}

// Rotation error in rad of X_WO against the truth, modulo the class's symmetry about O's z.
double AngleError(const ObjectClass& c, const Eigen::Isometry3d& X, const Eigen::Isometry3d& truth,
                  bool handle_seen) {
  const Eigen::Matrix3d R = truth.linear().transpose() * X.linear();
  const double full = Eigen::AngleAxisd(R).angle();
  if (c.name == "can" || (c.name == "mug" && !handle_seen)) {
    return std::acos(std::clamp((X.linear().col(2)).dot(truth.linear().col(2)), -1.0, 1.0));
  }
  if (c.name == "box") {
    const Eigen::Matrix3d flip =
        Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return std::min(full, Eigen::AngleAxisd(Eigen::Matrix3d(R * flip)).angle());
  }
  return full;
}

TEST(PairFeatures, MatchPcl) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 1);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d p1(g(rng), g(rng), g(rng)), p2(g(rng), g(rng), g(rng));
    const Eigen::Vector3d n1 = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d n2 = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    double theta, alpha, phi;
    ASSERT_TRUE(perception::PairFeatures(p1, n1, p2, n2, &theta, &alpha, &phi));
    float f1, f2, f3, f4;
    ASSERT_TRUE(pcl::computePairFeatures(
        Eigen::Vector4f(p1.x(), p1.y(), p1.z(), 0), Eigen::Vector4f(n1.x(), n1.y(), n1.z(), 0),
        Eigen::Vector4f(p2.x(), p2.y(), p2.z(), 0), Eigen::Vector4f(n2.x(), n2.y(), n2.z(), 0), f1,
        f2, f3, f4));
    EXPECT_NEAR(theta, f1, 1e-4);
    EXPECT_NEAR(alpha, f2, 1e-4);
    EXPECT_NEAR(phi, f3, 1e-4);
  }
}

TEST(Fpfh, InvariantToRigidMotion) {
  ObjectClass mug = MakeCup("mug", 0.04, 0.1, true, 0.005);
  // Perturbed, so that no pair is an exact tie of the source/target rule (a perfect cylinder
  // has many, and rounding would pick either side after the motion, in PCL as here).
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t i = 0; i < mug.cloud.p_O.size(); ++i) {
    mug.cloud.p_O[i] += 0.0005 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    mug.cloud.n_O[i] =
        (mug.cloud.n_O[i] + 0.05 * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
  }
  const Eigen::Isometry3d X =
      ToIsometry(PlanarPose{0.3, -0.2, 1.1}, 0.7) *
      Eigen::Isometry3d(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
  std::vector<Eigen::Vector3d> p, n;
  for (std::size_t i = 0; i < mug.cloud.p_O.size(); ++i) {
    p.push_back(X * mug.cloud.p_O[i]);
    n.push_back(X.linear() * mug.cloud.n_O[i]);
  }
  const auto a = perception::ComputeFpfh(mug.cloud.p_O, mug.cloud.n_O, 0.0237);
  const auto b = perception::ComputeFpfh(p, n, 0.0237);
  ASSERT_EQ(a.size(), b.size());
  double mean = 0;
  for (std::size_t i = 0; i < a.size(); ++i) mean += (a[i] - b[i]).norm() / a.size();
  EXPECT_LT(mean, 0.05);  // of histograms that sum to 300: only float rounding differs
  for (int part = 0; part < 3; ++part) {
    EXPECT_NEAR(a[100].segment<11>(11 * part).sum(), 100.0f, 1e-3);
  }
}

struct Trial {
  int class_index;
  PlanarPose pose;
  bool occluded;
};

TEST(GenerateHypotheses, TrueClassIsACandidateWithACloseHypothesis) {
  const std::vector<ObjectClass> classes = Classes();
  PerceptionParams params;
  const PreparedDatabase prepared = PrepareDatabase(classes, params);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> ux(-0.1, 0.1), uyaw(-std::numbers::pi, std::numbers::pi);
  int checked = 0;
  for (int c = 0; c < static_cast<int>(classes.size()); ++c) {
    for (int trial = 0; trial < 4; ++trial) {
      const bool occluded = trial % 2 == 1;
      const PlanarPose pose{ux(rng), ux(rng), uyaw(rng)};
      const Eigen::Isometry3d X_WO = ToIsometry(pose, 0.7);
      // Occluded: a vertical half-space through the object removes a third of its width.
      const Eigen::Vector3d toward = (kSensor - X_WO.translation()).normalized();
      const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(toward).normalized();
      const auto pts = occluded ? PartialView(classes[c], X_WO, kSensor, 0.0007, 100 + trial,
                                              X_WO.translation() + 0.015 * side, side)
                                : PartialView(classes[c], X_WO, kSensor, 0.0007, 100 + trial);
      Eigen::Vector3d hint = Eigen::Vector3d::Zero();
      for (const auto& p : pts) hint += p;
      hint /= static_cast<double>(pts.size());
      const Segmentation seg = Segment(MakeScan(pts, kSensor), hint, params);
      ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
      const HypothesisSet set = GenerateHypotheses(seg.observation, classes, prepared, params);
      ASSERT_EQ(set.status, PerceptionStatus::kOk) << set.message;
      std::string what =
          classes[c].name + " trial " + std::to_string(trial) + (occluded ? " (occluded)" : "") +
          ": fitness " + std::to_string(set.class_fitness_m[0]) + " " +
          std::to_string(set.class_fitness_m[1]) + " " + std::to_string(set.class_fitness_m[2]);
      EXPECT_NE(std::find(set.candidate_classes.begin(), set.candidate_classes.end(), c),
                set.candidate_classes.end())
          << what;
      // Is the mug's handle in the target cluster? (any point beyond the body radius; a handle
      // seen only behind the body is a cluster of its own, see segmentation_test)
      bool handle_seen = false;
      for (const auto& p : seg.observation.target_W) {
        handle_seen |= (X_WO.inverse() * p).head<2>().norm() > 0.046;
      }
      {
        const RegistrationTarget target = PrepareTarget(seg.observation, params);
        const Eigen::Isometry3d X_TP = target.X_WT.inverse() * X_WO;
        const PlanarRegistration truth =
            EvaluatePlanarPose(target, prepared.models[c], 0, ToPlanarPose(X_TP), params);
        what += " fitness at the truth " + std::to_string(truth.fitness_m);
      }
      double best_t = 1e9, best_a = 1e9, best_score = 1e9;
      int of_class = 0;
      for (const Hypothesis& h : set.hypotheses) {
        if (h.class_index != c) continue;
        ++of_class;
        const double t = (h.X_WO.translation() - X_WO.translation()).norm();
        const double a = AngleError(classes[c], h.X_WO, X_WO, handle_seen);
        if (t / 0.02 + a / (10 * kDeg) < best_score) {
          best_score = t / 0.02 + a / (10 * kDeg);
          best_t = t;
          best_a = a;
        }
      }
      what += " hypotheses of the class " + std::to_string(of_class) + " handle seen " +
              std::to_string(handle_seen);
      EXPECT_LT(best_t, 0.02) << what;
      EXPECT_LT(best_a, 10 * kDeg) << what;
      // p = 1/N, and the cloud and grasps travel with each hypothesis.
      for (const Hypothesis& h : set.hypotheses) {
        EXPECT_DOUBLE_EQ(h.p, 1.0 / set.hypotheses.size());
        EXPECT_EQ(h.cloud_W.size(), classes[h.class_index].cloud.p_O.size());
        EXPECT_EQ(h.X_WG.size(), classes[h.class_index].grasps.size());
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12);
}

TEST(GenerateHypotheses, SymmetricLabelsMultiplyPoses) {
  const std::vector<ObjectClass> classes = {MakeCup("mug", 0.04, 0.1, true)};
  PerceptionParams params;
  params.fitness_threshold_m = 0.01;
  const PreparedDatabase prepared = PrepareDatabase(classes, params);
  // Handle facing away (−x towards the sensor side hidden): only body labels correspond → 8.
  const Eigen::Vector3d sensor(-1.0, 0.0, 1.2);
  for (const auto& [yaw, expected] : {std::pair{0.0, 8}, std::pair{std::numbers::pi, 1}}) {
    const Eigen::Isometry3d X_WO = ToIsometry(PlanarPose{0, 0, yaw}, 0.7);
    // At yaw 0 the handle (+x in O) is cut away by an occluder plane x = 0.039, so only body
    // points are seen; at yaw π it faces the sensor.
    const auto pts = yaw == 0.0
                         ? PartialView(classes[0], X_WO, sensor, 0.0005, 3,
                                       Eigen::Vector3d(0.039, 0, 0), Eigen::Vector3d::UnitX())
                         : PartialView(classes[0], X_WO, sensor, 0.0005, 3);
    const Segmentation seg =
        Segment(MakeScan(pts, sensor),
                Eigen::Vector3d(-0.036, -0.015, 0.75) /* on the body, facing the sensor */, params);
    ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
    const HypothesisSet set = GenerateHypotheses(seg.observation, classes, prepared, params);
    ASSERT_EQ(set.status, PerceptionStatus::kOk);
    ASSERT_EQ(static_cast<int>(set.hypotheses.size()), expected)
        << "yaw " << yaw << " fitness " << set.class_fitness_m[0] << " labels "
        << set.registrations[0].corresponded_labels.size() << " ok " << set.registrations[0].ok
        << " target " << seg.observation.target_W.size();
    for (int k = 0; k < expected; ++k) EXPECT_EQ(set.hypotheses[k].symmetric_pose_index, k);
    if (expected == 8) {
      // Spread evenly about the axis: consecutive poses 45° apart, same origin.
      const Eigen::Matrix3d R =
          set.hypotheses[0].X_WO.linear().transpose() * set.hypotheses[1].X_WO.linear();
      EXPECT_NEAR(Eigen::AngleAxisd(R).angle(), std::numbers::pi / 4, 1e-9);
      EXPECT_LT(
          (set.hypotheses[0].X_WO.translation() - set.hypotheses[5].X_WO.translation()).norm(),
          1e-9);
    }
  }
}

TEST(GenerateHypotheses, SameAnswerForAnyThreadCountAndTooSmallTarget) {
  const std::vector<ObjectClass> classes = Classes();
  PerceptionParams one;
  one.threads = 1;
  PerceptionParams two = one;
  two.threads = 2;
  const PreparedDatabase prepared = PrepareDatabase(classes, one);
  const Eigen::Isometry3d X_WO = ToIsometry(PlanarPose{0.02, -0.03, 0.5}, 0.7);
  const auto pts = PartialView(classes[2], X_WO, kSensor, 0.0007, 4);
  const Segmentation seg = Segment(MakeScan(pts, kSensor), X_WO * Eigen::Vector3d(0, 0, 0.05), one);
  ASSERT_EQ(seg.status, PerceptionStatus::kOk);
  const HypothesisSet a = GenerateHypotheses(seg.observation, classes, prepared, one);
  const HypothesisSet b = GenerateHypotheses(seg.observation, classes, prepared, two);
  ASSERT_EQ(a.hypotheses.size(), b.hypotheses.size());
  EXPECT_EQ(a.class_fitness_m, b.class_fitness_m);
  for (std::size_t i = 0; i < a.hypotheses.size(); ++i) {
    EXPECT_TRUE(a.hypotheses[i].X_WO.matrix() == b.hypotheses[i].X_WO.matrix());
  }
  Observation tiny = seg.observation;
  tiny.target_W.resize(5);
  EXPECT_EQ(GenerateHypotheses(tiny, classes, prepared, one).status,
            PerceptionStatus::kTargetTooSmall);
}

// Before: a target that no class fitted gave status ok with zero hypotheses.
TEST(GenerateHypotheses, NoCandidateClassIsItsOwnStatus) {
  // The database holds a tall narrow box only; the target is a wide low cup.
  const std::vector<ObjectClass> classes = {MakeBox("tall_box", 0.03, 0.03, 0.3)};
  const PerceptionParams params;
  const PreparedDatabase prepared = PrepareDatabase(classes, params);
  const ObjectClass cup = MakeCup("cup", 0.06, 0.06, false);
  const Eigen::Isometry3d X_WO = ToIsometry(PlanarPose{0.0, 0.0, 0.0}, 0.7);
  const auto pts = PartialView(cup, X_WO, kSensor, 0.0007, 5);
  const Segmentation seg =
      Segment(MakeScan(pts, kSensor), X_WO * Eigen::Vector3d(0, 0, 0.03), params);
  ASSERT_EQ(seg.status, PerceptionStatus::kOk) << seg.message;
  const HypothesisSet set = GenerateHypotheses(seg.observation, classes, prepared, params);
  EXPECT_TRUE(set.hypotheses.empty());
  EXPECT_TRUE(set.candidate_classes.empty());
  EXPECT_EQ(set.status, PerceptionStatus::kNoCandidateClass);
  EXPECT_EQ(ToString(set.status), "no_candidate_class");
  EXPECT_EQ(set.message, "no class registered below the fitness threshold");
}

}  // namespace
}  // namespace vantage::planner
