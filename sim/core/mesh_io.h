#pragma once
/// @file
/// Loading meshes from files through assimp (STL, DAE, OBJ, PLY and the rest assimp reads).

#include <filesystem>

#include "sim/core/triangle_mesh.h"

namespace vantage::sim {

/// Loads every mesh in the file, with each node's transform applied and all parts merged into
/// one triangle mesh, in the file's units multiplied by `scale` per axis. Texture and material
/// files are not needed (missing textures are tolerated). COLLADA coordinates are taken as
/// written (the up-axis tag is ignored), as URDF tools do.
/// @throws std::runtime_error naming the path when the file is missing, unreadable, or holds
///         no triangles.
TriangleMesh LoadMesh(const std::filesystem::path& path,
                      const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace vantage::sim
