#include "sim/objects/grasps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace vantage::sim {
namespace {

constexpr double kRayStart_m = 1e-4;           // rays start this far off the surface
constexpr double kSweepTolerance_m = 0.0025;   // a pad may graze this close past its contact
constexpr double kPatchDepth_m = 0.001;        // hits this close behind the first contact touch too
constexpr double kMaxContactOffset_m = 0.015;  // contacts this far apart on the pads still oppose

// The first hit along the ray that lies on the object's real surface.
std::optional<MeshRaycaster::Hit> FirstSurfaceHit(const GraspTarget& target,
                                                  const Eigen::Vector3d& origin,
                                                  const Eigen::Vector3d& dir, double t_max,
                                                  const std::vector<std::uint32_t>& near) {
  for (const MeshRaycaster::Hit& h : target.rays->AllHits(origin, dir, 0.0, t_max, near)) {
    if (!target.on_surface || target.on_surface(origin + h.t * dir, h.triangle)) return h;
  }
  return std::nullopt;
}

// Where a pad is cast from: a grid over its face (x along the approach, z across).
constexpr double kPadRayX_m[] = {-0.034, -0.029, -0.024, -0.019, -0.014, -0.009,
                                 -0.004, 0.001,  0.006,  0.011,  0.015};
constexpr double kPadRayZ_m[] = {-0.008, -0.004, 0.0, 0.004, 0.008};

}  // namespace

std::vector<GripperBox> GripperBoxes(double opening_m) {
  const double half = 0.5 * opening_m;
  return {
      {"palm", {-0.151, -0.050, -0.024}, {-0.055, 0.050, 0.024}},
      {"finger links", {-0.112, -half - 0.02, -0.028}, {kPadXMin_m, half + 0.02, 0.028}},
      {"left pad",
       {kPadXMin_m, half, -kPadHalfHeight_m},
       {kPadXMax_m, half + 0.015, kPadHalfHeight_m}},
      {"right pad",
       {kPadXMin_m, -half - 0.015, -kPadHalfHeight_m},
       {kPadXMax_m, -half, kPadHalfHeight_m}},
  };
}

std::string CheckGrasp(const GraspTarget& target, const planner::Grasp& grasp,
                       const GraspOptions& options) {
  const double o = grasp.opening_m;
  if (!(o > 0.0) || o > planner::kMaxGripperOpening_m + 1e-12) {
    return "opening " + std::to_string(o) + " m is outside (0, 0.09] m";
  }
  for (const GripperBox& box : GripperBoxes(o)) {
    if (target.rays->BoxTouches(grasp.X_OG, box.lo, box.hi) ||
        target.dense->AnyInBox(grasp.X_OG, box.lo, box.hi)) {
      return "the open gripper's " + box.name + " cuts the object";
    }
  }
  const Eigen::Vector3d y = grasp.X_OG.linear().col(1);
  const double half = 0.5 * o;
  // Triangles near the pads' closing region.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e9);
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? kPadXMax_m : kPadXMin_m, (c & 2) ? half : -half,
                                 (c & 4) ? kPadHalfHeight_m : -kPadHalfHeight_m);
    lo = lo.cwiseMin(grasp.X_OG * corner);
    hi = hi.cwiseMax(grasp.X_OG * corner);
  }
  const std::vector<std::uint32_t> near = target.rays->TrianglesInBox(lo, hi);
  double travel[2] = {0.0, 0.0};
  Eigen::Vector2d contact_xz[2];
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d dir = -sign * y;
    // The pad closes until its first contact anywhere on its face; the contact patch is every
    // ray hit within 1 mm of that, and it must hold a face inside the friction cone.
    std::vector<std::pair<MeshRaycaster::Hit, Eigen::Vector2d>> hits;
    for (const double px : kPadRayX_m) {
      for (const double pz : kPadRayZ_m) {
        const Eigen::Vector3d start = grasp.X_OG * Eigen::Vector3d(px, sign * half, pz);
        const auto hit = FirstSurfaceHit(target, start, dir, o, near);
        if (!hit) continue;
        if (hit->n_M.dot(dir) >= 0.0) return "a pad starts inside the object";
        hits.emplace_back(*hit, Eigen::Vector2d(px, pz));
      }
    }
    if (hits.empty()) return "a pad closes on nothing";
    const MeshRaycaster::Hit* first = &hits.front().first;
    for (const auto& [h, xz] : hits) {
      if (h.t < first->t) first = &h;
    }
    double best_alignment = -1.0;
    for (const auto& [h, xz] : hits) {
      if (h.t > first->t + kPatchDepth_m) continue;
      if (-h.n_M.dot(dir) > best_alignment) {
        best_alignment = -h.n_M.dot(dir);
        contact_xz[side] = xz;
      }
    }
    if (best_alignment < std::cos(options.friction_cone_rad)) {
      return "no contact normal lies inside the friction cone";
    }
    if (first->t < options.clearance_m - 1e-9) return "a pad starts too close to the object";
    travel[side] = first->t;
    // Nothing thinner than the ray grid stands between the pad and its contact.
    const Eigen::Vector3d box_lo(kPadXMin_m, half - first->t + kSweepTolerance_m,
                                 -kPadHalfHeight_m);
    const Eigen::Vector3d box_hi(kPadXMax_m, half, kPadHalfHeight_m);
    Eigen::Isometry3d X_OS = grasp.X_OG;
    if (side == 1) {  // mirror the box to the −y side: rotate π about x
      X_OS.linear() = grasp.X_OG.linear() * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    }
    if (target.rays->BoxTouches(X_OS, box_lo, box_hi)) {
      return "something stands between a pad and its contact";
    }
    // And the pad, closed 1 mm past its first contact, does touch the object.
    const double inner = half - first->t - 0.001;
    if (!target.rays->BoxTouches(X_OS, Eigen::Vector3d(kPadXMin_m, inner, -kPadHalfHeight_m),
                                 Eigen::Vector3d(kPadXMax_m, inner + 0.015, kPadHalfHeight_m))) {
      return "a pad closed past its contact touches nothing";
    }
  }
  if (travel[0] + travel[1] >= o) return "the pads meet without closing on the object";
  if ((contact_xz[0] - contact_xz[1]).norm() > kMaxContactOffset_m) {
    return "the two contacts are not opposite each other";
  }
  return "";
}

double GripperClearanceAbovePlane(const planner::Grasp& grasp, const Eigen::Isometry3d& X_PO,
                                  double approach_m) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const double back : {0.0, approach_m}) {
    Eigen::Isometry3d X_PG = X_PO * grasp.X_OG;
    X_PG.translation() -= back * X_PG.linear().col(0);
    for (const GripperBox& box : GripperBoxes(grasp.opening_m)) {
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner((c & 1) ? box.hi.x() : box.lo.x(),
                                     (c & 2) ? box.hi.y() : box.lo.y(),
                                     (c & 4) ? box.hi.z() : box.lo.z());
        lowest = std::min(lowest, (X_PG * corner).z());
      }
    }
  }
  return lowest;
}

std::vector<FoundGrasp> FindGrasps(const GraspTarget& target,
                                   const std::vector<SurfacePoint>& contacts,
                                   const GraspOptions& options) {
  std::vector<FoundGrasp> found;
  const double max_width = planner::kMaxGripperOpening_m - 2.0 * options.clearance_m;
  for (const SurfacePoint& c : contacts) {
    const Eigen::Vector3d r = -c.n_M;
    const Eigen::Vector3d origin = c.p_M + kRayStart_m * c.n_M;
    for (const MeshRaycaster::Hit& h :
         target.rays->AllHits(origin, r, 0.0, max_width + kRayStart_m)) {
      if (h.n_M.dot(r) <= 0.0) continue;  // an entry, not an exit
      const Eigen::Vector3d q = origin + h.t * r;
      if (target.on_surface && !target.on_surface(q, h.triangle)) continue;
      const double alignment = h.n_M.dot(r);
      if (alignment < std::cos(options.friction_cone_rad)) continue;
      const double width = h.t - kRayStart_m;
      const double opening =
          std::min(planner::kMaxGripperOpening_m, width + options.extra_opening_m);
      if (opening - width < 2.0 * options.clearance_m) continue;
      const Eigen::Vector3d centre = c.p_M + 0.5 * width * r;
      const Eigen::Vector3d y = r;
      Eigen::Vector3d u = y.cross(Eigen::Vector3d::UnitZ());
      if (u.norm() < 1e-6) u = y.cross(Eigen::Vector3d::UnitX());
      u.normalize();
      const Eigen::Vector3d v = y.cross(u);
      for (int k = 0; k < options.approach_angles; ++k) {
        const double th = 2.0 * 3.14159265358979323846 * k / options.approach_angles;
        const Eigen::Vector3d x = std::cos(th) * u + std::sin(th) * v;
        // The contact at the pads' middle, or near their tips (for rims and edges).
        for (const double depth : options.contact_depths_m) {
          planner::Grasp g;
          g.X_OG.linear().col(0) = x;
          g.X_OG.linear().col(1) = y;
          g.X_OG.linear().col(2) = x.cross(y);
          g.X_OG.translation() = centre - depth * x;
          g.opening_m = opening;
          if (CheckGrasp(target, g, options).empty()) {
            found.push_back({g, alignment});
            if (!options.keep_every_depth) break;
          }
        }
      }
    }
  }
  return found;
}

std::vector<planner::Grasp> SpreadGrasps(const std::vector<FoundGrasp>& found, int count,
                                         const std::vector<planner::Grasp>& chosen_before) {
  std::vector<planner::Grasp> chosen;
  if (found.empty() || count <= 0) return chosen;
  // Farthest-point selection: position plus 5 cm per radian of approach direction.
  const auto distance = [](const planner::Grasp& a, const planner::Grasp& b) {
    const double angle =
        std::acos(std::clamp(a.X_OG.linear().col(0).dot(b.X_OG.linear().col(0)), -1.0, 1.0));
    return (a.X_OG.translation() - b.X_OG.translation()).norm() + 0.05 * angle;
  };
  std::vector<double> dist(found.size(), std::numeric_limits<double>::infinity());
  std::size_t next = 0;
  if (chosen_before.empty()) {
    for (std::size_t i = 1; i < found.size(); ++i) {
      if (found[i].alignment > found[next].alignment + 1e-12) next = i;
    }
  } else {
    double far = -1.0;
    for (std::size_t i = 0; i < found.size(); ++i) {
      for (const planner::Grasp& b : chosen_before) {
        dist[i] = std::min(dist[i], distance(found[i].grasp, b));
      }
      if (dist[i] > far) {
        far = dist[i];
        next = i;
      }
    }
    if (far < 1e-9) return chosen;
  }
  while (static_cast<int>(chosen.size()) < count) {
    const planner::Grasp& g = found[next].grasp;
    chosen.push_back(g);
    double far = 0.0;
    std::size_t far_i = 0;
    for (std::size_t i = 0; i < found.size(); ++i) {
      dist[i] = std::min(dist[i], distance(found[i].grasp, g));
      if (dist[i] > far) {
        far = dist[i];
        far_i = i;
      }
    }
    if (far < 1e-9) break;
    next = far_i;
  }
  return chosen;
}

std::vector<planner::Grasp> GenerateGrasps(const GraspTarget& target,
                                           const std::vector<SurfacePoint>& contacts,
                                           const GraspOptions& options) {
  std::vector<planner::Grasp> chosen =
      SpreadGrasps(FindGrasps(target, contacts, options), options.max_grasps);
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    chosen[i].name = (i < 10 ? "g0" : "g") + std::to_string(i);
  }
  return chosen;
}

}  // namespace vantage::sim
