#pragma once
/// @file
/// The points behind a prior's verdict, listed instead of counted (the same tests as
/// WeighHypothesis, belief.h): for diagnosis, e.g. the truth probe asks what they really are.

#include <Eigen/Core>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"
#include "planner/decision/params.h"

namespace vantage::planner {

/// Prior (b): the points `hypothesis` predicts visible from the observation's sensor that have
/// no observed point the prior counts as explaining within visibility_radius_m.
std::vector<Eigen::Vector3d> UnexplainedPredictedPoints(const Hypothesis& hypothesis,
                                                        const Observation& observation,
                                                        const BeliefParams& params);

/// Prior (d): the observed target points with no template point of `hypothesis` within
/// visibility_radius_m.
std::vector<Eigen::Vector3d> UnexplainedTargetPoints(const Hypothesis& hypothesis,
                                                     const Observation& observation,
                                                     const BeliefParams& params);

}  // namespace vantage::planner
