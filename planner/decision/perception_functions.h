#pragma once
/// @file
/// The Recognizer's perception wired to planner/perception: Segment (target = the cluster
/// nearest the hint) and GenerateHypotheses against a prepared database. Tests inject fakes
/// instead; the closed loop and real clouds use this.

#include <vector>

#include "planner/decision/recognizer.h"
#include "planner/objects/object_database.h"
#include "planner/perception/params.h"
#include "planner/perception/perception.h"

namespace vantage::planner {

/// segment = Segment(scan, hint, params); hypothesize = GenerateHypotheses(observation, classes,
/// prepared, params). The three references are captured: they must outlive the functions (and
/// the Recognizer holding them). Prepare once with PrepareDatabase(classes, params).
PerceptionFunctions MakePerceptionFunctions(const std::vector<ObjectClass>& classes,
                                            const PreparedDatabase& prepared,
                                            const PerceptionParams& params);

}  // namespace vantage::planner
