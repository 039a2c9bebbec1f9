// YAML for DecisionParams: every field by its dotted name (see params_yaml.h).

#include "planner/decision/params_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "common/yaml_fields.h"

namespace vantage::planner {
namespace {

using Field = common::YamlField<DecisionParams>;

// A value of type T from `node`; every number must be finite (NaN passed the range checks of
// Validate, which compare, and infinity is no length), a list at most 64 long.
template <typename T>
T Read(const YAML::Node& node) {
  T value = node.as<T>();
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) throw std::runtime_error("'" + node.Scalar() + "' is not finite");
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    if (value.size() > 64) {
      throw std::runtime_error(std::to_string(value.size()) + " values, more than 64");
    }
    for (const double v : value) {
      if (!std::isfinite(v)) throw std::runtime_error("a value is not finite");
    }
  }
  return value;
}

template <typename Section, typename T>
Field MakeField(Section DecisionParams::*section, T Section::*member) {
  return common::BindYamlField(section, member, Read<T>);
}

template <typename T>
Field MakeTop(T DecisionParams::*member) {
  return common::BindYamlField(member, Read<T>);
}

Field TerminationField() {
  return Field{
      [](DecisionParams& p, const YAML::Node& node) {
        const std::string rule = node.as<std::string>();
        if (rule == "utility") {
          p.termination = TerminationRule::kUtility;
        } else if (rule == "grasp-share") {
          p.termination = TerminationRule::kGraspShare;
        } else if (rule == "utility+agreement") {
          p.termination = TerminationRule::kUtilityAndAgreement;
        } else if (rule == "agreement") {
          p.termination = TerminationRule::kAgreement;
        } else {
          throw std::runtime_error("'" + rule +
                                   "' is not agreement, utility, utility+agreement or grasp-share");
        }
      },
      [](const DecisionParams& p, YAML::Emitter& out) {
        out << (p.termination == TerminationRule::kUtility      ? "utility"
                : p.termination == TerminationRule::kGraspShare ? "grasp-share"
                : p.termination == TerminationRule::kAgreement  ? "agreement"
                                                                : "utility+agreement");
      }};
}

Field ZeroGainFallbackField() {
  return Field{
      [](DecisionParams& p, const YAML::Node& node) {
        const std::string rule = node.as<std::string>();
        if (rule == "explore") {
          p.zero_gain_fallback = ZeroGainFallback::kExplore;
        } else if (rule == "give-up") {
          p.zero_gain_fallback = ZeroGainFallback::kGiveUp;
        } else {
          throw std::runtime_error("'" + rule + "' is not explore or give-up");
        }
      },
      [](const DecisionParams& p, YAML::Emitter& out) {
        out << (p.zero_gain_fallback == ZeroGainFallback::kExplore ? "explore" : "give-up");
      }};
}

// Section name → field name → accessor. The top level has section "".
const std::map<std::string, common::YamlFields<DecisionParams>>& Fields() {
  using D = DecisionParams;
  using B = BeliefParams;
  using G = ActionGridParams;
  using C = CostParams;
  using R = GraspParams;
  using T = TargetTrackingParams;
  static const std::map<std::string, common::YamlFields<DecisionParams>> fields = {
      {"",
       {{"termination", TerminationField()},
        {"zero_gain_fallback", ZeroGainFallbackField()},
        {"certain_min_fitness_weight", MakeTop(&D::certain_min_fitness_weight)},
        {"utility_threshold", MakeTop(&D::utility_threshold)},
        {"max_observations", MakeTop(&D::max_observations)},
        {"min_gain", MakeTop(&D::min_gain)},
        {"gain_min_relative_p", MakeTop(&D::gain_min_relative_p)},
        {"utility_max_points", MakeTop(&D::utility_max_points)},
        {"utility_query_points", MakeTop(&D::utility_query_points)},
        {"record_gains_for_all_policies", MakeTop(&D::record_gains_for_all_policies)},
        {"seed", MakeTop(&D::seed)},
        {"agreement_position_m", MakeTop(&D::agreement_position_m)},
        {"agreement_angle_rad", MakeTop(&D::agreement_angle_rad)},
        {"refine_map_pose", MakeTop(&D::refine_map_pose)},
        {"track_hypotheses", MakeTop(&D::track_hypotheses)},
        {"track_max_move_m", MakeTop(&D::track_max_move_m)},
        {"track_max_turn_rad", MakeTop(&D::track_max_turn_rad)},
        {"births", MakeTop(&D::births)},
        {"birth_fitness_weight", MakeTop(&D::birth_fitness_weight)},
        {"refine_max_move_m", MakeTop(&D::refine_max_move_m)},
        {"refine_max_turn_rad", MakeTop(&D::refine_max_turn_rad)}}},
      {"belief",
       {{"fitness_threshold_m", MakeField(&D::belief, &B::fitness_threshold_m)},
        {"fitness_tolerance_m", MakeField(&D::belief, &B::fitness_tolerance_m)},
        {"max_correspondence_m", MakeField(&D::belief, &B::max_correspondence_m)},
        {"prior_penalty", MakeField(&D::belief, &B::prior_penalty)},
        {"use_priors", MakeField(&D::belief, &B::use_priors)},
        {"table_explains", MakeField(&D::belief, &B::table_explains)},
        {"max_incidence_rad", MakeField(&D::belief, &B::max_incidence_rad)},
        {"min_splat_m", MakeField(&D::belief, &B::min_splat_m)},
        {"splat_spacing_factor", MakeField(&D::belief, &B::splat_spacing_factor)},
        {"depth_tolerance_m", MakeField(&D::belief, &B::depth_tolerance_m)},
        {"occlusion_start_offset_m", MakeField(&D::belief, &B::occlusion_start_offset_m)},
        {"collision_margin_m", MakeField(&D::belief, &B::collision_margin_m)},
        {"collision_min_points", MakeField(&D::belief, &B::collision_min_points)},
        {"visibility_radius_m", MakeField(&D::belief, &B::visibility_radius_m)},
        {"visibility_max_fraction", MakeField(&D::belief, &B::visibility_max_fraction)},
        {"visibility_min_points", MakeField(&D::belief, &B::visibility_min_points)},
        {"free_space_margin_m", MakeField(&D::belief, &B::free_space_margin_m)},
        {"free_space_min_points", MakeField(&D::belief, &B::free_space_min_points)},
        {"sector_priors", MakeField(&D::belief, &B::sector_priors)}}},
      {"grid",
       {{"base_step_rad", MakeField(&D::grid, &G::base_step_rad)},
        {"base_steps_each_side", MakeField(&D::grid, &G::base_steps_each_side)},
        {"torso_levels_m", MakeField(&D::grid, &G::torso_levels_m)},
        {"torso_min_m", MakeField(&D::grid, &G::torso_min_m)},
        {"torso_max_m", MakeField(&D::grid, &G::torso_max_m)}}},
      {"cost",
       {{"c_theta_per_rad", MakeField(&D::cost, &C::c_theta_per_rad)},
        {"c_h_per_m", MakeField(&D::cost, &C::c_h_per_m)},
        {"c_0", MakeField(&D::cost, &C::c_0)}}},
      {"grasp",
       {{"reach_z_min_m", MakeField(&D::grasp, &R::reach_z_min_m)},
        {"reach_z_max_m", MakeField(&D::grasp, &R::reach_z_max_m)},
        {"table_clearance_m", MakeField(&D::grasp, &R::table_clearance_m)},
        {"max_approach_up", MakeField(&D::grasp, &R::max_approach_up)},
        {"obstacle_max_points", MakeField(&D::grasp, &R::obstacle_max_points)},
        {"share_position_m", MakeField(&D::grasp, &R::share_position_m)},
        {"share_angle_rad", MakeField(&D::grasp, &R::share_angle_rad)}}},
      {"tracking",
       {{"enabled", MakeField(&D::tracking, &T::enabled)},
        {"cell_m", MakeField(&D::tracking, &T::cell_m)},
        {"min_coverage", MakeField(&D::tracking, &T::min_coverage)},
        {"min_inside_share", MakeField(&D::tracking, &T::min_inside_share)}}},
  };
  return fields;
}

// The section of a flat (pre-sectioned) field name, for files written before the sections.
const std::map<std::string, std::string>& LegacyFlat() {
  static const std::map<std::string, std::string> flat = {
      {"c_theta_per_rad", "cost"},       {"c_h_per_m", "cost"},       {"c_0", "cost"},
      {"fitness_threshold_m", "belief"}, {"prior_penalty", "belief"}, {"base_step_rad", "grid"},
      {"base_steps_each_side", "grid"},  {"torso_levels_m", "grid"}};
  return flat;
}

void ReadField(DecisionParams& p, const std::string& section, const std::string& name,
               const YAML::Node& value, const std::string& where) {
  const auto& fields = Fields();
  const auto s = fields.find(section);
  const std::string dotted = section.empty() ? name : section + "." + name;
  if (s == fields.end() || s->second.find(name) == s->second.end()) {
    throw std::runtime_error(where + "." + dotted + ": unknown field");
  }
  try {
    s->second.at(name).read(p, value);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(where + "." + dotted + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(where + "." + dotted + ": " + e.what());
  }
}

}  // namespace

void ApplyDecisionYaml(const YAML::Node& node, const std::string& where, DecisionParams& params) {
  if (!node.IsMap()) throw std::runtime_error(where + ": expected a map");
  const auto& fields = Fields();
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) throw std::runtime_error(where + ": a field name must be a word");
    const std::string key = entry.first.Scalar();
    if (!key.empty() && fields.count(key) && entry.second.IsMap()) {
      for (const auto& field : entry.second) {
        if (!field.first.IsScalar()) {
          throw std::runtime_error(where + "." + key + ": a field name must be a word");
        }
        ReadField(params, key, field.first.Scalar(), field.second, where);
      }
    } else if (const auto flat = LegacyFlat().find(key); flat != LegacyFlat().end()) {
      ReadField(params, flat->second, key, entry.second, where);
    } else {
      ReadField(params, "", key, entry.second, where);
    }
  }
  if (const auto error = Validate(params)) throw std::runtime_error(where + ": " + *error);
}

std::string ToYaml(const DecisionParams& params) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (const auto& [section, fields] : Fields()) {
    if (!section.empty()) out << YAML::Key << section << YAML::Value << YAML::BeginMap;
    common::EmitYamlFields(fields, params, out);
    if (!section.empty()) out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return out.c_str();
}

}  // namespace vantage::planner
