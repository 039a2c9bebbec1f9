#include "planner/perception/params.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <stdexcept>

#include "common/yaml_fields.h"
#include "planner/core/input_file.h"

namespace vantage::planner {
namespace {

// One row per field (common::YamlFields), with the range a value must lie in (checked when
// read; README "Perception parameters" lists them). Every number must be finite; the upper
// bounds keep the work one file can ask for bounded (RANSAC and ICP iterations, poses per
// axis, threads): a request beyond them is refused, not attempted.
using Field = common::YamlField<PerceptionParams>;

template <typename T>
Field MakeField(T PerceptionParams::*member, double lo, bool lo_open, double hi) {
  return common::BindRangeField(member, lo, lo_open, hi);
}

// Shorthands: lengths in m up to 10 m, angles in degrees up to 90 or 180, shares up to 1,
// counts of points up to 10 million, iterations up to 100000.
template <typename T>
Field Positive(T PerceptionParams::*member, double hi) {
  return MakeField(member, 0.0, true, hi);
}
template <typename T>
Field NonNegative(T PerceptionParams::*member, double hi) {
  return MakeField(member, 0.0, false, hi);
}
constexpr double kMaxLength_m = 10.0;
constexpr double kMaxPoints = 1e7;
constexpr double kMaxIterations = 1e5;

const common::YamlFields<PerceptionParams>& Fields() {
  using P = PerceptionParams;
  static const common::YamlFields<PerceptionParams> fields = {
      {"voxel_m", NonNegative(&P::voxel_m, 1.0)},
      {"table_distance_m", Positive(&P::table_distance_m, 1.0)},
      {"table_ransac_iterations", Positive(&P::table_ransac_iterations, kMaxIterations)},
      {"table_max_tilt_deg", Positive(&P::table_max_tilt_deg, 90.0)},
      {"table_min_points", Positive(&P::table_min_points, kMaxPoints)},
      {"min_height_m", NonNegative(&P::min_height_m, kMaxLength_m)},
      {"max_height_m", Positive(&P::max_height_m, kMaxLength_m)},
      {"table_hull_margin_m", NonNegative(&P::table_hull_margin_m, kMaxLength_m)},
      {"table_min_area_m2", NonNegative(&P::table_min_area_m2, 100.0)},
      {"cluster_tolerance_m", Positive(&P::cluster_tolerance_m, 1.0)},
      {"normal_radius_m", Positive(&P::normal_radius_m, 1.0)},
      {"concave_cut_deg", Positive(&P::concave_cut_deg, 180.0)},
      {"crease_variation", Positive(&P::crease_variation, 1.0)},
      {"merge_fraction", NonNegative(&P::merge_fraction, 1.0)},
      {"footprint_saddle_m", NonNegative(&P::footprint_saddle_m, 1.0)},
      {"footprint_min_core_m", NonNegative(&P::footprint_min_core_m, 1.0)},
      {"footprint_min_solidity", NonNegative(&P::footprint_min_solidity, 1.0)},
      {"min_cluster_points", Positive(&P::min_cluster_points, kMaxPoints)},
      {"hint_max_distance_m", Positive(&P::hint_max_distance_m, kMaxLength_m)},
      {"min_target_points", Positive(&P::min_target_points, kMaxPoints)},
      {"primitive_distance_m", Positive(&P::primitive_distance_m, 1.0)},
      {"primitive_normal_deg", Positive(&P::primitive_normal_deg, 180.0)},
      {"primitive_min_inlier_fraction", Positive(&P::primitive_min_inlier_fraction, 1.0)},
      {"primitive_iterations", Positive(&P::primitive_iterations, kMaxIterations)},
      {"primitive_min_radius_m", Positive(&P::primitive_min_radius_m, kMaxLength_m)},
      {"primitive_max_radius_m", Positive(&P::primitive_max_radius_m, kMaxLength_m)},
      {"primitive_max_axis_tilt_deg", Positive(&P::primitive_max_axis_tilt_deg, 90.0)},
      {"primitive_max_radius_per_width", Positive(&P::primitive_max_radius_per_width, 100.0)},
      {"registration_voxel_m", Positive(&P::registration_voxel_m, 1.0)},
      {"prune_tolerance_m", NonNegative(&P::prune_tolerance_m, kMaxLength_m)},
      {"fpfh_radius_m", Positive(&P::fpfh_radius_m, 1.0)},
      {"height_tolerance_m", Positive(&P::height_tolerance_m, kMaxLength_m)},
      {"normal_z_tolerance", Positive(&P::normal_z_tolerance, 2.0)},
      {"feature_neighbours", Positive(&P::feature_neighbours, 1000)},
      {"sac_iterations", Positive(&P::sac_iterations, kMaxIterations)},
      {"sac_min_sample_distance_m", NonNegative(&P::sac_min_sample_distance_m, kMaxLength_m)},
      {"sac_eval_points", Positive(&P::sac_eval_points, kMaxPoints)},
      {"icp_starts", Positive(&P::icp_starts, 1000)},
      {"icp_iterations", Positive(&P::icp_iterations, 10000)},
      {"icp_max_points", Positive(&P::icp_max_points, kMaxPoints)},
      {"icp_max_distance_m", Positive(&P::icp_max_distance_m, kMaxLength_m)},
      {"icp_tolerance_m", Positive(&P::icp_tolerance_m, 1.0)},
      {"fitness_cap_m", Positive(&P::fitness_cap_m, kMaxLength_m)},
      {"fitness_threshold_m", Positive(&P::fitness_threshold_m, kMaxLength_m)},
      {"correspondence_distance_m", Positive(&P::correspondence_distance_m, kMaxLength_m)},
      {"label_min_share", NonNegative(&P::label_min_share, 1.0)},
      {"symmetric_poses", Positive(&P::symmetric_poses, 360)},
      {"threads", Positive(&P::threads, 256)},
      {"seed", NonNegative(&P::seed, 1.8446744073709552e19)},
  };
  return fields;
}

}  // namespace

PerceptionParams PerceptionParamsFromYaml(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(origin + ": not valid YAML: " + e.what());
  }
  PerceptionParams params;
  if (root.IsNull()) return params;
  if (!root.IsMap()) throw std::runtime_error(origin + ": expected a map of parameter names");
  for (const auto& item : root) {
    if (!item.first.IsScalar()) {
      throw std::runtime_error(origin + ": a parameter name must be a plain word, not a " +
                               (item.first.IsMap() ? "map" : "list"));
    }
    const std::string name = item.first.Scalar();
    const auto it = Fields().find(name);
    if (it == Fields().end()) {
      throw std::runtime_error(origin + ": field '" + name + "': unknown perception parameter");
    }
    try {
      it->second.read(params, item.second);
    } catch (const std::exception& e) {
      throw std::runtime_error(origin + ": field '" + name + "': bad value '" +
                               (item.second.IsScalar() ? item.second.Scalar() : "<non-scalar>") +
                               "': " + e.what());
    }
  }
  if (params.min_height_m >= params.max_height_m) {
    throw std::runtime_error(origin + ": field 'max_height_m': must exceed min_height_m");
  }
  return params;
}

PerceptionParams LoadPerceptionParams(const std::filesystem::path& path) {
  return PerceptionParamsFromYaml(ReadInputFile(path, kMaxTextInputBytes, "parameter file"),
                                  path.string());
}

std::string ToYaml(const PerceptionParams& params) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  common::EmitYamlFields(Fields(), params, out);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace vantage::planner
