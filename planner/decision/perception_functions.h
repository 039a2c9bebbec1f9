#pragma once
/// @file
/// The Recognizer's perception wired to planner/perception: Segment (target = the cluster
/// nearest the hint), or the oracle segmentation of an ablation, and GenerateHypotheses and
/// RefineHypothesis against a prepared database. Tests inject fakes instead; the closed loop
/// and real clouds use this.

#include <vector>

#include "planner/decision/recognizer.h"
#include "planner/objects/object_database.h"
#include "planner/perception/params.h"
#include "planner/perception/perception.h"
#include "planner/perception/preparation_cache.h"

namespace vantage::planner {

/// segment = Segment(scan, hint, params); hypothesize = GenerateHypotheses(observation, classes,
/// prepared, params). The three references are captured: they must outlive the functions (and
/// the Recognizer holding them). Prepare once with PrepareDatabase(classes, params).
PerceptionFunctions MakePerceptionFunctions(const std::vector<ObjectClass>& classes,
                                            const PreparedDatabase& prepared,
                                            const PerceptionParams& params);

/// The same against a preparation cache: the database's preparation is fetched (waited for,
/// when it is under way) at the first registration, so segmenting the first scan overlaps it.
/// `params` is copied. With `oracle_labels` (the oracle-segmentation ablation) segment is
/// SegmentWithLabels(scan, *oracle_labels, params): the labels of the scan being stepped, kept
/// current by the caller. `database`, `preparations` and the labels must outlive the functions.
PerceptionFunctions MakePerceptionFunctions(const ObjectDatabase& database,
                                            PreparationCache& preparations,
                                            const PerceptionParams& params,
                                            const std::vector<int>* oracle_labels = nullptr);

}  // namespace vantage::planner
