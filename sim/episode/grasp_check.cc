#include "sim/episode/grasp_check.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "planner/decision/grasp.h"
#include "sim/core/convert.h"

namespace vantage::sim {
namespace {

// Collects the deepest signed distance between the probe and each body it meets.
struct DistanceCallback : btCollisionWorld::ContactResultCallback {
  explicit DistanceCallback(const btCollisionObject* probe) : probe_(probe) {}
  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    const btCollisionObject* other =
        a->getCollisionObject() == probe_ ? b->getCollisionObject() : a->getCollisionObject();
    const int index = other->getUserIndex();
    auto [it, inserted] = min_distance.emplace(index, point.getDistance());
    if (!inserted) it->second = std::min<double>(it->second, point.getDistance());
    return 0;
  }
  const btCollisionObject* probe_;
  std::map<int, double> min_distance;  // body index → most negative distance
};

}  // namespace

struct GraspChecker::Impl {
  const Pr2Model* pr2 = nullptr;
  GraspCheckParams params;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btBvhTriangleMeshShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::string> names;  // per body index

  ~Impl() {
    for (auto& object : objects) world.removeCollisionObject(object.get());
  }

  // Signed distances from one convex piece (mesh in its frame at X_WB) to every body it meets.
  std::map<int, double> Distances(const BodyGeometry& piece) const {
    btConvexHullShape hull;
    for (const Eigen::Vector3d& v : piece.mesh->vertices_M) hull.addPoint(ToBullet(v), false);
    hull.recalcLocalAabb();
    hull.setMargin(0.0005F);
    btCollisionObject probe;
    probe.setCollisionShape(&hull);
    probe.setWorldTransform(ToBullet(piece.X_WB));
    DistanceCallback callback(&probe);
    const_cast<btCollisionWorld&>(world).contactTest(&probe, callback);
    return callback.min_distance;
  }
};

GraspChecker::GraspChecker(const WorldGeometry& geometry, const Pr2Model& pr2,
                           GraspCheckParams params)
    : impl_(std::make_unique<Impl>()) {
  impl_->pr2 = &pr2;
  impl_->params = params;
  for (const BodyGeometry& body : geometry.bodies) {
    if (body.kind == BodyKind::kRobot || body.kind == BodyKind::kFloor || !body.mesh) continue;
    auto mesh = std::make_unique<btTriangleMesh>();
    for (const auto& t : body.mesh->triangles) {
      mesh->addTriangle(ToBullet(body.mesh->vertices_M[t[0]]),
                        ToBullet(body.mesh->vertices_M[t[1]]),
                        ToBullet(body.mesh->vertices_M[t[2]]));
    }
    auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
    shape->setMargin(0.0F);
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    object->setWorldTransform(ToBullet(body.X_WB));
    object->setUserIndex(static_cast<int>(impl_->names.size()));
    impl_->names.push_back(body.kind == BodyKind::kTable ? "table" : body.name);
    impl_->world.addCollisionObject(object.get());
    impl_->meshes.push_back(std::move(mesh));
    impl_->shapes.push_back(std::move(shape));
    impl_->objects.push_back(std::move(object));
  }
  impl_->world.updateAabbs();
}

GraspChecker::~GraspChecker() = default;

GraspCheck GraspChecker::Check(const Eigen::Isometry3d& X_WG, double opening_m,
                               const std::string& target_name) const {
  const auto target_it = std::find(impl_->names.begin(), impl_->names.end(), target_name);
  if (target_it == impl_->names.end()) {
    throw std::invalid_argument("grasp check: no body named '" + target_name + "'");
  }
  const int target = static_cast<int>(target_it - impl_->names.begin());
  const GraspCheckParams& p = impl_->params;
  GraspCheck check;

  // Open: nothing may be cut.
  std::set<std::string> cut;
  for (const BodyGeometry& piece : impl_->pr2->GripperGeometry(X_WG, opening_m)) {
    for (const auto& [body, distance] : impl_->Distances(piece)) {
      if (distance < -p.penetration_tolerance_m) cut.insert(impl_->names[body]);
    }
  }
  check.collisions.assign(cut.begin(), cut.end());
  if (!check.collisions.empty()) {
    check.reason = "the open gripper cuts " + check.collisions.front();
    for (std::size_t i = 1; i < check.collisions.size(); ++i) {
      check.reason += ", " + check.collisions[i];
    }
    return check;
  }

  // Close step by step until both fingers touch the target.
  const int steps = std::max(1, static_cast<int>(std::ceil(opening_m / p.closing_step_m)));
  for (int s = 0; s <= steps; ++s) {
    const double gap = std::max(0.0, opening_m - s * p.closing_step_m);
    for (const BodyGeometry& piece : impl_->pr2->GripperGeometry(X_WG, gap)) {
      const bool left = piece.name.find("l_finger") != std::string::npos;
      const bool right = piece.name.find("r_finger") != std::string::npos;
      if (!left && !right) continue;
      const auto distances = impl_->Distances(piece);
      const auto it = distances.find(target);
      if (it == distances.end() || it->second > p.contact_distance_m) continue;
      (left ? check.left_finger_contact : check.right_finger_contact) = true;
    }
    if (check.left_finger_contact && check.right_finger_contact) {
      check.contact_opening_m = gap;
      check.feasible = true;
      return check;
    }
  }
  check.reason = std::string("closing the gripper does not touch the target with ") +
                 (!check.left_finger_contact && !check.right_finger_contact
                      ? "either finger"
                      : (check.left_finger_contact ? "the right finger" : "the left finger"));
  return check;
}

std::vector<std::string> FeasibleTrueGrasps(const GraspChecker& checker,
                                            const planner::ObjectClass& object_class,
                                            const Eigen::Isometry3d& X_WO,
                                            const std::string& target_name, double table_top_z_m,
                                            const planner::GraspParams& filter, int max_count) {
  planner::Hypothesis truth;
  truth.class_name = object_class.name;
  truth.X_WO = X_WO;
  planner::Observation table_only;
  table_only.table_plane_W = Eigen::Vector4d(0.0, 0.0, 1.0, -table_top_z_m);
  std::vector<std::string> feasible;
  for (const planner::GraspCandidate& candidate :
       planner::EvaluateGrasps(truth, object_class, table_only, filter)) {
    if (max_count > 0 && static_cast<int>(feasible.size()) >= max_count) break;
    if (!candidate.feasible) continue;
    const double opening =
        object_class.grasps[static_cast<std::size_t>(candidate.grasp_index)].opening_m;
    if (checker.Check(candidate.X_WG, opening, target_name).feasible) {
      feasible.push_back(candidate.name);
    }
  }
  return feasible;
}

}  // namespace vantage::sim
