#include "sim/core/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <stdexcept>
#include <string>

#include "planner/core/input_file.h"

namespace vantage::sim {
namespace {

// Appends the node's meshes and its children's; false (and stops) when the result would exceed
// kMaxMeshElements or the node tree is deeper than 256 (instancing can repeat a mesh).
bool AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                const Eigen::Vector3d& scale, TriangleMesh& out, int depth = 0) {
  if (depth > 256) return false;
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    if (out.vertices_M.size() + mesh.mNumVertices > kMaxMeshElements ||
        out.triangles.size() + mesh.mNumFaces > kMaxMeshElements) {
      return false;
    }
    const auto base = static_cast<std::uint32_t>(out.vertices_M.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices_M.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    if (!AppendNode(scene, *node.mChildren[c], transform, scale, out, depth + 1)) return false;
  }
  return true;
}

}  // namespace

TriangleMesh LoadMesh(const std::filesystem::path& path, const Eigen::Vector3d& scale) {
  CheckInputFile(path, kMaxMeshBytes, "mesh file");
  Assimp::Importer importer;
  // Keep points and lines out; join identical vertices so the mesh is indexed.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // URDF takes mesh coordinates as written; assimp would otherwise rotate Z_UP COLLADA files
  // into its own y-up convention.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType | aiProcess_FindDegenerates);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::runtime_error("cannot read mesh " + path.string() + ": " +
                             importer.GetErrorString());
  }
  std::size_t vertices = 0, faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    vertices += scene->mMeshes[m]->mNumVertices;
    faces += scene->mMeshes[m]->mNumFaces;
  }
  if (vertices > kMaxMeshElements || faces > kMaxMeshElements) {
    throw std::runtime_error("mesh " + path.string() + ": " + std::to_string(vertices) +
                             " vertices and " + std::to_string(faces) + " faces, more than the " +
                             std::to_string(kMaxMeshElements) + " this reader accepts");
  }
  TriangleMesh mesh;
  if (!AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), scale, mesh)) {
    throw std::runtime_error("mesh " + path.string() + ": its nodes place more than " +
                             std::to_string(kMaxMeshElements) +
                             " vertices or triangles (or nest deeper than 256)");
  }
  if (mesh.empty()) {
    throw std::runtime_error("mesh " + path.string() + " holds no triangles");
  }
  for (std::size_t i = 0; i < mesh.vertices_M.size(); ++i) {
    if (!mesh.vertices_M[i].allFinite()) {
      throw std::runtime_error("mesh " + path.string() + ": vertex " + std::to_string(i) +
                               " is not finite (NaN or infinite coordinates)");
    }
  }
  return mesh;
}

}  // namespace vantage::sim
