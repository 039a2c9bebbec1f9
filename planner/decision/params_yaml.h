#pragma once
/// @file
/// DecisionParams from and to YAML. Sections mirror the struct: top-level fields
/// (`utility_threshold`, `max_observations`, `termination: utility|utility+agreement|grasp-share`,
/// `min_gain`, `seed`) and maps `belief:`, `grid:`, `cost:`, `grasp:` holding their fields by name,
/// e.g.
///
///     utility_threshold: 0.9
///     belief: {fitness_threshold_m: 0.015, fitness_tolerance_m: 0.008}
///     cost: {c_theta_per_rad: 1.0, c_h_per_m: 2.0, c_0: 1.0}
///
/// The older flat names (`c_0`, `fitness_threshold_m`, `base_step_rad`, …) are still read.
/// The rig (sensor geometry) is not a tuning parameter: the closed loop fills it from the URDF.

#include <string>

#include "planner/decision/params.h"

namespace YAML {
class Node;
}

namespace vantage::planner {

/// Overwrites the fields `node` names. @throws std::runtime_error naming `where` and the dotted
/// field ("p.yaml: decision.belief.fitness_threshold_m: …") for an unknown field, a value of the
/// wrong type, or a result that fails Validate.
void ApplyDecisionYaml(const YAML::Node& node, const std::string& where, DecisionParams& params);

/// Every tuning field, sectioned as ApplyDecisionYaml reads them (for records and templates).
std::string ToYaml(const DecisionParams& params);

}  // namespace vantage::planner
