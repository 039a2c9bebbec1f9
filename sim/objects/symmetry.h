#pragma once
/// @file
/// Symmetry detection on sampled surfaces: is a shape invariant under rotation about some axis
/// (a body of revolution, or n-fold), and which of its points are (the per-point labels).

#include <Eigen/Geometry>
#include <vector>

#include "common/point_grid.h"
#include "planner/objects/object_database.h"
#include "sim/objects/mesh_tools.h"

namespace vantage::sim {

/// An axis through `point_O` along unit `axis_O`.
struct Axis {
  Eigen::Vector3d axis_O = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d point_O = Eigen::Vector3d::Zero();
};

/// The axis along `direction` that best centres the points' cross-sections: per slice along the
/// direction the points lie on circles about the axis (a least-squares circle centre shared by
/// all slices, refit twice without the points farthest from their slice's radius), then refined
/// on the outline (per 5° sector the point farthest from the axis; a circle fit to them, sectors
/// that stand out such as a handle's dropped), which a flat shape's slices pin down poorly.
Axis FitRevolutionAxis(const std::vector<Eigen::Vector3d>& points_O,
                       const Eigen::Vector3d& direction);

/// The rotations a body of revolution is tested with, deg: each at least 8° away from every
/// multiple of 360°/n for n = 2 … 8 (so an n-fold shape fails the test).
inline constexpr double kRevolutionTestAngles_deg[] = {23.0, 81.0, 112.0, 167.0, 248.0, 337.0};
/// The highest n-fold order DetectSymmetry tries.
inline constexpr int kMaxNFoldOrder = 8;
/// Share of invariant points that makes a revolution certain (no n-fold test needed).
inline constexpr double kClearRevolutionFraction = 0.9;
/// Share of invariant points an n-fold symmetry needs.
inline constexpr double kNFoldFraction = 0.9;

/// Whether each point stays on the surface (within `tol_m` of a point of `surface`) when
/// rotated about `axis`: for a revolution (order 0), by each of kRevolutionTestAngles_deg (at
/// most one may miss); for order n ≥ 2, by every multiple of 2π/n.
std::vector<bool> InvariantPoints(const std::vector<Eigen::Vector3d>& points_O,
                                  const common::PointGrid& surface, const Axis& axis, int order,
                                  double tol_m);

/// Replaces each flag by the majority among the points within `radius_m` (itself included):
/// a point's neighbourhood, not the point alone, decides its label.
std::vector<bool> SmoothFlags(const std::vector<Eigen::Vector3d>& points_O,
                              const std::vector<bool>& flags, double radius_m);

/// What `DetectSymmetry` found.
struct DetectedSymmetry {
  planner::SymmetryType type = planner::SymmetryType::kNone;
  Axis axis;
  int order = 0;                    ///< n for kNFold
  double invariant_fraction = 0.0;  ///< share of the points invariant under the chosen motion
  /// kRevolution: the points not invariant under revolution repeat `rest_order`-fold about the
  /// same axis (two side handles: 2), or 0 when they do not (one handle).
  int rest_order = 0;
};

/// Tests candidate axes (the z axis and the three principal axes of the points, each centred by
/// FitRevolutionAxis):
/// - revolution, when at least kClearRevolutionFraction of the points are invariant;
/// - else n-fold with the largest n = 8 … 2 under which kNFoldFraction of the points are
///   invariant, when that explains at least 5% more points than revolution does (a box: 4-fold
///   if square, else 2-fold);
/// - else revolution, when at least `min_revolution_fraction` are invariant (a mug);
/// - else that n-fold symmetry if any, else none.
/// For a revolution, `rest_order` says whether the remaining points repeat n-fold (80% of them
/// invariant).
DetectedSymmetry DetectSymmetry(const std::vector<Eigen::Vector3d>& points_O,
                                const common::PointGrid& surface, double tol_m,
                                double min_revolution_fraction = 0.6);

}  // namespace vantage::sim
