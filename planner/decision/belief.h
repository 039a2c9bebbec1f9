#pragma once
/// @file
/// The belief update of paper section IV-B (eq. 12–18) with the priors of section V-B:
/// p_ψ(φ) ← w_{o_a}(φ) · p_ψ(φ), never renormalised; M = Σ p; f = 1 − M.
///
/// Fitness error e(o_a, o_φ): the mean of the two directed mean distances between the observed
/// target points and the points φ predicts visible from the sensor (each per-point distance
/// clamped at max_correspondence_m). A direction with no points is left out; with neither,
/// e = 0. w = 1 − min(e / e_T, 1) (eq. 13), then ε_p · w for each violated prior (eq. 14):
///  (a) collision: ≥ collision_min_points observed obstacle points lie deeper than
///      collision_margin_m inside φ (signed distance from the nearest template point along its
///      outward normal; the observed points, not the primitives, so the test is conservative);
///  (b) visibility: of the points φ predicts visible (facing the sensor, not self-occluded, not
///      behind a primitive), at least visibility_min_points and a share ≥ visibility_max_fraction
///      have no observed point (target or obstacle) within visibility_radius_m;
///  (c) free space: ≥ free_space_min_points table or obstacle points were observed more than
///      free_space_margin_m behind φ's surface along the ray from the sensor (seen through φ);
///  (d) shape (the mirror of (b), our addition): at least visibility_min_points and a share
///      ≥ visibility_max_fraction of the observed target points lie farther than
///      visibility_radius_m from every template point of φ (occluded or not). Without it a small
///      distinctive part (a handle seen against a cup hypothesis) only dilutes the mean error.

#include <string>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/observation.h"
#include "planner/decision/params.h"
#include "planner/decision/prediction.h"

namespace vantage::planner {

/// Why a hypothesis got the weight it got in one update. Every field is finite.
struct WeightRecord {
  /// False for a hypothesis whose p was already 0: p never grows again (eq. 15), so it is not
  /// weighed, and every other field keeps its default but `weight` 0 and `p_before`/`p_after` 0.
  bool weighed = true;
  double fitness_m = 0.0;       ///< e
  double fitness_weight = 1.0;  ///< 1 − min(e/e_T, 1)
  int predicted_visible = 0;    ///< |o_φ|
  int observed_points = 0;      ///< |o_a|
  int collision_points = 0;
  bool collision = false;
  int unexplained_points = 0;
  double unexplained_fraction = 0.0;
  bool visibility = false;
  int free_space_points = 0;
  bool free_space = false;
  int unexplained_target_points = 0;  ///< observed target points φ's surface cannot explain
  double unexplained_target_fraction = 0.0;
  bool shape = false;
  /// sector_priors: the rotation about the hypothesis' symmetry axis at which the priors were
  /// judged (0: at its own pose).
  double prior_turn_rad = 0.0;
  double weight = 1.0;  ///< after the penalties
  double p_before = 0.0;
  double p_after = 0.0;

  /// "collision,visibility" style list of the violated priors ("" when none).
  std::string PenaltyReasons() const;
};

/// The result of UpdateBelief: the new belief and what each hypothesis went through.
struct BeliefUpdate {
  std::vector<Hypothesis> belief;
  std::vector<WeightRecord> weights;  ///< one per hypothesis, same order
  double mass_before = 0.0;
  double mass_after = 0.0;
  double utility = 0.0;  ///< f = 1 − mass_after
};

/// Σ p over the belief (eq. 16). Negative or non-finite p count as 0.
double Mass(const std::vector<Hypothesis>& belief);
/// f = 1 − M (eq. 18), clamped to [0, 1].
double Utility(const std::vector<Hypothesis>& belief);

/// The weight of one hypothesis for one observation (eq. 13–14), without touching p.
/// `target_grid` indexes the points a predicted-visible point is matched against (the
/// observation's target points, and its table points with BeliefParams::table_explains),
/// `explained_grid` those and the obstacle points,
/// `witnesses` its table and obstacle points by direction from the sensor (free-space prior).
/// `with_fitness` = false leaves the fitness out (fitness_m 0, fitness_weight 1): the priors only.
WeightRecord WeighHypothesis(const Hypothesis& hypothesis, const HypothesisGeometry& geometry,
                             const Observation& observation, const PrimitiveSet& primitives,
                             const common::PointGrid& target_grid,
                             const common::PointGrid& explained_grid,
                             const DirectionIndex& witnesses, const BeliefParams& params,
                             bool with_fitness = true);

/// Whether `hypothesis` violates fewer than `limit` of the priors (a)–(d): the same answer as
/// counting the violations of WeighHypothesis(..., with_fitness = false), for less work (the
/// cheap priors first, each count stopped once its prior is certainly violated, the whole once
/// `limit` are). The belief update asks it of the sector-turned copies, which rarely win.
/// `explained_grid` and `witnesses` as for WeighHypothesis.
bool ViolatesFewerPriors(const Hypothesis& hypothesis, const HypothesisGeometry& geometry,
                         const Observation& observation, const PrimitiveSet& primitives,
                         const common::PointGrid& explained_grid, const DirectionIndex& witnesses,
                         const BeliefParams& params, int limit);

/// A table or obstacle point that prior (c) counts against a hypothesis: observed more than
/// free_space_margin_m behind its surface along the ray from the sensor.
struct FreeSpaceWitness {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double behind_m = 0.0;  ///< how far behind the hypothesis' (eroded) surface
  bool table = false;     ///< from observation.table_W (else obstacle_W)
};

/// The points prior (c) counts for `hypothesis` (the same test as WeighHypothesis, listed
/// instead of counted; for diagnosis: the truth probe asks what they really are).
std::vector<FreeSpaceWitness> FreeSpaceWitnesses(const Hypothesis& hypothesis,
                                                 const Observation& observation,
                                                 const BeliefParams& params);

/// What UpdateBelief keeps of a belief from one observation to the next. The hypotheses never
/// move, so their view-independent geometry (and that of the sector-turned copies the prior
/// checks use) is built once, at the first update that needs it, instead of at every update.
/// A cache belongs to one belief: it is rebuilt when the number of hypotheses changes.
struct BeliefCache {
  struct Turned {
    double turn_rad = 0.0;
    Hypothesis hypothesis;
    HypothesisGeometry geometry;
  };
  std::vector<HypothesisGeometry> geometries;  ///< one per hypothesis
  std::vector<std::vector<Turned>> turned;     ///< per hypothesis, built when first needed
};

/// Weighs every hypothesis against `observation` (sensor at observation.sensor_origin_W) and
/// multiplies its p by the weight; hypotheses at p = 0 (or non-finite) stay at 0 unweighed. `cache`
/// may be null (the geometry is then built here and dropped) or carry what earlier updates of the
/// same belief built. `num_threads` splits the hypotheses; results do not depend on it, nor on the
/// cache.
BeliefUpdate UpdateBelief(std::vector<Hypothesis> belief, const Observation& observation,
                          const BeliefParams& params, BeliefCache* cache = nullptr,
                          int num_threads = 1);

}  // namespace vantage::planner
