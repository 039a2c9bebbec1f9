#pragma once
/// @file
/// The physical world of one episode, on Bullet: the floor, a table, the PR2 as kinematic
/// bodies placed by forward kinematics, and the objects as dynamic rigid bodies (convex hulls or
/// convex decomposition pieces, 1 mm collision margin). The world is built from a scene and
/// rebuilt per episode, never reset. Stepping is at a fixed rate (240 Hz by default); the same
/// scene and options give bitwise-identical states on every run.
///
/// Frames: W (z up, origin on the floor under the table centre), B the robot's base_footprint,
/// L the laser (laser_tilt_link), O an object. The robot stands on a circle of radius R about
/// the table centre, facing it: at base angle θ, p_WB = R (cos θ, sin θ, 0) and the base x axis
/// points at the centre (yaw θ + π).

#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/core/scan.h"
#include "sim/core/world_geometry.h"
#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene.h"

namespace vantage::sim {

/// Speeds of the base along the ring and of the torso. The torso speed defaults to the URDF's
/// torso_lift_joint velocity limit (0.013 m/s); the base figures are typical PR2 navigation
/// limits (assumed, not from the facts sheet).
struct MotionLimits {
  double base_speed_mps = 0.5;     ///< along the arc
  double base_yaw_rate_rps = 1.0;  ///< the base turns by Δθ while driving the arc
  double torso_speed_mps = 0.0;    ///< 0: the URDF limit
  double check_step_m = 0.01;      ///< spacing of the collision checks along the path (m of arc)
};

/// Physics settings, each chosen on purpose (see README "Simulated world").
struct WorldOptions {
  double step_hz = 240.0;
  double friction = 0.6;  ///< objects; the table 0.6, the floor 0.8
  /// m (Bullet rolling and spinning friction): stops cylinders rolling forever and damps the
  /// rocking of objects resting on small faces (a pot on its side, on rim and handle). Measured
  /// over 40 drops of 10 kitchen objects on a 0.8 m table: 0.002 settled in 225 steps on
  /// average, 0.005 in 120; 0.01 in 110, but it would hold an object tipped 1 cm past its edge.
  double rolling_friction = 0.005;
  double restitution = 0.0;
  double hull_margin_m = 0.001;  ///< Bullet's default 0.04 m floats objects visibly
  /// Hulls are reduced to this many support points, plus up to 8 vertices of each face the
  /// class rests on in a stable pose (without them a mug on its side loses its resting
  /// triangle and rolls). 24 and 32 were no faster in settling kitchen drops (measured).
  int max_hull_vertices = 48;
  /// Dynamics shape of objects: false, one convex hull of the mesh (fast; concave classes such
  /// as bowls become solid); true, the class's convex decomposition pieces (when it has them).
  bool use_decomposition = false;
  double linear_damping = 0.05;
  double angular_damping = 0.1;
  /// Settled: every object's speed below these for `settle_window_s` (or asleep in Bullet);
  /// the settle loop stops at the first step where that holds. 0.15 s (was 0.3) took the mean
  /// settle of those drops from 120 to 80 steps; the reloaded scenes still stay put.
  double settle_linear_mps = 0.005;
  double settle_angular_rps = 0.05;
  double settle_window_s = 0.15;
  double settle_timeout_s = 10.0;  ///< simulated seconds before "did not settle"
  /// Bullet's own sleeping thresholds (its defaults 0.8 m/s and 1 rad/s freeze small objects
  /// mid-motion); set below the settle thresholds so bodies sleep only once truly at rest.
  double sleep_linear_mps = 0.003;
  double sleep_angular_rps = 0.03;
  int solver_iterations = 10;
  /// Contact generation between convex hulls: with Bullet's default (0) a contact gains one
  /// point per step, so a reloaded leaning object slips before its manifold fills (measured:
  /// up to 30 mm in the first second); 3 perturbed queries give the full manifold at once.
  int multipoint_iterations = 3;
  /// Polyhedral clipping for hull contacts (face contacts in one step, more work per pair).
  bool polyhedral_contacts = true;
  MotionLimits motion;
};

/// What the settle loop did.
struct SettleReport {
  int steps = 0;
  double simulated_s = 0.0;
  int redrops = 0;                     ///< objects dropped again after leaving the table
  std::vector<std::string> off_table;  ///< objects that left the table top (last attempt)
  /// Dropped objects spawned in a stable pose (DropSpec::kStable) that came to rest in
  /// another orientation: world up, seen in O, turned by more than 10° (toppled, or resting
  /// tilted on another object).
  int tilted = 0;
  int stacked = 0;  ///< dropped objects spawned on another object rather than on the table
  /// Objects dropped again because they would not come to rest (still moving at the settle
  /// time-out, or creeping after the contact resets), up to 4 rounds before "did not settle".
  int rest_redrops = 0;
};

/// A drop that did not come to rest: it "did not settle" within the time-out, or objects left
/// the table top (reject policy, or redrops exhausted). Scene generators redraw on it; other
/// bad input throws plain std::runtime_error.
class SettleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The result of a move request.
struct MoveResult {
  bool ok = false;
  double duration_s = 0.0;  ///< simulated duration of the move (0 when refused)
  double arc_m = 0.0;       ///< distance the base centre travels
  std::string reason;       ///< why it was refused (empty when ok)
};

/// The state of one object.
struct ObjectState {
  std::string name;
  std::string class_name;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  bool on_table = true;
};

/// Default ring radius for a table: its circumradius + half the base (0.334 m) + 0.05 m.
double DefaultRingRadius(const TableSpec& table);

/// X_WB of the base at base angle θ on a ring of radius R about the table centre (W origin).
Eigen::Isometry3d BasePose(double ring_radius_m, double base_angle_rad);

/// X_WL of the laser for a view pose and tilt angle: BasePose(R, θ) · pr2.X_BL(h, tilt).
/// @throws std::invalid_argument when the torso height or tilt is outside the joint limits.
Eigen::Isometry3d LaserPose(const Pr2Model& pr2, double ring_radius_m,
                            const planner::ViewPose& view, double tilt_rad);

class World {
 public:
  /// Builds the world of a scene: floor, table, the robot at the scene's start view, every
  /// object with a pose placed there (at rest), and every object with a drop spec spawned
  /// without overlap as DropSpec says (by default in a stable pose, released just above its
  /// support; or at a random orientation and height), seeded by the scene's seed, then stepped
  /// until all settle; then every contact is reset and the objects settled again until
  /// nothing creeps (as a reload would start). Objects that leave the table top are dropped
  /// again (up to `max_redrops` rounds) or rejected, as the scene says. `pr2` must outlive the
  /// world.
  /// @throws SettleError: a scene that does not settle within the time-out ("did not
  ///         settle"), or still creeps after 3 contact resets; objects off the table (reject
  ///         policy, or redrops exhausted).
  /// @throws std::runtime_error: unknown object class; a drop region too small for the
  ///         objects; a start view whose robot would collide with the table or an object.
  static World Build(const Scene& scene, const ObjectCatalog& catalog, const Pr2Model& pr2,
                     const WorldOptions& options = {});

  World(World&&) noexcept;
  World& operator=(World&&) = delete;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World();

  /// Every body (floor, table, objects, robot links with geometry) with its mesh and X_WB, in
  /// creation order; ids are stable for the world's life. Robot links are BodyKind::kRobot,
  /// placed at the current view with the laser at tilt 0.
  WorldGeometry Geometry() const;

  /// The objects' current poses, in scene order.
  std::vector<ObjectState> Objects() const;
  /// The scene with every object's pose replaced by its current one (drop specs removed) and
  /// the robot's start view set to the current view.
  Scene SettledScene() const;

  /// Advances the dynamics by whole steps covering `seconds` (rounded up).
  void Step(double seconds);
  /// Steps until every object has settled. @throws std::runtime_error "did not settle" naming
  /// the objects still moving, after options.settle_timeout_s simulated seconds.
  SettleReport Settle();
  /// Whether every object is asleep or below the settle speed thresholds right now.
  bool AtRest() const;

  const planner::ViewPose& view() const { return view_; }
  double ring_radius_m() const { return ring_radius_m_; }
  double time_s() const;
  const Pr2Model& pr2() const { return *pr2_; }
  const WorldOptions& options() const { return options_; }
  const Scene& scene() const { return scene_; }

  /// X_WL of the laser at view `view` and tilt `tilt_rad` (the robot need not stand there).
  Eigen::Isometry3d LaserPose(const planner::ViewPose& view, double tilt_rad) const;

  /// Checks the move from the current view to `target` along the ring arc (the shorter way)
  /// with the torso moving at the same time, at MotionLimits speeds; does not move.
  MoveResult CheckMove(const planner::ViewPose& target) const;
  /// As CheckMove, and when the move is possible places the robot at `target`.
  MoveResult MoveTo(const planner::ViewPose& target);

  /// Names of the bodies the robot at `view` would touch (table, objects), empty when free.
  /// Not thread-safe with other calls on the same world (it poses the robot bodies in turn).
  std::vector<std::string> RobotCollisions(const planner::ViewPose& view) const;
  /// Places the robot at `view` at once, without driving there (scene generation trying other
  /// start views of a settled draw), when it touches nothing there; otherwise it stays where it
  /// was. Returns the bodies it would touch at `view` (RobotCollisions), empty when it moved.
  std::vector<std::string> PlaceRobotAt(const planner::ViewPose& view);

  /// What the drop and settle of World::Build did (all zero when nothing was dropped).
  const SettleReport& build_report() const { return build_report_; }

  struct Impl;  ///< Bullet objects and their owners (world.cc)

 private:
  explicit World(std::unique_ptr<Impl> impl);
  void AddObject(int object, const CatalogObject& model, const Eigen::Isometry3d& X_WO);
  void Spawn(const std::vector<int>& objects, std::mt19937_64& rng);
  void SpawnStable(const std::vector<int>& objects, std::mt19937_64& rng);
  void PlaceBody(int object, const Eigen::Isometry3d& X_WC);
  void DropAndSettle(const std::vector<int>& objects, std::mt19937_64& rng);
  // Settle(), but at the time-out lists the objects still moving in `still_moving` (when not
  // null) and returns instead of throwing.
  SettleReport Settle(std::vector<int>* still_moving);
  bool OnTable(int object) const;

  std::unique_ptr<Impl> impl_;
  const Pr2Model* pr2_ = nullptr;
  WorldOptions options_;
  Scene scene_;
  planner::ViewPose view_;
  double ring_radius_m_ = 0.0;
  SettleReport build_report_;
  std::vector<double> object_radius_m_;  // bounding-sphere radius about the centre of mass
  std::vector<std::vector<planner::StablePose>> object_stable_poses_;  // per object, its class's
  std::vector<Eigen::Matrix3d> spawn_R_WC_;  // per object: orientation at its last spawn
  std::vector<bool> spawned_stable_;         // per object: last spawned in a stable pose
  std::vector<bool> spawned_stacked_;        // per object: last spawned on another object
};

}  // namespace vantage::sim
