#pragma once
/// @file
/// Off-screen snapshots of a world (OSMesa, no X, no GPU): the table, the robot and the objects
/// (one colour per object class), optionally the laser points (target points yellow as in the
/// paper's Fig 1, the others grey), the sensor origins (cyan, as in Fig 4), and two overlays for
/// the planner's state: hypotheses drawn translucent and coloured by probability, and obstacle
/// primitives in wireframe (Fig 4).
///
/// The world, the sensor origins, the obstacles and the hypotheses are drawn with OpenGL; the
/// laser points (often 10⁵ of them) are drawn into the read-back frame on the CPU as 2×2 px
/// squares, depth-tested against the world, because llvmpipe spends about a microsecond per GL
/// point. The translucent hypotheses go on last and tint the points behind them.
///
/// Same inputs on the same renderer give the same pixels (and so the same PNG bytes).

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/primitive.h"
#include "sim/core/triangle_mesh.h"
#include "sim/core/world_geometry.h"
#include "sim/render/gl_context.h"
#include "sim/render/image.h"

namespace vantage::sim {

/// A pinhole camera in W looking from `eye_W` at `target_W`, `up_W` roughly up in the image.
struct Camera {
  Eigen::Vector3d eye_W = Eigen::Vector3d(2.0, -2.0, 2.2);
  Eigen::Vector3d target_W = Eigen::Vector3d(0.0, 0.0, 0.65);
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();
  double fov_y_rad = 0.70;  ///< vertical field of view
  double near_m = 0.05;
  double far_m = 30.0;
};

/// The overview: the table and a robot on a circle of ≤ 1.5 m around it, seen from above. The
/// camera stands 70° around the table from the robot (the mean of the kRobot bodies' positions;
/// from θ = -45° when there is none), so that the robot is seen from its side and does not
/// hide the table.
Camera OverviewCamera(const WorldGeometry& geometry);
/// The robot's eye: from the laser origin of X_WL (laser_tilt_link) towards `target_W` (by
/// default the table top's centre). The near plane (0.15 m) clips the laser's own housing.
Camera RobotCamera(const Eigen::Isometry3d& X_WL,
                   const Eigen::Vector3d& target_W = Eigen::Vector3d(0.0, 0.0, 0.75));

/// A hypothesis to draw: the model mesh (in O) at hypothesis.X_WO when `mesh_O` is set, else its
/// template points hypothesis.cloud_W.
struct HypothesisOverlay {
  planner::Hypothesis hypothesis;
  std::shared_ptr<const TriangleMesh> mesh_O;
};

/// Everything drawn on top of the world. All optional.
struct SnapshotOverlays {
  std::vector<Eigen::Vector3d> points_W;  ///< laser points
  /// Per point: true draws it yellow (the target), false grey. Empty: all grey.
  std::vector<bool> point_is_target;
  std::vector<Eigen::Vector3d> sensor_origins_W;  ///< cyan markers (duplicates are harmless)
  /// Translucent, coloured by p / max p over the list: blue (low) through green to red (high).
  std::vector<HypothesisOverlay> hypotheses;
  std::vector<planner::ObstaclePrimitive> obstacles;  ///< wireframes, magenta
};

/// The display colour of an object class: a fixed palette indexed by a hash of the name, so a
/// class has the same colour in every picture. Alpha 1.
std::array<float, 4> ClassColour(std::string_view class_name);
/// The colour a body is drawn with: ClassColour(class_name) for objects, its rgba otherwise.
std::array<float, 4> BodyColour(const BodyGeometry& body);
/// The overlay colour of a hypothesis of relative probability `p_rel` in [0, 1].
std::array<float, 4> ProbabilityColour(double p_rel);

/// Renders snapshots of one size; keeps its OSMesa context between calls. Not thread-safe (one
/// renderer per thread). Logs the GL renderer string to stderr once per process.
class SnapshotRenderer {
 public:
  /// @throws std::runtime_error when the size is outside 1..8192 px or OSMesa fails.
  SnapshotRenderer(int width_px, int height_px);

  /// The background is a light blue-grey; the floor, if the geometry has one, is drawn.
  Image Render(const WorldGeometry& geometry, const Camera& camera,
               const SnapshotOverlays& overlays = {});

  std::string renderer_name() const { return renderer_name_; }

 private:
  GlContext context_;
  std::string renderer_name_;
};

/// The background colour of every snapshot, RGB8.
inline constexpr std::array<std::uint8_t, 3> kBackgroundRgb{222, 228, 236};

}  // namespace vantage::sim
