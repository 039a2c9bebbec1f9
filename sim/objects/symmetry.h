#pragma once
/// @file
/// Symmetry detection on sampled surfaces: is a shape invariant under rotation about some axis
/// (a body of revolution, or n-fold), and which of its points are (the per-point labels).

#include <Eigen/Geometry>
#include <vector>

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
/// all slices, refit twice without the points farthest from their slice's radius).
Axis FitRevolutionAxis(const std::vector<Eigen::Vector3d>& points_O,
                       const Eigen::Vector3d& direction);

/// Whether each point stays on the surface (within `tol_m` of a point of `surface`) when
/// rotated about `axis`: for a revolution, by each of 5 angles 60°…300° (at most one may miss);
/// for order n ≥ 2, by every multiple of 2π/n.
std::vector<bool> InvariantPoints(const std::vector<Eigen::Vector3d>& points_O,
                                  const PointGrid& surface, const Axis& axis, int order,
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
};

/// Tests candidate axes (the z axis and the three principal axes of the points, each centred by
/// FitRevolutionAxis) for revolution (invariant fraction ≥ `min_revolution_fraction` of the
/// points) and then for n-fold symmetry, n = 8 … 2 (fraction ≥ 0.9).
DetectedSymmetry DetectSymmetry(const std::vector<Eigen::Vector3d>& points_O,
                                const PointGrid& surface, double tol_m,
                                double min_revolution_fraction = 0.6);

}  // namespace vantage::sim
