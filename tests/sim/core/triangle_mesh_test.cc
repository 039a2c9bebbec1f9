#include "sim/core/triangle_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vantage::sim {
namespace {

// Signed volume by the divergence theorem: positive for outward (counter-clockwise) winding.
double SignedVolume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (const auto& t : mesh.triangles) {
    volume += mesh.vertices_M[t[0]].dot(mesh.vertices_M[t[1]].cross(mesh.vertices_M[t[2]])) / 6.0;
  }
  return volume;
}

TEST(TriangleMesh, BoxHasExactVolumeAndBounds) {
  const TriangleMesh box = MakeBoxMesh({0.2, 0.4, 1.0});
  EXPECT_EQ(box.triangles.size(), 12U);
  EXPECT_NEAR(SignedVolume(box), 0.08, 1e-15);
  const auto [lo, hi] = BoundingBox(box);
  EXPECT_EQ(lo, Eigen::Vector3d(-0.1, -0.2, -0.5));
  EXPECT_EQ(hi, Eigen::Vector3d(0.1, 0.2, 0.5));
}

TEST(TriangleMesh, CylinderVolumeIsThatOfTheInscribedPrism) {
  const int n = 64;
  const TriangleMesh cylinder = MakeCylinderMesh(0.05, 0.1, n);
  // A regular n-gon of circumradius r has area n/2 r² sin(2π/n).
  const double expected = 0.5 * n * 0.05 * 0.05 * std::sin(2.0 * std::numbers::pi / n) * 0.1;
  EXPECT_NEAR(SignedVolume(cylinder), expected, 1e-15);
}

TEST(TriangleMesh, SphereIsClosedAndOutwardFacing) {
  const TriangleMesh sphere = MakeSphereMesh(1.0, 24, 48);
  const double volume = SignedVolume(sphere);
  EXPECT_GT(volume, 0.0);
  EXPECT_NEAR(volume, 4.0 / 3.0 * std::numbers::pi, 0.05);
  for (const Eigen::Vector3d& v : sphere.vertices_M) EXPECT_NEAR(v.norm(), 1.0, 1e-12);
}

TEST(TriangleMesh, RejectsDegenerateTessellations) {
  EXPECT_THROW(MakeCylinderMesh(1.0, 1.0, 2), std::invalid_argument);
  EXPECT_THROW(MakeSphereMesh(1.0, 1, 8), std::invalid_argument);
}

TEST(TriangleMesh, EmptyMeshHasZeroBounds) {
  const auto [lo, hi] = BoundingBox(TriangleMesh{});
  EXPECT_EQ(lo, Eigen::Vector3d::Zero());
  EXPECT_EQ(hi, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace vantage::sim
