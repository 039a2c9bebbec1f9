#include "sim/laser/ray_scene.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "sim/core/convert.h"

namespace vantage::sim {

RayBackend ParseRayBackend(std::string_view name) {
  if (name == "bvh") return RayBackend::kBvh;
  if (name == "bullet") return RayBackend::kBullet;
  throw std::invalid_argument("unknown ray backend '" + std::string(name) +
                              "' (known: bvh, bullet)");
}

std::string_view RayBackendName(RayBackend backend) {
  return backend == RayBackend::kBvh ? "bvh" : "bullet";
}

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr std::uint32_t kNoHint = std::numeric_limits<std::uint32_t>::max();

// ---------------------------------------------------------------------------------------------
// Triangle BVH (backend kBvh).
//
// Built as a binary tree (binned SAH, leaves of at most kMaxLeaf triangles), then collapsed
// into a 4-wide tree: every node holds the boxes of up to four children side by side (structure
// of arrays), so one ray meets all four with one 4-lane slab test; every leaf is one packet of
// up to four triangles tested with one 4-lane Möller–Trumbore. Nodes are stored depth first.
// The traversal visits hit children nearest first and skips what lies beyond the closest hit
// so far. All arithmetic is IEEE single precision, lane by lane, so the answer is the same
// whatever thread casts the ray and whatever ray was cast before.

// A triangle ready for Möller–Trumbore: one vertex and two edges, in W.
struct Triangle {
  std::array<float, 3> v0;
  std::array<float, 3> e1;
  std::array<float, 3> e2;
  std::int32_t body_index;
};

// Four floats, one per lane: SSE2 on x86-64 (part of the baseline ISA), plain loops elsewhere.
#if defined(__SSE2__)
struct F4 {
  __m128 v;
};
inline F4 Load(const float* p) { return {_mm_load_ps(p)}; }
inline F4 Splat(float x) { return {_mm_set1_ps(x)}; }
inline F4 operator+(F4 a, F4 b) { return {_mm_add_ps(a.v, b.v)}; }
inline F4 operator-(F4 a, F4 b) { return {_mm_sub_ps(a.v, b.v)}; }
inline F4 operator*(F4 a, F4 b) { return {_mm_mul_ps(a.v, b.v)}; }
inline F4 operator/(F4 a, F4 b) { return {_mm_div_ps(a.v, b.v)}; }
inline F4 Min(F4 a, F4 b) { return {_mm_min_ps(a.v, b.v)}; }
inline F4 Max(F4 a, F4 b) { return {_mm_max_ps(a.v, b.v)}; }
inline F4 Abs(F4 a) { return {_mm_andnot_ps(_mm_set1_ps(-0.0F), a.v)}; }
// Comparisons give a lane mask as a 4-bit integer (bit k: lane k).
inline int Le(F4 a, F4 b) { return _mm_movemask_ps(_mm_cmple_ps(a.v, b.v)); }
inline int Ge(F4 a, F4 b) { return _mm_movemask_ps(_mm_cmpge_ps(a.v, b.v)); }
inline void Store(float* p, F4 a) { _mm_store_ps(p, a.v); }
#else
struct F4 {
  std::array<float, 4> v;
};
template <class Op>
inline F4 Lanes(F4 a, F4 b, Op op) {
  return {{op(a.v[0], b.v[0]), op(a.v[1], b.v[1]), op(a.v[2], b.v[2]), op(a.v[3], b.v[3])}};
}
inline F4 Load(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
inline F4 Splat(float x) { return {{x, x, x, x}}; }
inline F4 operator+(F4 a, F4 b) {
  return Lanes(a, b, [](float x, float y) { return x + y; });
}
inline F4 operator-(F4 a, F4 b) {
  return Lanes(a, b, [](float x, float y) { return x - y; });
}
inline F4 operator*(F4 a, F4 b) {
  return Lanes(a, b, [](float x, float y) { return x * y; });
}
inline F4 operator/(F4 a, F4 b) {
  return Lanes(a, b, [](float x, float y) { return x / y; });
}
inline F4 Min(F4 a, F4 b) {
  return Lanes(a, b, [](float x, float y) { return x < y ? x : y; });
}
inline F4 Max(F4 a, F4 b) {
  return Lanes(a, b, [](float x, float y) { return x > y ? x : y; });
}
inline F4 Abs(F4 a) {
  return {{std::abs(a.v[0]), std::abs(a.v[1]), std::abs(a.v[2]), std::abs(a.v[3])}};
}
inline int Le(F4 a, F4 b) {
  int m = 0;
  for (int k = 0; k < 4; ++k) m |= a.v[k] <= b.v[k] ? 1 << k : 0;
  return m;
}
inline int Ge(F4 a, F4 b) { return Le(b, a); }
inline void Store(float* p, F4 a) { std::copy(a.v.begin(), a.v.end(), p); }
#endif

// A child reference: an interior node's index, or (high bit set) a leaf packet's index.
constexpr std::uint32_t kLeafBit = 0x80000000U;

// 128 bytes: the boxes of up to four children, lane k = child k. Unused lanes are masked off by
// `valid`. Rows: lo x, y, z, hi x, y, z.
struct alignas(16) Node4 {
  std::array<std::array<float, 4>, 6> bounds;
  std::array<std::uint32_t, 4> child;
  std::uint32_t valid = 0;  // bit k: lane k holds a child
  std::array<std::uint32_t, 3> pad{};
};
static_assert(sizeof(Node4) == 128);

// Up to four triangles of one leaf, lane by lane. Unused lanes have zero edges (det = 0: never
// hit). `id` is the triangle's index in the input order, used to break ties between hits at
// the same distance.
struct alignas(16) Tri4 {
  std::array<std::array<float, 4>, 9> rows;  // v0 x y z, e1 x y z, e2 x y z
  std::array<std::int32_t, 4> body;
  std::array<std::uint32_t, 4> id;
};

// Per-ray constants of the traversal.
struct RayData {
  float ox, oy, oz, dx, dy, dz;
  F4 ixv, iyv, izv, oixv, oiyv, oizv;  // 1/d and o/d, splatted
  int near_x, near_y, near_z;          // the row of the entry plane per axis (lo or hi)
  float t_min;
};

// The closest hit so far. Between hits at the same t the lower triangle id wins, so the answer
// does not depend on the order leaves are visited in (nor on the hint).
struct Best {
  float t;
  std::int32_t body = -1;
  std::uint32_t id = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t packet = kNoHint;
};

struct Box {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(kInf);
  Eigen::Vector3f hi = Eigen::Vector3f::Constant(-kInf);
  void Grow(const Eigen::Vector3f& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void Grow(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  float HalfArea() const {
    if (lo.x() > hi.x()) return 0.0F;
    const Eigen::Vector3f d = hi - lo;
    return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
  }
};

struct BuildPrim {
  Box box;
  Eigen::Vector3f centroid;
  std::uint32_t triangle;
};

// The binary tree of the build. Interior: count == 0, children at first and first + 1. Leaf:
// prims [first, first + count).
struct BinaryNode {
  Box box;  // padded
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

constexpr int kBins = 16;
constexpr std::uint32_t kMaxLeaf = 4;

class Bvh {
 public:
  explicit Bvh(const std::vector<Triangle>& triangles) {
    if (triangles.empty()) return;
    std::vector<BuildPrim> prims(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      const Triangle& t = triangles[i];
      const Eigen::Vector3f v0(t.v0[0], t.v0[1], t.v0[2]);
      const Eigen::Vector3f v1 = v0 + Eigen::Vector3f(t.e1[0], t.e1[1], t.e1[2]);
      const Eigen::Vector3f v2 = v0 + Eigen::Vector3f(t.e2[0], t.e2[1], t.e2[2]);
      prims[i].box.Grow(v0);
      prims[i].box.Grow(v1);
      prims[i].box.Grow(v2);
      prims[i].centroid = (v0 + v1 + v2) / 3.0F;
      prims[i].triangle = static_cast<std::uint32_t>(i);
    }
    std::vector<BinaryNode> binary;
    binary.reserve(2 * prims.size() + 1);
    BuildBinary(binary, prims);
    // The traversal stack holds at most three entries per level.
    if (Depth(binary) >= 64) throw std::runtime_error("ray scene BVH deeper than 64 levels");
    nodes_.reserve(binary.size() / 2 + 1);
    nodes_.emplace_back();
    std::vector<std::uint32_t> root_children;
    if (binary[0].count > 0) {
      root_children.push_back(0);
    } else {
      root_children = {binary[0].first, binary[0].first + 1};
    }
    Collapse(0, root_children, binary, prims, triangles);
  }

  int triangle_count() const { return triangle_count_; }

  /// Casts one ray. `hint` (in/out) is a leaf packet to test first, or kNoHint; on return it is
  /// the hit's packet (unchanged on a miss).
  RayHit Cast(const Ray& ray, std::uint32_t& hint) const {
    RayHit result;
    if (nodes_.empty()) return result;
    RayData r;
    r.ox = static_cast<float>(ray.origin_W.x());
    r.oy = static_cast<float>(ray.origin_W.y());
    r.oz = static_cast<float>(ray.origin_W.z());
    r.dx = static_cast<float>(ray.direction_W.x());
    r.dy = static_cast<float>(ray.direction_W.y());
    r.dz = static_cast<float>(ray.direction_W.z());
    auto inverse = [](float c) {
      constexpr float kTiny = 1e-30F;
      return 1.0F / (std::abs(c) > kTiny ? c : std::copysign(kTiny, c));
    };
    const float ix = inverse(r.dx), iy = inverse(r.dy), iz = inverse(r.dz);
    r.ixv = Splat(ix);
    r.iyv = Splat(iy);
    r.izv = Splat(iz);
    r.oixv = Splat(r.ox * ix);
    r.oiyv = Splat(r.oy * iy);
    r.oizv = Splat(r.oz * iz);
    // Entering a slab through its lo plane when the direction is positive, else through hi.
    r.near_x = ix >= 0.0F ? 0 : 3;
    r.near_y = iy >= 0.0F ? 1 : 4;
    r.near_z = iz >= 0.0F ? 2 : 5;
    r.t_min = static_cast<float>(ray.t_min);
    Best best;
    best.t = static_cast<float>(ray.t_max);

    // A neighbouring ray's leaf first: its hit bounds the traversal from the start.
    if (hint < packets_.size()) TestPacket(hint, r, best);

    struct Entry {
      std::uint32_t ref;
      float t;
    };
    std::array<Entry, 3 * 64> stack;
    int top = 0;
    std::uint32_t current = 0;
    for (;;) {
      if ((current & kLeafBit) == 0) {
        const Node4& n = nodes_[current];
        const F4 tnx = Load(n.bounds[r.near_x].data()) * r.ixv - r.oixv;
        const F4 tfx = Load(n.bounds[FarRow(r.near_x)].data()) * r.ixv - r.oixv;
        const F4 tny = Load(n.bounds[r.near_y].data()) * r.iyv - r.oiyv;
        const F4 tfy = Load(n.bounds[FarRow(r.near_y)].data()) * r.iyv - r.oiyv;
        const F4 tnz = Load(n.bounds[r.near_z].data()) * r.izv - r.oizv;
        const F4 tfz = Load(n.bounds[FarRow(r.near_z)].data()) * r.izv - r.oizv;
        const F4 t0 = Max(Max(tnx, tny), Max(tnz, Splat(r.t_min)));
        const F4 t1 = Min(Min(tfx, tfy), Min(tfz, Splat(best.t)));
        const int mask = Le(t0, t1) & static_cast<int>(n.valid);
        if (mask != 0) {
          alignas(16) std::array<float, 4> t_enter;
          Store(t_enter.data(), t0);
          // Gather the hit children, nearest first (ties: lower lane first).
          std::array<Entry, 4> hit;
          int count = 0;
          for (int k = 0; k < 4; ++k) {
            if ((mask >> k & 1) == 0) continue;
            Entry e{n.child[k], t_enter[k]};
            int j = count++;
            while (j > 0 && hit[j - 1].t > e.t) {
              hit[j] = hit[j - 1];
              --j;
            }
            hit[j] = e;
          }
          for (int j = count - 1; j > 0; --j) stack[top++] = hit[j];
          current = hit[0].ref;
          continue;
        }
      } else {
        TestPacket(current & ~kLeafBit, r, best);
      }
      // Pop the next node that may still hold a closer hit.
      bool found = false;
      while (top > 0) {
        const Entry e = stack[--top];
        if (e.t <= best.t) {
          current = e.ref;
          found = true;
          break;
        }
      }
      if (!found) break;
    }
    if (best.body >= 0) {
      result.body_index = best.body;
      result.distance_m = static_cast<double>(best.t);
      hint = best.packet;
    }
    return result;
  }

 private:
  static int FarRow(int near_row) { return near_row < 3 ? near_row + 3 : near_row - 3; }

  // Möller–Trumbore on the packet's four lanes, with barycentric limits widened by kEdge so
  // that a ray through a shared edge or vertex cannot slip between two triangles by rounding.
  void TestPacket(std::uint32_t index, const RayData& r, Best& best) const {
    constexpr float kEdge = 1e-6F;
    const Tri4& p = packets_[index];
    const F4 dx = Splat(r.dx), dy = Splat(r.dy), dz = Splat(r.dz);
    const F4 e1x = Load(p.rows[3].data()), e1y = Load(p.rows[4].data()),
             e1z = Load(p.rows[5].data());
    const F4 e2x = Load(p.rows[6].data()), e2y = Load(p.rows[7].data()),
             e2z = Load(p.rows[8].data());
    // p = d × e2, det = e1 · p
    const F4 px = dy * e2z - dz * e2y;
    const F4 py = dz * e2x - dx * e2z;
    const F4 pz = dx * e2y - dy * e2x;
    const F4 det = e1x * px + e1y * py + e1z * pz;
    int mask = Ge(Abs(det), Splat(1e-20F));
    if (mask == 0) return;
    const F4 inv_det = Splat(1.0F) / det;
    const F4 sx = Splat(r.ox) - Load(p.rows[0].data());
    const F4 sy = Splat(r.oy) - Load(p.rows[1].data());
    const F4 sz = Splat(r.oz) - Load(p.rows[2].data());
    const F4 u = (sx * px + sy * py + sz * pz) * inv_det;
    mask &= Ge(u, Splat(-kEdge)) & Le(u, Splat(1.0F + kEdge));
    if (mask == 0) return;
    // q = s × e1
    const F4 qx = sy * e1z - sz * e1y;
    const F4 qy = sz * e1x - sx * e1z;
    const F4 qz = sx * e1y - sy * e1x;
    const F4 v = (dx * qx + dy * qy + dz * qz) * inv_det;
    mask &= Ge(v, Splat(-kEdge)) & Le(u + v, Splat(1.0F + kEdge));
    if (mask == 0) return;
    const F4 t = (e2x * qx + e2y * qy + e2z * qz) * inv_det;
    mask &= Ge(t, Splat(r.t_min)) & Le(t, Splat(best.t));
    if (mask == 0) return;
    alignas(16) std::array<float, 4> ts;
    Store(ts.data(), t);
    for (int k = 0; k < 4; ++k) {
      if ((mask >> k & 1) == 0) continue;
      if (ts[k] < best.t || (ts[k] == best.t && p.id[k] < best.id)) {
        best.t = ts[k];
        best.body = p.body[k];
        best.id = p.id[k];
        best.packet = index;
      }
    }
  }

  // Appends a leaf packet for prims [first, first + count) and returns its reference.
  std::uint32_t MakePacket(const BinaryNode& leaf, const std::vector<BuildPrim>& prims,
                           const std::vector<Triangle>& triangles) {
    Tri4 packet{};
    for (std::uint32_t k = 0; k < 4; ++k) {
      if (k >= leaf.count) {
        packet.body[k] = -1;
        packet.id[k] = std::numeric_limits<std::uint32_t>::max();
        continue;  // zero edges: never hit
      }
      const std::uint32_t id = prims[leaf.first + k].triangle;
      const Triangle& t = triangles[id];
      for (int a = 0; a < 3; ++a) {
        packet.rows[a][k] = t.v0[a];
        packet.rows[3 + a][k] = t.e1[a];
        packet.rows[6 + a][k] = t.e2[a];
      }
      packet.body[k] = t.body_index;
      packet.id[k] = id;
    }
    packets_.push_back(packet);
    triangle_count_ += static_cast<int>(leaf.count);
    return static_cast<std::uint32_t>(packets_.size() - 1) | kLeafBit;
  }

  // Fills nodes_[node] with up to four children, starting from the binary nodes `children` and
  // opening the largest interior one until there are four; then recurses, depth first.
  void Collapse(std::uint32_t node, std::vector<std::uint32_t> children,
                const std::vector<BinaryNode>& binary, const std::vector<BuildPrim>& prims,
                const std::vector<Triangle>& triangles) {
    while (children.size() < 4) {
      int open = -1;
      float largest = -1.0F;
      for (std::size_t k = 0; k < children.size(); ++k) {
        const BinaryNode& b = binary[children[k]];
        if (b.count == 0 && b.box.HalfArea() > largest) {
          largest = b.box.HalfArea();
          open = static_cast<int>(k);
        }
      }
      if (open < 0) break;
      const std::uint32_t first = binary[children[open]].first;
      children[open] = first;
      children.insert(children.begin() + open + 1, first + 1);
    }
    Node4 n{};
    for (auto& row : n.bounds) row.fill(0.0F);
    for (std::size_t k = 0; k < children.size(); ++k) {
      const Box& box = binary[children[k]].box;
      for (int a = 0; a < 3; ++a) {
        n.bounds[a][k] = box.lo[a];
        n.bounds[3 + a][k] = box.hi[a];
      }
      n.valid |= 1U << k;
    }
    nodes_[node] = n;
    for (std::size_t k = 0; k < children.size(); ++k) {
      const BinaryNode& b = binary[children[k]];
      if (b.count > 0) {
        nodes_[node].child[k] = MakePacket(b, prims, triangles);
      } else {
        const auto index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.emplace_back();
        nodes_[node].child[k] = index;
        Collapse(index, {b.first, b.first + 1}, binary, prims, triangles);
      }
    }
  }

  static void SetBounds(BinaryNode& node, const std::vector<BuildPrim>& prims, std::uint32_t begin,
                        std::uint32_t end) {
    Box box;
    for (std::uint32_t i = begin; i < end; ++i) box.Grow(prims[i].box);
    // Widen by a hair so that float rounding in the slab test cannot reject a ray that hits a
    // triangle lying exactly on the box's face (flat boxes of a table top, for instance).
    const Eigen::Vector3f pad = (box.hi - box.lo).cwiseAbs() * 1e-5F +
                                Eigen::Vector3f::Constant(1e-6F) +
                                box.lo.cwiseAbs().cwiseMax(box.hi.cwiseAbs()) * 1e-6F;
    node.box.lo = box.lo - pad;
    node.box.hi = box.hi + pad;
  }

  static void BuildBinary(std::vector<BinaryNode>& nodes, std::vector<BuildPrim>& prims) {
    // Iterative with an explicit stack: deep meshes must not overflow the call stack.
    struct Task {
      std::uint32_t node, begin, end;
    };
    nodes.emplace_back();
    std::vector<Task> tasks{{0, 0, static_cast<std::uint32_t>(prims.size())}};
    while (!tasks.empty()) {
      const Task task = tasks.back();
      tasks.pop_back();
      SetBounds(nodes[task.node], prims, task.begin, task.end);
      const std::uint32_t count = task.end - task.begin;
      Box centroids;
      Box bounds;
      for (std::uint32_t i = task.begin; i < task.end; ++i) {
        centroids.Grow(prims[i].centroid);
        bounds.Grow(prims[i].box);
      }
      // Binned SAH: find the cheapest plane among kBins - 1 per axis.
      float best_cost = kInf;
      int best_axis = -1;
      int best_split = 0;
      for (int axis = 0; axis < 3; ++axis) {
        const float lo = centroids.lo[axis];
        const float extent = centroids.hi[axis] - lo;
        if (!(extent > 0.0F)) continue;
        std::array<Box, kBins> bin_box;
        std::array<std::uint32_t, kBins> bin_count{};
        const float scale = kBins / extent;
        for (std::uint32_t i = task.begin; i < task.end; ++i) {
          const int b =
              std::min(kBins - 1, static_cast<int>((prims[i].centroid[axis] - lo) * scale));
          bin_box[b].Grow(prims[i].box);
          ++bin_count[b];
        }
        std::array<float, kBins> right_area{};
        std::array<std::uint32_t, kBins> right_count{};
        Box acc;
        std::uint32_t n = 0;
        for (int b = kBins - 1; b > 0; --b) {
          acc.Grow(bin_box[b]);
          n += bin_count[b];
          right_area[b] = acc.HalfArea();
          right_count[b] = n;
        }
        acc = Box{};
        n = 0;
        for (int b = 0; b < kBins - 1; ++b) {
          acc.Grow(bin_box[b]);
          n += bin_count[b];
          const float cost = acc.HalfArea() * static_cast<float>(n) +
                             right_area[b + 1] * static_cast<float>(right_count[b + 1]);
          if (n > 0 && right_count[b + 1] > 0 && cost < best_cost) {
            best_cost = cost;
            best_axis = axis;
            best_split = b + 1;
          }
        }
      }
      const float leaf_cost = bounds.HalfArea() * static_cast<float>(count);
      std::uint32_t mid = 0;
      if (best_axis >= 0 && (count > kMaxLeaf || best_cost + bounds.HalfArea() < leaf_cost)) {
        const float lo = centroids.lo[best_axis];
        const float scale = kBins / (centroids.hi[best_axis] - lo);
        auto* split = std::partition(
            prims.data() + task.begin, prims.data() + task.end, [&](const BuildPrim& p) {
              return std::min(kBins - 1, static_cast<int>((p.centroid[best_axis] - lo) * scale)) <
                     best_split;
            });
        mid = static_cast<std::uint32_t>(split - prims.data());
      } else if (count > kMaxLeaf) {
        mid = task.begin + count / 2;  // all centroids coincide: split the list in half
      } else {
        nodes[task.node].first = task.begin;
        nodes[task.node].count = count;
        continue;
      }
      const auto left = static_cast<std::uint32_t>(nodes.size());
      nodes[task.node].first = left;
      nodes[task.node].count = 0;
      nodes.emplace_back();
      nodes.emplace_back();
      tasks.push_back({left + 1, mid, task.end});
      tasks.push_back({left, task.begin, mid});
    }
  }

  static int Depth(const std::vector<BinaryNode>& nodes) {
    int depth = 0;
    std::vector<std::pair<std::uint32_t, int>> todo{{0U, 1}};
    while (!todo.empty()) {
      const auto [i, d] = todo.back();
      todo.pop_back();
      depth = std::max(depth, d);
      if (nodes[i].count == 0) {
        todo.push_back({nodes[i].first, d + 1});
        todo.push_back({nodes[i].first + 1, d + 1});
      }
    }
    return depth;
  }

  std::vector<Node4> nodes_;
  std::vector<Tri4> packets_;
  int triangle_count_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Bullet (backend kBullet).

// One body's triangle mesh as Bullet holds it: the arrays it points into and the shape over them.
struct BulletBody {
  int body_index = -1;
  std::vector<btScalar> vertices_B;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> mesh;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  btTransform X_WB;
};

// A collision world owned by one thread at a time, sharing the bodies' shapes.
class BulletWorld {
 public:
  explicit BulletWorld(const std::vector<std::unique_ptr<BulletBody>>& bodies)
      : dispatcher_(&configuration_), world_(&dispatcher_, &broadphase_, &configuration_) {
    for (const auto& body : bodies) {
      auto object = std::make_unique<btCollisionObject>();
      object->setCollisionShape(body->shape.get());
      object->setWorldTransform(body->X_WB);
      object->setUserIndex(body->body_index);
      world_.addCollisionObject(object.get());
      objects_.push_back(std::move(object));
    }
    world_.updateAabbs();
  }
  ~BulletWorld() {
    for (const auto& object : objects_) world_.removeCollisionObject(object.get());
  }
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  RayHit Cast(const Ray& ray) {
    const Eigen::Vector3d from = ray.origin_W + ray.t_min * ray.direction_W;
    const Eigen::Vector3d to = ray.origin_W + ray.t_max * ray.direction_W;
    const btVector3 bt_from = ToBullet(from);
    const btVector3 bt_to = ToBullet(to);
    btCollisionWorld::ClosestRayResultCallback callback(bt_from, bt_to);
    world_.rayTest(bt_from, bt_to, callback);
    RayHit hit;
    if (callback.hasHit() && callback.m_collisionObject != nullptr) {
      hit.body_index = callback.m_collisionObject->getUserIndex();
      hit.distance_m = ray.t_min + static_cast<double>(callback.m_closestHitFraction) *
                                       static_cast<double>((bt_to - bt_from).length());
    }
    return hit;
  }

 private:
  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;
};

}  // namespace

struct RayScene::Impl {
  RayBackend backend = RayBackend::kBvh;
  int triangle_count = 0;
  std::unique_ptr<Bvh> bvh;
  std::vector<std::unique_ptr<BulletBody>> bullet_bodies;
  // Idle Bullet worlds. A caller takes one for the duration of its casts and gives it back, so
  // no world is ever used by two threads at once.
  mutable std::mutex pool_mutex;
  mutable std::vector<std::unique_ptr<BulletWorld>> pool;

  std::unique_ptr<BulletWorld> Acquire() const {
    {
      std::lock_guard lock(pool_mutex);
      if (!pool.empty()) {
        auto world = std::move(pool.back());
        pool.pop_back();
        return world;
      }
    }
    return std::make_unique<BulletWorld>(bullet_bodies);
  }
  void Release(std::unique_ptr<BulletWorld> world) const {
    std::lock_guard lock(pool_mutex);
    pool.push_back(std::move(world));
  }

  void CastRange(std::span<const Ray> rays, std::span<RayHit> hits) const {
    if (backend == RayBackend::kBvh) {
      // Consecutive rays (beams of a scan line) mostly hit the same triangle: start each from the
      // previous hit. The result does not depend on it (see Bvh::Cast), so blocks may split
      // anywhere.
      std::uint32_t hint = kNoHint;
      for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = bvh->Cast(rays[i], hint);
      return;
    }
    std::unique_ptr<BulletWorld> world = Acquire();
    for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = world->Cast(rays[i]);
    Release(std::move(world));
  }
};

RayScene::RayScene(const WorldGeometry& geometry, RayBackend backend)
    : impl_(std::make_unique<Impl>()) {
  impl_->backend = backend;
  std::vector<Triangle> triangles;
  for (std::size_t b = 0; b < geometry.bodies.size(); ++b) {
    const BodyGeometry& body = geometry.bodies[b];
    if (!body.mesh) {
      throw std::invalid_argument("ray scene: body '" + body.name + "' has no mesh");
    }
    const TriangleMesh& mesh = *body.mesh;
    for (const auto& tri : mesh.triangles) {
      for (std::uint32_t index : tri) {
        if (index >= mesh.vertices_M.size()) {
          throw std::invalid_argument("ray scene: body '" + body.name +
                                      "' has a triangle index out of range");
        }
      }
    }
    if (mesh.empty()) continue;
    impl_->triangle_count += static_cast<int>(mesh.triangles.size());
    if (backend == RayBackend::kBvh) {
      std::vector<Eigen::Vector3f> v_W(mesh.vertices_M.size());
      for (std::size_t i = 0; i < v_W.size(); ++i) {
        v_W[i] = (body.X_WB * mesh.vertices_M[i]).cast<float>();
      }
      for (const auto& tri : mesh.triangles) {
        const Eigen::Vector3f& a = v_W[tri[0]];
        const Eigen::Vector3f e1 = v_W[tri[1]] - a;
        const Eigen::Vector3f e2 = v_W[tri[2]] - a;
        triangles.push_back({{a.x(), a.y(), a.z()},
                             {e1.x(), e1.y(), e1.z()},
                             {e2.x(), e2.y(), e2.z()},
                             static_cast<std::int32_t>(b)});
      }
    } else {
      auto bullet = std::make_unique<BulletBody>();
      bullet->body_index = static_cast<int>(b);
      for (const Eigen::Vector3d& v : mesh.vertices_M) {
        bullet->vertices_B.push_back(static_cast<btScalar>(v.x()));
        bullet->vertices_B.push_back(static_cast<btScalar>(v.y()));
        bullet->vertices_B.push_back(static_cast<btScalar>(v.z()));
      }
      for (const auto& tri : mesh.triangles) {
        for (std::uint32_t index : tri) bullet->indices.push_back(static_cast<int>(index));
      }
      bullet->mesh = std::make_unique<btTriangleIndexVertexArray>(
          static_cast<int>(mesh.triangles.size()), bullet->indices.data(),
          static_cast<int>(3 * sizeof(int)), static_cast<int>(mesh.vertices_M.size()),
          bullet->vertices_B.data(), static_cast<int>(3 * sizeof(btScalar)));
      bullet->shape = std::make_unique<btBvhTriangleMeshShape>(bullet->mesh.get(), true, true);
      bullet->X_WB = ToBullet(body.X_WB);
      impl_->bullet_bodies.push_back(std::move(bullet));
    }
  }
  if (backend == RayBackend::kBvh) impl_->bvh = std::make_unique<Bvh>(triangles);
}

RayScene::~RayScene() = default;
RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;

RayBackend RayScene::backend() const { return impl_->backend; }
int RayScene::triangle_count() const { return impl_->triangle_count; }

RayHit RayScene::Cast(const Ray& ray) const {
  RayHit hit;
  impl_->CastRange(std::span<const Ray>(&ray, 1), std::span<RayHit>(&hit, 1));
  return hit;
}

void RayScene::CastBatch(std::span<const Ray> rays, std::span<RayHit> hits, int threads) const {
  if (rays.size() != hits.size()) {
    throw std::invalid_argument("CastBatch: rays and hits differ in size");
  }
  if (threads < 1) throw std::invalid_argument("CastBatch: threads must be at least 1");
  const std::size_t n = rays.size();
  const auto workers =
      static_cast<std::size_t>(std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)));
  if (workers <= 1) {
    impl_->CastRange(rays, hits);
    return;
  }
  std::vector<std::jthread> pool;
  pool.reserve(workers - 1);
  auto block = [&](std::size_t w) {
    const std::size_t begin = n * w / workers;
    const std::size_t end = n * (w + 1) / workers;
    impl_->CastRange(rays.subspan(begin, end - begin), hits.subspan(begin, end - begin));
  };
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(block, w);
  block(0);
}

}  // namespace vantage::sim
