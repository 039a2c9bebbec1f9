#include "planner/perception/track.h"

#include <algorithm>
#include <cmath>

#include "common/parallel.h"
#include "planner/core/pose.h"
#include "planner/perception/cloud_ops.h"
#include "planner/perception/registration.h"

namespace vantage::planner {

void MoveHypothesis(Hypothesis& h, const Eigen::Isometry3d& X_WO) {
  const Eigen::Isometry3d delta = X_WO * h.X_WO.inverse();  // W → W
  for (auto& p : h.cloud_W) p = delta * p;
  for (auto& n : h.normals_W) n = delta.linear() * n;
  for (auto& g : h.X_WG) g = delta * g;
  h.sector_axis_W = (delta.linear() * h.sector_axis_W).normalized();
  h.sector_point_W = delta * h.sector_point_W;
  h.X_WO = X_WO;
}

namespace {

// PrepareTarget without the FPFH features: ICP and the fitness read only the points and their
// normals, and the features of every scan's target points cost more than the refinements.
RegistrationTarget TrackingTarget(const Observation& observation, const PerceptionParams& params) {
  if (observation.target_W.empty()) return RegistrationTarget{};
  return PrepareTargetGeometry(observation, params);
}

}  // namespace

std::vector<TrackedPose> TrackHypotheses(
    const std::vector<Hypothesis>& belief, const std::vector<int>& which,
    const std::vector<Eigen::Isometry3d>& born_W, const Observation& observation,
    const std::vector<ObjectClass>& classes, const PreparedDatabase& prepared,
    const PerceptionParams& params, double max_move_m, double max_turn_rad) {
  std::vector<TrackedPose> out(which.size());
  if (observation.target_W.size() < 3) return out;
  const RegistrationTarget target = TrackingTarget(observation, params);
  if (target.p_T.size() < 3) return out;
  const Eigen::Isometry3d X_TW = target.X_WT.inverse();
  common::ParallelFor(static_cast<int>(which.size()), params.threads, [&](int k) {
    const int i = which[k];
    const Hypothesis& h = belief[i];
    if (h.class_index < 0 || h.class_index >= static_cast<int>(prepared.models.size()) ||
        h.class_index >= static_cast<int>(classes.size())) {
      return;
    }
    const RegistrationModel& model = prepared.models[h.class_index];
    int slot = -1;
    for (size_t s = 0; s < model.poses.size(); ++s) {
      if (model.poses[s].stable_pose_index == h.stable_pose_index) slot = static_cast<int>(s);
    }
    if (slot < 0) return;
    const Eigen::Isometry3d X_PO = model.poses[slot].X_PO;
    const Eigen::Isometry3d X_TP = X_TW * h.X_WO * X_PO.inverse();
    // A symmetric copy turned about an axis that is not vertical in this pose (a mug on its
    // side) is no planar motion of the registered pose: ICP in x, y, yaw cannot hold it.
    if (X_TP.linear().col(2).z() < std::cos(1e-3)) return;
    const PlanarPose start = ToPlanarPose(X_TP);
    const PlanarRegistration before = EvaluatePlanarPose(target, model, slot, start, params);
    const PlanarRegistration after = RefinePlanar(target, model, slot, start, params);
    TrackedPose& t = out[k];
    t.fitness_before_m = t.fitness_after_m = before.fitness_m;
    if (!after.ok || !(after.fitness_m < before.fitness_m)) return;
    const Eigen::Isometry3d& born = born_W[i];
    const double from_birth_m = (after.X_WO.translation() - born.translation()).norm();
    const double turn_from_birth =
        std::abs(AngleDifference(YawOf(after.X_WO.linear()), YawOf(born.linear())));
    if (from_birth_m > max_move_m || turn_from_birth > max_turn_rad) return;
    t.moved = true;
    t.X_WO = after.X_WO;
    t.fitness_after_m = after.fitness_m;
    t.moved_m = (after.X_WO.translation() - h.X_WO.translation()).norm();
    t.turned_rad = std::abs(AngleDifference(YawOf(after.X_WO.linear()), YawOf(h.X_WO.linear())));
  });
  return out;
}

}  // namespace vantage::planner
