#pragma once
/// @file
/// Exact ray casting against the triangle meshes of a WorldGeometry, for the simulated laser.
///
/// Two interchangeable backends, both exact on triangle meshes (hits lie on the triangles, up to
/// single-precision rounding, ~1e-6 m at a few metres):
/// - kBvh: vantage's own bounding-volume hierarchy over every triangle of the world in W (binned
///   SAH build, float Möller–Trumbore). Immutable after construction, so any number of threads
///   may cast against one scene. This is the default: it is several times faster than Bullet.
/// - kBullet: one btBvhTriangleMeshShape per body (shared, built once) and one btCollisionWorld
///   per calling thread, as Bullet requires: Debian's Bullet is built without BT_THREADSAFE and
///   rayTest on a shared world writes a stack inside btDbvtBroadphase. Kept as the reference
///   implementation the tests cross-check kBvh against.
/// Bullet's ray test against convex shapes stops up to ~1 cm short of the surface, which is why
/// neither backend uses the dynamics shapes.

#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "sim/core/world_geometry.h"

namespace vantage::sim {

enum class RayBackend { kBvh, kBullet };

/// "bvh" or "bullet". @throws std::invalid_argument for anything else.
RayBackend ParseRayBackend(std::string_view name);
std::string_view RayBackendName(RayBackend backend);

/// A ray segment in W: the points origin_W + t·direction_W for t in [t_min, t_max].
/// `direction_W` is a unit vector, so t is a distance in metres.
struct Ray {
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitX();
  double t_min = 0.0;
  double t_max = 1.0;
};

/// The first surface a ray meets.
struct RayHit {
  double distance_m = 0.0;  ///< t of the hit along the ray (m); meaningless when body_index < 0
  int body_index = -1;      ///< index into WorldGeometry::bodies, or -1 when the ray hit nothing
  bool hit() const { return body_index >= 0; }
};

/// The world's triangles prepared for ray casting. Immutable after construction; the geometry
/// is copied (its poses are baked in), so the WorldGeometry may go away afterwards.
class RayScene {
 public:
  /// @throws std::invalid_argument if a body has no mesh or a triangle index is out of range.
  RayScene(const WorldGeometry& geometry, RayBackend backend = RayBackend::kBvh);
  ~RayScene();
  RayScene(RayScene&&) noexcept;
  RayScene& operator=(RayScene&&) noexcept;
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  RayBackend backend() const;
  int triangle_count() const;

  /// Casts one ray. Thread-safe for both backends (kBullet keeps one collision world per
  /// thread). Equal to the corresponding element of CastBatch, bit for bit.
  RayHit Cast(const Ray& ray) const;

  /// Casts rays[i] into hits[i] on `threads` threads (≥ 1; contiguous blocks of rays per
  /// thread). The result does not depend on `threads`.
  /// @throws std::invalid_argument if the spans differ in size or threads < 1.
  void CastBatch(std::span<const Ray> rays, std::span<RayHit> hits, int threads = 1) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vantage::sim
