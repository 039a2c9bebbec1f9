#include "sim/objects/generator.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/objects/mesh_tools.h"

namespace vantage::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A point of the body's profile in the (r, z) half-plane, with the outer-wall sample it belongs
// to (for the decomposition's height bands).
struct ProfilePoint {
  double r = 0.0;
  double z = 0.0;
  int band_sample = 0;  // index of the outer-wall sample; -1 for the floor and the poles
};

constexpr int kWallSamples = 16;

double OuterRadius(const BodySpec& b, double z) {
  const double u = std::clamp(z / b.wall_height_m, 0.0, 1.0);
  return b.bottom_radius_m +
         (b.top_radius_m - b.bottom_radius_m) * (1.0 - std::pow(1.0 - u, b.curve));
}

double OuterSlope(const BodySpec& b, double z) {  // dr/dz
  const double u = std::clamp(z / b.wall_height_m, 0.0, 1.0);
  return (b.top_radius_m - b.bottom_radius_m) * b.curve * std::pow(1.0 - u, b.curve - 1.0) /
         b.wall_height_m;
}

// Outward unit normal of the outer wall at height z, in (r, z).
Eigen::Vector2d WallNormal(const BodySpec& b, double z) {
  const Eigen::Vector2d tangent(OuterSlope(b, z), 1.0);
  return Eigen::Vector2d(tangent.y(), -tangent.x()).normalized();
}

// The point midway through the wall at outer height z, in (r, z).
Eigen::Vector2d MidWall(const BodySpec& b, double z) {
  return Eigen::Vector2d(OuterRadius(b, z), z) - 0.5 * b.wall_m * WallNormal(b, z);
}

std::vector<ProfilePoint> BodyProfile(const BodySpec& b) {
  std::vector<ProfilePoint> profile;
  profile.push_back({0.0, 0.0, -1});
  std::vector<Eigen::Vector2d> outer, inner;
  std::vector<int> inner_sample;
  for (int i = 0; i <= kWallSamples; ++i) {
    const double z = b.wall_height_m * i / kWallSamples;
    outer.emplace_back(OuterRadius(b, z), z);
    profile.push_back({outer.back().x(), z, i});
    const Eigen::Vector2d in = outer.back() - b.wall_m * WallNormal(b, z);
    if (in.y() >= b.base_m + 1e-4 && in.x() > 1e-3) {
      inner.push_back(in);
      inner_sample.push_back(i);
    }
  }
  if (inner.empty()) throw std::runtime_error("body profile has no inner wall");
  // Rim: a half-round from the outer top to the inner top, bulging along the wall's tangent.
  const Eigen::Vector2d top_out = outer.back();
  const Eigen::Vector2d top_in = inner.back();
  const Eigen::Vector2d centre = 0.5 * (top_out + top_in);
  const Eigen::Vector2d a = top_out - centre;
  const Eigen::Vector2d t = Eigen::Vector2d(-a.y(), a.x()).normalized() * a.norm();
  for (int k = 1; k < 6; ++k) {
    const double th = kPi * k / 6.0;
    const Eigen::Vector2d p = centre + std::cos(th) * a + std::sin(th) * t;
    profile.push_back({p.x(), p.y(), kWallSamples});
  }
  for (int i = static_cast<int>(inner.size()) - 1; i >= 0; --i) {
    profile.push_back({inner[i].x(), inner[i].y(), inner_sample[i]});
  }
  if (inner.front().y() > b.base_m + 1e-6) profile.push_back({inner.front().x(), b.base_m, -1});
  profile.push_back({0.0, b.base_m, -1});
  return profile;
}

void FixWinding(TriangleMesh& mesh) {
  if (ComputeMassProperties(mesh).volume_m3 < 0.0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
}

// Revolves the profile; returns the mesh and, per profile point, the first vertex of its ring
// (a pole has one vertex).
TriangleMesh Revolve(const std::vector<ProfilePoint>& profile, std::vector<std::uint32_t>& ring) {
  TriangleMesh mesh;
  const int n = kRevolutionSegments;
  ring.clear();
  for (const ProfilePoint& p : profile) {
    ring.push_back(static_cast<std::uint32_t>(mesh.vertices_M.size()));
    if (p.r < 1e-12) {
      mesh.vertices_M.emplace_back(0.0, 0.0, p.z);
      continue;
    }
    for (int j = 0; j < n; ++j) {
      const double phi = 2.0 * kPi * j / n;
      mesh.vertices_M.emplace_back(p.r * std::cos(phi), p.r * std::sin(phi), p.z);
    }
  }
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    const bool pole_a = profile[i].r < 1e-12;
    const bool pole_b = profile[i + 1].r < 1e-12;
    for (int j = 0; j < n; ++j) {
      const auto j1 = static_cast<std::uint32_t>((j + 1) % n);
      const auto j0 = static_cast<std::uint32_t>(j);
      const std::uint32_t a0 = ring[i] + (pole_a ? 0 : j0);
      const std::uint32_t a1 = ring[i] + (pole_a ? 0 : j1);
      const std::uint32_t b0 = ring[i + 1] + (pole_b ? 0 : j0);
      const std::uint32_t b1 = ring[i + 1] + (pole_b ? 0 : j1);
      if (!pole_a) mesh.triangles.push_back({a0, a1, b1});
      if (!pole_b) mesh.triangles.push_back({a0, b1, b0});
    }
  }
  FixWinding(mesh);
  return mesh;
}

std::vector<TriangleMesh> BodyPieces(const BodySpec& b, const std::vector<ProfilePoint>& profile,
                                     const TriangleMesh& mesh,
                                     const std::vector<std::uint32_t>& ring) {
  std::vector<TriangleMesh> pieces;
  const int n = kRevolutionSegments;
  const int per_sector = n / kDecompositionSectors;
  auto take = [&](auto member) {
    for (int s = 0; s < kDecompositionSectors; ++s) {
      std::vector<Eigen::Vector3d> points;
      for (std::size_t i = 0; i < profile.size(); ++i) {
        if (!member(profile[i])) continue;
        if (profile[i].r < 1e-12) {
          points.push_back(mesh.vertices_M[ring[i]]);
          continue;
        }
        for (int j = s * per_sector; j <= (s + 1) * per_sector; ++j) {
          points.push_back(mesh.vertices_M[ring[i] + static_cast<std::uint32_t>(j % n)]);
        }
      }
      TriangleMesh hull = ConvexHullMesh(points);
      if (!hull.empty()) pieces.push_back(std::move(hull));
    }
  };
  // Base: the floor, the poles and the foot of the wall.
  take([](const ProfilePoint& p) { return p.band_sample <= 0; });
  for (int band = 0; band < b.wall_bands; ++band) {
    const int lo = band * kWallSamples / b.wall_bands;
    const int hi = (band + 1) * kWallSamples / b.wall_bands;
    take([&](const ProfilePoint& p) { return p.band_sample >= lo && p.band_sample <= hi; });
  }
  return pieces;
}

Eigen::Vector3d Radial(double azimuth) {
  return Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0.0);
}

// A point at (r, z) of the half-plane at `azimuth`, in O.
Eigen::Vector3d AtAzimuth(double azimuth, const Eigen::Vector2d& rz) {
  return rz.x() * Radial(azimuth) + Eigen::Vector3d(0.0, 0.0, rz.y());
}

struct HandlePath {
  Eigen::Vector3d p0, c0, c1, p1;  // cubic Bézier control points
  Eigen::Vector3d side;            // the handle plane's normal (the width direction)
  int samples = 24;
  int rings_per_piece = 4;
};

HandlePath PathOf(const BodySpec& b, const HandleSpec& h) {
  HandlePath path;
  const Eigen::Vector3d tangential(-std::sin(h.azimuth_rad), std::cos(h.azimuth_rad), 0.0);
  switch (h.shape) {
    case HandleSpec::Shape::kLoop: {
      // Both ends leave the wall along its normal; a symmetric cubic reaches 3/4 of its
      // control offset.
      const double c = h.reach_m / 0.75;
      path.p0 = AtAzimuth(h.azimuth_rad, MidWall(b, h.z_high_m));
      path.p1 = AtAzimuth(h.azimuth_rad, MidWall(b, h.z_low_m));
      path.c0 = path.p0 + c * AtAzimuth(h.azimuth_rad, WallNormal(b, h.z_high_m));
      path.c1 = path.p1 + c * AtAzimuth(h.azimuth_rad, WallNormal(b, h.z_low_m));
      path.side = tangential;
      path.rings_per_piece = 4;
      break;
    }
    case HandleSpec::Shape::kSideLoop: {
      const Eigen::Vector2d mid = MidWall(b, h.z_low_m);
      const double half = std::asin(0.5 * h.span_m / mid.x());
      const double a0 = h.azimuth_rad + half;
      const double a1 = h.azimuth_rad - half;
      const double c = h.reach_m / 0.75;
      path.p0 = AtAzimuth(a0, mid);
      path.p1 = AtAzimuth(a1, mid);
      path.c0 = path.p0 + c * AtAzimuth(a0, WallNormal(b, h.z_low_m));
      path.c1 = path.p1 + c * AtAzimuth(a1, WallNormal(b, h.z_low_m));
      path.side = Eigen::Vector3d::UnitZ();
      path.rings_per_piece = 6;
      break;
    }
    case HandleSpec::Shape::kStraight: {
      const Eigen::Vector3d dir = std::cos(h.rise_rad) * Radial(h.azimuth_rad) +
                                  std::sin(h.rise_rad) * Eigen::Vector3d::UnitZ();
      path.p0 = AtAzimuth(h.azimuth_rad, MidWall(b, h.z_low_m));
      path.p1 = path.p0 + h.reach_m * dir;
      path.c0 = path.p0 + 0.03 * AtAzimuth(h.azimuth_rad, WallNormal(b, h.z_low_m));
      path.c1 = path.p1 - 0.6 * h.reach_m * dir;
      path.side = tangential;
      path.samples = 12;
      path.rings_per_piece = 4;
      break;
    }
  }
  return path;
}

ObjectPart SweepHandle(const HandlePath& path, const HandleSpec& h, const std::string& name) {
  constexpr int kAround = 12;
  ObjectPart part;
  part.name = name;
  part.label = kLabelAsymmetric;
  TriangleMesh& mesh = part.mesh;
  std::vector<Eigen::Vector3d> centres;
  std::vector<std::vector<Eigen::Vector3d>> rings;
  for (int k = 0; k <= path.samples; ++k) {
    const double s = static_cast<double>(k) / path.samples;
    const double u = 1.0 - s;
    const Eigen::Vector3d c = u * u * u * path.p0 + 3 * u * u * s * path.c0 +
                              3 * u * s * s * path.c1 + s * s * s * path.p1;
    const Eigen::Vector3d d = (3 * u * u * (path.c0 - path.p0) + 6 * u * s * (path.c1 - path.c0) +
                               3 * s * s * (path.p1 - path.c1))
                                  .normalized();
    const Eigen::Vector3d side = (path.side - path.side.dot(d) * d).normalized();
    const Eigen::Vector3d other = d.cross(side);
    centres.push_back(c);
    rings.emplace_back();
    for (int j = 0; j < kAround; ++j) {
      const double th = 2.0 * kPi * j / kAround;
      rings.back().push_back(c + 0.5 * h.width_m * std::cos(th) * side +
                             0.5 * h.thickness_m * std::sin(th) * other);
    }
  }
  for (const auto& r : rings) mesh.vertices_M.insert(mesh.vertices_M.end(), r.begin(), r.end());
  const auto cap0 = static_cast<std::uint32_t>(mesh.vertices_M.size());
  mesh.vertices_M.push_back(centres.front());
  const auto cap1 = static_cast<std::uint32_t>(mesh.vertices_M.size());
  mesh.vertices_M.push_back(centres.back());
  const auto at = [&](int k, int j) {
    return static_cast<std::uint32_t>(k * kAround + (j % kAround));
  };
  for (int k = 0; k < path.samples; ++k) {
    for (int j = 0; j < kAround; ++j) {
      mesh.triangles.push_back({at(k, j), at(k, j + 1), at(k + 1, j + 1)});
      mesh.triangles.push_back({at(k, j), at(k + 1, j + 1), at(k + 1, j)});
    }
  }
  for (int j = 0; j < kAround; ++j) {
    mesh.triangles.push_back({cap0, at(0, j + 1), at(0, j)});
    mesh.triangles.push_back({cap1, at(path.samples, j), at(path.samples, j + 1)});
  }
  FixWinding(mesh);
  for (int k0 = 0; k0 < path.samples; k0 += path.rings_per_piece) {
    std::vector<Eigen::Vector3d> points;
    for (int k = k0; k <= std::min(k0 + path.rings_per_piece, path.samples); ++k) {
      points.insert(points.end(), rings[k].begin(), rings[k].end());
    }
    part.convex_pieces.push_back(ConvexHullMesh(points));
  }
  return part;
}

}  // namespace

ObjectModel GenerateModel(const ClassSpec& spec) {
  ObjectModel model;
  model.name = spec.name;
  model.description = spec.description;
  model.source = spec.source;
  model.mass_kg = spec.mass_kg;

  ObjectPart body;
  body.name = "body";
  body.label = kLabelRevolution;
  const std::vector<ProfilePoint> profile = BodyProfile(spec.body);
  std::vector<std::uint32_t> ring;
  body.mesh = Revolve(profile, ring);
  body.convex_pieces = BodyPieces(spec.body, profile, body.mesh, ring);
  CheckClosedManifold(body.mesh, spec.name + " body");
  const MeshRaycaster body_rays(body.mesh);
  model.parts.push_back(std::move(body));

  for (std::size_t i = 0; i < spec.handles.size(); ++i) {
    const std::string name = spec.handles.size() == 1 ? "handle" : "handle_" + std::to_string(i);
    ObjectPart handle = SweepHandle(PathOf(spec.body, spec.handles[i]), spec.handles[i], name);
    CheckClosedManifold(handle.mesh, spec.name + " " + name);
    // The end caps (the last two vertices and the first and last rings) must sit in the wall.
    const std::size_t n = handle.mesh.vertices_M.size();
    for (std::size_t v = 0; v < n; ++v) {
      // Ring 0 and its cap always attach; the last ring and its cap attach unless the
      // handle is a straight bar with a free end.
      const bool attached_end = spec.handles[i].shape != HandleSpec::Shape::kStraight;
      const bool end = v < 12 || v == n - 2 || (attached_end && (v >= n - 14));
      if (end && !body_rays.Inside(handle.mesh.vertices_M[v])) {
        throw std::runtime_error(spec.name + " " + name +
                                 ": an end of the handle is not inside the body's wall");
      }
    }
    model.parts.push_back(std::move(handle));
  }

  planner::SymmetryDef revolution;
  revolution.label = kLabelRevolution;
  revolution.type = planner::SymmetryType::kRevolution;
  model.symmetries.push_back(revolution);
  if (!spec.handles.empty()) {
    planner::SymmetryDef none;
    none.label = kLabelAsymmetric;
    none.type = planner::SymmetryType::kNone;
    if (spec.handle_symmetry_order >= 2) {
      none.type = planner::SymmetryType::kNFold;
      none.order = spec.handle_symmetry_order;
    }
    model.symmetries.push_back(none);
  }
  return model;
}

}  // namespace vantage::sim
