#pragma once
/// @file
/// A still picture of a world's geometry: every body's triangle mesh and pose in W. The world
/// produces it from its settled state; the laser casts rays against it and the renderer draws
/// it. It holds no Bullet types, so the laser and the renderer are functions of (geometry, pose).

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/core/triangle_mesh.h"

namespace vantage::sim {

/// What a body is, for self-filtering (robot), scoring (target) and colouring.
enum class BodyKind { kFloor, kTable, kObject, kRobot };

/// One rigid body's geometry at its current pose.
struct BodyGeometry {
  int body_id = -1;  ///< unique within the world; the laser reports it per hit
  BodyKind kind = BodyKind::kObject;
  std::string name;                          ///< object instance name, link name, "table", "floor"
  std::string class_name;                    ///< object class (empty for non-objects)
  std::shared_ptr<const TriangleMesh> mesh;  ///< in the body frame B; shared, never mutated
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  std::array<float, 4> rgba{0.7F, 0.7F, 0.7F, 1.0F};  ///< display colour
};

/// All bodies of a world at one instant, in a fixed order (the order the world created them).
struct WorldGeometry {
  std::vector<BodyGeometry> bodies;
};

}  // namespace vantage::sim
