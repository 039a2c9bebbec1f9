#include "planner/decision/params.h"

#include <cmath>
#include <sstream>

namespace vantage::planner {
namespace {

std::string Describe(const char* field, double value, const char* rule) {
  std::ostringstream s;
  s << field << " = " << value << " " << rule;
  return s.str();
}

}  // namespace

std::optional<std::string> Validate(const DecisionParams& p) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!(p.utility_threshold > 0.0 && p.utility_threshold < 1.0)) {
    return Describe("utility_threshold", p.utility_threshold, "is outside (0, 1)");
  }
  if (!(p.certain_min_fitness_weight >= 0.0 && p.certain_min_fitness_weight <= 1.0)) {
    return Describe("certain_min_fitness_weight", p.certain_min_fitness_weight,
                    "is outside [0, 1]");
  }
  const BeliefParams& b = p.belief;
  if (!positive(b.fitness_threshold_m)) {
    return Describe("belief.fitness_threshold_m", b.fitness_threshold_m, "must be > 0");
  }
  if (!(std::isfinite(b.fitness_tolerance_m) && b.fitness_tolerance_m >= 0.0)) {
    return Describe("belief.fitness_tolerance_m", b.fitness_tolerance_m, "must be >= 0");
  }
  if (!positive(b.max_correspondence_m)) {
    return Describe("belief.max_correspondence_m", b.max_correspondence_m, "must be > 0");
  }
  if (!(b.prior_penalty > 0.0 && b.prior_penalty <= 1.0)) {
    return Describe("belief.prior_penalty", b.prior_penalty, "is outside (0, 1]");
  }
  if (!(b.max_incidence_rad > 0.0 && b.max_incidence_rad < 1.5707963267948966)) {
    return Describe("belief.max_incidence_rad", b.max_incidence_rad, "is outside (0, π/2)");
  }
  if (!positive(b.min_splat_m)) return Describe("belief.min_splat_m", b.min_splat_m, "must be > 0");
  if (!non_negative(b.splat_spacing_factor) || !non_negative(b.depth_tolerance_m) ||
      !non_negative(b.occlusion_start_offset_m) || !non_negative(b.collision_margin_m) ||
      !non_negative(b.free_space_margin_m)) {
    return std::string("belief: factors, tolerances and margins must be finite and >= 0");
  }
  if (!positive(b.visibility_radius_m) || b.visibility_radius_m > b.max_correspondence_m) {
    return Describe("belief.visibility_radius_m", b.visibility_radius_m,
                    "must be > 0 and <= max_correspondence_m");
  }
  if (!(b.visibility_max_fraction >= 0.0 && b.visibility_max_fraction <= 1.0)) {
    return Describe("belief.visibility_max_fraction", b.visibility_max_fraction,
                    "is outside [0, 1]");
  }
  if (!positive(p.grid.base_step_rad)) {
    return Describe("grid.base_step_rad", p.grid.base_step_rad, "must be > 0");
  }
  if (p.grid.base_steps_each_side < 0 || p.grid.base_steps_each_side > 100) {
    return Describe("grid.base_steps_each_side", p.grid.base_steps_each_side,
                    "is outside [0, 100]");
  }
  if (p.grid.torso_levels_m.size() > 64) {
    return std::string("grid.torso_levels_m must hold at most 64 heights");
  }
  for (const double h : p.grid.torso_levels_m) {
    if (!std::isfinite(h)) return std::string("grid.torso_levels_m: every height must be finite");
  }
  if (!std::isfinite(p.grid.torso_min_m) || !std::isfinite(p.grid.torso_max_m) ||
      !(p.grid.torso_min_m <= p.grid.torso_max_m)) {
    return std::string("grid.torso_min_m must be <= grid.torso_max_m");
  }
  if (!non_negative(p.cost.c_theta_per_rad) || !non_negative(p.cost.c_h_per_m) ||
      !positive(p.cost.c_0)) {
    return std::string("cost: c_theta_per_rad and c_h_per_m must be >= 0 and c_0 > 0 (eq. 10)");
  }
  if (!std::isfinite(p.grasp.reach_z_min_m) || !std::isfinite(p.grasp.reach_z_max_m) ||
      !(p.grasp.reach_z_min_m <= p.grasp.reach_z_max_m)) {
    return std::string("grasp.reach_z_min_m must be <= grasp.reach_z_max_m");
  }
  if (!positive(p.tracking.cell_m) || !(p.tracking.min_coverage > 0.0) ||
      !(p.tracking.min_coverage <= 1.0) || !(p.tracking.min_inside_share > 0.0) ||
      !(p.tracking.min_inside_share <= 1.0)) {
    return std::string("tracking: cell_m must be > 0, min_coverage and min_inside_share in (0, 1]");
  }
  if (!non_negative(p.refine_max_move_m) || !non_negative(p.refine_max_turn_rad)) {
    return std::string("refine_max_move_m and refine_max_turn_rad must be >= 0");
  }
  if (!(p.track_max_move_m >= 0.0 && p.track_max_move_m <= 0.5)) {
    return Describe("track_max_move_m", p.track_max_move_m, "is outside [0, 0.5] m");
  }
  if (!(p.track_max_turn_rad >= 0.0 && p.track_max_turn_rad <= 3.2)) {
    return Describe("track_max_turn_rad", p.track_max_turn_rad, "is outside [0, 3.2] rad");
  }
  if (!(p.birth_fitness_weight >= 0.0 && p.birth_fitness_weight <= 1.0)) {
    return Describe("birth_fitness_weight", p.birth_fitness_weight, "is outside [0, 1]");
  }
  if (p.max_observations < 1 || p.max_observations > 1000) {
    return Describe("max_observations", p.max_observations, "is outside [1, 1000]");
  }
  if (!non_negative(p.min_gain)) return Describe("min_gain", p.min_gain, "must be >= 0");
  if (!non_negative(p.agreement_position_m) || !non_negative(p.agreement_angle_rad)) {
    return std::string("agreement_position_m and agreement_angle_rad must be >= 0");
  }
  if (p.utility_query_points < 0) {
    return Describe("utility_query_points", p.utility_query_points, "must be >= 0");
  }
  if (p.utility_max_points < 0) {
    return Describe("utility_max_points", p.utility_max_points, "must be >= 0");
  }
  if (!(p.gain_min_relative_p >= 0.0 && p.gain_min_relative_p < 1.0)) {
    return Describe("gain_min_relative_p", p.gain_min_relative_p, "is outside [0, 1)");
  }
  if (p.num_threads < 1 || p.num_threads > 256) {
    return Describe("num_threads", p.num_threads, "is outside [1, 256]");
  }
  if (!p.rig.table_center_xy_W.allFinite() || !positive(p.rig.base_circle_radius_m) ||
      !std::isfinite(p.rig.laser_forward_m) || !std::isfinite(p.rig.laser_lateral_m) ||
      !std::isfinite(p.rig.laser_height_m)) {
    return std::string("rig: every field must be finite and base_circle_radius_m > 0");
  }
  return std::nullopt;
}

}  // namespace vantage::planner
