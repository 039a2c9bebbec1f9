#include "planner/objects/object_database.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "planner/core/input_file.h"

namespace vantage::planner {
namespace {

namespace fs = std::filesystem;

// Reads one object.yaml; every error names the file and the field (as a path like
// "grasps[2].opening_m").
class YamlReader {
 public:
  explicit YamlReader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(file_.string() + ": field '" + field + "': " + what);
  }

  YAML::Node Child(const YAML::Node& node, const std::string& key, const std::string& field) const {
    if (!node.IsMap()) Fail(field, "expected a mapping");
    const YAML::Node child = node[key];
    if (!child.IsDefined() || child.IsNull()) Fail(Join(field, key), "missing");
    return child;
  }

  double Double(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) Fail(field, "expected a number");
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      Fail(field, "expected a finite number, got '" + node.Scalar() + "'");
    }
    return value;
  }

  int Int(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) Fail(field, "expected an integer");
    int value = 0;
    if (!YAML::convert<int>::decode(node, value)) {
      Fail(field, "expected an integer, got '" + node.Scalar() + "'");
    }
    return value;
  }

  std::string String(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar() || node.Scalar().empty()) Fail(field, "expected a non-empty string");
    return node.Scalar();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence() || node.size() != static_cast<std::size_t>(N)) {
      Fail(field, "expected a list of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = Double(node[i], Index(field, i));
    return v;
  }

  Eigen::Quaterniond Quaternion(const YAML::Node& node, const std::string& field) const {
    const Eigen::Vector4d wxyz = Vector<4>(node, field);
    if (std::abs(wxyz.norm() - 1.0) > 1e-4) {
      Fail(field, "quaternion [w, x, y, z] must have unit norm (norm " +
                      std::to_string(wxyz.norm()) + ")");
    }
    return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized();
  }

  // A file named relative to the class folder and inside it, which must exist and be readable.
  fs::path File(const YAML::Node& node, const std::string& field) const {
    const fs::path name = String(node, field);
    if (name.is_absolute()) Fail(field, "file names are relative to the class folder");
    const fs::path normal = name.lexically_normal();
    if (normal.empty() || *normal.begin() == ".." || normal == ".") {
      Fail(field, "'" + name.string() + "' leaves the class folder (file names stay inside it)");
    }
    const fs::path path = file_.parent_path() / normal;
    if (!fs::is_regular_file(path)) Fail(field, "file not found: " + path.string());
    if (!std::ifstream(path).good()) Fail(field, "file not readable: " + path.string());
    return fs::absolute(path).lexically_normal();
  }

  // Fails on the first key of the mapping `node` that is not in `known`.
  void KnownKeys(const YAML::Node& node, const std::string& field,
                 std::initializer_list<const char*> known) const {
    if (!node.IsMap()) Fail(field, "expected a mapping");
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "<non-scalar>";
      if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
        std::string list;
        for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        Fail(Join(field, key), "unknown key (known: " + list + ")");
      }
    }
  }

  static std::string Join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }
  static std::string Index(const std::string& field, std::size_t i) {
    return field + "[" + std::to_string(i) + "]";
  }

 private:
  fs::path file_;
};

SymmetryType ParseSymmetryType(const YamlReader& in, const YAML::Node& node,
                               const std::string& field) {
  const std::string name = in.String(node, field);
  if (name == "none") return SymmetryType::kNone;
  if (name == "revolution") return SymmetryType::kRevolution;
  if (name == "n-fold") return SymmetryType::kNFold;
  in.Fail(field, "unknown symmetry type '" + name + "' (expected none, revolution or n-fold)");
}

SymmetryDef ParseSymmetry(const YamlReader& in, const YAML::Node& node, const std::string& field) {
  SymmetryDef def;
  in.KnownKeys(node, field, {"label", "type", "axis_O", "point_O", "order"});
  def.label = in.Int(in.Child(node, "label", field), YamlReader::Join(field, "label"));
  def.type = ParseSymmetryType(in, in.Child(node, "type", field), YamlReader::Join(field, "type"));
  if (def.type == SymmetryType::kNone) return def;
  const std::string axis_field = YamlReader::Join(field, "axis_O");
  def.axis_O = in.Vector<3>(in.Child(node, "axis_O", field), axis_field);
  if (def.axis_O.norm() < 1e-9) in.Fail(axis_field, "axis must be non-zero");
  def.axis_O.normalize();
  def.point_O = in.Vector<3>(in.Child(node, "point_O", field), YamlReader::Join(field, "point_O"));
  if (def.type == SymmetryType::kNFold) {
    const std::string order_field = YamlReader::Join(field, "order");
    def.order = in.Int(in.Child(node, "order", field), order_field);
    if (def.order < 2) in.Fail(order_field, "n-fold order must be at least 2");
  }
  return def;
}

template <typename Parse>
auto ParseList(const YamlReader& in, const YAML::Node& root, const std::string& key,
               bool allow_empty, Parse parse) {
  const YAML::Node list = in.Child(root, key, "");
  if (!list.IsSequence()) in.Fail(key, "expected a list");
  if (!allow_empty && list.size() == 0) in.Fail(key, "must not be empty");
  std::vector<decltype(parse(list[0], std::string()))> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(parse(list[i], YamlReader::Index(key, i)));
  }
  return out;
}

}  // namespace

Eigen::Isometry3d StablePose::X_PO() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_PO;
  X.translation() = Eigen::Vector3d(0.0, 0.0, z_m);
  return X;
}

const SymmetryDef& ObjectClass::Symmetry(int label) const {
  for (const SymmetryDef& def : symmetries) {
    if (def.label == label) return def;
  }
  throw std::out_of_range("object class '" + name + "' has no symmetry label " +
                          std::to_string(label));
}

bool ObjectClass::GraspUsableInPose(int pose_index, int grasp_index) const {
  if (pose_index < 0 || pose_index >= static_cast<int>(stable_poses.size())) {
    throw std::out_of_range("object class '" + name + "' has no stable pose " +
                            std::to_string(pose_index));
  }
  if (grasp_index < 0 || grasp_index >= static_cast<int>(grasps.size())) {
    throw std::out_of_range("object class '" + name + "' has no grasp " +
                            std::to_string(grasp_index));
  }
  const std::vector<int>& usable = stable_poses[pose_index].grasp_indices;
  return std::binary_search(usable.begin(), usable.end(), grasp_index);
}

std::vector<const Grasp*> ObjectClass::UsableGrasps(int pose_index) const {
  if (pose_index < 0 || pose_index >= static_cast<int>(stable_poses.size())) {
    throw std::out_of_range("object class '" + name + "' has no stable pose " +
                            std::to_string(pose_index));
  }
  std::vector<const Grasp*> out;
  for (const int g : stable_poses[pose_index].grasp_indices) out.push_back(&grasps.at(g));
  return out;
}

std::string_view ToString(SymmetryType type) {
  switch (type) {
    case SymmetryType::kNone:
      return "none";
    case SymmetryType::kRevolution:
      return "revolution";
    case SymmetryType::kNFold:
      return "n-fold";
  }
  return "none";
}

ObjectClass LoadObjectClass(const fs::path& class_dir) {
  const fs::path file = class_dir / "object.yaml";
  const std::string text = ReadInputFile(file, kMaxTextInputBytes, "object file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ": malformed YAML: " + e.what());
  }
  const YamlReader in(file);
  if (!root.IsMap()) in.Fail("", "the document must be a mapping");
  in.KnownKeys(root, "",
               {"format_version", "name", "description", "source", "extent_m", "mass_kg", "com_O_m",
                "mesh", "decomposition", "template_cloud", "symmetry", "stable_poses", "grasps"});

  const int version = in.Int(in.Child(root, "format_version", ""), "format_version");
  if (version != kObjectFormatVersion) {
    in.Fail("format_version", "unsupported version " + std::to_string(version) +
                                  " (this build reads " + std::to_string(kObjectFormatVersion) +
                                  ")");
  }

  ObjectClass c;
  c.name = in.String(in.Child(root, "name", ""), "name");
  if (const std::string folder = fs::path(class_dir).lexically_normal().filename().string();
      !folder.empty() && folder != "." && c.name != folder) {
    in.Fail("name", "'" + c.name + "' differs from the folder name '" + folder + "'");
  }
  c.extent_m = in.Vector<3>(in.Child(root, "extent_m", ""), "extent_m");
  if ((c.extent_m.array() <= 0.0).any()) in.Fail("extent_m", "every extent must be positive");
  c.mass_kg = in.Double(in.Child(root, "mass_kg", ""), "mass_kg");
  if (c.mass_kg <= 0.0) in.Fail("mass_kg", "mass must be positive");

  c.com_O = in.Vector<3>(in.Child(root, "com_O_m", ""), "com_O_m");
  c.source = in.String(in.Child(root, "source", ""), "source");
  c.mesh_file = in.File(in.Child(root, "mesh", ""), "mesh");
  c.decomposition_files =
      ParseList(in, root, "decomposition", false,
                [&](const YAML::Node& n, const std::string& f) { return in.File(n, f); });

  c.symmetries =
      ParseList(in, root, "symmetry", false,
                [&](const YAML::Node& n, const std::string& f) { return ParseSymmetry(in, n, f); });
  std::set<int> labels;
  for (std::size_t i = 0; i < c.symmetries.size(); ++i) {
    if (!labels.insert(c.symmetries[i].label).second) {
      in.Fail(YamlReader::Index("symmetry", i) + ".label",
              "label " + std::to_string(c.symmetries[i].label) + " defined twice");
    }
  }

  c.grasps = ParseList(in, root, "grasps", true, [&](const YAML::Node& n, const std::string& f) {
    Grasp grasp;
    in.KnownKeys(n, f, {"name", "quaternion_OG_wxyz", "position_OG_m", "opening_m"});
    grasp.name = in.String(in.Child(n, "name", f), YamlReader::Join(f, "name"));
    grasp.X_OG.linear() = in.Quaternion(in.Child(n, "quaternion_OG_wxyz", f),
                                        YamlReader::Join(f, "quaternion_OG_wxyz"))
                              .toRotationMatrix();
    grasp.X_OG.translation() =
        in.Vector<3>(in.Child(n, "position_OG_m", f), YamlReader::Join(f, "position_OG_m"));
    const std::string w_field = YamlReader::Join(f, "opening_m");
    grasp.opening_m = in.Double(in.Child(n, "opening_m", f), w_field);
    if (grasp.opening_m <= 0.0 || grasp.opening_m > kMaxGripperOpening_m + 1e-12) {
      std::ostringstream what;
      what << "opening " << grasp.opening_m << " m is outside (0, " << kMaxGripperOpening_m
           << "] m, the PR2 gripper's range";
      in.Fail(w_field, what.str());
    }
    return grasp;
  });

  std::map<std::string, int> grasp_index;
  for (std::size_t i = 0; i < c.grasps.size(); ++i) {
    if (!grasp_index.emplace(c.grasps[i].name, static_cast<int>(i)).second) {
      in.Fail(YamlReader::Index("grasps", i) + ".name",
              "grasp name '" + c.grasps[i].name + "' used twice");
    }
  }

  c.stable_poses =
      ParseList(in, root, "stable_poses", false, [&](const YAML::Node& n, const std::string& f) {
        StablePose pose;
        in.KnownKeys(n, f, {"quaternion_PO_wxyz", "z_m", "probability", "usable_grasps"});
        pose.R_PO = in.Quaternion(in.Child(n, "quaternion_PO_wxyz", f),
                                  YamlReader::Join(f, "quaternion_PO_wxyz"))
                        .toRotationMatrix();
        pose.z_m = in.Double(in.Child(n, "z_m", f), YamlReader::Join(f, "z_m"));
        const std::string p_field = YamlReader::Join(f, "probability");
        pose.probability = in.Double(in.Child(n, "probability", f), p_field);
        if (pose.probability <= 0.0 || pose.probability > 1.0) {
          in.Fail(p_field, "probability must lie in (0, 1]");
        }
        const std::string u_field = YamlReader::Join(f, "usable_grasps");
        const YAML::Node usable = in.Child(n, "usable_grasps", f);
        if (!usable.IsSequence()) in.Fail(u_field, "expected a list of grasp names");
        for (std::size_t k = 0; k < usable.size(); ++k) {
          const std::string g_field = YamlReader::Index(u_field, k);
          const std::string g = in.String(usable[k], g_field);
          const auto it = grasp_index.find(g);
          if (it == grasp_index.end()) in.Fail(g_field, "no grasp named '" + g + "'");
          pose.grasp_indices.push_back(it->second);
        }
        std::sort(pose.grasp_indices.begin(), pose.grasp_indices.end());
        if (std::adjacent_find(pose.grasp_indices.begin(), pose.grasp_indices.end()) !=
            pose.grasp_indices.end()) {
          in.Fail(u_field, "a grasp is listed twice");
        }
        return pose;
      });
  double total = 0.0;
  for (const StablePose& pose : c.stable_poses) total += pose.probability;
  if (std::abs(total - 1.0) > 1e-3) {
    in.Fail("stable_poses", "probabilities sum to " + std::to_string(total) + ", not 1");
  }

  const fs::path cloud_file = in.File(in.Child(root, "template_cloud", ""), "template_cloud");
  try {
    c.cloud = ReadTemplateCloud(cloud_file);
  } catch (const std::runtime_error& e) {
    in.Fail("template_cloud", e.what());
  }
  for (std::size_t i = 0; i < c.cloud.label.size(); ++i) {
    if (labels.count(c.cloud.label[i]) == 0) {
      in.Fail("template_cloud", "point " + std::to_string(i) + " carries label " +
                                    std::to_string(c.cloud.label[i]) +
                                    ", which no symmetry entry defines");
    }
  }
  return c;
}

ObjectDatabase ObjectDatabase::Load(const fs::path& dir) {
  if (!fs::is_directory(dir)) {
    throw std::runtime_error("object database " + dir.string() + ": not a directory");
  }
  std::vector<fs::path> class_dirs;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory() && fs::is_regular_file(entry.path() / "object.yaml")) {
      class_dirs.push_back(entry.path());
    }
  }
  std::sort(class_dirs.begin(), class_dirs.end());
  if (class_dirs.empty()) {
    throw std::runtime_error("object database " + dir.string() + ": no <class>/object.yaml inside");
  }
  ObjectDatabase db;
  db.dir_ = fs::absolute(dir).lexically_normal();
  // Classes load independently (yaml-cpp parsing dominates); a few threads share them out. The
  // result and the error reported (the first failing class in name order) do not depend on the
  // thread count.
  std::vector<std::optional<ObjectClass>> loaded(class_dirs.size());
  std::vector<std::exception_ptr> errors(class_dirs.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < class_dirs.size(); i = next++) {
      try {
        loaded[i] = LoadObjectClass(class_dirs[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(
      class_dirs.size(), std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 4));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (std::size_t i = 0; i < class_dirs.size(); ++i) {
    if (errors[i]) std::rethrow_exception(errors[i]);
    db.classes_.push_back(std::move(*loaded[i]));
  }
  return db;
}

const ObjectClass& ObjectDatabase::Find(std::string_view name) const {
  for (const ObjectClass& c : classes_) {
    if (c.name == name) return c;
  }
  std::string known;
  for (const ObjectClass& c : classes_) known += (known.empty() ? "" : ", ") + c.name;
  throw std::out_of_range("no object class '" + std::string(name) + "' in " + dir_.string() +
                          " (known: " + known + ")");
}

bool ObjectDatabase::Contains(std::string_view name) const {
  return std::any_of(classes_.begin(), classes_.end(),
                     [&](const ObjectClass& c) { return c.name == name; });
}

fs::path DefaultObjectDatabaseDir() {
  if (const char* env = std::getenv("VANTAGE_OBJECT_DB"); env != nullptr && *env != '\0') {
    return env;
  }
  // The checkout, as configured (not __FILE__: a compiler cache with a base directory compiles
  // the file by a relative path, which would resolve against the working directory).
  return fs::path(VANTAGE_PLANNER_SOURCE_DIR) / "assets" / "objects";
}

}  // namespace vantage::planner
