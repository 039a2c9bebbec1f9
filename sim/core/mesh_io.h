#pragma once
/// @file
/// Loading meshes from files through assimp (STL, DAE, OBJ, PLY and the rest assimp reads).

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "sim/core/triangle_mesh.h"

namespace vantage::sim {

/// Bounds of a mesh input: 512 MiB of file and 5 million vertices or triangles (a 16k-face
/// YCB scan is 1.5 MB; the bound keeps a mesh under ~0.5 GB in memory).
inline constexpr std::uintmax_t kMaxMeshBytes = std::uintmax_t{512} << 20;
inline constexpr std::size_t kMaxMeshElements = 5'000'000;

/// Loads every mesh in the file, with each node's transform applied and all parts merged into
/// one triangle mesh, in the file's units multiplied by `scale` per axis. Texture and material
/// files are not needed (missing textures are tolerated). COLLADA coordinates are taken as
/// written (the up-axis tag is ignored), as URDF tools do.
/// @throws std::runtime_error naming the path when the file is missing, not a regular file,
///         larger than kMaxMeshBytes, unreadable, holds no triangles, more than kMaxMeshElements
///         vertices or triangles, or a vertex that is not finite (NaN or infinite).
TriangleMesh LoadMesh(const std::filesystem::path& path,
                      const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace vantage::sim
