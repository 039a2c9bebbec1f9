#include "planner/perception/registration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "planner/perception/cloud_ops.h"

namespace vantage::planner {
namespace {

using common::PointGrid;
using perception::Fpfh;

// Cell of the near-neighbour tables: 4 mm puts a looked-up point within ~3.5 mm of the nearest,
// along the surface mostly, which point-to-plane ICP does not feel.
constexpr double kNearCell_m = 0.004;

// A planar transform t = R(yaw)·q + (x, y) acting on the xy part; z is unchanged.
struct Planar {
  double yaw = 0.0, x = 0.0, y = 0.0;
  double c = 1.0, s = 0.0;  // cos, sin of yaw
  static Planar Make(double yaw, double x, double y) {
    return Planar{yaw, x, y, std::cos(yaw), std::sin(yaw)};
  }
  // Target (T) point into the plane frame P: q = R^T (t − tr).
  Eigen::Vector3d ToModel(const Eigen::Vector3d& t) const {
    const double dx = t.x() - x, dy = t.y() - y;
    return Eigen::Vector3d(c * dx + s * dy, -s * dx + c * dy, t.z());
  }
};

// Closed-form least-squares planar motion mapping q_k to t_k (xy parts).
template <typename GetQ, typename GetT>
Planar Procrustes2d(std::size_t count, GetQ q, GetT t) {
  Eigen::Vector2d q_mean = Eigen::Vector2d::Zero(), t_mean = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < count; ++k) {
    q_mean += q(k);
    t_mean += t(k);
  }
  q_mean /= static_cast<double>(count);
  t_mean /= static_cast<double>(count);
  double dot = 0.0, cross = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector2d a = q(k) - q_mean, b = t(k) - t_mean;
    dot += a.dot(b);
    cross += a.x() * b.y() - a.y() * b.x();
  }
  const double yaw = std::atan2(cross, dot);
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector2d tr =
      t_mean - Eigen::Vector2d(c * q_mean.x() - s * q_mean.y(), s * q_mean.x() + c * q_mean.y());
  return Planar{yaw, tr.x(), tr.y(), c, s};
}

std::uint64_t SplitMix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Truncated mean near-neighbour distance of the given target points under `pose` (through the
// near table: a ranking score for SAC-IA samples, not the fitness).
double TruncatedMean(const std::vector<Eigen::Vector3d>& p_T, const std::vector<int>& subset,
                     const RegistrationModel::PoseModel& pm, const Planar& pose, double cap) {
  double sum = 0.0;
  for (const int i : subset) {
    const Eigen::Vector3d q = pose.ToModel(p_T[i]);
    const int j = pm.near_P.Lookup(q);
    sum += j < 0 ? cap : std::min(cap, (pm.template_P.points()[j] - q).norm());
  }
  return sum / static_cast<double>(std::max<std::size_t>(subset.size(), 1));
}

// ICP from `start`, point-to-plane with a weak point-to-point term, in x, y, yaw. Each step
// pairs every point with its nearest template point within the gate and solves the linearised
// least-squares problem Σ (ν·e)² + w² |e_xy|² for a small motion (δθ, δx, δy) of the target
// points in P, where e = m − q is the offset from the target point q to its template point m
// with normal ν. Sliding along a surface costs nothing in the first term, so it converges in a
// few steps where point-to-point ICP needs tens; the second term keeps the problem regular
// when the seen surfaces constrain a direction poorly (a plate seen from above).
Planar Icp(const std::vector<Eigen::Vector3d>& p_T, const RegistrationModel::PoseModel& pm,
           Planar pose, const PerceptionParams& params, int* iterations) {
  const PointGrid& grid = pm.template_P;
  const std::vector<Eigen::Vector3d>& normal_P = pm.normal_P;
  constexpr double kPointWeight2 = 0.2 * 0.2;
  for (const double gate : {params.icp_max_distance_m, 0.5 * params.icp_max_distance_m}) {
    for (int it = 0; it < params.icp_iterations; ++it) {
      ++*iterations;
      Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      int pairs = 0;
      for (const auto& p : p_T) {
        const Eigen::Vector3d q = pose.ToModel(p);
        const int j = pm.near_P.Lookup(q);
        if (j < 0) continue;
        const Eigen::Vector3d e = grid.points()[j] - q;
        if (e.squaredNorm() > gate * gate) continue;
        ++pairs;
        const Eigen::Vector3d& nu = normal_P[j];
        // d(q')/d(δθ, δx, δy) for q' = Rz(δθ) q + (δx, δy, 0), at 0.
        const Eigen::Vector3d dq_dtheta(-q.y(), q.x(), 0.0);
        const Eigen::Vector3d plane(nu.dot(dq_dtheta), nu.x(), nu.y());
        A += plane * plane.transpose();
        b += plane * nu.dot(e);
        // Point-to-point rows for x and y.
        const Eigen::Vector3d row_x(dq_dtheta.x(), 1.0, 0.0), row_y(dq_dtheta.y(), 0.0, 1.0);
        A += kPointWeight2 * (row_x * row_x.transpose() + row_y * row_y.transpose());
        b += kPointWeight2 * (row_x * e.x() + row_y * e.y());
      }
      if (pairs < 3) break;
      const Eigen::Vector3d delta = A.ldlt().solve(b);
      if (!delta.allFinite()) break;
      // q' = Rδ q + δt with q = Rᵀ(p − t) gives R' = R Rδᵀ and t' = t − R' δt.
      const double yaw = pose.yaw - delta(0);
      const Planar moved_to = Planar::Make(yaw, 0.0, 0.0);
      const Eigen::Vector2d dt(moved_to.c * delta(1) - moved_to.s * delta(2),
                               moved_to.s * delta(1) + moved_to.c * delta(2));
      const Planar next = Planar::Make(WrapAngle(yaw), pose.x - dt.x(), pose.y - dt.y());
      // Own convergence check: how far the pose moved at the object's scale (0.1 m lever).
      const double moved = std::hypot(next.x - pose.x, next.y - pose.y) +
                           0.1 * std::abs(WrapAngle(next.yaw - pose.yaw));
      pose = next;
      if (moved < params.icp_tolerance_m) break;
    }
  }
  return pose;
}

// The evenly strided subset of at most icp_max_points target points (in T) that ICP runs on.
std::vector<Eigen::Vector3d> IcpSubset(const RegistrationTarget& target,
                                       const PerceptionParams& params) {
  const std::size_t nt = target.p_T.size();
  const std::size_t max_points = static_cast<std::size_t>(std::max(1, params.icp_max_points));
  const std::size_t stride = std::max<std::size_t>(1, (nt + max_points - 1) / max_points);
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < nt; i += stride) out.push_back(target.p_T[i]);
  return out;
}

// Largest distance between two of the points' xy parts (over their convex hull).
double FootprintDiameter(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(points.size());
  for (const auto& p : points) xy.push_back(p.head<2>());
  const std::vector<Eigen::Vector2d> hull = perception::ConvexHull(std::move(xy));
  double best = 0.0;
  for (std::size_t a = 0; a < hull.size(); ++a) {
    for (std::size_t b = a + 1; b < hull.size(); ++b) {
      best = std::max(best, (hull[a] - hull[b]).squaredNorm());
    }
  }
  return std::sqrt(best);
}

}  // namespace

RegistrationModel PrepareModel(const ObjectClass& object_class, int class_index,
                               const PerceptionParams& params) {
  RegistrationModel model;
  model.class_index = class_index;
  model.class_name = object_class.name;
  const TemplateCloud& cloud = object_class.cloud;
  model.labels = cloud.label;
  model.feature_index = perception::VoxelRepresentatives(cloud.p_O, params.registration_voxel_m);
  std::vector<Eigen::Vector3d> fp, fn;
  for (const int i : model.feature_index) {
    fp.push_back(cloud.p_O[i]);
    fn.push_back(cloud.n_O[i]);
  }
  model.features = perception::ComputeFpfh(fp, fn, params.fpfh_radius_m);
  const double cell = std::max(params.registration_voxel_m, 0.004);
  for (int s = 0; s < static_cast<int>(object_class.stable_poses.size()); ++s) {
    const StablePose& stable = object_class.stable_poses[s];
    RegistrationModel::PoseModel pose;
    pose.stable_pose_index = s;
    pose.X_PO.linear() = stable.R_PO;
    pose.X_PO.translation() = Eigen::Vector3d(0, 0, stable.z_m);
    std::vector<Eigen::Vector3d> all_P;
    all_P.reserve(cloud.p_O.size());
    for (const auto& p : cloud.p_O) all_P.push_back(pose.X_PO * p);
    for (const auto& n : cloud.n_O) pose.normal_P.push_back(stable.R_PO * n);
    pose.top_m = -std::numeric_limits<double>::infinity();
    for (const auto& p : all_P) pose.top_m = std::max(pose.top_m, p.z());
    pose.footprint_diameter_m = FootprintDiameter(all_P);
    // Every query of this grid (ICP, SAC-IA scores, fitness) has a radius of at most the
    // larger of the fitness cap and the ICP gate: the reach mask answers far queries at once.
    const double reach = std::max(params.fitness_cap_m, params.icp_max_distance_m);
    pose.template_P = PointGrid(std::move(all_P), cell, {.reach_m = reach});
    pose.near_P = perception::NearTable(pose.template_P, kNearCell_m, reach);
    // Axes of revolution that stand vertical in this pose: turning about them is planar.
    for (const SymmetryDef& sym : object_class.symmetries) {
      if (sym.type != SymmetryType::kRevolution) continue;
      const Eigen::Vector3d axis_P = stable.R_PO * sym.axis_O.normalized();
      if (std::abs(axis_P.z()) < std::cos(1.0 * std::numbers::pi / 180.0)) continue;
      const Eigen::Vector2d a = (pose.X_PO * sym.point_O).head<2>();
      bool known = false;
      for (const auto& b : pose.revolution_axes_xy) known |= (a - b).norm() < 1e-6;
      if (!known) pose.revolution_axes_xy.push_back(a);
    }
    for (std::size_t k = 0; k < fp.size(); ++k) {
      pose.feature_p_P.push_back(pose.X_PO * fp[k]);
      pose.feature_nz.push_back((stable.R_PO * fn[k]).z());
    }
    pose.feature_by_height.resize(fp.size());
    for (std::size_t k = 0; k < fp.size(); ++k) pose.feature_by_height[k] = static_cast<int>(k);
    std::stable_sort(
        pose.feature_by_height.begin(), pose.feature_by_height.end(),
        [&](int a, int b) { return pose.feature_p_P[a].z() < pose.feature_p_P[b].z(); });
    for (const int k : pose.feature_by_height)
      pose.sorted_height.push_back(pose.feature_p_P[k].z());
    model.poses.push_back(std::move(pose));
  }
  return model;
}

RegistrationTarget PrepareTargetGeometry(const Observation& observation,
                                         const PerceptionParams& params) {
  RegistrationTarget target;
  Eigen::Vector3d n = observation.table_plane_W.head<3>();
  const double norm = n.norm();
  if (!(norm > 0.0)) return target;
  n /= norm;
  const double d = observation.table_plane_W(3) / norm;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : observation.target_W) centroid += p;
  if (!observation.target_W.empty()) centroid /= static_cast<double>(observation.target_W.size());
  target.X_WT.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
  target.X_WT.translation() = centroid - (n.dot(centroid) + d) * n;
  const Eigen::Isometry3d X_TW = target.X_WT.inverse();
  std::vector<Eigen::Vector3d> p_T;
  p_T.reserve(observation.target_W.size());
  for (const auto& p : observation.target_W) p_T.push_back(X_TW * p);
  target.p_T = perception::VoxelCentroids(p_T, params.registration_voxel_m);
  target.n_T = perception::EstimateNormals(target.p_T, params.normal_radius_m,
                                           {X_TW * observation.sensor_origin_W});
  for (const auto& p : target.p_T) target.top_m = std::max(target.top_m, p.z());
  return target;
}

RegistrationTarget PrepareTarget(const Observation& observation, const PerceptionParams& params) {
  RegistrationTarget target = PrepareTargetGeometry(observation, params);
  if (!(observation.table_plane_W.head<3>().norm() > 0.0)) return target;
  target.features = perception::ComputeFpfh(target.p_T, target.n_T, params.fpfh_radius_m);
  target.footprint_diameter_m = FootprintDiameter(target.p_T);
  return target;
}

bool PoseCanMatch(const RegistrationTarget& target, const RegistrationModel& model, int pose_slot,
                  const PerceptionParams& params) {
  if (!(params.prune_tolerance_m > 0.0)) return true;
  const RegistrationModel::PoseModel& pm = model.poses.at(pose_slot);
  return target.top_m <= pm.top_m + params.prune_tolerance_m &&
         target.footprint_diameter_m <= pm.footprint_diameter_m + params.prune_tolerance_m;
}

PlanarRegistration EvaluatePlanarPose(const RegistrationTarget& target,
                                      const RegistrationModel& model, int pose_slot,
                                      const PlanarPose& X_TP, const PerceptionParams& params) {
  const RegistrationModel::PoseModel& pm = model.poses.at(pose_slot);
  PlanarRegistration out;
  out.ok = true;
  out.class_index = model.class_index;
  out.stable_pose_index = pm.stable_pose_index;
  out.X_TP = X_TP;
  out.X_WO = target.X_WT * ToIsometry(X_TP) * pm.X_PO;
  const Planar pose = Planar::Make(X_TP.yaw_rad, X_TP.x_m, X_TP.y_m);
  const double cap = params.fitness_cap_m;
  double sum = 0.0;
  int inliers = 0;
  std::vector<int> labels;
  for (const auto& p : target.p_T) {
    const PointGrid::Hit hit = pm.template_P.Nearest(pose.ToModel(p), cap);
    const int j = hit.index;
    const double dist = j < 0 ? cap : hit.distance_m;
    sum += std::min(dist, cap);
    if (j >= 0 && dist <= params.correspondence_distance_m) {
      ++inliers;
      if (j < static_cast<int>(model.labels.size())) labels.push_back(model.labels[j]);
    }
  }
  const double count = static_cast<double>(std::max<std::size_t>(target.p_T.size(), 1));
  out.fitness_m = target.p_T.empty() ? cap : sum / count;
  out.inlier_fraction = inliers / count;
  // A label counts when enough target points correspond to it: a few stray correspondences
  // (noise at a handle's root) must not decide that a symmetry is broken.
  std::sort(labels.begin(), labels.end());
  const double min_count =
      std::max(3.0, params.label_min_share * static_cast<double>(labels.size()));
  for (std::size_t a = 0; a < labels.size();) {
    std::size_t b = a;
    while (b < labels.size() && labels[b] == labels[a]) ++b;
    if (static_cast<double>(b - a) >= min_count) out.corresponded_labels.push_back(labels[a]);
    a = b;
  }
  return out;
}

PlanarRegistration RegisterPlanar(const RegistrationTarget& target, const RegistrationModel& model,
                                  int pose_slot, const PerceptionParams& params,
                                  std::uint64_t seed) {
  const RegistrationModel::PoseModel& pm = model.poses.at(pose_slot);
  PlanarRegistration failed;
  failed.class_index = model.class_index;
  failed.stable_pose_index = pm.stable_pose_index;
  failed.fitness_m = params.fitness_cap_m;
  const std::size_t nt = target.p_T.size();
  if (nt < 3 || pm.feature_p_P.empty()) return failed;
  if (!PoseCanMatch(target, model, pose_slot, params)) {
    failed.pruned = true;
    return failed;
  }

  // 1. Correspondence candidates: per target point, the model feature points at the same
  //    height and with a similar vertical normal component, best `feature_neighbours` by FPFH.
  const int k_best = std::max(1, params.feature_neighbours);
  std::vector<std::vector<int>> candidates(nt);
  std::vector<std::pair<float, int>> scored;
  for (std::size_t i = 0; i < nt; ++i) {
    const double z = target.p_T[i].z();
    const auto lo = std::lower_bound(pm.sorted_height.begin(), pm.sorted_height.end(),
                                     z - params.height_tolerance_m);
    const auto hi = std::upper_bound(pm.sorted_height.begin(), pm.sorted_height.end(),
                                     z + params.height_tolerance_m);
    scored.clear();
    const double nz = target.n_T[i].z();
    for (auto it = lo; it != hi; ++it) {
      const int k = pm.feature_by_height[static_cast<std::size_t>(it - pm.sorted_height.begin())];
      if (std::abs(pm.feature_nz[k] - nz) > params.normal_z_tolerance) continue;
      scored.emplace_back((model.features[k] - target.features[i]).squaredNorm(), k);
    }
    const std::size_t keep = std::min<std::size_t>(scored.size(), k_best);
    std::partial_sort(scored.begin(), scored.begin() + keep, scored.end());
    for (std::size_t r = 0; r < keep; ++r) candidates[i].push_back(scored[r].second);
  }
  std::vector<int> usable;
  for (std::size_t i = 0; i < nt; ++i) {
    if (!candidates[i].empty()) usable.push_back(static_cast<int>(i));
  }
  if (usable.size() < 2) return failed;

  // 2. SAC-IA in 3 DoF: two sampled correspondences fix (x, y, yaw); score each consistent
  //    sample by the truncated mean distance of a fixed subset of target points.
  std::vector<int> eval_subset;
  const std::size_t stride =
      std::max<std::size_t>(1, nt / static_cast<std::size_t>(std::max(1, params.sac_eval_points)));
  for (std::size_t i = 0; i < nt; i += stride) eval_subset.push_back(static_cast<int>(i));
  std::mt19937_64 rng(SplitMix(seed));
  struct Scored {
    double score;
    Planar pose;
  };
  std::vector<Scored> results;
  const double min_sep2 = params.sac_min_sample_distance_m * params.sac_min_sample_distance_m;
  const double length_tol = 2.0 * params.registration_voxel_m;
  for (int it = 0; it < params.sac_iterations; ++it) {
    const int a = usable[rng() % usable.size()];
    const int b = usable[rng() % usable.size()];
    const Eigen::Vector2d ta = target.p_T[a].head<2>(), tb = target.p_T[b].head<2>();
    if ((ta - tb).squaredNorm() < min_sep2) continue;
    const int ma = candidates[a][rng() % candidates[a].size()];
    const int mb = candidates[b][rng() % candidates[b].size()];
    const Eigen::Vector2d qa = pm.feature_p_P[ma].head<2>(), qb = pm.feature_p_P[mb].head<2>();
    if (std::abs((qa - qb).norm() - (ta - tb).norm()) > length_tol) continue;
    const std::array<Eigen::Vector2d, 2> q{qa, qb}, t{ta, tb};
    const Planar pose = Procrustes2d(
        2, [&](std::size_t k) { return q[k]; }, [&](std::size_t k) { return t[k]; });
    results.push_back(
        {TruncatedMean(target.p_T, eval_subset, pm, pose, params.fitness_cap_m), pose});
  }
  // A start from the centred, unrotated pose too, so a target without consistent feature
  // pairs (tiny, featureless) still gets refined.
  {
    Eigen::Vector2d t_mean = Eigen::Vector2d::Zero(), q_mean = Eigen::Vector2d::Zero();
    for (const auto& p : target.p_T) t_mean += p.head<2>();
    t_mean /= static_cast<double>(nt);
    for (const auto& p : pm.feature_p_P) q_mean += p.head<2>();
    q_mean /= static_cast<double>(pm.feature_p_P.size());
    const Planar pose = Planar::Make(0.0, t_mean.x() - q_mean.x(), t_mean.y() - q_mean.y());
    results.push_back(
        {TruncatedMean(target.p_T, eval_subset, pm, pose, params.fitness_cap_m), pose});
  }
  std::stable_sort(results.begin(), results.end(),
                   [](const Scored& l, const Scored& r) { return l.score < r.score; });

  // 3. ICP from the best distinct starts; keep the lowest fitness.
  std::vector<Planar> starts;
  for (const Scored& r : results) {
    if (static_cast<int>(starts.size()) >= std::max(1, params.icp_starts)) break;
    bool distinct = true;
    for (const Planar& s : starts) {
      if (std::hypot(s.x - r.pose.x, s.y - r.pose.y) < 0.01 &&
          std::abs(WrapAngle(s.yaw - r.pose.yaw)) < 15.0 * std::numbers::pi / 180.0) {
        distinct = false;
        break;
      }
    }
    if (distinct) starts.push_back(r.pose);
  }
  // ICP runs on a subset of the target; the fitness of each result is measured on all of it.
  const std::vector<Eigen::Vector3d> icp_points = IcpSubset(target, params);
  PlanarRegistration best = failed;
  int iterations = 0;
  for (const Planar& start : starts) {
    const Planar refined = Icp(icp_points, pm, start, params, &iterations);
    PlanarRegistration r = EvaluatePlanarPose(
        target, model, pose_slot, PlanarPose{refined.x, refined.y, WrapAngle(refined.yaw)}, params);
    if (!best.ok || r.fitness_m < best.fitness_m) best = std::move(r);
  }
  // Restart from the best pose turned about each vertical axis of revolution: every turned
  // start is scored like a SAC-IA sample, the two most promising are refined.
  if (best.ok && !pm.revolution_axes_xy.empty()) {
    const int j = std::max(2, params.symmetric_poses);
    const Planar base = Planar::Make(best.X_TP.yaw_rad, best.X_TP.x_m, best.X_TP.y_m);
    std::vector<Scored> turned;
    for (const Eigen::Vector2d& a : pm.revolution_axes_xy) {
      for (int k = 1; k < j; ++k) {
        const double theta = 2.0 * std::numbers::pi * k / j;
        // t = R (Rθ (q − a) + a) + tr
        const double yaw = base.yaw + theta;
        const Eigen::Vector2d Ra(base.c * a.x() - base.s * a.y(), base.s * a.x() + base.c * a.y());
        const double c = std::cos(yaw), s = std::sin(yaw);
        const Eigen::Vector2d RRa(c * a.x() - s * a.y(), s * a.x() + c * a.y());
        const Planar start =
            Planar::Make(yaw, Ra.x() - RRa.x() + base.x, Ra.y() - RRa.y() + base.y);
        turned.push_back(
            {TruncatedMean(target.p_T, eval_subset, pm, start, params.fitness_cap_m), start});
      }
    }
    std::stable_sort(turned.begin(), turned.end(),
                     [](const Scored& l, const Scored& r) { return l.score < r.score; });
    for (std::size_t k = 0; k < std::min<std::size_t>(2, turned.size()); ++k) {
      const Planar refined = Icp(icp_points, pm, turned[k].pose, params, &iterations);
      PlanarRegistration r =
          EvaluatePlanarPose(target, model, pose_slot,
                             PlanarPose{refined.x, refined.y, WrapAngle(refined.yaw)}, params);
      if (r.fitness_m < best.fitness_m) best = std::move(r);
    }
  }
  best.icp_iterations = iterations;
  return best;
}

PlanarRegistration RefinePlanar(const RegistrationTarget& target, const RegistrationModel& model,
                                int pose_slot, const PlanarPose& start,
                                const PerceptionParams& params) {
  const RegistrationModel::PoseModel& pm = model.poses.at(pose_slot);
  const std::vector<Eigen::Vector3d> icp_points = IcpSubset(target, params);
  int iterations = 0;
  const Planar refined =
      Icp(icp_points, pm, Planar::Make(start.yaw_rad, start.x_m, start.y_m), params, &iterations);
  PlanarRegistration out = EvaluatePlanarPose(
      target, model, pose_slot, PlanarPose{refined.x, refined.y, WrapAngle(refined.yaw)}, params);
  out.icp_iterations = iterations;
  return out;
}

}  // namespace vantage::planner
