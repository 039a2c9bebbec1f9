#pragma once
/// @file
/// Obstacle primitive fitting (paper V-D, Fig 4): RANSAC sphere and cylinder fits using point
/// normals, each bounded by two horizontal planes (the table and the cluster's top); the better
/// one wins when enough of the cluster are its inliers, else the cluster's oriented bounding box
/// (from the table to its top; the conservative fallback).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planner/core/primitive.h"
#include "planner/perception/params.h"

namespace vantage::planner {

/// The fit and the evidence for it.
struct PrimitiveFit {
  ObstaclePrimitive primitive;
  double sphere_inlier_fraction = 0.0;    ///< best sphere's inlier share (0 when none was found)
  double cylinder_inlier_fraction = 0.0;  ///< best cylinder's inlier share
};

/// Fits a primitive to one obstacle cluster in W (z up). `normals_W` are unit normals pointing
/// out of the object (towards the sensor); `table_z_m` is the table's height under the cluster.
/// Points of a flat top (normal up, at the cluster's top) count as inliers of the bounded
/// sphere/cylinder when they lie within its radius. A normal may point either way along the
/// radius (a mug's or bowl's inside wall is part of the same cylinder or sphere). Deterministic for
/// a given `seed`. An empty cluster yields a zero-size box at the origin.
PrimitiveFit FitObstaclePrimitive(const std::vector<Eigen::Vector3d>& points_W,
                                  const std::vector<Eigen::Vector3d>& normals_W, double table_z_m,
                                  const PerceptionParams& params, std::uint64_t seed);

}  // namespace vantage::planner
