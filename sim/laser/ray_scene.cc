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

// A triangle ready for Möller–Trumbore: one vertex and two edges, in W.
struct Triangle {
  std::array<float, 3> v0;
  std::array<float, 3> e1;
  std::array<float, 3> e2;
  std::int32_t body_index;
};

// 32 bytes. Interior: count == 0, children at first and first + 1. Leaf: triangles
// [first, first + count) of the reordered triangle array.
struct Node {
  std::array<float, 3> lo;
  std::uint32_t first;
  std::array<float, 3> hi;
  std::uint32_t count;
};

struct Vec3f {
  float x, y, z;
};
inline Vec3f Sub(const Vec3f& a, const Vec3f& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3f Cross(const Vec3f& a, const Vec3f& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float Dot(const Vec3f& a, const Vec3f& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3f V(const std::array<float, 3>& a) { return {a[0], a[1], a[2]}; }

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

constexpr int kBins = 16;
constexpr std::uint32_t kMaxLeaf = 4;

class Bvh {
 public:
  explicit Bvh(std::vector<Triangle> triangles) {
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
    nodes_.reserve(2 * prims.size() + 1);
    nodes_.push_back({});
    if (!prims.empty()) Build(0, prims, 0, static_cast<std::uint32_t>(prims.size()));
    triangles_.reserve(triangles.size());
    for (const BuildPrim& p : prims) triangles_.push_back(triangles[p.triangle]);
  }

  int triangle_count() const { return static_cast<int>(triangles_.size()); }

  /// Casts one ray. `hint` (in/out) is a triangle index to test first, or kNoHint; on return
  /// it is the hit triangle's index (unchanged on a miss).
  RayHit Cast(const Ray& ray, std::uint32_t& hint) const {
    RayHit result;
    if (triangles_.empty()) return result;
    const Vec3f o{static_cast<float>(ray.origin_W.x()), static_cast<float>(ray.origin_W.y()),
                  static_cast<float>(ray.origin_W.z())};
    const Vec3f d{static_cast<float>(ray.direction_W.x()), static_cast<float>(ray.direction_W.y()),
                  static_cast<float>(ray.direction_W.z())};
    auto inverse = [](float c) {
      constexpr float kTiny = 1e-30F;
      return 1.0F / (std::abs(c) > kTiny ? c : std::copysign(kTiny, c));
    };
    const Vec3f inv{inverse(d.x), inverse(d.y), inverse(d.z)};
    const Vec3f o_inv{o.x * inv.x, o.y * inv.y, o.z * inv.z};
    const float t_min = static_cast<float>(ray.t_min);
    float t_best = static_cast<float>(ray.t_max);
    std::int32_t best_body = -1;

    // Entry distance of the ray into a node's box, or +inf when it misses within [t_min, t_best].
    auto enter = [&](const Node& n) {
      const float tx1 = n.lo[0] * inv.x - o_inv.x, tx2 = n.hi[0] * inv.x - o_inv.x;
      const float ty1 = n.lo[1] * inv.y - o_inv.y, ty2 = n.hi[1] * inv.y - o_inv.y;
      const float tz1 = n.lo[2] * inv.z - o_inv.z, tz2 = n.hi[2] * inv.z - o_inv.z;
      const float t0 = std::max(std::max(std::min(tx1, tx2), std::min(ty1, ty2)),
                                std::max(std::min(tz1, tz2), t_min));
      const float t1 = std::min(std::min(std::max(tx1, tx2), std::max(ty1, ty2)),
                                std::min(std::max(tz1, tz2), t_best));
      return t0 <= t1 ? t0 : kInf;
    };

    // The closest hit wins; between hits at the same t the lower triangle index wins, so the
    // answer does not depend on the order triangles are visited in (nor on the hint).
    std::uint32_t best_triangle = kNoHint;
    auto test = [&](std::uint32_t i) {
      const Triangle& tri = triangles_[i];
      // Möller–Trumbore, with barycentric limits widened by kEdge so that a ray through a
      // shared edge or vertex cannot slip between two triangles by rounding.
      constexpr float kEdge = 1e-6F;
      const Vec3f e1 = V(tri.e1), e2 = V(tri.e2);
      const Vec3f p = Cross(d, e2);
      const float det = Dot(e1, p);
      if (std::abs(det) < 1e-20F) return;
      const float inv_det = 1.0F / det;
      const Vec3f s = Sub(o, V(tri.v0));
      const float u = Dot(s, p) * inv_det;
      if (u < -kEdge || u > 1.0F + kEdge) return;
      const Vec3f q = Cross(s, e1);
      const float v = Dot(d, q) * inv_det;
      if (v < -kEdge || u + v > 1.0F + kEdge) return;
      const float t = Dot(e2, q) * inv_det;
      if (t >= t_min && (t < t_best || (t == t_best && i < best_triangle))) {
        t_best = t;
        best_body = tri.body_index;
        best_triangle = i;
      }
    };
    // A neighbouring ray's triangle first: its hit bounds t_best before the traversal starts.
    if (hint < triangles_.size()) test(hint);

    struct Entry {
      std::uint32_t node;
      float t;
    };
    std::array<Entry, 64> stack;
    int top = 0;
    if (enter(nodes_[0]) == kInf) return result;
    std::uint32_t current = 0;
    for (;;) {
      const Node& n = nodes_[current];
      if (n.count > 0) {
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i) test(i);
      } else {
        const float t_left = enter(nodes_[n.first]);
        const float t_right = enter(nodes_[n.first + 1]);
        if (t_left != kInf || t_right != kInf) {
          const bool left_first = t_left <= t_right;
          const std::uint32_t near = left_first ? n.first : n.first + 1;
          const std::uint32_t far = left_first ? n.first + 1 : n.first;
          const float t_far = left_first ? t_right : t_left;
          if (t_far != kInf) stack[top++] = {far, t_far};
          current = near;
          continue;
        }
      }
      // Pop the next node that may still hold a closer hit.
      bool found = false;
      while (top > 0) {
        const Entry e = stack[--top];
        if (e.t <= t_best) {
          current = e.node;
          found = true;
          break;
        }
      }
      if (!found) break;
    }
    if (best_body >= 0) {
      result.body_index = best_body;
      result.distance_m = static_cast<double>(t_best);
      hint = best_triangle;
    }
    return result;
  }

 private:
  void SetBounds(Node& node, const std::vector<BuildPrim>& prims, std::uint32_t begin,
                 std::uint32_t end) {
    Box box;
    for (std::uint32_t i = begin; i < end; ++i) box.Grow(prims[i].box);
    // Widen by a hair so that float rounding in the slab test cannot reject a ray that hits a
    // triangle lying exactly on the box's face (flat boxes of a table top, for instance).
    const Eigen::Vector3f pad = (box.hi - box.lo).cwiseAbs() * 1e-5F +
                                Eigen::Vector3f::Constant(1e-6F) +
                                box.lo.cwiseAbs().cwiseMax(box.hi.cwiseAbs()) * 1e-6F;
    for (int k = 0; k < 3; ++k) {
      node.lo[k] = box.lo[k] - pad[k];
      node.hi[k] = box.hi[k] + pad[k];
    }
  }

  void Build(std::uint32_t node_index, std::vector<BuildPrim>& prims, std::uint32_t begin,
             std::uint32_t end) {
    // Iterative with an explicit stack: deep meshes must not overflow the call stack.
    struct Task {
      std::uint32_t node, begin, end;
    };
    std::vector<Task> tasks{{node_index, begin, end}};
    while (!tasks.empty()) {
      const Task task = tasks.back();
      tasks.pop_back();
      SetBounds(nodes_[task.node], prims, task.begin, task.end);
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
      Node& node = nodes_[task.node];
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
        node.first = task.begin;
        node.count = count;
        continue;
      }
      const auto left = static_cast<std::uint32_t>(nodes_.size());
      node.first = left;
      node.count = 0;
      nodes_.push_back({});
      nodes_.push_back({});
      tasks.push_back({left + 1, mid, task.end});
      tasks.push_back({left, task.begin, mid});
    }
    // The traversal stack holds at most one entry per level.
    if (Depth() >= 64) throw std::runtime_error("ray scene BVH deeper than 64 levels");
  }

  int Depth() const {
    int depth = 0;
    std::vector<std::pair<std::uint32_t, int>> todo{{0U, 1}};
    while (!todo.empty()) {
      const auto [i, d] = todo.back();
      todo.pop_back();
      depth = std::max(depth, d);
      if (nodes_[i].count == 0 && nodes_.size() > 1) {
        todo.push_back({nodes_[i].first, d + 1});
        todo.push_back({nodes_[i].first + 1, d + 1});
      }
    }
    return depth;
  }

  std::vector<Node> nodes_;
  std::vector<Triangle> triangles_;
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
  if (backend == RayBackend::kBvh) impl_->bvh = std::make_unique<Bvh>(std::move(triangles));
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
