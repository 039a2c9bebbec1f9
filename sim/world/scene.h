#pragma once
/// @file
/// A scene: the table, the objects (each with a resting pose, or a drop spec to be dropped and
/// settled), the target object, the robot's start view and the seed. Read from and written to
/// YAML (format below); World::Build (sim/world/world.h) turns a scene into a Bullet world.
///
/// ```yaml
/// format_version: 1
/// seed: 7                          # seeds the drop (positions, orientations, redrops)
/// table:
///   shape: round                   # round | rectangular
///   radius_m: 0.5                  # round
///   size_m: [1.2, 0.8]             # rectangular: x and y extents
///   height_m: 0.75                 # top surface above the floor
///   thickness_m: 0.04
/// robot:
///   start_view: {base_angle_rad: 0.0, torso_m: 0.1}
///   ring_radius_m: 0.93            # optional; default: the table's circumradius + 0.384 m
/// drop:                            # optional; how objects without a pose are dropped
///   orientation: stable            # stable | random (see DropSpec)
///   region_radius_m: 0.3           # round: disk of spawn centres (default radius − 0.15)
///   region_size_m: [0.8, 0.5]      # rectangular: spawn rectangle (default size − 0.3)
///   clearance_m: 0.002             # stable: gap above the support when released
///   height_m: 0.05                 # random: lowest gap between an object and the table top
///   height_range_m: 0.3            # random: spawn heights spread over this range above that;
///                                  # stable: how high a stacked object may rest (default 0.3)
///   off_table: redrop              # redrop | reject: objects that fall off the table top
///   max_redrops: 3
/// objects:
///   - name: mug_0                  # unique; default <class>_<index>
///     class: mug                   # a class of the object catalog
///     pose:                        # resting pose X_WO: position m, quaternion w x y z
///       position: [0.1, -0.05, 0.75]
///       quaternion_wxyz: [1, 0, 0, 0]
///   - class: box
///     drop: {}                     # dropped at a random place in the drop region
///   - class: box
///     drop: {xy_m: [0.0, 0.1]}     # dropped above this point, random orientation
/// target: mug_0                    # the object to recognise and grasp (optional)
/// ```
/// Unknown keys are errors (a typo must not pass silently).

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/scan.h"

namespace vantage::sim {

inline constexpr int kSceneFormatVersion = 1;

struct TableSpec {
  enum class Shape { kRound, kRectangular };
  Shape shape = Shape::kRound;
  double radius_m = 0.5;                               ///< kRound
  Eigen::Vector2d size_m = Eigen::Vector2d(1.2, 0.8);  ///< kRectangular: x, y extents
  double height_m = 0.75;                              ///< top surface z in W
  double thickness_m = 0.04;
  /// Radius of the smallest circle about the table centre holding the top.
  double CircumRadius() const;
  /// Whether the point (x, y) in W (table centred at the origin) lies over the top, at least
  /// `inset_m` inside its edge.
  bool Covers(double x_m, double y_m, double inset_m = 0.0) const;
};

struct DropSpec {
  /// How dropped objects are spawned.
  /// kStable (default): each in one of its class's stable poses (drawn by their probabilities)
  /// with a random yaw, at a random point of the region, lowered (a convex sweep) onto the
  /// table or whatever lies under it and released `clearance_m` above it. A point where it
  /// would rest on the table itself is preferred (up to 64 tries); failing that, the lowest
  /// resting place tried, as long as its lowest point stays within `height_range_m` (default
  /// 0.3 m) of the table top. Classes without stable poses take a random orientation.
  /// kRandom: a uniformly random orientation, a random height in
  /// [height_m, height_m + height_range_m] above the table plus the object's radius, spawned
  /// without bounding-sphere overlap: a free fall, slower to settle and not in stable poses.
  enum class Orientation { kStable, kRandom };
  Orientation orientation = Orientation::kStable;
  std::optional<double> region_radius_m;         ///< round tables; default radius − 0.15
  std::optional<Eigen::Vector2d> region_size_m;  ///< rectangular; default size − 0.3
  double clearance_m = 0.002;                    ///< kStable
  double height_m = 0.05;                        ///< kRandom
  /// kRandom: spawn heights spread over this range above `height_m`. Unset: 0.3 m, grown by
  /// 0.1 m steps (up to 3 m) while the objects do not fit; set: a hard limit.
  /// kStable: the highest an object's lowest point may rest above the table top (unset: 0.3).
  std::optional<double> height_range_m;
  enum class OffTable { kRedrop, kReject };
  OffTable off_table = OffTable::kRedrop;
  int max_redrops = 3;
};

struct SceneObject {
  std::string name;
  std::string class_name;
  /// The pose X_WO if given; without one the object is dropped.
  std::optional<Eigen::Isometry3d> X_WO;
  /// For dropped objects: a fixed (x, y) to drop above, else a random point of the region.
  std::optional<Eigen::Vector2d> drop_xy_m;
};

/// The most objects a scene may hold (a scene file's objects, or a random scene's count): a
/// 1 m table holds about 30 kitchen objects; beyond 100 a drop only piles them up.
inline constexpr int kMaxSceneObjects = 100;

/// Where a scene file may place an object's origin: |x|, |y| up to 20 m (the widest ring of
/// robot views) and z from the floor (0) up to 5 m.
inline constexpr double kWorldHalfWidth_m = 20.0;
inline constexpr double kWorldHeight_m = 5.0;

struct Scene {
  std::uint64_t seed = 0;
  TableSpec table;
  planner::ViewPose start_view;
  std::optional<double> ring_radius_m;
  DropSpec drop;
  std::vector<SceneObject> objects;
  std::string target;  ///< an object name, or empty
};

/// Parses scene YAML. `source` names the text in errors.
/// @throws std::runtime_error "source: field: what is wrong" for malformed YAML (with line),
///         unknown keys, wrong types or ranges, duplicate object names, a target naming no object.
Scene ParseScene(std::string_view yaml, std::string_view source = "<scene>");
/// Reads a scene file. @throws std::runtime_error as ParseScene, or naming a missing file.
Scene LoadScene(const std::filesystem::path& path);
/// The YAML text of a scene. Doubles are written with 17 significant digits, so
/// ParseScene(SceneToYaml(s)) gives back exactly the same numbers, except rotations, which
/// travel as quaternions and come back equal to within 1e-15. The same scene always gives
/// the same bytes.
std::string SceneToYaml(const Scene& scene);
/// Writes SceneToYaml(scene) atomically (temporary file, then rename).
/// @throws std::runtime_error naming the path when it cannot be written.
void SaveScene(const Scene& scene, const std::filesystem::path& path);

}  // namespace vantage::sim
