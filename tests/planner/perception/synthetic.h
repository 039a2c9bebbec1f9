#pragma once
// Hand-made object classes and synthetic scans for the perception tests: a cup (a closed
// cylinder of revolution, optionally with a box handle that breaks the symmetry), a box, a
// table, and partial views of them seen from a sensor point (back faces culled, optional
// occluding half-space, seeded noise).

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "planner/core/hypothesis.h"
#include "planner/core/pose.h"
#include "planner/core/scan.h"
#include "planner/objects/object_database.h"

namespace vantage::testing {

using planner::ObjectClass;

inline void AddPoint(ObjectClass* c, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                     int label) {
  c->cloud.p_O.push_back(p);
  c->cloud.n_O.push_back(n.normalized());
  c->cloud.label.push_back(label);
}

// Points on the six faces of an axis-aligned box [lo, hi], spacing ~`step`; with
// skip_minus_x the −x face is left out (where a handle is glued to a body).
inline void AddBoxSurface(ObjectClass* c, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                          double step, int label, bool skip_minus_x = false) {
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = std::max(1, static_cast<int>(std::round((hi[u] - lo[u]) / step)));
    const int nv = std::max(1, static_cast<int>(std::round((hi[v] - lo[v]) / step)));
    for (const int side : {-1, 1}) {
      if (skip_minus_x && axis == 0 && side < 0) continue;
      for (int a = 0; a <= nu; ++a) {
        for (int b = 0; b <= nv; ++b) {
          Eigen::Vector3d p;
          p[axis] = side < 0 ? lo[axis] : hi[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * a / nu;
          p[v] = lo[v] + (hi[v] - lo[v]) * b / nv;
          Eigen::Vector3d n = Eigen::Vector3d::Zero();
          n[axis] = side;
          AddPoint(c, p, n, label);
        }
      }
    }
  }
}

// A closed cylinder of radius r and height h standing on z = 0 (O at the centre of its base),
// label 1 = revolution about z; with a handle (label 0, no symmetry) on +x when asked.
inline ObjectClass MakeCup(const std::string& name, double r, double h, bool handle,
                           double step = 0.003) {
  ObjectClass c;
  c.name = name;
  c.extent_m = Eigen::Vector3d(2 * r + (handle ? 0.03 : 0.0), 2 * r, h);
  const int around = static_cast<int>(std::round(2 * std::numbers::pi * r / step));
  const int up = static_cast<int>(std::round(h / step));
  for (int a = 0; a < around; ++a) {
    const double t = 2 * std::numbers::pi * a / around;
    const Eigen::Vector3d radial(std::cos(t), std::sin(t), 0);
    for (int k = 0; k <= up; ++k)
      AddPoint(&c, r * radial + Eigen::Vector3d(0, 0, h * k / up), radial, 1);
  }
  for (double rho = step; rho < r; rho += step) {
    const int n = std::max(1, static_cast<int>(std::round(2 * std::numbers::pi * rho / step)));
    for (int a = 0; a < n; ++a) {
      const double t = 2 * std::numbers::pi * a / n;
      const Eigen::Vector3d q(rho * std::cos(t), rho * std::sin(t), 0);
      AddPoint(&c, q, -Eigen::Vector3d::UnitZ(), 1);
      AddPoint(&c, q + Eigen::Vector3d(0, 0, h), Eigen::Vector3d::UnitZ(), 1);
    }
  }
  AddPoint(&c, Eigen::Vector3d(0, 0, 0), -Eigen::Vector3d::UnitZ(), 1);
  AddPoint(&c, Eigen::Vector3d(0, 0, h), Eigen::Vector3d::UnitZ(), 1);
  if (handle) {
    AddBoxSurface(&c, Eigen::Vector3d(r, -0.008, 0.25 * h),
                  Eigen::Vector3d(r + 0.03, 0.008, 0.75 * h), step, 0, /*skip_minus_x=*/true);
  }
  planner::SymmetryDef body;
  body.label = 1;
  body.type = planner::SymmetryType::kRevolution;
  c.symmetries.push_back(body);
  planner::SymmetryDef none;
  none.label = 0;
  c.symmetries.push_back(none);
  planner::StablePose upright;
  upright.probability = 1.0;
  c.stable_poses.push_back(upright);
  planner::Grasp g;
  g.name = "side";
  g.X_OG.translation() = Eigen::Vector3d(-r - 0.01, 0, 0.5 * h);
  c.grasps.push_back(g);
  return c;
}

// A box sx × sy × sz resting on its base (O at the centre of the base), 2-fold about z
// (label 2), with a second stable pose lying on its side (rotated 90° about x).
inline ObjectClass MakeBox(const std::string& name, double sx, double sy, double sz,
                           double step = 0.003) {
  ObjectClass c;
  c.name = name;
  c.extent_m = Eigen::Vector3d(sx, sy, sz);
  AddBoxSurface(&c, Eigen::Vector3d(-sx / 2, -sy / 2, 0), Eigen::Vector3d(sx / 2, sy / 2, sz), step,
                2);
  planner::SymmetryDef sym;
  sym.label = 2;
  sym.type = planner::SymmetryType::kNFold;
  sym.order = 2;
  c.symmetries.push_back(sym);
  planner::StablePose upright;
  upright.probability = 0.7;
  c.stable_poses.push_back(upright);
  planner::StablePose side;
  side.R_PO = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  side.z_m = sy / 2;  // O's origin (base centre) is now at half the y extent above the plane
  side.probability = 0.3;
  c.stable_poses.push_back(side);
  return c;
}

// The template of `c` at X_WO as seen from `sensor_W`: points whose normal faces the sensor,
// minus those with (p − occluder_point)·occluder_normal > 0, with Gaussian noise `sigma`.
inline std::vector<Eigen::Vector3d> PartialView(
    const ObjectClass& c, const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& sensor_W,
    double sigma, std::uint64_t seed, const Eigen::Vector3d& occluder_point = {0, 0, 0},
    const Eigen::Vector3d& occluder_normal = {0, 0, 0}) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < c.cloud.p_O.size(); ++i) {
    const Eigen::Vector3d p = X_WO * c.cloud.p_O[i];
    const Eigen::Vector3d n = X_WO.linear() * c.cloud.n_O[i];
    if (n.dot(sensor_W - p) <= 0.0) continue;
    if (occluder_normal.squaredNorm() > 0 && (p - occluder_point).dot(occluder_normal) > 0)
      continue;
    out.push_back(p + (sigma > 0 ? Eigen::Vector3d(noise(rng), noise(rng), noise(rng))
                                 : Eigen::Vector3d::Zero()));
  }
  return out;
}

// A scan of a table top z = table_z over [−half, half]² (spacing `step`) plus the given points,
// all measured from `sensor_W`.
inline planner::Scan MakeScan(const std::vector<Eigen::Vector3d>& objects,
                              const Eigen::Vector3d& sensor_W, double table_z = 0.7,
                              double half = 0.4, double step = 0.005) {
  planner::Scan scan;
  for (double x = -half; x <= half; x += step) {
    for (double y = -half; y <= half; y += step) scan.p_W.emplace_back(x, y, table_z);
  }
  scan.p_W.insert(scan.p_W.end(), objects.begin(), objects.end());
  scan.origin_W.assign(scan.p_W.size(), sensor_W);
  return scan;
}

/// A hypothesis of `object_class` (class index 0, stable pose 0) at a planar pose on the table
/// at height z: its template cloud, normals and grasps moved to W.
inline planner::Hypothesis HypothesisAt(const ObjectClass& object_class,
                                        const planner::PlanarPose& pose, double z) {
  planner::Hypothesis h;
  h.class_name = object_class.name;
  h.class_index = 0;
  h.stable_pose_index = 0;
  h.X_WO = planner::ToIsometry(pose, z);
  for (const auto& p : object_class.cloud.p_O) h.cloud_W.push_back(h.X_WO * p);
  for (const auto& n : object_class.cloud.n_O) h.normals_W.push_back(h.X_WO.linear() * n);
  for (const planner::Grasp& g : object_class.grasps) h.X_WG.push_back(h.X_WO * g.X_OG);
  h.sector_point_W = h.X_WO.translation();
  return h;
}

}  // namespace vantage::testing
