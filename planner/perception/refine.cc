#include "planner/perception/refine.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "planner/core/pose.h"
#include "planner/perception/registration.h"

namespace vantage::planner {

RefinedHypothesis RefineHypothesis(const Hypothesis& h, const Observation& observation,
                                   const std::vector<ObjectClass>& classes,
                                   const PreparedDatabase& prepared, const PerceptionParams& params,
                                   double max_move_m, double max_turn_rad) {
  RefinedHypothesis out;
  out.hypothesis = h;
  if (h.class_index < 0 || h.class_index >= static_cast<int>(classes.size()) ||
      h.class_index >= static_cast<int>(prepared.models.size())) {
    out.reason = "the hypothesis names no class of the database";
    return out;
  }
  if (observation.target_W.size() < 3) {
    out.reason = "fewer than 3 target points";
    return out;
  }
  const RegistrationModel& model = prepared.models[h.class_index];
  int slot = -1;
  for (size_t k = 0; k < model.poses.size(); ++k) {
    if (model.poses[k].stable_pose_index == h.stable_pose_index) slot = static_cast<int>(k);
  }
  if (slot < 0) {
    out.reason = "the class has no stable pose " + std::to_string(h.stable_pose_index);
    return out;
  }
  const RegistrationTarget target = PrepareTarget(observation, params);
  if (target.p_T.size() < 3) {
    out.reason = "fewer than 3 target points after voxel filtering";
    return out;
  }
  const PlanarPose start =
      ToPlanarPose(target.X_WT.inverse() * h.X_WO * model.poses[slot].X_PO.inverse());
  const PlanarRegistration before = EvaluatePlanarPose(target, model, slot, start, params);
  // ICP alone hardly turns a body of revolution: its many body points pin the yaw where it is
  // and only the few handle points pull. So the yaw is first searched over ±max_turn_rad in 1°
  // steps about O (the lowest fitness wins; ties go to the smaller turn), then ICP refines.
  const double kStep = std::numbers::pi / 180.0;
  const int steps = static_cast<int>(std::min(max_turn_rad, std::numbers::pi) / kStep);
  PlanarPose best_start = start;
  double best_fitness = before.fitness_m;
  const Eigen::Vector3d o_T = (target.X_WT.inverse() * h.X_WO).translation();
  for (int k = 1; k <= steps; ++k) {
    for (const int sign : {1, -1}) {
      const double turn = sign * k * kStep;
      // Turn X_TP about O's origin (in T): yaw += turn, xy rotated about o_T.
      const Eigen::Rotation2Dd R(turn);
      const Eigen::Vector2d xy =
          R * (Eigen::Vector2d(start.x_m, start.y_m) - o_T.head<2>()) + o_T.head<2>();
      const PlanarPose candidate{xy.x(), xy.y(), WrapAngle(start.yaw_rad + turn)};
      const double e = EvaluatePlanarPose(target, model, slot, candidate, params).fitness_m;
      if (e < best_fitness) {
        best_fitness = e;
        best_start = candidate;
      }
    }
  }
  const PlanarRegistration after = RefinePlanar(target, model, slot, best_start, params);
  out.fitness_before_m = out.fitness_after_m = before.fitness_m;
  const double moved = (after.X_WO.translation() - h.X_WO.translation()).norm();
  const double turned = std::abs(WrapAngle(after.X_TP.yaw_rad - start.yaw_rad));
  if (!after.ok || !(after.fitness_m < before.fitness_m)) {
    out.reason = "ICP did not lower the fitness";
    return out;
  }
  if (moved > max_move_m || turned > max_turn_rad) {
    out.reason = "ICP moved the pose too far to be this hypothesis";
    return out;
  }
  const ObjectClass& cls = classes[h.class_index];
  Hypothesis& r = out.hypothesis;
  r.X_WO = after.X_WO;
  r.fitness_m = after.fitness_m;
  r.cloud_W.clear();
  r.normals_W.clear();
  r.X_WG.clear();
  for (const auto& p : cls.cloud.p_O) r.cloud_W.push_back(r.X_WO * p);
  for (const auto& n : cls.cloud.n_O) r.normals_W.push_back(r.X_WO.linear() * n);
  for (const Grasp& g : cls.grasps) r.X_WG.push_back(r.X_WO * g.X_OG);
  out.refined = true;
  out.fitness_after_m = after.fitness_m;
  out.moved_m = moved;
  out.turned_rad = turned;
  return out;
}

}  // namespace vantage::planner
