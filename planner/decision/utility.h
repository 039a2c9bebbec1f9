#pragma once
/// @file
/// Expected marginal utility of a view (paper eq. 19–23, Algorithm 1 lines 27–34):
///   Δ_f(a) = Σ_φ P(φ) · Σ_φ' (1 − w(o_φ(a), φ')) · p(φ'),   P(φ) = p(φ) / M,
/// where o_φ(a) is the observation φ predicts from view a (virtual occlusion by the current
/// primitives plus self-occlusion) and w(o, φ') the weight φ' would get for it: the fitness term
/// of eq. 13 between the two predicted clouds and the visibility and shape priors (belief.h (b),
/// (d)). The collision
/// and free-space priors are left out of the prediction: they depend on obstacle points that a
/// prediction does not have, and re-applying the known ones would count them again for every view.
///
/// The cost is dominated by nearest-neighbour queries between predicted clouds (A·H²·P). An
/// ExpectedUtilityModel precomputes, once per belief, for every ordered pair of live hypotheses
/// (p > 0) and every template point, its few nearest template points of the other hypothesis
/// within max_correspondence_m. For a view, the nearest *visible* one is then the first visible
/// entry of that list (exact: the list is sorted); only when all listed points are hidden and the
/// list is full is a masked grid query made, and not even that when a coarse occupancy grid of
/// the visible points (cells of max_correspondence_m) shows none within reach.
///
/// Views are evaluated up to 64 at once, one bit of a word each: per template point a word says
/// from which views it is predicted visible, so a pair's neighbour lists are read once for all
/// the views (one list entry tested against 64 masks by an AND) and the masked grid queries of
/// all views that need one for a point are one search. Each view's sums still add their terms in
/// the same order as alone, so a view's Δ_f does not depend on which views share its pass. The
/// predictions are split over the threads by (view, hypothesis), the sums by pair of hypotheses,
/// each output written by one thread: results are identical for any thread count.
/// The lists keep 4 neighbours with float distances: a different count would change which
/// distances come from a list (float) and which from the grid query (double), so Δ_f would move
/// in the 12th digit.
///
/// The lists are built block by block rather than by one grid search per point and pair: all
/// hypotheses' points go into one grid (cells of max_correspondence_m / 3); for each cell, the
/// points of every hypothesis up to two cells away are gathered once, per hypothesis ordered by
/// distance to the cell's centre, and each query point of the cell scans them in that order until
/// the triangle inequality rules out the rest. Where the gathered cells cannot settle a list
/// (fewer than kNeighbours points near, or the bound reaches beyond them) that list comes from
/// the per-pair search (the other hypothesis' PointGrid). The lists are exactly the per-pair
/// search's (nearest first, ties to the lower index) for any thread count: the blocks are split
/// over the threads and each list is written by one.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/primitive.h"
#include "planner/core/scan.h"
#include "planner/decision/params.h"
#include "planner/decision/prediction.h"

namespace vantage::planner {

/// Δ_f for one view, with the numbers behind it.
struct ActionGain {
  ViewPose view;
  double gain = 0.0;  ///< Δ_f(a) ≥ 0
  double cost = 0.0;  ///< c(a) from the current view (filled by the caller)
  double gain_per_cost = 0.0;
  int hypotheses_seen = 0;  ///< live hypotheses with at least one predicted-visible point
};

/// What Δ_f needs that does not depend on the view or on the probabilities: per hypothesis its
/// geometry, per ordered pair and point the nearest template points of the other hypothesis.
/// Build it once per set of hypotheses (the Recognizer keeps one per episode: the hypotheses'
/// poses do not change between steps, only their p) and evaluate it for any belief over them.
class ExpectedUtilityModel {
 public:
  /// Neighbours kept per point and pair.
  static constexpr int kNeighbours = 4;

  /// Precomputes for `hypotheses` (their clouds and poses, copied; p is ignored).
  /// `max_query_points` > 0 averages the pairwise distances over every k-th template point of
  /// each hypothesis, at most that many (its predicted-visible ones, for a view); the masks,
  /// z-buffers and the points searched keep every point. 0 averages over every point.
  /// `geometries`, when not empty, holds each hypothesis' MakeHypothesisGeometry (built
  /// already, e.g. by the belief update) and is copied instead of built again.
  ExpectedUtilityModel(const std::vector<Hypothesis>& hypotheses, const BeliefParams& params,
                       int num_threads = 1, int max_query_points = 0,
                       const std::vector<const HypothesisGeometry*>& geometries = {});

  /// Whether the model was built for these hypotheses (same count, poses and cloud sizes).
  bool BuiltFor(const std::vector<Hypothesis>& hypotheses) const;

  /// Δ_f for the sensor at `sensor_W`, obstacle primitives `primitives` and belief `p` (one
  /// unnormalised probability per hypothesis; non-finite or ≤ 0 entries are dead).
  ActionGain Evaluate(const std::vector<double>& p, const Eigen::Vector3d& sensor_W,
                      const PrimitiveSet& primitives) const;

  /// Δ_f for every view (sensor origin from `rig`), one thread per share of the views; cost and
  /// gain_per_cost are left 0. Identical results for any `num_threads`.
  std::vector<ActionGain> EvaluateAll(const std::vector<double>& p,
                                      const std::vector<ViewPose>& views,
                                      const std::vector<ObstaclePrimitive>& primitives,
                                      const SensorRigParams& rig, int num_threads) const;

  /// Δ_f for each sensor position (views left default), the views split over the threads in
  /// stages; identical results for any `num_threads`.
  std::vector<ActionGain> EvaluateSensors(const std::vector<double>& p,
                                          const std::vector<Eigen::Vector3d>& sensors_W,
                                          const PrimitiveSet& primitives, int num_threads) const;

  const std::vector<HypothesisGeometry>& geometries() const { return geometries_; }

  /// One entry of a neighbour list.
  struct Neighbour {
    std::int32_t index;  ///< into the other hypothesis' cloud_W
    float distance_m;
  };
  /// Every how many template points of hypothesis `x` one is a query point (0: empty cloud).
  int QueryStride(int x) const;
  /// The up to kNeighbours nearest template points of hypothesis `y` within
  /// max_correspondence_m of the `row`-th query point of hypothesis `x` (its template point
  /// row · QueryStride(x)), nearest first, ties lower index first, as PointGrid::KNearest over
  /// y's cloud gives them; empty for x == y, an empty cloud or a row out of range.
  std::vector<Neighbour> Neighbours(int x, int y, int row) const;

 private:
  size_t PairOffset(int x, int y) const {
    return pair_offset_[static_cast<size_t>(x) * slots_.size() + y];
  }

  std::vector<Hypothesis> hypotheses_;
  BeliefParams params_;
  std::vector<HypothesisGeometry> geometries_;  ///< one per hypothesis
  std::vector<int> slots_;                      ///< hypotheses with a non-empty cloud
  std::vector<int> slot_of_;                    ///< per hypothesis its slot, −1 for none
  std::vector<int> stride_;                     ///< per slot: every stride-th point is a query
  /// Per slot its whole cloud in cells of max_correspondence_m, for the masked queries (the
  /// geometry's finer grid walks many empty cells at that radius).
  std::vector<common::PointGrid> wide_grids_;
  std::vector<size_t> pair_offset_;    ///< into neighbours_ / counts_, per slot pair
  std::vector<Neighbour> neighbours_;  ///< kNeighbours per point per pair
  std::vector<std::uint8_t> counts_;   ///< entries used per query point per pair
};

/// The probabilities of a belief, as ExpectedUtilityModel::Evaluate takes them.
std::vector<double> Probabilities(const std::vector<Hypothesis>& belief);

}  // namespace vantage::planner
