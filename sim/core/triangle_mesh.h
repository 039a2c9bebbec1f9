#pragma once
/// @file
/// Triangle meshes as the sim passes them around: to the laser (exact ray casts), the renderer
/// and the world's dynamics shapes. Vertices are in the mesh's own frame, in metres.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace vantage::sim {

/// An indexed triangle mesh. Triangles wind counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_M;              ///< m, in the mesh frame M
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into vertices_M

  bool empty() const { return triangles.empty(); }
};

/// Axis-aligned box of a mesh's vertices: (min, max) in M. Both zero for an empty mesh.
std::array<Eigen::Vector3d, 2> BoundingBox(const TriangleMesh& mesh);

/// The mesh with every vertex mapped by X_AB (vertices in B → in A); triangles unchanged.
TriangleMesh Transformed(const TriangleMesh& mesh_B, const Eigen::Isometry3d& X_AB);
/// Appends `from`'s vertices and triangles to `to` (both in the same frame).
void Append(TriangleMesh& to, const TriangleMesh& from);

/// A box of the given full extents (m), centred at the origin of M.
TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size_m);
/// A closed cylinder along z of the given radius and length, centred at the origin, `segments`
/// facets around (≥ 3).
TriangleMesh MakeCylinderMesh(double radius_m, double length_m, int segments = 32);
/// A UV sphere of the given radius centred at the origin (`rings` ≥ 2, `segments` ≥ 3).
TriangleMesh MakeSphereMesh(double radius_m, int rings = 12, int segments = 24);

}  // namespace vantage::sim
