#pragma once
/// @file
/// Turning an object model (closed part meshes in O, their convex pieces and symmetry labels)
/// into a database entry: template cloud, stable poses checked in Bullet, grasps checked against
/// the mesh, and the files of `assets/objects/<class>/`. Also the sim-side loaders for an
/// entry's mesh and convex decomposition.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/objects/object_database.h"
#include "sim/core/triangle_mesh.h"

namespace vantage::sim {

/// One closed shell of an object (a body of revolution, a handle). Shells may interpenetrate
/// (a handle's ends sit inside the body's wall); surface points inside another shell are not
/// part of the object's surface and are dropped from samples.
struct ObjectPart {
  std::string name;                         ///< "body", "handle", ...
  TriangleMesh mesh;                        ///< closed, outward-wound, in O
  std::vector<TriangleMesh> convex_pieces;  ///< convex hulls covering the part, in O
  int label = 0;                            ///< symmetry label of its points (generated models)
};

/// An object model in its frame O (z up, origin at the centre of the resting face), before
/// sampling and analysis.
struct ObjectModel {
  std::string name;
  std::string description;  ///< one line: what it is
  std::string source;       ///< where the dimensions (or the mesh) come from
  double mass_kg = 0.0;
  std::vector<ObjectPart> parts;
  std::vector<planner::SymmetryDef> symmetries;
  /// Labels surface points; when empty, a point takes its part's `label`.
  std::function<int(const Eigen::Vector3d& p_O, const Eigen::Vector3d& n_O)> labeler;
};

/// Knobs of the analysis, all in one place (defaults are the ones the committed assets use).
struct EntryOptions {
  int template_points = 3000;          ///< aimed-for template cloud size (even spacing)
  double dense_spacing_m = 0.0025;     ///< spacing of the dense sample used for collision checks
  int max_grasps = 24;                 ///< grasps kept (spread out by farthest-point selection)
  double min_pose_probability = 0.01;  ///< stable poses rarer than this are dropped
  int drop_directions = 4096;          ///< directions of the quasi-static drop estimate
  /// A grasp is usable in a stable pose when the open gripper, at the grasp and along this much
  /// of its straight approach, stays at least `table_clearance_m` above the table plane.
  double grasp_approach_m = 0.10;
  double table_clearance_m = 0.0;
  /// A stable pose in which fewer of the `max_grasps` spread-out grasps are usable gets up to
  /// this many more, appended (g24, g25, ...), chosen among the grasps usable in it.
  int min_usable_grasps = 4;
  bool verbose = false;  ///< print a line per dropped pose or rejected item
};

/// A finished entry, in memory.
struct DatabaseEntry {
  ObjectModel model;
  TriangleMesh mesh;  ///< all parts merged (closed shells), in O
  Eigen::Vector3d com_O = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();
  planner::TemplateCloud cloud;
  std::vector<planner::StablePose> stable_poses;
  std::vector<planner::Grasp> grasps;
  double grasp_approach_m = 0.0;   ///< the approach length the usable-grasp check used
  std::vector<std::string> notes;  ///< what the analysis dropped, for the user
};

/// Samples, labels and analyses a model. Deterministic: the seed comes from the model's name.
/// @throws std::runtime_error naming the model and part when a part is not a closed manifold,
///         or no stable pose survives the Bullet check.
DatabaseEntry BuildDatabaseEntry(ObjectModel model, const EntryOptions& options = {});

/// Writes `<class_dir>/object.yaml`, `mesh.obj`, `convex/piece_NN.obj` and `template.pcd`
/// (each through a temporary file renamed into place). Removes stale `convex/piece_*.obj`.
void WriteDatabaseEntry(const DatabaseEntry& entry, const std::filesystem::path& class_dir);

/// A class name (the folder under the database): non-empty, lower-case letters, digits, '_'
/// and '-'.
bool IsClassName(std::string_view name);

/// Writes the entry as `<db_dir>/<name>/` without leaving a half-written class behind: the
/// files go to a staging folder `<db_dir>/.staging-<name>/<name>/`, are read back through
/// planner::LoadObjectClass (the one loader), and only then replace any previous
/// `<db_dir>/<name>/`. On failure the staging folder is removed and the previous class (if any)
/// is untouched. Returns the class folder. @throws std::runtime_error naming the folder.
std::filesystem::path InstallDatabaseEntry(const DatabaseEntry& entry,
                                           const std::filesystem::path& db_dir);

/// The class's watertight mesh, loaded (assimp) and checked closed and manifold.
/// @throws std::runtime_error naming the file and the field "mesh".
TriangleMesh LoadObjectMesh(const planner::ObjectClass& object_class);

/// The class's convex pieces, loaded (assimp), in O.
/// @throws std::runtime_error naming the file and the field "decomposition".
std::vector<TriangleMesh> LoadConvexPieces(const planner::ObjectClass& object_class);

}  // namespace vantage::sim
