#include "sim/world/world.h"

#include <LinearMath/btConvexHullComputer.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "planner/core/pose.h"
#include "sim/core/convert.h"

namespace vantage::sim {
namespace {

constexpr double kBaseHalfLength_m = 0.334;  // facts sheet §1: 0.668 × 0.668 footprint
constexpr double kRingClearance_m = 0.05;
constexpr double kFloorHalfSize_m = 3.0;
constexpr double kLegRadius_m = 0.05;
constexpr double kStackLimit_m = 0.3;      // DropSpec::height_range_m's default for kStable
constexpr int kStableTries = 64;           // places tried for an object to rest on the table
constexpr double kNeighbourGap_m = 0.005;  // preferred gap between objects on the table
constexpr double kEdgeInset_m = 0.02;      // stable spawns: the footprint stays this far inside
// A re-settle pass (at least 0.15 s) that moves an object more than this finds the pile still
// creeping. Measured: a rate limit instead (0.5 mm/s) let through a pile whose reload moved
// 1.8 mm in its first second.
constexpr double kResettleTolerance_m = 1e-4;
constexpr double kOverhangReach_m = 0.06;  // ... from this much of the object's reach
// A drop that does not come to rest (still moving at the time-out, or creeping after the
// contact resets) drops the objects that would not rest again, up to this many rounds, before
// it fails: in a crowded pile one unstable object otherwise costs the whole draw (16 kitchen
// objects on the 0.5 m table: 12 of 12 draws of seed 1 failed, nearly all by creeping).
constexpr int kRestRedropRounds = 4;
// Of creeping objects, those that moved at least this much in the last pass are dropped again
// (the others move because they touch them); at least the one that moved most.
constexpr double kRedropCreep_m = 1e-3;

// A uniform double in [0, 1) from the top 53 bits: the same on every platform, unlike
// std::uniform_real_distribution.
double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  // Shoemake's uniform unit quaternion.
  const double u1 = Uniform(rng);
  const double u2 = 2.0 * std::numbers::pi * Uniform(rng);
  const double u3 = 2.0 * std::numbers::pi * Uniform(rng);
  const double a = std::sqrt(1.0 - u1);
  const double b = std::sqrt(u1);
  return Eigen::Quaterniond(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3))
      .normalized();
}

Eigen::Isometry3d Translation(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

// Points of the convex hull of `points`, reduced to at most `max_vertices` by keeping the
// support points of a fixed, evenly spread set of directions (a Fibonacci sphere). The
// reduced hull lies inside the full one; for the object meshes here it loses at most a few
// millimetres at rounded edges, and it makes every contact query proportionally cheaper.
// For each outward normal in `face_normals` (the faces an object rests on in its stable
// poses) the face's own vertices are kept too, up to 8 of them (the face's supports in 8
// directions of its plane): without them a mug on its side, resting on rim and handle,
// loses its resting triangle and rolls.
std::vector<Eigen::Vector3d> HullPoints(const std::vector<Eigen::Vector3d>& points,
                                        int max_vertices,
                                        const std::vector<Eigen::Vector3d>& face_normals = {}) {
  std::vector<float> coords;
  coords.reserve(points.size() * 3);
  for (const Eigen::Vector3d& p : points) {
    coords.push_back(static_cast<float>(p.x()));
    coords.push_back(static_cast<float>(p.y()));
    coords.push_back(static_cast<float>(p.z()));
  }
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * sizeof(float), static_cast<int>(points.size()), 0.0F, 0.0F);
  std::vector<Eigen::Vector3d> vertices;
  for (int i = 0; i < hull.vertices.size(); ++i) vertices.push_back(ToEigen(hull.vertices[i]));
  if (vertices.empty()) vertices = points;
  if (static_cast<int>(vertices.size()) <= max_vertices) return vertices;
  std::vector<Eigen::Vector3d> reduced;
  std::set<std::size_t> chosen;
  auto keep_support = [&](const Eigen::Vector3d& d, const std::vector<std::size_t>& among) {
    std::size_t best = among.front();
    for (std::size_t i : among) {
      if (vertices[i].dot(d) > vertices[best].dot(d)) best = i;
    }
    if (chosen.insert(best).second) reduced.push_back(vertices[best]);
  };
  std::vector<std::size_t> all(vertices.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < max_vertices; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / max_vertices;
    const double r = std::sqrt(1.0 - z * z);
    keep_support(Eigen::Vector3d(r * std::cos(golden * k), r * std::sin(golden * k), z), all);
  }
  constexpr double kFaceTolerance_m = 5e-4;
  constexpr int kFaceDirections = 8;
  for (const Eigen::Vector3d& n : face_normals) {
    double extreme = -1e300;
    for (const Eigen::Vector3d& v : vertices) extreme = std::max(extreme, v.dot(n));
    std::vector<std::size_t> face;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      if (vertices[i].dot(n) >= extreme - kFaceTolerance_m) face.push_back(i);
    }
    // Two in-plane axes.
    const Eigen::Vector3d u = n.unitOrthogonal();
    const Eigen::Vector3d v = n.cross(u);
    for (int k = 0; k < kFaceDirections; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kFaceDirections;
      keep_support(std::cos(a) * u + std::sin(a) * v, face);
    }
  }
  return reduced;
}

// Collects which bodies a query object touches (penetration only), or, with `within_m` > 0,
// comes closer to than that.
struct TouchCallback : btCollisionWorld::ContactResultCallback {
  const btCollisionObject* query = nullptr;
  std::set<int> touched;
  double within_m = 0.0;
  explicit TouchCallback(double within = 0.0) : within_m(within) {
    m_closestDistanceThreshold = btScalar(within);
  }
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    if (cp.getDistance() >= within_m) return 0;
    const btCollisionObject* other =
        a->getCollisionObject() == query ? b->getCollisionObject() : a->getCollisionObject();
    touched.insert(other->getUserIndex());
    return 0;
  }
};

// The closest hit of a convex sweep among the table and the objects, skipping the swept body.
struct SweepCallback : btCollisionWorld::ClosestConvexResultCallback {
  const btCollisionObject* self = nullptr;
  SweepCallback(const btVector3& from, const btVector3& to)
      : ClosestConvexResultCallback(from, to) {
    m_collisionFilterGroup = btBroadphaseProxy::DefaultFilter;
    m_collisionFilterMask = btBroadphaseProxy::DefaultFilter | btBroadphaseProxy::StaticFilter;
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return static_cast<const btCollisionObject*>(proxy->m_clientObject) != self &&
           ClosestConvexResultCallback::needsCollision(proxy);
  }
};

// An index into `poses` drawn by their probabilities.
std::size_t PickStablePose(const std::vector<planner::StablePose>& poses, double u) {
  double total = 0.0;
  for (const planner::StablePose& pose : poses) total += std::max(0.0, pose.probability);
  if (!(total > 0.0)) return static_cast<std::size_t>(u * static_cast<double>(poses.size()));
  double cumulative = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    cumulative += std::max(0.0, poses[i].probability) / total;
    if (u < cumulative) return i;
  }
  return poses.size() - 1;
}

std::string Format(double x) {
  std::ostringstream out;
  out << std::setprecision(4) << x;
  return out.str();
}

// A uniformly random point (x, y) of the drop region: a disk on round tables, a rectangle on
// rectangular ones, centred on the table.
Eigen::Vector2d DropPoint(const TableSpec& table, const DropSpec& drop, std::mt19937_64& rng) {
  if (table.shape == TableSpec::Shape::kRound) {
    const double region = drop.region_radius_m.value_or(std::max(0.0, table.radius_m - 0.15));
    const double rho = region * std::sqrt(Uniform(rng));
    const double phi = 2.0 * std::numbers::pi * Uniform(rng);
    return Eigen::Vector2d(rho * std::cos(phi), rho * std::sin(phi));
  }
  const Eigen::Vector2d region =
      drop.region_size_m.value_or((table.size_m - Eigen::Vector2d::Constant(0.3)).cwiseMax(0.0));
  const double x = (Uniform(rng) - 0.5) * region.x();
  const double y = (Uniform(rng) - 0.5) * region.y();
  return Eigen::Vector2d(x, y);
}

// A random point (x, y) for the centre of mass of an object spawned in a stable pose whose
// footprint reaches `reach_m` from it: the drop region if the scene gives one, else the whole
// top less kEdgeInset_m and the reach, at most kOverhangReach_m: small objects start wholly
// over the table, large ones (a pan's handle, a plate's rim) may overhang the edge as they do
// on real tables. Measured on 40 drops of 10 kitchen objects on the 0.5 m table: the default
// centre region (radius − 0.15 m) left 7 unsettled after 10 s, the whole top less each
// object's full reach 6, this 5, with half the settle time.
Eigen::Vector2d StableDropPoint(const TableSpec& table, const DropSpec& drop, double reach_m,
                                std::mt19937_64& rng) {
  if (drop.region_radius_m || drop.region_size_m) return DropPoint(table, drop, rng);
  DropSpec fitted = drop;
  reach_m = std::min(reach_m, kOverhangReach_m);
  if (table.shape == TableSpec::Shape::kRound) {
    fitted.region_radius_m = std::max(0.0, table.radius_m - reach_m - kEdgeInset_m);
  } else {
    fitted.region_size_m =
        (table.size_m - Eigen::Vector2d::Constant(2.0 * (reach_m + kEdgeInset_m))).cwiseMax(0.0);
  }
  return DropPoint(table, fitted, rng);
}

std::string RegionText(const TableSpec& table, const DropSpec& drop) {
  if (table.shape == TableSpec::Shape::kRound) {
    return "drop.region_radius_m is " +
           Format(drop.region_radius_m.value_or(std::max(0.0, table.radius_m - 0.15)));
  }
  return "drop.region_size_m is set or defaults to the table size less 0.3 m";
}

constexpr double kTiltedAngle_rad = 10.0 * std::numbers::pi / 180.0;

}  // namespace

double DefaultRingRadius(const TableSpec& table) {
  return table.CircumRadius() + kBaseHalfLength_m + kRingClearance_m;
}

Eigen::Isometry3d BasePose(double ring_radius_m, double base_angle_rad) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(base_angle_rad + std::numbers::pi, Eigen::Vector3d::UnitZ())
                      .toRotationMatrix();
  X_WB.translation() = Eigen::Vector3d(ring_radius_m * std::cos(base_angle_rad),
                                       ring_radius_m * std::sin(base_angle_rad), 0.0);
  return X_WB;
}

Eigen::Isometry3d LaserPose(const Pr2Model& pr2, double ring_radius_m,
                            const planner::ViewPose& view, double tilt_rad) {
  return BasePose(ring_radius_m, view.base_angle_rad) * pr2.X_BL(view.torso_m, tilt_rad);
}

// ---------------------------------------------------------------------------------------------

struct World::Impl {
  // One rigid body and everything Bullet needs kept alive for it.
  struct Body {
    std::vector<std::unique_ptr<btCollisionShape>> children;
    std::unique_ptr<btCompoundShape> shape;
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> rigid;
    BodyGeometry geometry;
    Eigen::Isometry3d X_CO = Eigen::Isometry3d::Identity();  // objects: O in the body frame C
    int robot_link = -1;
  };

  // Declaration order is destruction order reversed: bodies go first, then the world, then
  // what the world points to.
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::vector<std::unique_ptr<Body>> bodies;
  std::vector<int> object_bodies;  // scene object i → index into bodies
  std::vector<int> robot_bodies;
  std::vector<std::shared_ptr<const TriangleMesh>> robot_meshes;  // per link, may be null
  double time_s = 0.0;
  int steps = 0;

  Impl() {
    configuration = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher = std::make_unique<btCollisionDispatcher>(configuration.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    solver = std::make_unique<btSequentialImpulseConstraintSolver>();
    world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                      solver.get(), configuration.get());
    world->setGravity(btVector3(0, 0, btScalar(-9.81)));
    // Only moving bodies need their boxes refreshed each step; PlaceRobot refreshes the robot's.
    world->setForceUpdateAllAabbs(false);
  }

  ~Impl() {
    for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) {
      if (*it && (*it)->rigid) world->removeRigidBody((*it)->rigid.get());
    }
    bodies.clear();
  }

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // Adds a body at `index` (replacing what was there) or at the end (index < 0).
  int Add(std::unique_ptr<Body> body, double mass_kg, const Eigen::Isometry3d& X_WC, int index) {
    btVector3 inertia(0, 0, 0);
    if (mass_kg > 0) body->shape->calculateLocalInertia(btScalar(mass_kg), inertia);
    body->motion = std::make_unique<btDefaultMotionState>(ToBullet(X_WC));
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass_kg), body->motion.get(),
                                                  body->shape.get(), inertia);
    body->rigid = std::make_unique<btRigidBody>(info);
    if (index < 0) {
      index = static_cast<int>(bodies.size());
      bodies.push_back(nullptr);
    } else if (bodies[static_cast<std::size_t>(index)]) {
      world->removeRigidBody(bodies[static_cast<std::size_t>(index)]->rigid.get());
    }
    body->rigid->setUserIndex(index);
    body->geometry.body_id = index;
    bodies[static_cast<std::size_t>(index)] = std::move(body);
    return index;
  }

  // Collision groups: robot links meet only objects (and are queried against the table and
  // objects by RobotTouches); the floor meets only objects.
  static constexpr int kRobotGroup = 64;
  static constexpr int kFloorGroup = 128;
  void Insert(int index) {
    Body& body = *bodies[static_cast<std::size_t>(index)];
    switch (body.geometry.kind) {
      case BodyKind::kRobot:
        world->addRigidBody(body.rigid.get(), kRobotGroup, btBroadphaseProxy::DefaultFilter);
        break;
      case BodyKind::kFloor:
        world->addRigidBody(body.rigid.get(), kFloorGroup, btBroadphaseProxy::DefaultFilter);
        break;
      default:
        world->addRigidBody(body.rigid.get());
    }
  }

  Eigen::Isometry3d BodyPose(const Body& body) const {
    return ToEigen(body.rigid->getWorldTransform()) * body.X_CO;
  }

  void PlaceRobot(const Pr2Model& pr2, double ring_radius_m, const planner::ViewPose& view) {
    const auto X_WL = pr2.robot().LinkPoses(pr2.Configuration(view.torso_m, 0.0),
                                            BasePose(ring_radius_m, view.base_angle_rad));
    for (int b : robot_bodies) {
      Body& body = *bodies[static_cast<std::size_t>(b)];
      const btTransform X = ToBullet(X_WL[static_cast<std::size_t>(body.robot_link)]);
      body.rigid->setWorldTransform(X);
      body.rigid->setInterpolationWorldTransform(X);
      body.motion->setWorldTransform(X);
      body.geometry.X_WB = X_WL[static_cast<std::size_t>(body.robot_link)];
      world->updateSingleAabb(body.rigid.get());
    }
  }

  std::set<int> RobotTouches() {
    std::set<int> touched;
    for (int b : robot_bodies) {
      TouchCallback callback;
      callback.query = bodies[static_cast<std::size_t>(b)]->rigid.get();
      callback.m_collisionFilterGroup = kRobotGroup;
      callback.m_collisionFilterMask =
          btBroadphaseProxy::DefaultFilter | btBroadphaseProxy::StaticFilter;
      world->contactTest(bodies[static_cast<std::size_t>(b)]->rigid.get(), callback);
      for (int other : callback.touched) {
        const BodyKind kind = bodies[static_cast<std::size_t>(other)]->geometry.kind;
        if (kind == BodyKind::kTable || kind == BodyKind::kObject) touched.insert(other);
      }
    }
    return touched;
  }
};

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::World(World&&) noexcept = default;
World::~World() = default;

namespace {

std::unique_ptr<World::Impl::Body> StaticBox(const Eigen::Vector3d& size, BodyKind kind,
                                             std::string name) {
  auto body = std::make_unique<World::Impl::Body>();
  body->shape = std::make_unique<btCompoundShape>();
  body->children.push_back(std::make_unique<btBoxShape>(ToBullet(Eigen::Vector3d(0.5 * size))));
  body->shape->addChildShape(btTransform::getIdentity(), body->children.back().get());
  body->geometry.kind = kind;
  body->geometry.name = std::move(name);
  body->geometry.mesh = std::make_shared<const TriangleMesh>(MakeBoxMesh(size));
  return body;
}

}  // namespace

World World::Build(const Scene& scene, const ObjectCatalog& catalog, const Pr2Model& pr2,
                   const WorldOptions& options) {
  auto impl = std::make_unique<Impl>();
  if (options.multipoint_iterations > 0) {
    impl->configuration->setConvexConvexMultipointIterations(options.multipoint_iterations, 3);
    impl->configuration->setPlaneConvexMultipointIterations(options.multipoint_iterations, 3);
  }
  impl->solver->reset();
  impl->world->getSolverInfo().m_numIterations = options.solver_iterations;
  const TableSpec& table = scene.table;
  if (table.shape == TableSpec::Shape::kRound && !(table.radius_m > kLegRadius_m)) {
    throw std::runtime_error("table.radius_m must exceed the leg radius " + Format(kLegRadius_m));
  }

  // Floor: a slab whose top is z = 0.
  {
    auto floor = StaticBox(Eigen::Vector3d(2 * kFloorHalfSize_m, 2 * kFloorHalfSize_m, 0.1),
                           BodyKind::kFloor, "floor");
    floor->geometry.rgba = {0.55F, 0.55F, 0.5F, 1.0F};
    const Eigen::Isometry3d X_WF = Translation(Eigen::Vector3d(0, 0, -0.05));
    floor->geometry.X_WB = X_WF;
    const int index = impl->Add(std::move(floor), 0.0, X_WF, -1);
    impl->bodies[static_cast<std::size_t>(index)]->rigid->setFriction(0.8F);
    impl->Insert(index);
  }
  // Table: a top and a central leg; the body frame T is on the floor under the centre.
  {
    auto body = std::make_unique<Impl::Body>();
    body->shape = std::make_unique<btCompoundShape>();
    const double top_z = table.height_m - 0.5 * table.thickness_m;
    const double leg_length = table.height_m - table.thickness_m;
    TriangleMesh mesh;
    if (table.shape == TableSpec::Shape::kRound) {
      body->children.push_back(std::make_unique<btCylinderShapeZ>(btVector3(
          btScalar(table.radius_m), btScalar(table.radius_m), btScalar(0.5 * table.thickness_m))));
      Append(mesh, Transformed(MakeCylinderMesh(table.radius_m, table.thickness_m, 64),
                               Translation(Eigen::Vector3d(0, 0, top_z))));
    } else {
      const Eigen::Vector3d size(table.size_m.x(), table.size_m.y(), table.thickness_m);
      body->children.push_back(std::make_unique<btBoxShape>(ToBullet(Eigen::Vector3d(0.5 * size))));
      Append(mesh, Transformed(MakeBoxMesh(size), Translation(Eigen::Vector3d(0, 0, top_z))));
    }
    body->shape->addChildShape(ToBullet(Translation(Eigen::Vector3d(0, 0, top_z))),
                               body->children.back().get());
    body->children.push_back(std::make_unique<btCylinderShapeZ>(
        btVector3(btScalar(kLegRadius_m), btScalar(kLegRadius_m), btScalar(0.5 * leg_length))));
    body->shape->addChildShape(ToBullet(Translation(Eigen::Vector3d(0, 0, 0.5 * leg_length))),
                               body->children.back().get());
    Append(mesh, Transformed(MakeCylinderMesh(kLegRadius_m, leg_length, 24),
                             Translation(Eigen::Vector3d(0, 0, 0.5 * leg_length))));
    body->geometry.kind = BodyKind::kTable;
    body->geometry.name = "table";
    body->geometry.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
    body->geometry.rgba = {0.6F, 0.45F, 0.3F, 1.0F};
    const int index = impl->Add(std::move(body), 0.0, Eigen::Isometry3d::Identity(), -1);
    impl->bodies[static_cast<std::size_t>(index)]->rigid->setFriction(btScalar(options.friction));
    impl->Insert(index);
  }

  World world(std::move(impl));
  world.pr2_ = &pr2;
  world.options_ = options;
  world.scene_ = scene;
  world.view_ = scene.start_view;
  world.ring_radius_m_ = scene.ring_radius_m.value_or(DefaultRingRadius(table));
  Impl& w = *world.impl_;

  // Robot: one kinematic body per link with collision geometry.
  w.robot_meshes = LinkCollisionMeshes(pr2.robot());
  for (std::size_t l = 0; l < pr2.robot().links().size(); ++l) {
    const RobotLink& link = pr2.robot().links()[l];
    if (link.collisions.empty()) continue;
    auto body = std::make_unique<Impl::Body>();
    body->shape = std::make_unique<btCompoundShape>();
    for (const LinkShape& shape : link.collisions) {
      std::unique_ptr<btCollisionShape> child;
      switch (shape.type) {
        case ShapeType::kBox:
          child = std::make_unique<btBoxShape>(ToBullet(Eigen::Vector3d(0.5 * shape.box_size_m)));
          break;
        case ShapeType::kCylinder:
          child = std::make_unique<btCylinderShapeZ>(btVector3(
              btScalar(shape.radius_m), btScalar(shape.radius_m), btScalar(0.5 * shape.length_m)));
          break;
        case ShapeType::kSphere:
          child = std::make_unique<btSphereShape>(btScalar(shape.radius_m));
          break;
        case ShapeType::kMesh: {
          auto hull = std::make_unique<btConvexHullShape>();
          for (const Eigen::Vector3d& p : HullPoints(shape.mesh->vertices_M, 64)) {
            hull->addPoint(ToBullet(p), false);
          }
          hull->recalcLocalAabb();
          hull->setMargin(btScalar(options.hull_margin_m));
          child = std::move(hull);
          break;
        }
      }
      body->shape->addChildShape(ToBullet(shape.X_LS), child.get());
      body->children.push_back(std::move(child));
    }
    body->robot_link = static_cast<int>(l);
    body->geometry.kind = BodyKind::kRobot;
    body->geometry.name = link.name;
    body->geometry.mesh = w.robot_meshes[l];
    body->geometry.rgba = link.visuals.empty() ? std::array<float, 4>{0.7F, 0.7F, 0.7F, 1.0F}
                                               : link.visuals.front().rgba;
    const int index = w.Add(std::move(body), 0.0, Eigen::Isometry3d::Identity(), -1);
    btRigidBody& rigid = *w.bodies[static_cast<std::size_t>(index)]->rigid;
    rigid.setCollisionFlags(rigid.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    rigid.setActivationState(ISLAND_SLEEPING);  // moved only by PlaceRobot, between steps
    w.Insert(index);
    w.robot_bodies.push_back(index);
  }
  w.PlaceRobot(pr2, world.ring_radius_m_, world.view_);

  // Objects.
  std::mt19937_64 rng(scene.seed);
  std::vector<int> to_drop;
  w.object_bodies.assign(scene.objects.size(), -1);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    const CatalogObject& model = catalog.Find(object.class_name);
    world.AddObject(static_cast<int>(i), model,
                    object.X_WO.value_or(Eigen::Isometry3d::Identity()));
    if (!object.X_WO) to_drop.push_back(static_cast<int>(i));
  }
  if (const std::vector<std::string> hit = world.RobotCollisions(world.view_); !hit.empty()) {
    std::string names;
    for (const std::string& name : hit) names += (names.empty() ? "" : ", ") + name;
    throw std::runtime_error("the robot's start view (base_angle_rad " +
                             Format(world.view_.base_angle_rad) + ", torso_m " +
                             Format(world.view_.torso_m) + ", ring radius " +
                             Format(world.ring_radius_m_) + " m) collides with " + names);
  }
  if (!to_drop.empty()) world.DropAndSettle(to_drop, rng);
  return world;
}

void World::AddObject(int object, const CatalogObject& model, const Eigen::Isometry3d& X_WO) {
  Impl& w = *impl_;
  const SceneObject& spec = scene_.objects[static_cast<std::size_t>(object)];
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  static const std::vector<std::shared_ptr<const TriangleMesh>> kNone;
  const std::vector<std::shared_ptr<const TriangleMesh>>& convex_pieces =
      options_.use_decomposition ? model.ConvexPieces() : kNone;
  if (convex_pieces.empty()) {
    std::vector<Eigen::Vector3d> resting_faces_O;  // outward normals, in O
    for (const planner::StablePose& pose : model.stable_poses) {
      resting_faces_O.push_back(pose.R_PO.transpose() * -Eigen::Vector3d::UnitZ());
    }
    pieces.push_back(
        HullPoints(model.mesh->vertices_M, options_.max_hull_vertices, resting_faces_O));
  } else {
    for (const auto& piece : convex_pieces) {
      pieces.push_back(HullPoints(piece->vertices_M, options_.max_hull_vertices));
    }
  }
  // Body frame C: O moved to the centre of mass (the class's, else the mean of the hull
  // points), axes of O. Bullet takes a body's origin as its centre of mass; whether a pose
  // is stable depends on it.
  Eigen::Vector3d c_O = Eigen::Vector3d::Zero();
  if (model.com_O) {
    c_O = *model.com_O;
  } else {
    std::size_t count = 0;
    for (const auto& piece : pieces) {
      for (const Eigen::Vector3d& p : piece) c_O += p;
      count += piece.size();
    }
    c_O /= static_cast<double>(std::max<std::size_t>(count, 1));
  }
  auto body = std::make_unique<Impl::Body>();
  body->shape = std::make_unique<btCompoundShape>();
  double radius = 0.0;
  for (const auto& piece : pieces) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const Eigen::Vector3d& p_O : piece) {
      hull->addPoint(ToBullet(Eigen::Vector3d(p_O - c_O)), false);
      radius = std::max(radius, (p_O - c_O).norm());
    }
    hull->recalcLocalAabb();
    hull->setMargin(btScalar(options_.hull_margin_m));
    if (options_.polyhedral_contacts) hull->initializePolyhedralFeatures();
    body->shape->addChildShape(btTransform::getIdentity(), hull.get());
    body->children.push_back(std::move(hull));
  }
  body->X_CO = Translation(-c_O);
  body->geometry.kind = BodyKind::kObject;
  body->geometry.name = spec.name;
  body->geometry.class_name = model.class_name;
  body->geometry.mesh = model.mesh;
  body->geometry.rgba = model.rgba;
  const Eigen::Isometry3d X_WC = X_WO * Translation(c_O);
  const int existing = w.object_bodies[static_cast<std::size_t>(object)];
  const int index = w.Add(std::move(body), model.mass_kg, X_WC, existing);
  btRigidBody& rigid = *w.bodies[static_cast<std::size_t>(index)]->rigid;
  rigid.setFriction(btScalar(options_.friction));
  rigid.setRollingFriction(btScalar(options_.rolling_friction));
  rigid.setSpinningFriction(btScalar(options_.rolling_friction));
  rigid.setRestitution(btScalar(options_.restitution));
  rigid.setDamping(btScalar(options_.linear_damping), btScalar(options_.angular_damping));
  rigid.setSleepingThresholds(btScalar(options_.sleep_linear_mps),
                              btScalar(options_.sleep_angular_rps));
  w.Insert(index);
  w.object_bodies[static_cast<std::size_t>(object)] = index;
  if (object_radius_m_.size() < scene_.objects.size()) {
    object_radius_m_.resize(scene_.objects.size());
    object_stable_poses_.resize(scene_.objects.size());
    spawn_R_WC_.resize(scene_.objects.size(), Eigen::Matrix3d::Identity());
    spawned_stable_.resize(scene_.objects.size(), false);
    spawned_stacked_.resize(scene_.objects.size(), false);
  }
  object_radius_m_[static_cast<std::size_t>(object)] = radius;
  object_stable_poses_[static_cast<std::size_t>(object)] = model.stable_poses;
}

void World::PlaceBody(int object, const Eigen::Isometry3d& X_WC) {
  Impl& w = *impl_;
  btRigidBody& rigid =
      *w.bodies[static_cast<std::size_t>(w.object_bodies[static_cast<std::size_t>(object)])]->rigid;
  const btTransform X = ToBullet(X_WC);
  rigid.setWorldTransform(X);
  rigid.setInterpolationWorldTransform(X);
  rigid.getMotionState()->setWorldTransform(X);
  rigid.setLinearVelocity(btVector3(0, 0, 0));
  rigid.setAngularVelocity(btVector3(0, 0, 0));
  rigid.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  rigid.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  rigid.clearForces();
  rigid.activate(true);
  w.world->updateSingleAabb(&rigid);
  spawn_R_WC_[static_cast<std::size_t>(object)] = X_WC.linear();
}

void World::Spawn(const std::vector<int>& objects, std::mt19937_64& rng) {
  Impl& w = *impl_;
  const TableSpec& table = scene_.table;
  const DropSpec& drop = scene_.drop;
  struct Sphere {
    Eigen::Vector3d c;
    double r;
  };
  std::vector<Sphere> placed;
  const std::set<int> pending(objects.begin(), objects.end());
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    if (pending.count(static_cast<int>(i)) != 0) continue;
    const auto& body = *w.bodies[static_cast<std::size_t>(w.object_bodies[i])];
    placed.push_back({ToEigen(body.rigid->getWorldTransform().getOrigin()), object_radius_m_[i]});
  }
  constexpr int kAttempts = 500;
  constexpr double kGap_m = 0.005;
  int done = 0;
  for (int object : objects) {
    const SceneObject& spec = scene_.objects[static_cast<std::size_t>(object)];
    const double r = object_radius_m_[static_cast<std::size_t>(object)];
    bool ok = false;
    Eigen::Vector3d c;
    // Without an explicit range the column of spawn heights grows until the objects fit.
    const bool fixed_range = drop.height_range_m.has_value();
    double range = drop.height_range_m.value_or(0.3);
    constexpr double kMaxAutoRange_m = 3.0;
    for (int attempt = 0; !ok; ++attempt) {
      if (attempt == kAttempts) {
        if (fixed_range || range >= kMaxAutoRange_m) break;
        range += 0.1;
        attempt = 0;
      }
      c.head<2>() = spec.drop_xy_m ? *spec.drop_xy_m : DropPoint(table, drop, rng);
      c.z() = table.height_m + drop.height_m + r + range * Uniform(rng);
      ok = std::all_of(placed.begin(), placed.end(),
                       [&](const Sphere& s) { return (s.c - c).norm() >= s.r + r + kGap_m; });
    }
    if (!ok) {
      std::ostringstream message;
      message << "drop region too small for " << objects.size() << " objects: placed " << done
              << " without overlap, then found no free place for '" << spec.name << "' (radius "
              << Format(r) << " m) in " << kAttempts << " tries; " << RegionText(table, drop)
              << ", drop.height_range_m " << Format(range)
              << " (enlarge them or drop fewer objects)";
      throw std::runtime_error(message.str());
    }
    placed.push_back({c, r});
    ++done;
    Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
    X_WC.linear() = RandomRotation(rng).toRotationMatrix();
    X_WC.translation() = c;
    PlaceBody(object, X_WC);
    spawned_stable_[static_cast<std::size_t>(object)] = false;
    spawned_stacked_[static_cast<std::size_t>(object)] = false;
  }
}

void World::SpawnStable(const std::vector<int>& objects, std::mt19937_64& rng) {
  Impl& w = *impl_;
  const TableSpec& table = scene_.table;
  const DropSpec& drop = scene_.drop;
  const double limit = drop.height_range_m.value_or(kStackLimit_m);
  auto rigid_of = [&](int i) -> btRigidBody& {
    return *w.bodies[static_cast<std::size_t>(w.object_bodies[static_cast<std::size_t>(i)])]->rigid;
  };
  const btCollisionObject* table_body = nullptr;
  for (const auto& body : w.bodies) {
    if (body->geometry.kind == BodyKind::kTable) table_body = body->rigid.get();
  }
  // Sweeps start above everything already resting (and everything placed here).
  double top_z = table.height_m;
  auto raise_top = [&](int i) {
    btVector3 lo;
    btVector3 hi;
    rigid_of(i).getAabb(lo, hi);
    top_z = std::max(top_z, static_cast<double>(hi.z()));
  };
  const std::set<int> pending(objects.begin(), objects.end());
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    if (pending.count(static_cast<int>(i)) == 0) raise_top(static_cast<int>(i));
  }
  int done = 0;
  for (int object : objects) {
    const auto o = static_cast<std::size_t>(object);
    const SceneObject& spec = scene_.objects[o];
    btRigidBody& rigid = rigid_of(object);
    const auto& compound = *static_cast<const btCompoundShape*>(rigid.getCollisionShape());
    const std::vector<planner::StablePose>& poses = object_stable_poses_[o];
    const bool stable = !poses.empty();
    Eigen::Matrix3d R_WC;
    if (stable) {
      const planner::StablePose& pose = poses[PickStablePose(poses, Uniform(rng))];
      const double yaw = 2.0 * std::numbers::pi * Uniform(rng);
      R_WC = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.R_PO;
    } else {
      R_WC = RandomRotation(rng).toRotationMatrix();
    }
    // Depth of the shape's lowest point (hull points plus margin) below C, and its reach
    // from C across the table.
    double below = 0.0;
    double reach = 0.0;
    for (int k = 0; k < compound.getNumChildShapes(); ++k) {
      const auto& hull = *static_cast<const btConvexHullShape*>(compound.getChildShape(k));
      const double margin = hull.getMargin();
      for (int i = 0; i < hull.getNumPoints(); ++i) {
        const Eigen::Vector3d p_W = R_WC * ToEigen(hull.getUnscaledPoints()[i]);
        below = std::max(below, -p_W.z() + margin);
        reach = std::max(reach, p_W.head<2>().norm() + margin);
      }
    }
    struct Candidate {
      Eigen::Vector3d c;
      double support_m;  // height of the lowest point above the table top at rest
      bool on_table;
      bool clear;  // on the table, kNeighbourGap_m from every other object
      int Rank() const { return on_table ? (clear ? 0 : 1) : 2; }
    };
    std::optional<Candidate> best;
    const int tries = spec.drop_xy_m ? 1 : kStableTries;
    for (int t = 0; t < tries; ++t) {
      const Eigen::Vector2d xy =
          spec.drop_xy_m ? *spec.drop_xy_m : StableDropPoint(table, drop, reach, rng);
      const Eigen::Vector3d from(xy.x(), xy.y(), top_z + 0.01 + below);
      const Eigen::Vector3d to(xy.x(), xy.y(), table.height_m - 0.01 + below);
      double fraction = 1.0;
      const btCollisionObject* hit = nullptr;
      for (int k = 0; k < compound.getNumChildShapes(); ++k) {
        const auto* child = static_cast<const btConvexShape*>(compound.getChildShape(k));
        Eigen::Isometry3d X_from = Eigen::Isometry3d::Identity();
        X_from.linear() = R_WC;
        X_from.translation() = from;
        Eigen::Isometry3d X_to = X_from;
        X_to.translation() = to;
        const btTransform X_CK = compound.getChildTransform(k);
        SweepCallback callback(ToBullet(from), ToBullet(to));
        callback.self = &rigid;
        w.world->convexSweepTest(child, ToBullet(X_from) * X_CK, ToBullet(X_to) * X_CK, callback);
        if (callback.hasHit() && callback.m_closestHitFraction < fraction) {
          fraction = callback.m_closestHitFraction;
          hit = callback.m_hitCollisionObject;
        }
      }
      // Nothing below (a fixed drop point beyond the edge): released at table height.
      const Eigen::Vector3d c = hit != nullptr
                                    ? Eigen::Vector3d(from + fraction * (to - from))
                                    : Eigen::Vector3d(xy.x(), xy.y(), table.height_m + below);
      Candidate candidate{c, c.z() - below - table.height_m, hit == nullptr || hit == table_body,
                          false};
      if (candidate.support_m > limit + 1e-3) continue;
      if (candidate.on_table) {
        // Objects that touch their neighbours jostle each other for a long time.
        Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
        X_WC.linear() = R_WC;
        X_WC.translation() = c + Eigen::Vector3d(0.0, 0.0, drop.clearance_m);
        PlaceBody(object, X_WC);
        TouchCallback near(kNeighbourGap_m);
        near.query = &rigid;
        near.m_collisionFilterGroup = btBroadphaseProxy::DefaultFilter;
        near.m_collisionFilterMask = btBroadphaseProxy::DefaultFilter;  // objects only
        w.world->contactTest(&rigid, near);
        candidate.clear = near.touched.empty();
      }
      if (!best || candidate.Rank() < best->Rank() ||
          (candidate.Rank() == best->Rank() && candidate.support_m < best->support_m)) {
        best = candidate;
      }
      if (best->Rank() == 0) break;
    }
    if (!best) {
      std::ostringstream message;
      message << "drop region too small for " << objects.size() << " objects: placed " << done
              << " in stable poses, then found no place for '" << spec.name
              << "' whose lowest point rests within drop.height_range_m " << Format(limit)
              << " m of the table top in " << tries << " tries; " << RegionText(table, drop)
              << " (enlarge them or drop fewer objects)";
      throw std::runtime_error(message.str());
    }
    Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
    X_WC.linear() = R_WC;
    X_WC.translation() = best->c + Eigen::Vector3d(0.0, 0.0, drop.clearance_m);
    PlaceBody(object, X_WC);
    // The sweep stops at first touch, within Bullet's cast tolerance: make sure the released
    // pose overlaps nothing, raising it by millimetres if it does.
    for (int k = 0; k < 10; ++k) {
      TouchCallback touch;
      touch.query = &rigid;
      touch.m_collisionFilterGroup = btBroadphaseProxy::DefaultFilter;
      touch.m_collisionFilterMask =
          btBroadphaseProxy::DefaultFilter | btBroadphaseProxy::StaticFilter;
      w.world->contactTest(&rigid, touch);
      if (touch.touched.empty()) break;
      X_WC.translation().z() += 0.001;
      PlaceBody(object, X_WC);
    }
    spawned_stable_[o] = stable;
    spawned_stacked_[o] = !best->on_table;
    raise_top(object);
    ++done;
  }
}

bool World::OnTable(int object) const {
  const auto& body = *impl_->bodies[static_cast<std::size_t>(
      impl_->object_bodies[static_cast<std::size_t>(object)])];
  const Eigen::Vector3d c = ToEigen(body.rigid->getWorldTransform().getOrigin());
  return c.z() > scene_.table.height_m && scene_.table.Covers(c.x(), c.y());
}

void World::DropAndSettle(const std::vector<int>& objects, std::mt19937_64& rng) {
  std::vector<int> pending = objects;
  SettleReport total;
  Impl& w = *impl_;
  for (int rest_round = 0;; ++rest_round) {
    const bool may_redrop = rest_round < kRestRedropRounds;
    bool restless = false;  // objects still moving at the time-out were put back in `pending`
    for (int round = 0;; ++round) {
      if (scene_.drop.orientation == DropSpec::Orientation::kStable) {
        SpawnStable(pending, rng);
      } else {
        Spawn(pending, rng);
      }
      std::vector<int> moving;
      const SettleReport report = Settle(may_redrop ? &moving : nullptr);
      total.steps += report.steps;
      total.simulated_s += report.simulated_s;
      if (!moving.empty()) {
        pending = moving;
        total.rest_redrops += static_cast<int>(moving.size());
        restless = true;
        break;
      }
      pending.clear();
      total.off_table.clear();
      for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
        if (!OnTable(static_cast<int>(i))) {
          pending.push_back(static_cast<int>(i));
          total.off_table.push_back(scene_.objects[i].name);
        }
      }
      if (pending.empty()) break;
      std::string names;
      for (const std::string& name : total.off_table) names += (names.empty() ? "" : ", ") + name;
      if (scene_.drop.off_table == DropSpec::OffTable::kReject) {
        throw SettleError("objects left the table top: " + names +
                          " (the scene's drop.off_table is reject)");
      }
      if (round >= scene_.drop.max_redrops) {
        throw SettleError("objects still off the table top after " +
                          std::to_string(scene_.drop.max_redrops) + " redrops: " + names);
      }
      total.redrops += static_cast<int>(pending.size());
    }
    if (restless) continue;
    // A pile can rest on friction that its contacts' warm-started impulses hold, or creep below
    // the settle speeds: loaded afresh (no contacts, no impulses) it slips again. So the rest is
    // checked as a reload would see it: every contact is dropped and the objects are settled
    // again, until a pass moves no object by kResettleTolerance_m. A pile still creeping after
    // 3 passes has its worst creepers dropped again (kRestRedropRounds), else did not settle.
    std::vector<int> creepers;
    for (int pass = 0;; ++pass) {
      std::vector<Eigen::Vector3d> before;
      for (int b : w.object_bodies) {
        btRigidBody& rigid = *w.bodies[static_cast<std::size_t>(b)]->rigid;
        before.push_back(ToEigen(rigid.getWorldTransform().getOrigin()));
        rigid.setLinearVelocity(btVector3(0, 0, 0));
        rigid.setAngularVelocity(btVector3(0, 0, 0));
        rigid.activate(true);
        w.world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
            rigid.getBroadphaseHandle(), w.dispatcher.get());
      }
      std::vector<int> moving;
      const SettleReport report = Settle(may_redrop ? &moving : nullptr);
      total.steps += report.steps;
      total.simulated_s += report.simulated_s;
      if (!moving.empty()) {
        creepers = moving;
        break;
      }
      double moved = 0.0;
      int worst = -1;
      std::vector<double> moved_by(w.object_bodies.size(), 0.0);
      std::string creeping;
      for (std::size_t i = 0; i < w.object_bodies.size(); ++i) {
        const btRigidBody& rigid = *w.bodies[static_cast<std::size_t>(w.object_bodies[i])]->rigid;
        const double d = (ToEigen(rigid.getWorldTransform().getOrigin()) - before[i]).norm();
        moved_by[i] = d;
        if (d > moved) {
          moved = d;
          worst = static_cast<int>(i);
        }
        if (d >= kResettleTolerance_m) {
          creeping += (creeping.empty() ? "" : ", ") + scene_.objects[i].name + " (" +
                      Format(1e3 * d) + " mm)";
        }
      }
      if (moved < kResettleTolerance_m) break;
      if (pass == 2) {
        if (!may_redrop) {
          throw SettleError("scene did not settle: still creeping after its contacts were reset " +
                            std::string("3 times: ") + creeping + " in the last " +
                            Format(report.simulated_s) + " s");
        }
        for (std::size_t i = 0; i < moved_by.size(); ++i) {
          if (moved_by[i] >= kRedropCreep_m) creepers.push_back(static_cast<int>(i));
        }
        if (creepers.empty()) creepers.push_back(worst);
        break;
      }
    }
    if (creepers.empty()) break;
    pending = creepers;
    total.rest_redrops += static_cast<int>(creepers.size());
  }
  for (int object : objects) {
    const auto o = static_cast<std::size_t>(object);
    total.stacked += spawned_stacked_[o] ? 1 : 0;
    if (!spawned_stable_[o]) continue;
    const Eigen::Matrix3d R_WC =
        ToEigen(impl_->bodies[static_cast<std::size_t>(impl_->object_bodies[o])]
                    ->rigid->getWorldTransform())
            .linear();
    const Eigen::Vector3d up_then = spawn_R_WC_[o].transpose() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up_now = R_WC.transpose() * Eigen::Vector3d::UnitZ();
    if (std::acos(std::clamp(up_then.dot(up_now), -1.0, 1.0)) > kTiltedAngle_rad) ++total.tilted;
  }
  build_report_ = total;
}

SettleReport World::Settle() { return Settle(nullptr); }

SettleReport World::Settle(std::vector<int>* still_moving) {
  Impl& w = *impl_;
  const double dt = 1.0 / options_.step_hz;
  const int max_steps = static_cast<int>(std::ceil(options_.settle_timeout_s * options_.step_hz));
  const int window =
      std::max(1, static_cast<int>(std::ceil(options_.settle_window_s * options_.step_hz)));
  SettleReport report;
  int calm_steps = 0;
  auto calm = [&](const btRigidBody& rigid) {
    return !rigid.isActive() || (rigid.getLinearVelocity().length() < options_.settle_linear_mps &&
                                 rigid.getAngularVelocity().length() < options_.settle_angular_rps);
  };
  while (true) {
    bool all_calm = true;
    for (int b : w.object_bodies)
      all_calm = all_calm && calm(*w.bodies[static_cast<std::size_t>(b)]->rigid);
    calm_steps = all_calm ? calm_steps + 1 : 0;
    if (calm_steps > window || w.object_bodies.empty()) break;
    if (report.steps >= max_steps) {
      if (still_moving != nullptr) {
        for (std::size_t i = 0; i < w.object_bodies.size(); ++i) {
          if (!calm(*w.bodies[static_cast<std::size_t>(w.object_bodies[i])]->rigid)) {
            still_moving->push_back(static_cast<int>(i));
          }
        }
        if (still_moving->empty()) {  // calm, but not for a whole window: all of them
          for (std::size_t i = 0; i < w.object_bodies.size(); ++i) {
            still_moving->push_back(static_cast<int>(i));
          }
        }
        break;
      }
      std::string moving;
      for (std::size_t i = 0; i < w.object_bodies.size(); ++i) {
        const btRigidBody& rigid = *w.bodies[static_cast<std::size_t>(w.object_bodies[i])]->rigid;
        if (calm(rigid)) continue;
        moving += (moving.empty() ? "" : ", ") + scene_.objects[i].name + " (" +
                  Format(rigid.getLinearVelocity().length()) + " m/s, " +
                  Format(rigid.getAngularVelocity().length()) + " rad/s)";
      }
      throw SettleError("scene did not settle within " + Format(options_.settle_timeout_s) +
                        " s of simulated time; still moving: " +
                        (moving.empty() ? std::string("none (not calm long enough)") : moving));
    }
    w.world->stepSimulation(btScalar(dt), 0, btScalar(dt));
    ++w.steps;
    ++report.steps;
  }
  report.simulated_s = report.steps * dt;
  w.time_s = w.steps * dt;
  return report;
}

void World::Step(double seconds) {
  Impl& w = *impl_;
  const double dt = 1.0 / options_.step_hz;
  const int steps = static_cast<int>(std::ceil(seconds * options_.step_hz - 1e-9));
  for (int i = 0; i < steps; ++i) {
    w.world->stepSimulation(btScalar(dt), 0, btScalar(dt));
    ++w.steps;
  }
  w.time_s = w.steps * dt;
}

double World::time_s() const { return impl_->time_s; }

bool World::AtRest() const {
  for (int b : impl_->object_bodies) {
    const btRigidBody& rigid = *impl_->bodies[static_cast<std::size_t>(b)]->rigid;
    if (rigid.isActive() && (rigid.getLinearVelocity().length() >= options_.settle_linear_mps ||
                             rigid.getAngularVelocity().length() >= options_.settle_angular_rps)) {
      return false;
    }
  }
  return true;
}

WorldGeometry World::Geometry() const {
  WorldGeometry geometry;
  for (const auto& body : impl_->bodies) {
    BodyGeometry g = body->geometry;
    if (g.kind == BodyKind::kObject) g.X_WB = impl_->BodyPose(*body);
    if (g.kind == BodyKind::kTable) g.X_WB = Eigen::Isometry3d::Identity();
    geometry.bodies.push_back(std::move(g));
  }
  return geometry;
}

std::vector<ObjectState> World::Objects() const {
  std::vector<ObjectState> out;
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    const auto& body = *impl_->bodies[static_cast<std::size_t>(impl_->object_bodies[i])];
    out.push_back({scene_.objects[i].name, scene_.objects[i].class_name, impl_->BodyPose(body),
                   OnTable(static_cast<int>(i))});
  }
  return out;
}

Scene World::SettledScene() const {
  Scene scene = scene_;
  const std::vector<ObjectState> objects = Objects();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    scene.objects[i].X_WO = objects[i].X_WO;
    scene.objects[i].drop_xy_m.reset();
  }
  scene.start_view = view_;
  return scene;
}

Eigen::Isometry3d World::LaserPose(const planner::ViewPose& view, double tilt_rad) const {
  return sim::LaserPose(*pr2_, ring_radius_m_, view, tilt_rad);
}

std::vector<std::string> World::RobotCollisions(const planner::ViewPose& view) const {
  Impl& w = *impl_;
  w.PlaceRobot(*pr2_, ring_radius_m_, view);
  const std::set<int> touched = w.RobotTouches();
  w.PlaceRobot(*pr2_, ring_radius_m_, view_);
  std::vector<std::string> names;
  for (int b : touched) names.push_back(w.bodies[static_cast<std::size_t>(b)]->geometry.name);
  return names;
}

std::vector<std::string> World::PlaceRobotAt(const planner::ViewPose& view) {
  std::vector<std::string> hit = RobotCollisions(view);
  if (!hit.empty()) return hit;
  view_ = {planner::WrapAngle(view.base_angle_rad), view.torso_m};
  impl_->PlaceRobot(*pr2_, ring_radius_m_, view_);
  return hit;
}

MoveResult World::CheckMove(const planner::ViewPose& target) const {
  MoveResult result;
  const double h_min = pr2_->torso_min_m();
  const double h_max = pr2_->torso_max_m();
  if (!std::isfinite(target.base_angle_rad) || !std::isfinite(target.torso_m)) {
    result.reason = "the target view is not finite";
    return result;
  }
  if (target.torso_m < h_min || target.torso_m > h_max) {
    result.reason = "torso height " + Format(target.torso_m) + " m lies outside [" + Format(h_min) +
                    ", " + Format(h_max) + "]";
    return result;
  }
  const MotionLimits& limits = options_.motion;
  const double torso_speed =
      limits.torso_speed_mps > 0 ? limits.torso_speed_mps : pr2_->torso_speed_mps();
  const double d_theta = planner::AngleDifference(target.base_angle_rad, view_.base_angle_rad);
  const double d_h = target.torso_m - view_.torso_m;
  result.arc_m = ring_radius_m_ * std::abs(d_theta);
  const int samples = std::max({1, static_cast<int>(std::ceil(result.arc_m / limits.check_step_m)),
                                static_cast<int>(std::ceil(std::abs(d_h) / limits.check_step_m))});
  Impl& w = *impl_;
  for (int i = 1; i <= samples; ++i) {
    const double s = static_cast<double>(i) / samples;
    const planner::ViewPose at{view_.base_angle_rad + s * d_theta, view_.torso_m + s * d_h};
    w.PlaceRobot(*pr2_, ring_radius_m_, at);
    const std::set<int> touched = w.RobotTouches();
    if (!touched.empty()) {
      w.PlaceRobot(*pr2_, ring_radius_m_, view_);
      std::string names;
      for (int b : touched)
        names += (names.empty() ? "" : ", ") + w.bodies[static_cast<std::size_t>(b)]->geometry.name;
      result.reason = "the robot would collide with " + names + " at base angle " +
                      Format(planner::WrapAngle(at.base_angle_rad)) + " rad, torso " +
                      Format(at.torso_m) + " m";
      result.arc_m = 0.0;
      return result;
    }
  }
  w.PlaceRobot(*pr2_, ring_radius_m_, view_);
  result.ok = true;
  result.duration_s =
      std::max({result.arc_m / limits.base_speed_mps, std::abs(d_theta) / limits.base_yaw_rate_rps,
                torso_speed > 0 ? std::abs(d_h) / torso_speed : 0.0});
  return result;
}

MoveResult World::MoveTo(const planner::ViewPose& target) {
  MoveResult result = CheckMove(target);
  if (!result.ok) return result;
  view_ = {planner::WrapAngle(target.base_angle_rad), target.torso_m};
  impl_->PlaceRobot(*pr2_, ring_radius_m_, view_);
  return result;
}

}  // namespace vantage::sim
