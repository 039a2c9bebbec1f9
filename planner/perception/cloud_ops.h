#pragma once
/// @file
/// Small point-cloud operations shared by segmentation, primitives and registration: voxel
/// filters, PCA normals, plane fits, 2D hulls. Pure functions over Eigen vectors, any frame.

#include <Eigen/Core>
#include <vector>

namespace vantage::planner::perception {

/// One point per occupied voxel of size `voxel_m`: the centroid of the voxel's points. The
/// output order is deterministic (sorted by voxel). voxel_m <= 0 returns the input.
/// Any finite coordinate is handled (points more than 2^52 voxels out share the edge voxel).
/// @throws std::invalid_argument when voxel_m is NaN or infinite.
std::vector<Eigen::Vector3d> VoxelCentroids(const std::vector<Eigen::Vector3d>& points,
                                            double voxel_m);

/// For each occupied voxel, the index of the input point nearest the voxel's centroid (a real
/// point, so per-point attributes such as normals and labels carry over). Sorted by voxel.
std::vector<int> VoxelRepresentatives(const std::vector<Eigen::Vector3d>& points, double voxel_m);

/// Unit normals by PCA of the neighbours within `radius_m` (the eigenvector of the smallest
/// eigenvalue), flipped to face `viewpoints[i]` (or viewpoints[0] when it has one entry). A
/// point with fewer than 3 neighbours gets the direction towards its viewpoint. When
/// `surface_variation` is given it receives λ0 / (λ0 + λ1 + λ2) per point (0 on a plane, up to
/// 1/3; high on creases), 0 for points with fewer than 3 neighbours. `threads` workers share
/// the points; the result does not depend on their number.
std::vector<Eigen::Vector3d> EstimateNormals(const std::vector<Eigen::Vector3d>& points,
                                             double radius_m,
                                             const std::vector<Eigen::Vector3d>& viewpoints,
                                             std::vector<double>* surface_variation = nullptr,
                                             int threads = 1);

/// Least-squares plane (n, d), n·p + d = 0, |n| = 1, through the given points (PCA).
Eigen::Vector4d FitPlane(const std::vector<Eigen::Vector3d>& points);

/// Convex hull of 2D points, counter-clockwise, no repeated or collinear vertices.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points);

/// Signed distance from q to a CCW convex polygon's boundary: negative inside.
double SignedDistanceToConvexPolygon(const std::vector<Eigen::Vector2d>& hull,
                                     const Eigen::Vector2d& q);

/// The minimum-area rectangle enclosing 2D points (rotating calipers on the hull).
struct Rectangle2d {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double angle_rad = 0.0;  ///< of the rectangle's first axis
  Eigen::Vector2d half_extents = Eigen::Vector2d::Zero();
};
Rectangle2d MinAreaRectangle(const std::vector<Eigen::Vector2d>& points);

}  // namespace vantage::planner::perception
