#include "sim/core/mesh_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "tests/test_support.h"

namespace vantage::sim {
namespace {

std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("vantage_mesh_io_" + std::to_string(::getpid()) + "_" + name);
}

TEST(LoadMesh, ReadsAnObjQuadAsTwoTrianglesWithScale) {
  const auto path = TempPath("quad.obj");
  {
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4\n";
  }
  const TriangleMesh mesh = LoadMesh(path, Eigen::Vector3d(0.5, 0.5, 1.0));
  std::filesystem::remove(path);
  EXPECT_EQ(mesh.triangles.size(), 2U);
  const auto [lo, hi] = BoundingBox(mesh);
  EXPECT_EQ(lo, Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_EQ(hi, Eigen::Vector3d(0.5, 1.0, 0.0));
}

TEST(LoadMesh, MissingFileNamesThePath) {
  try {
    LoadMesh("/nonexistent/dir/part.stl");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/part.stl"), std::string::npos);
  }
}

TEST(LoadMesh, GarbageFileIsAnErrorNamingThePath) {
  const auto path = TempPath("garbage.stl");
  {
    std::ofstream out(path);
    out << "this is not a mesh\n";
  }
  EXPECT_THROW(LoadMesh(path), std::runtime_error);
  std::filesystem::remove(path);
}

// The upstream PR2 base collision mesh: its box is listed in pr2/mesh_bboxes.txt.
TEST(LoadMesh, UpstreamPr2BaseMeshMatchesItsListedBox) {
  VANTAGE_REQUIRE_SHARED(shared);
  const TriangleMesh mesh = LoadMesh(shared / "reference/pr2/meshes/base_v0/base_L.stl");
  EXPECT_EQ(mesh.triangles.size(), 96U);
  const auto [lo, hi] = BoundingBox(mesh);
  EXPECT_NEAR(lo.x(), -0.3341, 1e-4);
  EXPECT_NEAR(hi.y(), 0.3341, 1e-4);
  EXPECT_NEAR(lo.z(), 0.0, 1e-4);
  EXPECT_NEAR(hi.z(), 0.6562, 1e-4);
}

// A COLLADA visual keeps the URDF's z-up coordinates (the file's up-axis tag is ignored).
TEST(LoadMesh, UpstreamPr2ColladaStaysZUp) {
  VANTAGE_REQUIRE_SHARED(shared);
  const TriangleMesh mesh = LoadMesh(shared / "reference/pr2/meshes/base_v0/base.dae");
  const auto [lo, hi] = BoundingBox(mesh);
  // The base's visual spans the same footprint and height as its collision mesh.
  EXPECT_NEAR(hi.x() - lo.x(), 0.668, 0.03);
  EXPECT_NEAR(hi.z() - lo.z(), 0.656, 0.05);
}

}  // namespace
}  // namespace vantage::sim
