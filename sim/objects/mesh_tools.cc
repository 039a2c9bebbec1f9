#include "sim/objects/mesh_tools.h"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "common/atomic_file.h"

namespace vantage::sim {

TriangleMesh WeldVertices(const TriangleMesh& mesh, double tol_m) {
  TriangleMesh out;
  std::vector<std::uint32_t> remap(mesh.vertices_M.size());
  if (tol_m <= 0.0) {
    std::map<std::array<double, 3>, std::uint32_t> index;
    for (std::size_t i = 0; i < mesh.vertices_M.size(); ++i) {
      const Eigen::Vector3d& v = mesh.vertices_M[i];
      const auto [it, inserted] = index.emplace(std::array<double, 3>{v.x(), v.y(), v.z()},
                                                static_cast<std::uint32_t>(out.vertices_M.size()));
      if (inserted) out.vertices_M.push_back(v);
      remap[i] = it->second;
    }
  } else {
    // Greedy: a vertex joins the first earlier kept vertex within tol.
    std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells;
    auto key = [&](const Eigen::Vector3d& p, int dx, int dy, int dz) {
      const auto i = static_cast<std::int64_t>(std::floor(p.x() / tol_m)) + dx;
      const auto j = static_cast<std::int64_t>(std::floor(p.y() / tol_m)) + dy;
      const auto k = static_cast<std::int64_t>(std::floor(p.z() / tol_m)) + dz;
      return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
    };
    for (std::size_t i = 0; i < mesh.vertices_M.size(); ++i) {
      const Eigen::Vector3d& v = mesh.vertices_M[i];
      std::uint32_t found = UINT32_MAX;
      for (int dx = -1; dx <= 1 && found == UINT32_MAX; ++dx) {
        for (int dy = -1; dy <= 1 && found == UINT32_MAX; ++dy) {
          for (int dz = -1; dz <= 1 && found == UINT32_MAX; ++dz) {
            const auto it = cells.find(key(v, dx, dy, dz));
            if (it == cells.end()) continue;
            for (std::uint32_t k : it->second) {
              if ((out.vertices_M[k] - v).norm() <= tol_m) {
                found = k;
                break;
              }
            }
          }
        }
      }
      if (found == UINT32_MAX) {
        found = static_cast<std::uint32_t>(out.vertices_M.size());
        out.vertices_M.push_back(v);
        cells[key(v, 0, 0, 0)].push_back(found);
      }
      remap[i] = found;
    }
  }
  for (const auto& t : mesh.triangles) {
    const std::array<std::uint32_t, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    out.triangles.push_back(r);
  }
  return out;
}

TriangleMesh WeldOpenSeams(const TriangleMesh& mesh, double tol_m) {
  std::unordered_map<std::uint64_t, int> directed;
  auto code = [](std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | b;
  };
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) ++directed[code(t[e], t[(e + 1) % 3])];
  }
  std::vector<bool> open(mesh.vertices_M.size(), false);
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      if (directed.count(code(t[(e + 1) % 3], t[e])) == 0) {
        open[t[e]] = true;
        open[t[(e + 1) % 3]] = true;
      }
    }
  }
  // Weld the open vertices among themselves, keep the rest as they are.
  std::vector<std::uint32_t> open_index;
  for (std::size_t i = 0; i < mesh.vertices_M.size(); ++i) {
    if (open[i]) open_index.push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::uint32_t> remap(mesh.vertices_M.size());
  TriangleMesh out;
  for (std::size_t i = 0; i < mesh.vertices_M.size(); ++i) {
    if (!open[i]) {
      remap[i] = static_cast<std::uint32_t>(out.vertices_M.size());
      out.vertices_M.push_back(mesh.vertices_M[i]);
    }
  }
  // Greedy merge of the open vertices within tol (exact for 0).
  std::vector<std::uint32_t> kept;
  for (std::size_t k = 0; k < open_index.size(); ++k) {
    const Eigen::Vector3d& v = mesh.vertices_M[open_index[k]];
    std::uint32_t found = UINT32_MAX;
    for (const std::uint32_t j : kept) {
      if ((out.vertices_M[j] - v).norm() <= tol_m) {
        found = j;
        break;
      }
    }
    if (found == UINT32_MAX) {
      found = static_cast<std::uint32_t>(out.vertices_M.size());
      out.vertices_M.push_back(v);
      kept.push_back(found);
    }
    remap[open_index[k]] = found;
  }
  for (const auto& t : mesh.triangles) {
    const std::array<std::uint32_t, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    out.triangles.push_back(r);
  }
  return out;
}

int RemoveFoldedDuplicates(TriangleMesh& mesh) {
  std::map<std::array<std::uint32_t, 3>, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    auto key = mesh.triangles[i];
    std::sort(key.begin(), key.end());
    groups[key].push_back(i);
  }
  std::vector<bool> remove(mesh.triangles.size(), false);
  bool any = false;
  for (const auto& [key, members] : groups) {
    if (members.size() < 2) continue;
    any = true;
    for (const std::size_t i : members) remove[i] = true;
  }
  if (!any) return 0;
  std::unordered_map<std::uint64_t, int> directed;
  auto code = [](std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | b;
  };
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (remove[i]) continue;
    const auto& t = mesh.triangles[i];
    for (int e = 0; e < 3; ++e) ++directed[code(t[e], t[(e + 1) % 3])];
  }
  for (const auto& [key, members] : groups) {
    if (members.size() < 2) continue;
    for (const std::size_t i : members) {
      const auto& t = mesh.triangles[i];
      bool fits = true;
      for (int e = 0; e < 3; ++e) {
        fits = fits && directed.count(code(t[(e + 1) % 3], t[e])) == 1 &&
               directed.count(code(t[e], t[(e + 1) % 3])) == 0;
      }
      if (fits) {
        remove[i] = false;
        for (int e = 0; e < 3; ++e) ++directed[code(t[e], t[(e + 1) % 3])];
        break;
      }
    }
  }
  std::vector<std::array<std::uint32_t, 3>> kept;
  int removed = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (remove[i]) {
      ++removed;
    } else {
      kept.push_back(mesh.triangles[i]);
    }
  }
  mesh.triangles = std::move(kept);
  return removed;
}

void CheckClosedManifold(const TriangleMesh& mesh, const std::string& what) {
  if (mesh.empty()) throw std::runtime_error(what + ": the mesh holds no triangles");
  // Directed edge -> number of uses; a closed, consistently oriented mesh uses each directed
  // edge exactly once and its reverse exactly once.
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(mesh.triangles.size() * 3);
  auto code = [](std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | b;
  };
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      if (t[e] >= mesh.vertices_M.size()) {
        throw std::runtime_error(what + ": a triangle indexes a missing vertex");
      }
      ++directed[code(t[e], t[(e + 1) % 3])];
    }
  }
  for (const auto& [edge, uses] : directed) {
    const auto a = static_cast<std::uint32_t>(edge >> 32);
    const auto b = static_cast<std::uint32_t>(edge & 0xffffffffU);
    const auto reverse = directed.find(code(b, a));
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (uses != 1 || back != 1) {
      std::ostringstream msg;
      msg << what << ": not a closed manifold: edge (" << a << ", " << b << ") is used " << uses
          << " time(s) in that direction and " << back << " time(s) reversed";
      if (back == 0) msg << " (a hole or a boundary)";
      throw std::runtime_error(msg.str());
    }
  }
  CheckManifoldVertices(mesh, what);
  if (ComputeMassProperties(mesh).volume_m3 <= 0.0) {
    throw std::runtime_error(what + ": the triangles wind inwards (negative or zero volume)");
  }
}

void CheckManifoldVertices(const TriangleMesh& mesh, const std::string& what) {
  // Around each vertex v, a triangle (v, a, b) contributes the link edge a -> b. On a closed
  // manifold the link edges of v form one cycle; two cycles mean two surfaces touch only at v
  // (two cubes sharing a corner), which every edge test passes.
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> link(mesh.vertices_M.size());
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      throw std::runtime_error(what + ": not a closed manifold: a triangle repeats a vertex (" +
                               std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                               std::to_string(t[2]) + ")");
    }
    for (int e = 0; e < 3; ++e) link[t[e]].emplace_back(t[(e + 1) % 3], t[(e + 2) % 3]);
  }
  for (std::size_t v = 0; v < link.size(); ++v) {
    auto& edges = link[v];
    if (edges.empty()) continue;
    std::sort(edges.begin(), edges.end());
    // Follow a -> b -> ... from the first edge; the cycle must use every edge.
    std::size_t steps = 0;
    std::uint32_t at = edges.front().second;
    const std::uint32_t start = edges.front().first;
    while (steps < edges.size()) {
      ++steps;
      if (at == start) break;
      const auto next =
          std::lower_bound(edges.begin(), edges.end(), std::make_pair(at, std::uint32_t{0}));
      if (next == edges.end() || next->first != at) break;
      at = next->second;
    }
    if (at != start || steps != edges.size()) {
      throw std::runtime_error(what + ": not a closed manifold: the triangles around vertex " +
                               std::to_string(v) +
                               " form more than one fan (surfaces touching at a single point)");
    }
  }
}

MassProperties ComputeMassProperties(const TriangleMesh& mesh) {
  MassProperties m;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_M[t[0]];
    const Eigen::Vector3d& b = mesh.vertices_M[t[1]];
    const Eigen::Vector3d& c = mesh.vertices_M[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron volume with the origin
    m.volume_m3 += v;
    moment += v * (a + b + c) / 4.0;
  }
  if (std::abs(m.volume_m3) > 0.0) m.com_M = moment / m.volume_m3;
  return m;
}

double SurfaceArea(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    area += 0.5 * (mesh.vertices_M[t[1]] - mesh.vertices_M[t[0]])
                      .cross(mesh.vertices_M[t[2]] - mesh.vertices_M[t[0]])
                      .norm();
  }
  return area;
}

double UnitDouble(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;  // 53 random bits in [0, 1)
}

std::uint64_t SeedFromString(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  return h;
}

std::vector<SurfacePoint> SampleSurface(const TriangleMesh& mesh, std::size_t count,
                                        std::mt19937_64& rng) {
  std::vector<double> cumulative;
  cumulative.reserve(mesh.triangles.size());
  double total = 0.0;
  for (const auto& t : mesh.triangles) {
    total += 0.5 * (mesh.vertices_M[t[1]] - mesh.vertices_M[t[0]])
                       .cross(mesh.vertices_M[t[2]] - mesh.vertices_M[t[0]])
                       .norm();
    cumulative.push_back(total);
  }
  std::vector<SurfacePoint> out;
  if (total <= 0.0) return out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double pick = UnitDouble(rng) * total;
    const auto tri = static_cast<std::uint32_t>(std::min<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
        cumulative.size() - 1));
    double u = UnitDouble(rng);
    double v = UnitDouble(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const auto& t = mesh.triangles[tri];
    const Eigen::Vector3d& a = mesh.vertices_M[t[0]];
    const Eigen::Vector3d e1 = mesh.vertices_M[t[1]] - a;
    const Eigen::Vector3d e2 = mesh.vertices_M[t[2]] - a;
    out.push_back({a + u * e1 + v * e2, e1.cross(e2).normalized(), tri});
  }
  return out;
}

std::vector<SurfacePoint> ThinEvenly(const std::vector<SurfacePoint>& points, double spacing_m) {
  std::vector<SurfacePoint> kept;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells;
  auto cell = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / spacing_m)),
                           static_cast<int>(std::floor(p.y() / spacing_m)),
                           static_cast<int>(std::floor(p.z() / spacing_m)));
  };
  auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<std::int64_t>(c.x()) * 73856093LL) ^
           (static_cast<std::int64_t>(c.y()) * 19349663LL) ^
           (static_cast<std::int64_t>(c.z()) * 83492791LL);
  };
  const double s2 = spacing_m * spacing_m;
  for (const SurfacePoint& sp : points) {
    const Eigen::Vector3i c = cell(sp.p_M);
    bool close = false;
    for (int dx = -1; dx <= 1 && !close; ++dx) {
      for (int dy = -1; dy <= 1 && !close; ++dy) {
        for (int dz = -1; dz <= 1 && !close; ++dz) {
          const auto it = cells.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells.end()) continue;
          for (std::uint32_t k : it->second) {
            if ((kept[k].p_M - sp.p_M).squaredNorm() < s2) {
              close = true;
              break;
            }
          }
        }
      }
    }
    if (close) continue;
    cells[key(c)].push_back(static_cast<std::uint32_t>(kept.size()));
    kept.push_back(sp);
  }
  return kept;
}

MeshRaycaster::MeshRaycaster(const TriangleMesh& mesh) {
  tris_.reserve(mesh.triangles.size());
  const auto box = BoundingBox(mesh);
  box_min_ = box[0];
  box_max_ = box[1];
  for (const auto& t : mesh.triangles) {
    Tri tri;
    tri.a = mesh.vertices_M[t[0]];
    tri.e1 = mesh.vertices_M[t[1]] - tri.a;
    tri.e2 = mesh.vertices_M[t[2]] - tri.a;
    tri.n = tri.e1.cross(tri.e2);
    const double norm = tri.n.norm();
    tri.n = norm > 0.0 ? Eigen::Vector3d(tri.n / norm) : Eigen::Vector3d::UnitZ();
    tri.lo = tri.a.cwiseMin(tri.a + tri.e1).cwiseMin(tri.a + tri.e2);
    tri.hi = tri.a.cwiseMax(tri.a + tri.e1).cwiseMax(tri.a + tri.e2);
    tris_.push_back(tri);
  }
}

std::vector<MeshRaycaster::Hit> MeshRaycaster::AllHits(const Eigen::Vector3d& origin_M,
                                                       const Eigen::Vector3d& dir_M, double t_min,
                                                       double t_max) const {
  std::vector<Hit> hits;
  // Slab test against the bounding box (slightly grown) first.
  double lo = t_min;
  double hi = t_max;
  for (int k = 0; k < 3; ++k) {
    const double pad = 1e-6;
    if (std::abs(dir_M[k]) < 1e-15) {
      if (origin_M[k] < box_min_[k] - pad || origin_M[k] > box_max_[k] + pad) return hits;
      continue;
    }
    double t0 = (box_min_[k] - pad - origin_M[k]) / dir_M[k];
    double t1 = (box_max_[k] + pad - origin_M[k]) / dir_M[k];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return hits;
  }
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    double t = 0.0;
    if (Intersect(tris_[i], origin_M, dir_M, t_min, t_max, t)) {
      hits.push_back({t, tris_[i].n, static_cast<std::uint32_t>(i)});
    }
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
    return a.t < b.t || (a.t == b.t && a.triangle < b.triangle);
  });
  return hits;
}

std::vector<MeshRaycaster::Hit> MeshRaycaster::AllHits(
    const Eigen::Vector3d& origin_M, const Eigen::Vector3d& dir_M, double t_min, double t_max,
    const std::vector<std::uint32_t>& subset) const {
  std::vector<Hit> hits;
  for (const std::uint32_t i : subset) {
    double t = 0.0;
    if (Intersect(tris_[i], origin_M, dir_M, t_min, t_max, t)) hits.push_back({t, tris_[i].n, i});
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
    return a.t < b.t || (a.t == b.t && a.triangle < b.triangle);
  });
  return hits;
}

std::vector<std::uint32_t> MeshRaycaster::TrianglesInBox(const Eigen::Vector3d& lo,
                                                         const Eigen::Vector3d& hi) const {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    if ((tris_[i].hi.array() >= lo.array()).all() && (tris_[i].lo.array() <= hi.array()).all()) {
      out.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return out;
}

namespace {

// Separating-axis overlap of a triangle (v0, v1, v2, in box coordinates centred on the box) and
// the box of half extents h.
bool TriangleOverlapsBox(const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                         const Eigen::Vector3d& v2, const Eigen::Vector3d& h) {
  const Eigen::Vector3d e[3] = {v1 - v0, v2 - v1, v0 - v2};
  const auto separated = [&](const Eigen::Vector3d& axis) {
    const double p0 = v0.dot(axis), p1 = v1.dot(axis), p2 = v2.dot(axis);
    const double r =
        h.x() * std::abs(axis.x()) + h.y() * std::abs(axis.y()) + h.z() * std::abs(axis.z());
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
  };
  for (int k = 0; k < 3; ++k) {
    if (separated(Eigen::Vector3d::Unit(k))) return false;
  }
  if (separated(e[0].cross(e[1]))) return false;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k).cross(e[i]);
      if (axis.squaredNorm() > 1e-24 && separated(axis)) return false;
    }
  }
  return true;
}

}  // namespace

bool MeshRaycaster::BoxTouches(const Eigen::Isometry3d& X, const Eigen::Vector3d& lo,
                               const Eigen::Vector3d& hi) const {
  Eigen::Vector3d wlo = Eigen::Vector3d::Constant(1e18);
  Eigen::Vector3d whi = Eigen::Vector3d::Constant(-1e18);
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner =
        X * Eigen::Vector3d((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                            (c & 4) ? hi.z() : lo.z());
    wlo = wlo.cwiseMin(corner);
    whi = whi.cwiseMax(corner);
  }
  const Eigen::Isometry3d X_inv = X.inverse();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const Eigen::Vector3d half = 0.5 * (hi - lo);
  for (const Tri& tri : tris_) {
    if ((tri.hi.array() < wlo.array()).any() || (tri.lo.array() > whi.array()).any()) continue;
    const Eigen::Vector3d a = X_inv * tri.a - centre;
    const Eigen::Vector3d b = X_inv * (tri.a + tri.e1) - centre;
    const Eigen::Vector3d c = X_inv * (tri.a + tri.e2) - centre;
    if (TriangleOverlapsBox(a, b, c, half)) return true;
  }
  return false;
}

bool MeshRaycaster::Intersect(const Tri& tri, const Eigen::Vector3d& origin,
                              const Eigen::Vector3d& dir, double t_min, double t_max,
                              double& t) const {
  const Eigen::Vector3d pvec = dir.cross(tri.e2);
  const double det = tri.e1.dot(pvec);
  if (std::abs(det) < 1e-18) return false;
  const double inv = 1.0 / det;
  const Eigen::Vector3d tvec = origin - tri.a;
  const double u = tvec.dot(pvec) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d qvec = tvec.cross(tri.e1);
  const double v = dir.dot(qvec) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  t = tri.e2.dot(qvec) * inv;
  return t > t_min && t < t_max;
}

bool MeshRaycaster::Inside(const Eigen::Vector3d& p_M) const {
  for (int k = 0; k < 3; ++k) {
    if (p_M[k] < box_min_[k] || p_M[k] > box_max_[k]) return false;
  }
  // An irrational-looking direction avoids edges and vertices of the regular meshes we build.
  const Eigen::Vector3d dir = Eigen::Vector3d(0.5773, 0.3127, 0.7541).normalized();
  const std::vector<Hit> hits = AllHits(p_M, dir);
  // Parity; a crossing counted twice at a shared edge is filtered by merging equal t.
  int crossings = 0;
  double last = -1.0;
  for (const Hit& h : hits) {
    if (std::abs(h.t - last) < 1e-12) continue;
    last = h.t;
    ++crossings;
  }
  return (crossings % 2) == 1;
}

void WriteObj(const TriangleMesh& mesh, const std::string& path, const std::string& comment) {
  std::string out;
  out.reserve(mesh.vertices_M.size() * 40 + mesh.triangles.size() * 24);
  out += "# " + comment + "\n";
  char line[128];
  for (const auto& v : mesh.vertices_M) {
    std::snprintf(line, sizeof(line), "v %.6f %.6f %.6f\n", v.x() == 0.0 ? 0.0 : v.x(),
                  v.y() == 0.0 ? 0.0 : v.y(), v.z() == 0.0 ? 0.0 : v.z());
    out += line;
  }
  for (const auto& t : mesh.triangles) {
    std::snprintf(line, sizeof(line), "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
    out += line;
  }
  common::WriteFileAtomically(path, out);
}

void AppendMesh(const TriangleMesh& part, TriangleMesh& mesh) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices_M.size());
  mesh.vertices_M.insert(mesh.vertices_M.end(), part.vertices_M.begin(), part.vertices_M.end());
  for (const auto& t : part.triangles) {
    mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
}

TriangleMesh ConvexHullMesh(const std::vector<Eigen::Vector3d>& points) {
  TriangleMesh hull;
  if (points.size() < 4) return hull;
  btConvexHullComputer computer;
  computer.compute(points[0].data(), static_cast<int>(sizeof(Eigen::Vector3d)),
                   static_cast<int>(points.size()), 0.0F, 0.0F);
  for (int i = 0; i < computer.vertices.size(); ++i) {
    hull.vertices_M.push_back(points[static_cast<std::size_t>(computer.original_vertex_index[i])]);
  }
  for (int f = 0; f < computer.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    std::vector<std::uint32_t> loop;
    const btConvexHullComputer::Edge* e = first;
    do {
      loop.push_back(static_cast<std::uint32_t>(e->getSourceVertex()));
      e = e->getNextEdgeOfFace();
    } while (e != first);
    for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
      hull.triangles.push_back({loop[0], loop[k], loop[k + 1]});
    }
  }
  return hull;
}

}  // namespace vantage::sim
