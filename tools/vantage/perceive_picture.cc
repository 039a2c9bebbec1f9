// The picture of `vantage perceive --png`: the perception result turned into geometry and
// overlays for sim/render's snapshot renderer. Presentation only; no perception happens here.

#include "tools/vantage/perceive_picture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "planner/perception/cloud_ops.h"
#include "sim/objects/database_entry.h"
#include "sim/render/snapshot.h"

namespace vantage::tools {
namespace {

// Obstacle cluster colours (the target is yellow, as in the paper's Fig 1).
constexpr std::array<std::array<float, 4>, 8> kClusterColours{{
    {0.20F, 0.45F, 0.85F, 1.0F},
    {0.15F, 0.65F, 0.30F, 1.0F},
    {0.85F, 0.35F, 0.15F, 1.0F},
    {0.55F, 0.30F, 0.75F, 1.0F},
    {0.10F, 0.65F, 0.65F, 1.0F},
    {0.75F, 0.20F, 0.45F, 1.0F},
    {0.45F, 0.45F, 0.10F, 1.0F},
    {0.40F, 0.25F, 0.15F, 1.0F},
}};

// One mesh holding a small cube at every point.
sim::BodyGeometry Cubes(const std::vector<Eigen::Vector3d>& points, double size_m,
                        const std::array<float, 4>& rgba, int id) {
  const sim::TriangleMesh cube = sim::MakeBoxMesh(Eigen::Vector3d::Constant(size_m));
  auto mesh = std::make_shared<sim::TriangleMesh>();
  for (const Eigen::Vector3d& p : points) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = p;
    sim::Append(*mesh, sim::Transformed(cube, X));
  }
  sim::BodyGeometry body;
  body.body_id = id;
  body.kind = sim::BodyKind::kTable;  // drawn in its own rgba
  body.name = "points_" + std::to_string(id);
  body.mesh = std::move(mesh);
  body.rgba = rgba;
  return body;
}

// The table plane: the convex hull of its inliers, 3 mm below the plane (points stay visible).
sim::BodyGeometry TablePatch(const planner::Observation& obs, int id) {
  Eigen::Vector3d n = obs.table_plane_W.head<3>().normalized();
  const double d = obs.table_plane_W(3) / obs.table_plane_W.head<3>().norm();
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  std::vector<Eigen::Vector2d> uv;
  for (const auto& p : obs.table_W) uv.emplace_back(p.dot(e1), p.dot(e2));
  const std::vector<Eigen::Vector2d> hull = planner::perception::ConvexHull(std::move(uv));
  auto mesh = std::make_shared<sim::TriangleMesh>();
  for (const auto& q : hull) mesh->vertices_M.push_back(q.x() * e1 + q.y() * e2 - (d + 0.003) * n);
  for (std::uint32_t k = 1; k + 1 < hull.size(); ++k) mesh->triangles.push_back({0, k, k + 1});
  sim::BodyGeometry body;
  body.body_id = id;
  body.kind = sim::BodyKind::kTable;
  body.name = "table_plane";
  body.mesh = std::move(mesh);
  body.rgba = {0.80F, 0.78F, 0.72F, 1.0F};
  return body;
}

}  // namespace

void WritePerceptionPicture(const std::filesystem::path& png, const planner::Observation& obs,
                            const planner::HypothesisSet& set, const planner::ObjectDatabase& db,
                            int width_px, int height_px, int max_classes) {
  sim::WorldGeometry geometry;
  if (obs.table_W.size() >= 3) geometry.bodies.push_back(TablePatch(obs, 0));
  const double cube = 0.004;
  geometry.bodies.push_back(Cubes(obs.target_W, cube, {1.0F, 0.86F, 0.0F, 1.0F}, 1));
  std::vector<bool> clustered(obs.obstacle_W.size(), false);
  for (std::size_t k = 0; k < obs.obstacle_clusters.size(); ++k) {
    std::vector<Eigen::Vector3d> pts;
    for (const int i : obs.obstacle_clusters[k]) {
      pts.push_back(obs.obstacle_W[i]);
      clustered[i] = true;
    }
    geometry.bodies.push_back(
        Cubes(pts, cube, kClusterColours[k % kClusterColours.size()], static_cast<int>(k) + 2));
  }
  std::vector<Eigen::Vector3d> loose;
  for (std::size_t i = 0; i < obs.obstacle_W.size(); ++i) {
    if (!clustered[i]) loose.push_back(obs.obstacle_W[i]);
  }
  geometry.bodies.push_back(Cubes(loose, 0.5 * cube, {0.45F, 0.45F, 0.48F, 1.0F}, 1000));

  sim::SnapshotOverlays overlays;
  overlays.points_W = obs.table_W;
  overlays.sensor_origins_W = {obs.sensor_origin_W};
  overlays.obstacles = obs.primitives;
  // The best registration of each class, best first; colour by e_best / e (the best is red).
  std::vector<const planner::PlanarRegistration*> best(db.classes().size(), nullptr);
  for (const planner::PlanarRegistration& r : set.registrations) {
    if (!r.ok || r.class_index < 0 || r.class_index >= static_cast<int>(best.size())) continue;
    if (best[r.class_index] == nullptr || r.fitness_m < best[r.class_index]->fitness_m) {
      best[r.class_index] = &r;
    }
  }
  std::erase(best, nullptr);
  std::stable_sort(best.begin(), best.end(),
                   [](const auto* a, const auto* b) { return a->fitness_m < b->fitness_m; });
  // Candidates only (fitness below e_T), or the best fit when there is none.
  std::size_t shown = 0;
  while (shown < best.size() &&
         std::find(set.candidate_classes.begin(), set.candidate_classes.end(),
                   best[shown]->class_index) != set.candidate_classes.end()) {
    ++shown;
  }
  best.resize(std::min<std::size_t>(std::max<std::size_t>(shown, 1), best.size()));
  if (static_cast<int>(best.size()) > max_classes) best.resize(max_classes);
  for (const planner::PlanarRegistration* r : best) {
    const planner::ObjectClass& cls = db.classes()[r->class_index];
    sim::HypothesisOverlay o;
    o.hypothesis.class_name = cls.name;
    o.hypothesis.class_index = r->class_index;
    o.hypothesis.X_WO = r->X_WO;
    o.hypothesis.fitness_m = r->fitness_m;
    o.hypothesis.p = best.front()->fitness_m / std::max(r->fitness_m, 1e-6);
    o.mesh_O = std::make_shared<sim::TriangleMesh>(sim::LoadObjectMesh(cls));
    overlays.hypotheses.push_back(std::move(o));
  }

  // Cameras: at the target, from the sensor's side and from above, far enough to hold every
  // cluster.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : obs.target_W) centre += p;
  centre /= static_cast<double>(std::max<std::size_t>(obs.target_W.size(), 1));
  double extent = 0.1;
  for (const auto& p : obs.target_W) extent = std::max(extent, (p - centre).norm());
  for (const auto& p : obs.obstacle_W) extent = std::max(extent, (p - centre).norm());
  extent = std::min(extent, 1.0);
  const Eigen::Vector3d up = obs.table_plane_W.head<3>().normalized();
  Eigen::Vector3d toward = obs.sensor_origin_W - centre;
  Eigen::Vector3d level = toward - toward.dot(up) * up;
  if (level.norm() < 1e-6) level = up.unitOrthogonal();
  level.normalize();
  sim::Camera side;
  side.target_W = centre;
  side.eye_W = centre + (2.4 * extent + 0.2) * (0.8 * level + 0.6 * up).normalized();
  side.near_m = 0.02;
  sim::Camera top = side;
  top.eye_W = centre + (2.4 * extent + 0.2) * (0.1 * level + up).normalized();
  top.up_W = level;

  sim::SnapshotRenderer renderer(width_px, height_px);
  const sim::Image a = renderer.Render(geometry, side, overlays);
  const sim::Image b = renderer.Render(geometry, top, overlays);
  sim::Image both;
  both.width_px = 2 * width_px;
  both.height_px = height_px;
  both.rgb.resize(static_cast<std::size_t>(both.width_px) * height_px * 3U);
  const std::size_t row = static_cast<std::size_t>(width_px) * 3U;
  for (int y = 0; y < height_px; ++y) {
    std::copy_n(a.rgb.data() + y * row, row, both.rgb.data() + 2 * y * row);
    std::copy_n(b.rgb.data() + y * row, row, both.rgb.data() + (2 * y + 1) * row);
  }
  sim::WritePng(png, both);
}

}  // namespace vantage::tools
