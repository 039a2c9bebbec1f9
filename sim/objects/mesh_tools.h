#pragma once
/// @file
/// Geometry on closed triangle meshes that the object-database tools share: validity checks,
/// mass properties, seeded surface sampling, ray casts, inside tests and a point grid for
/// neighbourhood queries. All in the mesh frame M, metres.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sim/core/triangle_mesh.h"

namespace vantage::sim {

/// Merges vertices closer than `tol_m` (exact duplicates for 0) and drops triangles that become
/// degenerate; returns the welded mesh. Scanned meshes split vertices along texture seams.
TriangleMesh WeldVertices(const TriangleMesh& mesh, double tol_m);

/// Like WeldVertices, but only vertices on open edges (an edge without its reverse) are merged,
/// with each other: it closes seams (texture seams split scans) without touching vertices that
/// are already closed up, such as two distinct vertices that happen to coincide.
TriangleMesh WeldOpenSeams(const TriangleMesh& mesh, double tol_m);

/// Resolves triangles that share all three vertices (welding coincident vertices of a scan can
/// fold a triangle onto an inverted copy of itself): of each such group, keeps the one copy
/// whose edges pair up with the rest of the mesh, or none. Returns the number removed.
int RemoveFoldedDuplicates(TriangleMesh& mesh);

/// Checks that `mesh` is non-empty, closed and consistently oriented: every edge is used by
/// exactly two triangles, once in each direction, and the enclosed volume is positive.
/// @throws std::runtime_error "<what>: ..." naming the first offending edge.
void CheckClosedManifold(const TriangleMesh& mesh, const std::string& what);

/// Checks that the triangles around every vertex form a single fan (one cycle of link edges)
/// and that no triangle repeats a vertex. CheckClosedManifold calls it.
/// @throws std::runtime_error naming `what` and the vertex.
void CheckManifoldVertices(const TriangleMesh& mesh, const std::string& what);

/// Volume (m³) and centre of mass (m, in M) of the solid a closed mesh bounds, uniform density.
struct MassProperties {
  double volume_m3 = 0.0;
  Eigen::Vector3d com_M = Eigen::Vector3d::Zero();
};
MassProperties ComputeMassProperties(const TriangleMesh& mesh);

/// Total surface area, m².
double SurfaceArea(const TriangleMesh& mesh);

/// A uniformly distributed 64-bit generator's double in [0, 1): the same on every standard
/// library (std::uniform_real_distribution is not).
double UnitDouble(std::mt19937_64& rng);

/// A seed from a string (FNV-1a), stable across platforms, for generators seeded from inputs.
std::uint64_t SeedFromString(const std::string& text);

/// Points drawn uniformly on the surface (area-weighted), with the outward triangle normal and
/// the triangle index.
struct SurfacePoint {
  Eigen::Vector3d p_M;
  Eigen::Vector3d n_M;
  std::uint32_t triangle = 0;
};
std::vector<SurfacePoint> SampleSurface(const TriangleMesh& mesh, std::size_t count,
                                        std::mt19937_64& rng);

/// Keeps a subset of `points` no two of which are closer than `spacing_m`, visiting them in the
/// given order (Poisson-disk thinning of a dense random sample: an even sampling).
std::vector<SurfacePoint> ThinEvenly(const std::vector<SurfacePoint>& points, double spacing_m);

/// Exact ray casts and inside tests against one mesh (brute force over precomputed triangles,
/// with a bounding-box early out; meshes here have a few thousand triangles).
class MeshRaycaster {
 public:
  explicit MeshRaycaster(const TriangleMesh& mesh);

  struct Hit {
    double t = 0.0;       ///< distance along the unit direction, m
    Eigen::Vector3d n_M;  ///< outward unit normal of the triangle hit
    std::uint32_t triangle = 0;
  };
  /// Every hit of the ray origin + t·dir, t in (t_min, t_max), sorted by t. `dir` is unit.
  std::vector<Hit> AllHits(const Eigen::Vector3d& origin_M, const Eigen::Vector3d& dir_M,
                           double t_min = 0.0, double t_max = 1e9) const;
  /// The same, testing only the listed triangles (from TrianglesInBox).
  std::vector<Hit> AllHits(const Eigen::Vector3d& origin_M, const Eigen::Vector3d& dir_M,
                           double t_min, double t_max,
                           const std::vector<std::uint32_t>& subset) const;
  /// Whether any triangle of the mesh overlaps the box {X·b : lo ≤ b ≤ hi} (exact separating-
  /// axis test; X maps box coordinates into M). A box wholly inside the closed mesh is not
  /// detected (it overlaps no triangle).
  bool BoxTouches(const Eigen::Isometry3d& X, const Eigen::Vector3d& lo,
                  const Eigen::Vector3d& hi) const;
  /// Triangles whose bounding boxes overlap the box [lo, hi] (in M).
  std::vector<std::uint32_t> TrianglesInBox(const Eigen::Vector3d& lo,
                                            const Eigen::Vector3d& hi) const;
  /// Whether the point lies inside the closed mesh (parity of crossings along a fixed ray).
  bool Inside(const Eigen::Vector3d& p_M) const;

  const Eigen::Vector3d& box_min() const { return box_min_; }
  const Eigen::Vector3d& box_max() const { return box_max_; }

 private:
  struct Tri {
    Eigen::Vector3d a, e1, e2, n, lo, hi;
  };
  bool Intersect(const Tri& tri, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                 double t_min, double t_max, double& t) const;
  std::vector<Tri> tris_;
  Eigen::Vector3d box_min_, box_max_;
};

/// Writes a mesh as Wavefront OBJ ("v x y z" with 6 decimals, "f a b c", 1-based), atomically.
void WriteObj(const TriangleMesh& mesh, const std::string& path, const std::string& comment);

/// Appends `part` to `mesh` (vertex indices shifted).
void AppendMesh(const TriangleMesh& part, TriangleMesh& mesh);

/// Convex hull of points as a closed triangle mesh (Bullet's btConvexHullComputer).
TriangleMesh ConvexHullMesh(const std::vector<Eigen::Vector3d>& points);

}  // namespace vantage::sim
