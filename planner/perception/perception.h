#pragma once
/// @file
/// The planner's perception (paper section V A–D): segmentation of a scan into table, target and
/// obstacles, obstacle primitives, registration of every database class to the target, and the
/// hypotheses that follow. Pure functions: inputs in, results or a status out.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"
#include "planner/core/scan.h"
#include "planner/objects/object_database.h"

namespace vantage::planner {

/// Why perception could not produce what was asked. Never an exception for bad data.
enum class PerceptionStatus {
  kOk,
  kEmptyCloud,       ///< no finite point in the scan
  kNoTablePlane,     ///< RANSAC found no horizontal plane with enough support
  kNoTargetCluster,  ///< the hint lies outside every cluster above the table
  kTargetTooSmall,   ///< the target cluster has too few points to register
};

/// Result of Segment().
struct Segmentation {
  PerceptionStatus status = PerceptionStatus::kOk;
  std::string message;        ///< human-readable reason when status != kOk
  int dropped_nonfinite = 0;  ///< NaN/inf points removed from the input (never propagated)
  Observation observation;    ///< valid when status == kOk
};

/// Result of GenerateHypotheses(): every class's registration fitness, and the hypotheses of the
/// candidate classes (fitness < e_T), each with p = 1/N.
struct HypothesisSet {
  PerceptionStatus status = PerceptionStatus::kOk;
  std::string message;
  std::vector<double> class_fitness_m;  ///< per database class: best fitness over stable poses
  std::vector<Hypothesis> hypotheses;
};

}  // namespace vantage::planner
