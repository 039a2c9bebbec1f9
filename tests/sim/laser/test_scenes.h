#pragma once
// Hand-built WorldGeometry fixtures shared by the laser and renderer tests and benchmarks:
// a round table (radius 0.5 m, top at 0.75 m) on a floor, clutter on it, and a crude robot
// standing on a circle around it, with the laser pose of the PR2 (laser_tilt_link 0.0489 m in
// front of the base centre, 1.0477 m + torso above the floor).

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "sim/core/triangle_mesh.h"
#include "sim/core/world_geometry.h"

namespace vantage::sim::testing {

inline constexpr double kTableRadius = 0.5;
inline constexpr double kTableTop = 0.75;
inline constexpr double kTableThickness = 0.03;

inline Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

inline BodyGeometry Body(int id, BodyKind kind, std::string name, std::string class_name,
                         TriangleMesh mesh, const Eigen::Isometry3d& X_WB) {
  BodyGeometry body;
  body.body_id = id;
  body.kind = kind;
  body.name = std::move(name);
  body.class_name = std::move(class_name);
  body.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
  body.X_WB = X_WB;
  return body;
}

/// Floor (id 0) and the table top (id 1) with a central leg (id 2), nothing else.
inline WorldGeometry BareTable() {
  WorldGeometry geometry;
  geometry.bodies.push_back(Body(0, BodyKind::kFloor, "floor", "", MakeBoxMesh({6.0, 6.0, 0.02}),
                                 Translation(0, 0, -0.01)));
  geometry.bodies.push_back(Body(1, BodyKind::kTable, "table", "",
                                 MakeCylinderMesh(kTableRadius, kTableThickness, 64),
                                 Translation(0, 0, kTableTop - 0.5 * kTableThickness)));
  geometry.bodies.push_back(Body(2, BodyKind::kTable, "table_leg", "",
                                 MakeCylinderMesh(0.04, kTableTop - kTableThickness, 16),
                                 Translation(0, 0, 0.5 * (kTableTop - kTableThickness))));
  return geometry;
}

/// The base pose for base angle θ at radius r from the table centre, facing the centre.
inline Eigen::Isometry3d BasePose(double theta_rad, double radius_m) {
  Eigen::Isometry3d X_WBase = Eigen::Isometry3d::Identity();
  X_WBase.translation() =
      Eigen::Vector3d(radius_m * std::cos(theta_rad), radius_m * std::sin(theta_rad), 0.0);
  X_WBase.linear() =
      Eigen::AngleAxisd(theta_rad + std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X_WBase;
}

/// X_WL of the PR2 tilting laser at base pose X_WBase, torso height h and tilt angle.
inline Eigen::Isometry3d LaserPose(const Eigen::Isometry3d& X_WBase, double torso_m,
                                   double tilt_rad) {
  Eigen::Isometry3d X_BaseL = Translation(0.0489, 0.0, 1.0477 + torso_m);
  X_BaseL.linear() = Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return X_WBase * X_BaseL;
}

inline std::vector<Eigen::Isometry3d> LaserPoses(const Eigen::Isometry3d& X_WBase, double torso_m,
                                                 const std::vector<double>& tilts) {
  std::vector<Eigen::Isometry3d> poses;
  for (double tilt : tilts) poses.push_back(LaserPose(X_WBase, torso_m, tilt));
  return poses;
}

/// A crude robot at X_WBase: a base box, a torso column and a head box, kind kRobot, ids from
/// `first_id`. It stays clear of the laser's origin and of its forward field of view.
inline void AddRobot(WorldGeometry& geometry, const Eigen::Isometry3d& X_WBase, int first_id) {
  geometry.bodies.push_back(Body(first_id, BodyKind::kRobot, "base_link", "",
                                 MakeBoxMesh({0.66, 0.66, 0.3}),
                                 X_WBase * Translation(0, 0, 0.15)));
  geometry.bodies.push_back(Body(first_id + 1, BodyKind::kRobot, "torso_lift_link", "",
                                 MakeBoxMesh({0.3, 0.5, 0.8}),
                                 X_WBase * Translation(-0.2, 0, 0.7)));
  geometry.bodies.push_back(Body(first_id + 2, BodyKind::kRobot, "r_shoulder_pan_link", "",
                                 MakeBoxMesh({0.25, 0.2, 0.25}),
                                 X_WBase * Translation(0.05, -0.3, 0.9)));
}

/// The bare table plus `count` (≤ 10) objects of a few classes on the table top, ids from 10
/// (object k has id 10 + k); the first object, "target", is a cylinder near the table centre.
inline WorldGeometry ClutteredTable(int count = 10) {
  WorldGeometry geometry = BareTable();
  struct Spec {
    const char* class_name;
    double x, y;
  };
  const Spec specs[] = {{"mug", 0.0, 0.0},    {"box", 0.2, 0.1},    {"ball", -0.2, 0.15},
                        {"can", 0.1, -0.25},  {"box", -0.25, -0.2}, {"mug", 0.3, -0.1},
                        {"ball", -0.05, 0.3}, {"can", -0.35, 0.0},  {"box", 0.05, -0.4},
                        {"can", 0.25, 0.3}};
  for (int k = 0; k < count && k < 10; ++k) {
    const Spec& s = specs[k];
    const std::string cls = s.class_name;
    TriangleMesh mesh;
    double half_height = 0.0;
    if (cls == "mug" || cls == "can") {
      const double height = cls == "mug" ? 0.12 : 0.15;
      mesh = MakeCylinderMesh(cls == "mug" ? 0.045 : 0.033, height, 48);
      half_height = 0.5 * height;
    } else if (cls == "box") {
      mesh = MakeBoxMesh({0.08, 0.12, 0.2});
      half_height = 0.1;
    } else {
      mesh = MakeSphereMesh(0.05, 16, 32);
      half_height = 0.05;
    }
    geometry.bodies.push_back(
        Body(10 + k, BodyKind::kObject, k == 0 ? "target" : cls + std::to_string(k), cls,
             std::move(mesh), Translation(s.x, s.y, kTableTop + half_height)));
  }
  return geometry;
}

}  // namespace vantage::sim::testing
