#include "sim/objects/class_catalog.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <numbers>
#include <stdexcept>

#include "common/yaml_fields.h"
#include "planner/core/input_file.h"

namespace vantage::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kFormatVersion = 1;

// Where a field is: the file, and the field's path in it ("mug.handles[0]").
struct Where {
  std::string origin;
  std::string path;

  std::string Field(const std::string& key) const { return path.empty() ? key : path + "." + key; }
};

// "FILE:LINE: FIELD: what".
[[noreturn]] void Fail(const std::string& origin, const YAML::Node& at, const std::string& field,
                       const std::string& what) {
  std::string line;
  if (at.IsDefined() && at.Mark().line >= 0) line = ":" + std::to_string(at.Mark().line + 1);
  throw std::runtime_error(origin + line + ": " + field + ": " + what);
}

using common::BindRangeField;

// An angle given in degrees in the file, held in radians.
common::YamlField<HandleSpec> Degrees(double HandleSpec::*member, double lo, double hi) {
  return {[member, lo, hi](HandleSpec& h, const YAML::Node& node) {
            h.*member = common::DecodeInRange<double>(node, lo, false, hi) * kDeg;
          },
          [member](const HandleSpec& h, YAML::Emitter& out) { out << h.*member / kDeg; }};
}

common::YamlField<ClassSpec> Text(std::string ClassSpec::*member) {
  return common::BindYamlField(member, [](const YAML::Node& node) {
    if (!node.IsScalar() || node.Scalar().empty()) {
      throw std::invalid_argument("must be a non-empty string");
    }
    return node.Scalar();
  });
}

// Sizes of a tabletop object (docs/objects.md: at most 1 m across).
constexpr double kMaxRadius_m = 0.5;
constexpr double kMaxLength_m = 1.0;
constexpr double kMaxWall_m = 0.05;

const common::YamlFields<BodySpec>& BodyFields() {
  using B = BodySpec;
  static const common::YamlFields<BodySpec> fields = {
      {"bottom_radius_m", BindRangeField(&B::bottom_radius_m, 0.0, true, kMaxRadius_m)},
      {"top_radius_m", BindRangeField(&B::top_radius_m, 0.0, true, kMaxRadius_m)},
      {"wall_height_m", BindRangeField(&B::wall_height_m, 0.0, true, kMaxLength_m)},
      {"curve", BindRangeField(&B::curve, 1.0, false, 10.0)},
      {"wall_m", BindRangeField(&B::wall_m, 0.0, true, kMaxWall_m)},
      {"base_m", BindRangeField(&B::base_m, 0.0, true, kMaxWall_m)},
      {"wall_bands", BindRangeField(&B::wall_bands, 1.0, false, 16.0)},
  };
  return fields;
}

const common::YamlFields<HandleSpec>& HandleFields() {
  using H = HandleSpec;
  static const common::YamlFields<HandleSpec> fields = {
      {"azimuth_deg", Degrees(&H::azimuth_rad, -360.0, 360.0)},
      {"z_low_m", BindRangeField(&H::z_low_m, 0.0, false, kMaxLength_m)},
      {"z_high_m", BindRangeField(&H::z_high_m, 0.0, true, kMaxLength_m)},
      {"reach_m", BindRangeField(&H::reach_m, 0.0, true, kMaxLength_m)},
      {"span_m", BindRangeField(&H::span_m, 0.0, true, kMaxLength_m)},
      {"rise_deg", Degrees(&H::rise_rad, -89.0, 89.0)},
      {"width_m", BindRangeField(&H::width_m, 0.0, true, kMaxWall_m * 2)},
      {"thickness_m", BindRangeField(&H::thickness_m, 0.0, true, kMaxWall_m * 2)},
  };
  return fields;
}

const common::YamlFields<ClassSpec>& ClassFields() {
  using C = ClassSpec;
  static const common::YamlFields<ClassSpec> fields = {
      {"name", common::BindYamlField(&C::name,
                                     [](const YAML::Node& node) {
                                       if (!node.IsScalar() || !IsClassName(node.Scalar())) {
                                         throw std::invalid_argument(
                                             "not a class name (lower-case letters, digits, "
                                             "'_', '-')");
                                       }
                                       return node.Scalar();
                                     })},
      {"description", Text(&C::description)},
      {"source", Text(&C::source)},
      {"mass_kg", BindRangeField(&C::mass_kg, 0.0, true, 50.0)},
      {"handle_symmetry_order", BindRangeField(&C::handle_symmetry_order, 0.0, false, 16.0)},
  };
  return fields;
}

std::string Joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// Reads the mapping `node` into `spec`: its keys must be among `allowed` (`also`: keys the caller
// reads itself), each of `required` must be there, and each value passes its row of `fields`.
template <typename Spec>
void ReadFields(const Where& where, const YAML::Node& node, const common::YamlFields<Spec>& fields,
                const std::vector<std::string>& allowed, const std::vector<std::string>& required,
                const std::vector<std::string>& also, Spec& spec) {
  if (!node.IsMap()) Fail(where.origin, node, where.path, "must be a mapping");
  for (const auto& item : node) {
    if (!item.first.IsScalar()) Fail(where.origin, item.first, where.path, "a key must be a word");
    const std::string key = item.first.Scalar();
    if (std::find(also.begin(), also.end(), key) != also.end()) continue;
    const auto row = fields.find(key);
    if (row == fields.end() || std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::vector<std::string> known = allowed;
      known.insert(known.end(), also.begin(), also.end());
      Fail(where.origin, item.first, where.Field(key),
           "unknown key (known: " + Joined(known) + ")");
    }
    try {
      row->second.read(spec, item.second);
    } catch (const std::exception& e) {
      const std::string value = item.second.IsScalar() ? "'" + item.second.Scalar() + "'" : "";
      Fail(where.origin, item.second, where.Field(key),
           (value.empty() ? "" : "bad value " + value + ": ") + e.what());
    }
  }
  for (const std::string& key : required) {
    if (!node[key].IsDefined()) Fail(where.origin, node, where.Field(key), "missing");
  }
}

BodySpec ReadBody(const Where& where, const YAML::Node& node) {
  const std::vector<std::string> keys = {"bottom_radius_m", "top_radius_m", "wall_height_m",
                                         "curve",           "wall_m",       "base_m",
                                         "wall_bands"};
  BodySpec body;
  ReadFields(where, node, BodyFields(), keys, keys, {}, body);
  if (body.wall_m >= std::min(body.bottom_radius_m, body.top_radius_m)) {
    Fail(where.origin, node["wall_m"], where.Field("wall_m"),
         "must be less than the bottom and top radii");
  }
  if (body.base_m >= body.wall_height_m) {
    Fail(where.origin, node["base_m"], where.Field("base_m"), "must be less than wall_height_m");
  }
  return body;
}

HandleSpec ReadHandle(const Where& where, const YAML::Node& node) {
  if (!node.IsMap()) Fail(where.origin, node, where.path, "must be a mapping");
  const YAML::Node shape = node["shape"];
  if (!shape.IsDefined()) Fail(where.origin, node, where.Field("shape"), "missing");
  static const std::map<std::string, HandleSpec::Shape> kShapes = {
      {"loop", HandleSpec::Shape::kLoop},
      {"side_loop", HandleSpec::Shape::kSideLoop},
      {"straight", HandleSpec::Shape::kStraight}};
  const auto it = shape.IsScalar() ? kShapes.find(shape.Scalar()) : kShapes.end();
  if (it == kShapes.end()) {
    Fail(where.origin, shape, where.Field("shape"), "must be loop, side_loop or straight");
  }
  HandleSpec handle;
  handle.shape = it->second;
  // Each shape takes the common fields and the one that only it has.
  std::vector<std::string> keys = {"azimuth_deg", "z_low_m", "reach_m", "width_m", "thickness_m"};
  keys.push_back(handle.shape == HandleSpec::Shape::kLoop       ? "z_high_m"
                 : handle.shape == HandleSpec::Shape::kSideLoop ? "span_m"
                                                                : "rise_deg");
  ReadFields(where, node, HandleFields(), keys, keys, {"shape"}, handle);
  if (handle.shape == HandleSpec::Shape::kLoop && handle.z_high_m <= handle.z_low_m) {
    Fail(where.origin, node["z_high_m"], where.Field("z_high_m"), "must exceed z_low_m");
  }
  return handle;
}

ClassSpec ReadClass(const std::string& origin, const YAML::Node& node, std::size_t index) {
  Where where{origin, "classes[" + std::to_string(index) + "]"};
  if (!node.IsMap()) Fail(origin, node, where.path, "must be a mapping");
  // The class is named by its name in every later message, once that has been read.
  ClassSpec spec;
  if (node["name"].IsDefined()) {
    ReadFields(where, node, ClassFields(), {"name"}, {"name"},
               {"description", "source", "mass_kg", "handle_symmetry_order", "body", "handles"},
               spec);
    where.path = spec.name;
  }
  ReadFields(where, node, ClassFields(),
             {"name", "description", "source", "mass_kg", "handle_symmetry_order"},
             {"name", "description", "source", "mass_kg"}, {"body", "handles"}, spec);
  if (!node["body"].IsDefined()) Fail(origin, node, where.Field("body"), "missing");
  spec.body = ReadBody({origin, where.Field("body")}, node["body"]);
  if (const YAML::Node handles = node["handles"]; handles.IsDefined() && !handles.IsNull()) {
    if (!handles.IsSequence()) Fail(origin, handles, where.Field("handles"), "must be a list");
    for (std::size_t i = 0; i < handles.size(); ++i) {
      const std::string path = where.Field("handles[" + std::to_string(i) + "]");
      spec.handles.push_back(ReadHandle({origin, path}, handles[i]));
    }
  }
  const int order = spec.handle_symmetry_order;
  if (order == 1 || (order >= 2 && spec.handles.empty())) {
    Fail(origin, node["handle_symmetry_order"], where.Field("handle_symmetry_order"),
         order == 1 ? "must be 0 (asymmetric handles) or at least 2"
                    : "a class without handles takes none");
  }
  return spec;
}

}  // namespace

std::filesystem::path DefaultClassCatalogFile() {
  if (const char* env = std::getenv("VANTAGE_CLASS_CATALOG"); env != nullptr && *env != '\0') {
    return env;
  }
  // The checkout, as configured (as DefaultObjectDatabaseDir and DefaultSuiteDir).
  return std::filesystem::path(VANTAGE_OBJECTS_SOURCE_DIR) / "assets" / "classes" / "kitchen.yaml";
}

std::vector<ClassSpec> ClassCatalogFromYaml(const std::string& yaml_text,
                                            const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(origin + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) Fail(origin, root, "(document)", "must be a mapping");
  for (const auto& item : root) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : "";
    if (key != "version" && key != "classes") {
      Fail(origin, item.first, key.empty() ? "(document)" : key,
           "unknown key (known: version, classes)");
    }
  }
  int version = 0;
  if (!root["version"].IsDefined()) Fail(origin, root, "version", "missing");
  if (!root["version"].IsScalar() || !YAML::convert<int>::decode(root["version"], version) ||
      version != kFormatVersion) {
    Fail(origin, root["version"], "version", "must be " + std::to_string(kFormatVersion));
  }
  const YAML::Node classes = root["classes"];
  if (!classes.IsDefined()) Fail(origin, root, "classes", "missing");
  if (!classes.IsSequence() || classes.size() == 0) {
    Fail(origin, classes, "classes", "must be a non-empty list");
  }
  std::vector<ClassSpec> specs;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    ClassSpec spec = ReadClass(origin, classes[i], i);
    for (std::size_t j = 0; j < specs.size(); ++j) {
      if (specs[j].name == spec.name) {
        Fail(origin, classes[i]["name"], "classes[" + std::to_string(i) + "].name",
             "'" + spec.name + "' is also classes[" + std::to_string(j) + "]");
      }
    }
    specs.push_back(std::move(spec));
  }
  std::sort(specs.begin(), specs.end(),
            [](const ClassSpec& a, const ClassSpec& b) { return a.name < b.name; });
  return specs;
}

std::vector<ClassSpec> LoadClassCatalog(const std::filesystem::path& file) {
  return ClassCatalogFromYaml(ReadInputFile(file, kMaxTextInputBytes, "class catalog"),
                              file.string());
}

}  // namespace vantage::sim
