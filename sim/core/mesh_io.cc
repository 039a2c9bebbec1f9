#include "sim/core/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <stdexcept>

namespace vantage::sim {
namespace {

void AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                const Eigen::Vector3d& scale, TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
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
    AppendNode(scene, *node.mChildren[c], transform, scale, out);
  }
}

}  // namespace

TriangleMesh LoadMesh(const std::filesystem::path& path, const Eigen::Vector3d& scale) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("mesh file not found: " + path.string());
  }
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
  TriangleMesh mesh;
  AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), scale, mesh);
  if (mesh.empty()) {
    throw std::runtime_error("mesh " + path.string() + " holds no triangles");
  }
  return mesh;
}

}  // namespace vantage::sim
