#pragma once
/// @file
/// The recognizer's records as JSON, the form episode.json keeps them in (`vantage.episode/1`).
/// A field added to StepRecord is serialised here and nowhere else.

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "planner/core/scan.h"
#include "planner/decision/recognizer.h"

namespace vantage::planner {

using Json = nlohmann::ordered_json;

/// {position [x, y, z], quaternion_wxyz [w, x, y, z], yaw} of a pose X_WA.
Json PoseJson(const Eigen::Isometry3d& X);
/// {base_angle_rad, torso_m}.
Json ViewJson(const ViewPose& view);
/// One step as the recognizer saw and decided it: perception, belief, actions, policy, grasps
/// (not the decision's kind nor the timings: the episode adds those where it keeps them).
Json StepRecordJson(const StepRecord& record);
/// The final decision: kind, and for a grasp the class, X_WO, X_WG and grasp name; for giving
/// up the reason and message.
Json DecisionJson(const Decision& decision);

}  // namespace vantage::planner
