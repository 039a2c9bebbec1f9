#include "sim/world/scene.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "planner/core/input_file.h"

namespace vantage::sim {
namespace {

// Reads one YAML mapping, checking types and rejecting keys nobody asked for.
class Reader {
 public:
  Reader(const YAML::Node& node, std::string source, std::string path)
      : node_(node), source_(std::move(source)), path_(std::move(path)) {
    if (!node_.IsMap()) Fail(path_, "must be a mapping");
  }

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    Fail(node_, field, what);
  }
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& field,
                         const std::string& what) const {
    std::string line;
    if (at.IsDefined() && at.Mark().line >= 0) line = ":" + std::to_string(at.Mark().line + 1);
    throw std::runtime_error(source_ + line + ": " + field + ": " + what);
  }

  std::string Field(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  bool Has(const std::string& key) {
    seen_.insert(key);
    return node_[key].IsDefined() && !node_[key].IsNull();
  }
  YAML::Node Get(const std::string& key) {
    seen_.insert(key);
    return node_[key];
  }

  double Number(const std::string& key, double fallback, double min, double max) {
    if (!Has(key)) return fallback;
    return ToNumber(Get(key), Field(key), min, max);
  }
  double ToNumber(const YAML::Node& value, const std::string& field, double min, double max) const {
    double x = 0.0;
    if (!value.IsScalar() || !YAML::convert<double>::decode(value, x) || !std::isfinite(x)) {
      Fail(value, field, "must be a number");
    }
    if (x < min || x > max) {
      std::ostringstream message;
      message << "must lie in [" << min << ", " << max << "], got " << x;
      Fail(value, field, message.str());
    }
    return x;
  }
  std::string String(const std::string& key, const std::string& fallback) {
    if (!Has(key)) return fallback;
    const YAML::Node value = Get(key);
    if (!value.IsScalar()) Fail(value, Field(key), "must be a string");
    return value.as<std::string>();
  }
  std::vector<double> Numbers(const std::string& key, std::size_t count, double min, double max) {
    const YAML::Node value = Get(key);
    if (!value.IsSequence() || value.size() != count) {
      Fail(value.IsDefined() ? value : node_, Field(key),
           "must be a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) {
      out.push_back(ToNumber(value[i], Field(key) + "[" + std::to_string(i) + "]", min, max));
    }
    return out;
  }
  Reader Child(const std::string& key) { return Reader(Get(key), source_, Field(key)); }

  /// Fails on the first key that no accessor asked for.
  void RejectUnknown() const {
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar()) Fail(entry.first, Field("?"), "a key must be a word");
      const std::string key = entry.first.Scalar();
      if (seen_.count(key) == 0) Fail(entry.first, Field(key), "unknown key");
    }
  }

  const YAML::Node& node() const { return node_; }
  const std::string& source() const { return source_; }

 private:
  YAML::Node node_;
  std::string source_;
  std::string path_;
  std::set<std::string> seen_;
};

constexpr double kHuge = 1e6;

Eigen::Isometry3d ReadPose(Reader& pose) {
  // Inside the world: over the floor (W's z = 0; O's origin is the centre of its resting face)
  // and within reach of the widest ring of views.
  const YAML::Node position = pose.Get("position");
  std::vector<double> p = pose.Numbers("position", 3, -kHuge, kHuge);
  for (int i = 0; i < 3; ++i) {
    const double lo = i < 2 ? -kWorldHalfWidth_m : 0.0;
    const double hi = i < 2 ? kWorldHalfWidth_m : kWorldHeight_m;
    p[static_cast<std::size_t>(i)] =
        pose.ToNumber(position[i], pose.Field("position") + "[" + std::to_string(i) + "]", lo, hi);
  }
  const std::vector<double> q = pose.Numbers("quaternion_wxyz", 4, -1.0, 1.0);
  const Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
  if (std::abs(quaternion.norm() - 1.0) > 1e-6) {
    pose.Fail(pose.Get("quaternion_wxyz"), pose.Field("quaternion_wxyz"),
              "must be a unit quaternion");
  }
  pose.RejectUnknown();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = quaternion.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return X;
}

}  // namespace

double TableSpec::CircumRadius() const {
  return shape == Shape::kRound ? radius_m : 0.5 * size_m.norm();
}

bool TableSpec::Covers(double x_m, double y_m, double inset_m) const {
  if (shape == Shape::kRound) return std::hypot(x_m, y_m) <= radius_m - inset_m;
  return std::abs(x_m) <= 0.5 * size_m.x() - inset_m && std::abs(y_m) <= 0.5 * size_m.y() - inset_m;
}

Scene ParseScene(std::string_view yaml, std::string_view source_name) {
  const std::string source(source_name);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(source + ":" + std::to_string(e.mark.line + 1) +
                             ": malformed YAML: " + e.msg);
  }
  Reader top(root, source, "");
  Scene scene;
  const double version = top.Number("format_version", kSceneFormatVersion, 1, 1e9);
  if (version != kSceneFormatVersion) {
    top.Fail(top.Get("format_version"), "format_version",
             "this program reads version " + std::to_string(kSceneFormatVersion));
  }
  if (top.Has("seed")) {
    const YAML::Node seed = top.Get("seed");
    std::uint64_t value = 0;
    if (!seed.IsScalar() || !YAML::convert<std::uint64_t>::decode(seed, value)) {
      top.Fail(seed, "seed", "must be a non-negative integer");
    }
    scene.seed = value;
  }
  if (top.Has("table")) {
    Reader table = top.Child("table");
    const std::string shape = table.String("shape", "round");
    if (shape == "round") {
      scene.table.shape = TableSpec::Shape::kRound;
    } else if (shape == "rectangular") {
      scene.table.shape = TableSpec::Shape::kRectangular;
    } else {
      table.Fail(table.Get("shape"), "table.shape", "must be round or rectangular, got " + shape);
    }
    scene.table.radius_m = table.Number("radius_m", scene.table.radius_m, 0.1, 5.0);
    if (table.Has("size_m")) {
      const std::vector<double> size = table.Numbers("size_m", 2, 0.1, 10.0);
      scene.table.size_m = Eigen::Vector2d(size[0], size[1]);
    }
    scene.table.height_m = table.Number("height_m", scene.table.height_m, 0.2, 2.0);
    scene.table.thickness_m = table.Number("thickness_m", scene.table.thickness_m, 0.005, 0.2);
    table.RejectUnknown();
  }
  if (top.Has("robot")) {
    Reader robot = top.Child("robot");
    if (robot.Has("start_view")) {
      Reader view = robot.Child("start_view");
      scene.start_view.base_angle_rad = view.Number("base_angle_rad", 0.0, -100.0, 100.0);
      scene.start_view.torso_m = view.Number("torso_m", 0.0, 0.0, 1.0);
      view.RejectUnknown();
    }
    if (robot.Has("ring_radius_m")) scene.ring_radius_m = robot.Number("ring_radius_m", 0, 0.1, 20);
    robot.RejectUnknown();
  }
  if (top.Has("drop")) {
    Reader drop = top.Child("drop");
    const std::string orientation = drop.String("orientation", "stable");
    if (orientation == "stable") {
      scene.drop.orientation = DropSpec::Orientation::kStable;
    } else if (orientation == "random") {
      scene.drop.orientation = DropSpec::Orientation::kRandom;
    } else {
      drop.Fail(drop.Get("orientation"), "drop.orientation",
                "must be stable or random, got " + orientation);
    }
    if (drop.Has("region_radius_m")) {
      scene.drop.region_radius_m = drop.Number("region_radius_m", 0, 0.0, 5.0);
    }
    if (drop.Has("region_size_m")) {
      const std::vector<double> size = drop.Numbers("region_size_m", 2, 0.0, 10.0);
      scene.drop.region_size_m = Eigen::Vector2d(size[0], size[1]);
    }
    scene.drop.clearance_m = drop.Number("clearance_m", scene.drop.clearance_m, 0.0, 0.5);
    scene.drop.height_m = drop.Number("height_m", scene.drop.height_m, 0.0, 2.0);
    if (drop.Has("height_range_m")) {
      scene.drop.height_range_m = drop.Number("height_range_m", 0.0, 0.0, 5.0);
    }
    const std::string policy = drop.String("off_table", "redrop");
    if (policy == "redrop") {
      scene.drop.off_table = DropSpec::OffTable::kRedrop;
    } else if (policy == "reject") {
      scene.drop.off_table = DropSpec::OffTable::kReject;
    } else {
      drop.Fail(drop.Get("off_table"), "drop.off_table", "must be redrop or reject, got " + policy);
    }
    scene.drop.max_redrops =
        static_cast<int>(drop.Number("max_redrops", scene.drop.max_redrops, 0, 100));
    drop.RejectUnknown();
  }
  if (top.Has("objects")) {
    const YAML::Node objects = top.Get("objects");
    if (!objects.IsSequence()) top.Fail(objects, "objects", "must be a list");
    if (objects.size() > static_cast<std::size_t>(kMaxSceneObjects)) {
      top.Fail(objects, "objects",
               std::to_string(objects.size()) + " objects, more than the " +
                   std::to_string(kMaxSceneObjects) + " a scene may hold");
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      Reader object(objects[i], source, "objects[" + std::to_string(i) + "]");
      SceneObject out;
      out.class_name = object.String("class", "");
      if (out.class_name.empty()) object.Fail(object.Field("class"), "is required");
      out.name = object.String("name", out.class_name + "_" + std::to_string(i));
      if (!names.insert(out.name).second) {
        object.Fail(object.Field("name"), "'" + out.name + "' names two objects");
      }
      const bool has_pose = object.Has("pose");
      const bool has_drop = object.Has("drop");
      if (has_pose == has_drop) {
        object.Fail(object.Field("pose"), "give exactly one of pose and drop");
      }
      if (has_pose) {
        Reader pose = object.Child("pose");
        out.X_WO = ReadPose(pose);
      } else {
        const YAML::Node drop_node = object.Get("drop");
        if (drop_node.IsMap()) {
          Reader drop(drop_node, source, object.Field("drop"));
          if (drop.Has("xy_m")) {
            const std::vector<double> xy =
                drop.Numbers("xy_m", 2, -kWorldHalfWidth_m, kWorldHalfWidth_m);
            out.drop_xy_m = Eigen::Vector2d(xy[0], xy[1]);
          }
          drop.RejectUnknown();
        } else if (!(drop_node.IsScalar() && drop_node.as<std::string>() == "random")) {
          object.Fail(drop_node, object.Field("drop"), "must be a mapping or 'random'");
        }
      }
      object.RejectUnknown();
      scene.objects.push_back(std::move(out));
    }
  }
  scene.target = top.String("target", "");
  const bool target_known =
      std::any_of(scene.objects.begin(), scene.objects.end(),
                  [&](const SceneObject& object) { return object.name == scene.target; });
  if (!scene.target.empty() && !target_known) {
    top.Fail(top.Get("target"), "target", "'" + scene.target + "' names no object of the scene");
  }
  top.RejectUnknown();
  return scene;
}

Scene LoadScene(const std::filesystem::path& path) {
  return ParseScene(ReadInputFile(path, kMaxTextInputBytes, "scene file"), path.string());
}

std::string SceneToYaml(const Scene& scene) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << kSceneFormatVersion;
  out << YAML::Key << "seed" << YAML::Value << scene.seed;
  out << YAML::Key << "table" << YAML::Value << YAML::BeginMap;
  if (scene.table.shape == TableSpec::Shape::kRound) {
    out << YAML::Key << "shape" << YAML::Value << "round";
    out << YAML::Key << "radius_m" << YAML::Value << scene.table.radius_m;
  } else {
    out << YAML::Key << "shape" << YAML::Value << "rectangular";
    out << YAML::Key << "size_m" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << scene.table.size_m.x() << scene.table.size_m.y() << YAML::EndSeq;
  }
  out << YAML::Key << "height_m" << YAML::Value << scene.table.height_m;
  out << YAML::Key << "thickness_m" << YAML::Value << scene.table.thickness_m;
  out << YAML::EndMap;
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "start_view" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "base_angle_rad" << YAML::Value << scene.start_view.base_angle_rad << YAML::Key
      << "torso_m" << YAML::Value << scene.start_view.torso_m << YAML::EndMap;
  if (scene.ring_radius_m)
    out << YAML::Key << "ring_radius_m" << YAML::Value << *scene.ring_radius_m;
  out << YAML::EndMap;
  out << YAML::Key << "drop" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "orientation" << YAML::Value
      << (scene.drop.orientation == DropSpec::Orientation::kStable ? "stable" : "random");
  if (scene.drop.region_radius_m) {
    out << YAML::Key << "region_radius_m" << YAML::Value << *scene.drop.region_radius_m;
  }
  if (scene.drop.region_size_m) {
    out << YAML::Key << "region_size_m" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << scene.drop.region_size_m->x() << scene.drop.region_size_m->y() << YAML::EndSeq;
  }
  out << YAML::Key << "clearance_m" << YAML::Value << scene.drop.clearance_m;
  out << YAML::Key << "height_m" << YAML::Value << scene.drop.height_m;
  if (scene.drop.height_range_m) {
    out << YAML::Key << "height_range_m" << YAML::Value << *scene.drop.height_range_m;
  }
  out << YAML::Key << "off_table" << YAML::Value
      << (scene.drop.off_table == DropSpec::OffTable::kRedrop ? "redrop" : "reject");
  out << YAML::Key << "max_redrops" << YAML::Value << scene.drop.max_redrops;
  out << YAML::EndMap;
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const SceneObject& object : scene.objects) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << object.name;
    out << YAML::Key << "class" << YAML::Value << object.class_name;
    if (object.X_WO) {
      const Eigen::Vector3d p = object.X_WO->translation();
      const Eigen::Quaterniond q(object.X_WO->linear());
      out << YAML::Key << "pose" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << p.x()
          << p.y() << p.z() << YAML::EndSeq;
      out << YAML::Key << "quaternion_wxyz" << YAML::Value << YAML::Flow << YAML::BeginSeq << q.w()
          << q.x() << q.y() << q.z() << YAML::EndSeq;
      out << YAML::EndMap;
    } else {
      out << YAML::Key << "drop" << YAML::Value << YAML::Flow << YAML::BeginMap;
      if (object.drop_xy_m) {
        out << YAML::Key << "xy_m" << YAML::Value << YAML::Flow << YAML::BeginSeq
            << object.drop_xy_m->x() << object.drop_xy_m->y() << YAML::EndSeq;
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!scene.target.empty()) out << YAML::Key << "target" << YAML::Value << scene.target;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void SaveScene(const Scene& scene, const std::filesystem::path& path) {
  common::WriteFileAtomically(path, SceneToYaml(scene));
}

}  // namespace vantage::sim
