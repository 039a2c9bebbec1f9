#include "sim/core/triangle_mesh.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vantage::sim {

std::array<Eigen::Vector3d, 2> BoundingBox(const TriangleMesh& mesh) {
  if (mesh.vertices_M.empty()) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d lo = mesh.vertices_M.front();
  Eigen::Vector3d hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices_M) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

TriangleMesh Transformed(const TriangleMesh& mesh_B, const Eigen::Isometry3d& X_AB) {
  TriangleMesh out;
  out.vertices_M.reserve(mesh_B.vertices_M.size());
  for (const Eigen::Vector3d& p_B : mesh_B.vertices_M) out.vertices_M.push_back(X_AB * p_B);
  out.triangles = mesh_B.triangles;
  return out;
}

void Append(TriangleMesh& to, const TriangleMesh& from) {
  const auto base = static_cast<std::uint32_t>(to.vertices_M.size());
  to.vertices_M.insert(to.vertices_M.end(), from.vertices_M.begin(), from.vertices_M.end());
  for (const auto& t : from.triangles)
    to.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size_m) {
  const Eigen::Vector3d h = 0.5 * size_m;
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices_M.emplace_back((i & 1) != 0 ? h.x() : -h.x(), (i & 2) != 0 ? h.y() : -h.y(),
                                 (i & 4) != 0 ? h.z() : -h.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

TriangleMesh MakeCylinderMesh(double radius_m, double length_m, int segments) {
  if (segments < 3) throw std::invalid_argument("cylinder mesh needs at least 3 segments");
  TriangleMesh mesh;
  const double half = 0.5 * length_m;
  const auto n = static_cast<std::uint32_t>(segments);
  for (std::uint32_t i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    mesh.vertices_M.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a), -half);
    mesh.vertices_M.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a), half);
  }
  const std::uint32_t bottom = 2 * n;
  const std::uint32_t top = 2 * n + 1;
  mesh.vertices_M.emplace_back(0.0, 0.0, -half);
  mesh.vertices_M.emplace_back(0.0, 0.0, half);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    const std::uint32_t b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    mesh.triangles.push_back({b0, b1, t1});
    mesh.triangles.push_back({b0, t1, t0});
    mesh.triangles.push_back({bottom, b1, b0});
    mesh.triangles.push_back({top, t0, t1});
  }
  return mesh;
}

TriangleMesh MakeSphereMesh(double radius_m, int rings, int segments) {
  if (rings < 2 || segments < 3) throw std::invalid_argument("sphere mesh needs rings≥2, segs≥3");
  TriangleMesh mesh;
  const auto nr = static_cast<std::uint32_t>(rings);
  const auto ns = static_cast<std::uint32_t>(segments);
  mesh.vertices_M.emplace_back(0.0, 0.0, radius_m);  // north pole: index 0
  for (std::uint32_t r = 1; r < nr; ++r) {
    const double polar = std::numbers::pi * r / nr;
    for (std::uint32_t s = 0; s < ns; ++s) {
      const double az = 2.0 * std::numbers::pi * s / ns;
      mesh.vertices_M.emplace_back(radius_m * std::sin(polar) * std::cos(az),
                                   radius_m * std::sin(polar) * std::sin(az),
                                   radius_m * std::cos(polar));
    }
  }
  const auto south = static_cast<std::uint32_t>(mesh.vertices_M.size());
  mesh.vertices_M.emplace_back(0.0, 0.0, -radius_m);
  auto ring = [ns](std::uint32_t r, std::uint32_t s) { return 1 + (r - 1) * ns + (s % ns); };
  for (std::uint32_t s = 0; s < ns; ++s) {
    mesh.triangles.push_back({0, ring(1, s), ring(1, s + 1)});
    mesh.triangles.push_back({south, ring(nr - 1, s + 1), ring(nr - 1, s)});
  }
  for (std::uint32_t r = 1; r + 1 < nr; ++r) {
    for (std::uint32_t s = 0; s < ns; ++s) {
      mesh.triangles.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      mesh.triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
  }
  return mesh;
}

}  // namespace vantage::sim
