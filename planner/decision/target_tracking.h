#pragma once
/// @file
/// Keeping track of the target after the first scan. The user's hint picks the target cluster
/// once; in later scans the target's visible surface often comes apart — an obstacle's shadow
/// cuts a handle off the body, the footprint split parts a hollow mug's near wall from its far
/// wall — and a piece filed as an obstacle does double harm: its points veto the right
/// hypotheses through the collision and free-space priors, and the primitive fitted to it
/// occludes the target in every prediction. The belief knows where the target is, so an
/// obstacle cluster that lies mostly inside the footprint the belief gives the target is the
/// target's own: no other object can stand there.

#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"

namespace vantage::planner {

struct TargetTrackingParams {
  /// Off: every obstacle cluster stays an obstacle (the hint's cluster alone is the target).
  bool enabled = true;
  /// Footprint grid cell on the table plane, m.
  double cell_m = 0.01;
  /// A cell belongs to the target's footprint when hypotheses holding at least this share of
  /// the normalised belief cover it (their template points, grown by one cell).
  double min_coverage = 0.05;
  /// An obstacle cluster joins the target when at least this share of its points lie in the
  /// target's footprint.
  double min_inside_share = 0.6;
};

/// What AbsorbTargetFragments did.
struct TrackingRecord {
  int absorbed_clusters = 0;
  int absorbed_points = 0;
};

/// Moves every obstacle cluster of `observation` that lies mostly inside the belief's footprint
/// of the target (see TargetTrackingParams) into `target_W`, with its primitive. `belief` and
/// `p_normalised` are parallel (NormalisedBelief); hypotheses with p = 0 do not count. Points
/// of obstacle_W that belong to no cluster stay. Deterministic; does nothing when disabled,
/// when the belief is empty, or when no cluster qualifies.
TrackingRecord AbsorbTargetFragments(Observation& observation,
                                     const std::vector<Hypothesis>& belief,
                                     const std::vector<double>& p_normalised,
                                     const TargetTrackingParams& params);

}  // namespace vantage::planner
