#include "planner/perception/params.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace vantage::planner {
namespace {

// One row per field: name, reader, writer. Positive-valued fields are checked when read.
struct Field {
  std::function<void(PerceptionParams&, const YAML::Node&)> read;
  std::function<void(const PerceptionParams&, YAML::Emitter&)> write;
};

template <typename T>
Field MakeField(T PerceptionParams::*member, bool allow_zero) {
  return Field{[member, allow_zero](PerceptionParams& p, const YAML::Node& node) {
                 const T value = node.as<T>();
                 if (value < T{0} || (!allow_zero && value == T{0})) {
                   throw std::invalid_argument(allow_zero ? "must be >= 0" : "must be > 0");
                 }
                 p.*member = value;
               },
               [member](const PerceptionParams& p, YAML::Emitter& out) { out << p.*member; }};
}

const std::map<std::string, Field>& Fields() {
  using P = PerceptionParams;
  static const std::map<std::string, Field> fields = {
      {"voxel_m", MakeField(&P::voxel_m, true)},
      {"table_distance_m", MakeField(&P::table_distance_m, false)},
      {"table_ransac_iterations", MakeField(&P::table_ransac_iterations, false)},
      {"table_max_tilt_deg", MakeField(&P::table_max_tilt_deg, false)},
      {"table_min_points", MakeField(&P::table_min_points, false)},
      {"min_height_m", MakeField(&P::min_height_m, true)},
      {"max_height_m", MakeField(&P::max_height_m, false)},
      {"table_hull_margin_m", MakeField(&P::table_hull_margin_m, true)},
      {"cluster_tolerance_m", MakeField(&P::cluster_tolerance_m, false)},
      {"normal_radius_m", MakeField(&P::normal_radius_m, false)},
      {"concave_cut_deg", MakeField(&P::concave_cut_deg, false)},
      {"crease_variation", MakeField(&P::crease_variation, false)},
      {"merge_fraction", MakeField(&P::merge_fraction, true)},
      {"footprint_saddle_m", MakeField(&P::footprint_saddle_m, true)},
      {"footprint_min_core_m", MakeField(&P::footprint_min_core_m, true)},
      {"footprint_min_solidity", MakeField(&P::footprint_min_solidity, true)},
      {"min_cluster_points", MakeField(&P::min_cluster_points, false)},
      {"hint_max_distance_m", MakeField(&P::hint_max_distance_m, false)},
      {"min_target_points", MakeField(&P::min_target_points, false)},
      {"primitive_distance_m", MakeField(&P::primitive_distance_m, false)},
      {"primitive_normal_deg", MakeField(&P::primitive_normal_deg, false)},
      {"primitive_min_inlier_fraction", MakeField(&P::primitive_min_inlier_fraction, false)},
      {"primitive_iterations", MakeField(&P::primitive_iterations, false)},
      {"primitive_min_radius_m", MakeField(&P::primitive_min_radius_m, false)},
      {"primitive_max_radius_m", MakeField(&P::primitive_max_radius_m, false)},
      {"primitive_max_axis_tilt_deg", MakeField(&P::primitive_max_axis_tilt_deg, false)},
      {"primitive_max_radius_per_width", MakeField(&P::primitive_max_radius_per_width, false)},
      {"registration_voxel_m", MakeField(&P::registration_voxel_m, false)},
      {"prune_tolerance_m", MakeField(&P::prune_tolerance_m, true)},
      {"fpfh_radius_m", MakeField(&P::fpfh_radius_m, false)},
      {"height_tolerance_m", MakeField(&P::height_tolerance_m, false)},
      {"normal_z_tolerance", MakeField(&P::normal_z_tolerance, false)},
      {"feature_neighbours", MakeField(&P::feature_neighbours, false)},
      {"sac_iterations", MakeField(&P::sac_iterations, false)},
      {"sac_min_sample_distance_m", MakeField(&P::sac_min_sample_distance_m, true)},
      {"sac_eval_points", MakeField(&P::sac_eval_points, false)},
      {"icp_starts", MakeField(&P::icp_starts, false)},
      {"icp_iterations", MakeField(&P::icp_iterations, false)},
      {"icp_max_points", MakeField(&P::icp_max_points, false)},
      {"icp_max_distance_m", MakeField(&P::icp_max_distance_m, false)},
      {"icp_tolerance_m", MakeField(&P::icp_tolerance_m, false)},
      {"fitness_cap_m", MakeField(&P::fitness_cap_m, false)},
      {"fitness_threshold_m", MakeField(&P::fitness_threshold_m, false)},
      {"correspondence_distance_m", MakeField(&P::correspondence_distance_m, false)},
      {"label_min_share", MakeField(&P::label_min_share, true)},
      {"symmetric_poses", MakeField(&P::symmetric_poses, false)},
      {"threads", MakeField(&P::threads, false)},
      {"seed", MakeField(&P::seed, true)},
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
    const std::string name = item.first.as<std::string>();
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
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot read the parameter file");
  std::stringstream text;
  text << in.rdbuf();
  return PerceptionParamsFromYaml(text.str(), path.string());
}

std::string ToYaml(const PerceptionParams& params) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  for (const auto& [name, field] : Fields()) {
    out << YAML::Key << name << YAML::Value;
    field.write(params, out);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace vantage::planner
