#include "sim/robot/robot_model.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "planner/core/input_file.h"
#include "sim/core/mesh_io.h"

namespace vantage::sim {
namespace {

// Collects what urdfdom says through console_bridge while one model is parsed. console_bridge
// keeps one process-wide handler, so parsing is serialised by a mutex.
class MessageCapture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages_.push_back(text);
  }
  std::string Joined() const {
    std::string out;
    for (const std::string& m : messages_) out += (out.empty() ? "" : "; ") + m;
    return out.empty() ? "no message" : out;
  }

 private:
  std::vector<std::string> messages_;
};

std::mutex& ParseMutex() {
  static std::mutex mutex;
  return mutex;
}

// The joints as parent links of child links: every link has at most one parent joint, and
// following parents never comes back to a link (urdfdom does not check it: a cycle crashed it).
struct JointTree {
  struct Edge {
    std::string joint;
    int line = 0;
    std::string parent;
  };
  std::map<std::string, int> joint_lines;
  std::map<std::string, Edge> parent_of;  // child link -> its joint

  void Add(const std::string& joint, int line, const std::string& parent, const std::string& child,
           const std::string& where) {
    if (parent == child) {
      throw std::runtime_error(where + ":" + std::to_string(line) + ": joint '" + joint +
                               "' joins link '" + child + "' to itself (a cycle)");
    }
    if (auto [it, inserted] = parent_of.emplace(child, Edge{joint, line, parent}); !inserted) {
      throw std::runtime_error(where + ":" + std::to_string(line) + ": joint '" + joint +
                               "' gives link '" + child + "' a second parent (joint '" +
                               it->second.joint + "' at line " + std::to_string(it->second.line) +
                               " is its first): URDF links form a tree");
    }
  }

  void CheckAcyclic(const std::string& where) const {
    std::map<std::string, int> state;  // 1: on the current path, 2: known to reach a root
    for (const auto& [start, unused] : parent_of) {
      std::vector<std::string> path;
      std::string link = start;
      while (state[link] == 0) {
        state[link] = 1;
        path.push_back(link);
        const auto up = parent_of.find(link);
        if (up == parent_of.end()) break;
        link = up->second.parent;
        if (state[link] == 1) {
          const Edge& edge = parent_of.at(link);
          throw std::runtime_error(where + ":" + std::to_string(edge.line) + ": joint '" +
                                   edge.joint + "' closes a cycle of joints through link '" + link +
                                   "': URDF links form a tree");
        }
      }
      for (const std::string& l : path) state[l] = 2;
    }
  }
};

// The well-formedness and link-reference checks urdfdom makes without line numbers, made here
// with them. Returns the link names in document order.
// urdfdom passes some messages that quote attribute values to console_bridge as the format
// string itself, so a '%' in a value (a fuzzed `size="%1$0.4 0.6"`) reached printf as a
// directive and glibc aborted the process. No URDF value needs a '%': refuse it, naming the line.
void RefusePercentInAttributes(const TiXmlElement* element, const std::string& where) {
  for (; element != nullptr; element = element->NextSiblingElement()) {
    for (const TiXmlAttribute* a = element->FirstAttribute(); a != nullptr; a = a->Next()) {
      if (std::string_view(a->Value()).find('%') != std::string_view::npos) {
        throw std::runtime_error(where + ":" + std::to_string(element->Row()) + ": attribute '" +
                                 a->Name() + "' of <" + element->Value() +
                                 "> contains '%', which no URDF value may hold");
      }
    }
    RefusePercentInAttributes(element->FirstChildElement(), where);
  }
}

std::vector<std::string> PreCheck(const std::string& xml, std::string_view source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  const std::string where(source);
  if (doc.Error()) {
    throw std::runtime_error(where + ":" + std::to_string(doc.ErrorRow()) + ":" +
                             std::to_string(doc.ErrorCol()) +
                             ": malformed XML: " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") {
    throw std::runtime_error(where + ": the root element is not <robot>");
  }
  RefusePercentInAttributes(robot, where);
  std::vector<std::string> link_names;
  std::map<std::string, int> link_lines;
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (name == nullptr || *name == '\0') {
      throw std::runtime_error(where + ":" + std::to_string(link->Row()) +
                               ": <link> has no name attribute");
    }
    if (auto [it, inserted] = link_lines.emplace(name, link->Row()); !inserted) {
      throw std::runtime_error(where + ":" + std::to_string(link->Row()) + ": link '" + name +
                               "' is defined twice (first at line " + std::to_string(it->second) +
                               ")");
    }
    link_names.emplace_back(name);
  }
  JointTree tree;
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const char* name_attr = joint->Attribute("name");
    const std::string name = name_attr == nullptr ? "" : name_attr;
    if (name.empty()) {
      throw std::runtime_error(where + ":" + std::to_string(joint->Row()) +
                               ": <joint> has no name attribute");
    }
    if (auto [it, inserted] = tree.joint_lines.emplace(name, joint->Row()); !inserted) {
      throw std::runtime_error(where + ":" + std::to_string(joint->Row()) + ": joint '" + name +
                               "' is defined twice (first at line " + std::to_string(it->second) +
                               ")");
    }
    for (const char* role : {"parent", "child"}) {
      const TiXmlElement* element = joint->FirstChildElement(role);
      const char* link = element == nullptr ? nullptr : element->Attribute("link");
      if (link == nullptr) {
        throw std::runtime_error(where + ":" + std::to_string(joint->Row()) + ": joint '" + name +
                                 "' has no <" + role + " link=...>");
      }
      if (link_lines.count(link) == 0) {
        throw std::runtime_error(where + ":" + std::to_string(element->Row()) + ": joint '" + name +
                                 "' names " + role + " link '" + link +
                                 "', which no <link> defines");
      }
    }
    tree.Add(name, joint->Row(), joint->FirstChildElement("parent")->Attribute("link"),
             joint->FirstChildElement("child")->Attribute("link"), where);
  }
  tree.CheckAcyclic(where);
  return link_names;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

class ShapeBuilder {
 public:
  ShapeBuilder(const urdf::ModelInterface& model, const std::filesystem::path& base_dir,
               const PackagePaths& packages, std::string_view source)
      : model_(model), base_dir_(base_dir), packages_(packages), source_(source) {}

  LinkShape Build(const urdf::Geometry& geometry, const urdf::Pose& origin, const std::string& link,
                  const char* role) {
    LinkShape shape;
    shape.X_LS = ToIsometry(origin);
    switch (geometry.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(geometry);
        shape.type = ShapeType::kBox;
        shape.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        shape.mesh = std::make_shared<const TriangleMesh>(MakeBoxMesh(shape.box_size_m));
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
        shape.type = ShapeType::kCylinder;
        shape.radius_m = cylinder.radius;
        shape.length_m = cylinder.length;
        shape.mesh = std::make_shared<const TriangleMesh>(
            MakeCylinderMesh(cylinder.radius, cylinder.length));
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
        shape.type = ShapeType::kSphere;
        shape.radius_m = sphere.radius;
        shape.mesh = std::make_shared<const TriangleMesh>(MakeSphereMesh(sphere.radius));
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
        shape.type = ShapeType::kMesh;
        shape.mesh_uri = mesh.filename;
        shape.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        const std::string what = std::string(source_) + ": link '" + link + "' " + role +
                                 " mesh '" + mesh.filename + "'";
        try {
          shape.mesh_path = packages_.Resolve(mesh.filename, base_dir_);
        } catch (const std::runtime_error& e) {
          throw std::runtime_error(what + ": " + e.what());
        }
        if (!std::filesystem::is_regular_file(shape.mesh_path)) {
          throw std::runtime_error(what + " resolved to " + shape.mesh_path.string() +
                                   ", which does not exist");
        }
        shape.mesh = LoadCached(shape.mesh_path, shape.mesh_scale, what);
        break;
      }
    }
    return shape;
  }

  void SetMaterial(const urdf::Visual& visual, LinkShape& shape) const {
    shape.material = visual.material_name;
    urdf::MaterialSharedPtr material = visual.material;
    if ((!material || material->color.a <= 0.0F) && !visual.material_name.empty()) {
      if (auto named = model_.getMaterial(visual.material_name)) material = named;
    }
    if (material) {
      shape.rgba = {material->color.r, material->color.g, material->color.b, material->color.a};
    }
  }

 private:
  std::shared_ptr<const TriangleMesh> LoadCached(const std::filesystem::path& path,
                                                 const Eigen::Vector3d& scale,
                                                 const std::string& what) {
    std::ostringstream key;
    key.precision(17);
    key << path.string() << '|' << scale.x() << '|' << scale.y() << '|' << scale.z();
    if (auto it = cache_.find(key.str()); it != cache_.end()) return it->second;
    std::shared_ptr<const TriangleMesh> mesh;
    try {
      mesh = std::make_shared<const TriangleMesh>(LoadMesh(path, scale));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(what + ": " + e.what());
    }
    cache_.emplace(key.str(), mesh);
    return mesh;
  }

  const urdf::ModelInterface& model_;
  const std::filesystem::path& base_dir_;
  const PackagePaths& packages_;
  std::string_view source_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> cache_;
};

void CheckValues(const RobotModel& model, const JointValues& q) {
  if (q.size() != model.joints().size()) {
    throw std::invalid_argument("robot '" + model.name() + "': " + std::to_string(q.size()) +
                                " joint values for " + std::to_string(model.joints().size()) +
                                " joints");
  }
  constexpr double kTolerance = 1e-9;
  for (std::size_t j = 0; j < q.size(); ++j) {
    const RobotJoint& joint = model.joints()[j];
    if (joint.type == JointType::kFixed) continue;
    if (!std::isfinite(q[j]) || (joint.HasLimits() && (q[j] < joint.lower - kTolerance ||
                                                       q[j] > joint.upper + kTolerance))) {
      std::ostringstream message;
      message << "robot '" << model.name() << "': joint '" << joint.name << "' value " << q[j]
              << " lies outside its limits [" << joint.lower << ", " << joint.upper << "]";
      throw std::invalid_argument(message.str());
    }
  }
}

}  // namespace

RobotModel RobotModel::LoadFile(const std::filesystem::path& urdf_file,
                                const PackagePaths& packages) {
  return FromString(ReadInputFile(urdf_file, kMaxTextInputBytes, "URDF file"),
                    urdf_file.parent_path(), packages, urdf_file.string());
}

RobotModel RobotModel::FromString(std::string_view urdf_xml, const std::filesystem::path& base_dir,
                                  const PackagePaths& packages, std::string_view source) {
  const std::string xml(urdf_xml);
  const std::string where(source);
  const std::vector<std::string> document_order = PreCheck(xml, source);

  urdf::ModelInterfaceSharedPtr parsed;
  {
    const std::lock_guard<std::mutex> lock(ParseMutex());
    MessageCapture capture;
    console_bridge::useOutputHandler(&capture);
    try {
      parsed = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      console_bridge::restorePreviousOutputHandler();
      throw std::runtime_error(where + ": urdfdom rejected the model: " + e.what());
    }
    console_bridge::restorePreviousOutputHandler();
    if (!parsed) {
      throw std::runtime_error(where + ": urdfdom rejected the model: " + capture.Joined());
    }
  }
  const urdf::ModelInterface& model = *parsed;
  if (!model.getRoot()) throw std::runtime_error(where + ": the model has no root link");

  std::map<std::string, int> document_index;
  for (std::size_t i = 0; i < document_order.size(); ++i) {
    document_index.emplace(document_order[i], static_cast<int>(i));
  }
  auto order_of = [&](const std::string& link) {
    auto it = document_index.find(link);
    return it == document_index.end() ? static_cast<int>(document_index.size()) : it->second;
  };

  RobotModel out;
  out.name_ = model.getName();
  ShapeBuilder builder(model, base_dir, packages, source);

  // Depth-first from the root, children in document order: parents precede children.
  std::function<void(const urdf::Link&, int)> visit = [&](const urdf::Link& link,
                                                          int parent_joint) {
    const int link_index = static_cast<int>(out.links_.size());
    RobotLink robot_link;
    robot_link.name = link.name;
    robot_link.parent_joint = parent_joint;
    if (link.inertial) robot_link.mass_kg = link.inertial->mass;
    for (const urdf::VisualSharedPtr& visual : link.visual_array) {
      if (!visual || !visual->geometry) continue;
      LinkShape shape = builder.Build(*visual->geometry, visual->origin, link.name, "visual");
      builder.SetMaterial(*visual, shape);
      robot_link.visuals.push_back(std::move(shape));
    }
    for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      robot_link.collisions.push_back(
          builder.Build(*collision->geometry, collision->origin, link.name, "collision"));
    }
    out.links_.push_back(std::move(robot_link));
    if (parent_joint >= 0)
      out.joints_[static_cast<std::size_t>(parent_joint)].child_link = link_index;

    std::vector<urdf::JointSharedPtr> children = link.child_joints;
    std::sort(children.begin(), children.end(),
              [&](const urdf::JointSharedPtr& a, const urdf::JointSharedPtr& b) {
                return order_of(a->child_link_name) < order_of(b->child_link_name);
              });
    for (const urdf::JointSharedPtr& joint : children) {
      RobotJoint robot_joint;
      robot_joint.name = joint->name;
      switch (joint->type) {
        case urdf::Joint::FIXED:
          robot_joint.type = JointType::kFixed;
          break;
        case urdf::Joint::REVOLUTE:
          robot_joint.type = JointType::kRevolute;
          break;
        case urdf::Joint::CONTINUOUS:
          robot_joint.type = JointType::kContinuous;
          break;
        case urdf::Joint::PRISMATIC:
          robot_joint.type = JointType::kPrismatic;
          break;
        default:
          throw std::runtime_error(where + ": joint '" + joint->name +
                                   "' has an unsupported type (only fixed, revolute, "
                                   "continuous and prismatic are)");
      }
      robot_joint.parent_link = link_index;
      robot_joint.X_PJ = ToIsometry(joint->parent_to_joint_origin_transform);
      Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!robot_joint.X_PJ.matrix().allFinite() || !axis.allFinite()) {
        throw std::runtime_error(where + ": joint '" + joint->name +
                                 "': its origin or axis is not finite");
      }
      if (robot_joint.type != JointType::kFixed) {
        if (axis.norm() < 1e-12) {
          throw std::runtime_error(where + ": joint '" + joint->name + "' has a zero axis");
        }
        axis.normalize();
      }
      robot_joint.axis_J = axis;
      if (joint->limits) {
        robot_joint.lower = joint->limits->lower;
        robot_joint.upper = joint->limits->upper;
        robot_joint.velocity = joint->limits->velocity;
        robot_joint.effort = joint->limits->effort;
      }
      if (std::isnan(robot_joint.lower) || std::isnan(robot_joint.upper) ||
          std::isnan(robot_joint.velocity) || std::isnan(robot_joint.effort)) {
        throw std::runtime_error(where + ": joint '" + joint->name + "': a limit is NaN");
      }
      if (robot_joint.HasLimits() && robot_joint.lower > robot_joint.upper) {
        throw std::runtime_error(where + ": joint '" + joint->name +
                                 "' has lower limit above upper limit");
      }
      const int joint_index = static_cast<int>(out.joints_.size());
      out.joints_.push_back(std::move(robot_joint));
      out.links_[static_cast<std::size_t>(link_index)].child_joints.push_back(joint_index);
      urdf::LinkConstSharedPtr child = model.getLink(joint->child_link_name);
      if (!child) {
        throw std::runtime_error(where + ": joint '" + joint->name + "' names child link '" +
                                 joint->child_link_name + "', which no <link> defines");
      }
      visit(*child, joint_index);
    }
  };
  visit(*model.getRoot(), -1);
  if (out.links_.size() != model.links_.size()) {
    throw std::runtime_error(
        where + ": " + std::to_string(model.links_.size() - out.links_.size()) +
        " link(s) are not connected to the root link '" + model.getRoot()->name + "'");
  }
  return out;
}

int RobotModel::FindLink(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::FindJoint(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::LinkIndex(std::string_view name) const {
  const int index = FindLink(name);
  if (index < 0) {
    throw std::out_of_range("robot '" + name_ + "' has no link '" + std::string(name) + "'");
  }
  return index;
}

int RobotModel::JointIndex(std::string_view name) const {
  const int index = FindJoint(name);
  if (index < 0) {
    throw std::out_of_range("robot '" + name_ + "' has no joint '" + std::string(name) + "'");
  }
  return index;
}

JointValues RobotModel::ZeroConfiguration() const {
  JointValues q(joints_.size(), 0.0);
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (joints_[j].HasLimits()) q[j] = std::clamp(0.0, joints_[j].lower, joints_[j].upper);
  }
  return q;
}

Eigen::Isometry3d RobotModel::JointTransform(int joint_index, double value) const {
  const RobotJoint& joint = joints_.at(static_cast<std::size_t>(joint_index));
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::kFixed:
      break;
    case JointType::kRevolute:
    case JointType::kContinuous:
      motion.linear() = Eigen::AngleAxisd(value, joint.axis_J).toRotationMatrix();
      break;
    case JointType::kPrismatic:
      motion.translation() = value * joint.axis_J;
      break;
  }
  return joint.X_PJ * motion;
}

std::vector<Eigen::Isometry3d> RobotModel::LinkPoses(const JointValues& q,
                                                     const Eigen::Isometry3d& X_WR) const {
  CheckValues(*this, q);
  std::vector<Eigen::Isometry3d> X_WL(links_.size(), X_WR);
  for (std::size_t l = 1; l < links_.size(); ++l) {
    const int j = links_[l].parent_joint;
    const RobotJoint& joint = joints_[static_cast<std::size_t>(j)];
    X_WL[l] = X_WL[static_cast<std::size_t>(joint.parent_link)] *
              JointTransform(j, q[static_cast<std::size_t>(j)]);
  }
  return X_WL;
}

Eigen::Isometry3d RobotModel::RelativePose(int ancestor, int link, const JointValues& q) const {
  CheckValues(*this, q);
  Eigen::Isometry3d X_AL = Eigen::Isometry3d::Identity();
  int current = link;
  while (current != ancestor) {
    const int j = links_.at(static_cast<std::size_t>(current)).parent_joint;
    if (j < 0) {
      throw std::invalid_argument(
          "robot '" + name_ + "': link '" + links_.at(static_cast<std::size_t>(ancestor)).name +
          "' is not an ancestor of link '" + links_.at(static_cast<std::size_t>(link)).name + "'");
    }
    X_AL = JointTransform(j, q[static_cast<std::size_t>(j)]) * X_AL;
    current = joints_[static_cast<std::size_t>(j)].parent_link;
  }
  return X_AL;
}

}  // namespace vantage::sim
