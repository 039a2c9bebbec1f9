#pragma once
/// @file
/// Antipodal grasps for the PR2 gripper, generated on and checked against an object's mesh.
///
/// The gripper in its tool frame G (+x approach, ±y closing, see object_database.h), as boxes
/// taken from the PR2 model (../shared/reference/pr2_facts.md §8, palm frame → G is x − 0.18):
/// - palm: x [−0.151, −0.055], y ±0.050, z ±0.024;
/// - proximal finger links (conservatively one box between and around them):
///   x [−0.112, −0.038], |y| ≤ opening/2 + 0.02, z ±0.028;
/// - fingertip pads: x [−0.038, 0.019], y from ±opening/2 outwards 0.015, z ±0.011.

#include <functional>
#include <string>
#include <vector>

#include "common/point_grid.h"
#include "planner/objects/object_database.h"
#include "sim/core/triangle_mesh.h"
#include "sim/objects/mesh_tools.h"

namespace vantage::sim {

/// The gripper boxes, in G, for a given finger gap.
struct GripperBox {
  std::string name;
  Eigen::Vector3d lo, hi;
};
std::vector<GripperBox> GripperBoxes(double opening_m);

/// The pads' extent along x and z in G (the region that closes on the object).
inline constexpr double kPadXMin_m = -0.038;
inline constexpr double kPadXMax_m = 0.019;
inline constexpr double kPadHalfHeight_m = 0.011;

struct GraspOptions {
  int max_grasps = 24;
  double friction_cone_rad = 20.0 * 3.14159265358979323846 / 180.0;  ///< μ ≈ 0.36
  double clearance_m = 0.004;        ///< free gap each side between open finger and object
  double extra_opening_m = 0.02;     ///< opening = min(0.09, width + this)
  int approach_angles = 8;           ///< approach directions tried around the closing axis
  double contact_spacing_m = 0.008;  ///< spacing of candidate contact points
  /// How far behind the contact pair the tool frame may sit, along the approach (0: the
  /// contacts at the pads' middle; 0.012: near their tips, for rims and edges). The first depth
  /// that passes CheckGrasp is kept, or every passing one when `keep_every_depth`.
  std::vector<double> contact_depths_m = {0.0, 0.012};
  bool keep_every_depth = false;
};

/// The object as grasps see it: its surface (exact rays) and a dense sample of it (for the
/// gripper-box tests).
struct GraspTarget {
  const TriangleMesh* mesh = nullptr;
  const MeshRaycaster* rays = nullptr;
  const common::PointGrid* dense = nullptr;
  /// Whether a point on the merged mesh's surface is really on the object's surface (not a
  /// face of one shell buried inside another). Null: every surface point is.
  std::function<bool(const Eigen::Vector3d& p_O, std::uint32_t triangle)> on_surface;
};

/// Why `grasp` fails on the target, or "" when it holds: each pad, closing from ±opening/2,
/// meets the object before the middle, on a face whose normal lies within the friction cone of
/// the closing direction; the open gripper (palm, finger links, pads) touches nothing; nothing
/// stands between a pad and its contact; the opening is in (0, 0.09] m.
std::string CheckGrasp(const GraspTarget& target, const planner::Grasp& grasp,
                       const GraspOptions& options = {});

/// How far the open gripper (palm, finger links, pads) stays above the plane z = 0 of a frame P
/// when the object rests at X_PO and the gripper is at X_PG = X_PO · X_OG or anywhere along the
/// last `approach_m` of its straight approach (retracted along −x of G), m; negative when it
/// cuts the plane. Heights are linear along the approach, so the box corners at its two ends
/// bound it. The pads' closing motion stays inside the boxes of the open pads.
double GripperClearanceAbovePlane(const planner::Grasp& grasp, const Eigen::Isometry3d& X_PO,
                                  double approach_m);

/// A grasp that passed CheckGrasp, with how well its contact normals align with the closing
/// direction (cosine, the worse of the two).
struct FoundGrasp {
  planner::Grasp grasp;
  double alignment = 0.0;
};

/// Every antipodal grasp from contact candidates (points with outward normals): for each, the
/// ray into the object finds opposite faces within the gripper's reach; each pair is tried with
/// `approach_angles` approach directions and kept when CheckGrasp passes. Unnamed.
std::vector<FoundGrasp> FindGrasps(const GraspTarget& target,
                                   const std::vector<SurfacePoint>& contacts,
                                   const GraspOptions& options = {});

/// Up to `count` of `found`, spread out by farthest-point order (position plus 5 cm per radian
/// of approach direction): from the best-aligned one, or, when `chosen_before` is not empty,
/// from the one farthest from those (which are not repeated). Names are left as found.
std::vector<planner::Grasp> SpreadGrasps(const std::vector<FoundGrasp>& found, int count,
                                         const std::vector<planner::Grasp>& chosen_before = {});

/// Antipodal grasps from contact candidates (points with outward normals): for each, the ray
/// into the object finds opposite faces within the gripper's reach; each pair is tried with
/// `approach_angles` approach directions and kept when CheckGrasp passes (FindGrasps); then up
/// to `max_grasps` are chosen spread out (SpreadGrasps) and named g00, g01, ...
std::vector<planner::Grasp> GenerateGrasps(const GraspTarget& target,
                                           const std::vector<SurfacePoint>& contacts,
                                           const GraspOptions& options = {});

}  // namespace vantage::sim
