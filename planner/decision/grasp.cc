#include "planner/decision/grasp.h"

#include <array>
#include <cmath>

namespace vantage::planner {
namespace {

struct Box {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
};

std::array<Box, 3> GripperBoxes(double opening_m) {
  const double y = 0.5 * opening_m + 0.0075;
  return {Box{{-0.045, y - 0.0075, -0.01}, {0.005, y + 0.0075, 0.01}},
          Box{{-0.045, -y - 0.0075, -0.01}, {0.005, -y + 0.0075, 0.01}},
          Box{{-0.13, -0.05, -0.03}, {-0.045, 0.05, 0.03}}};
}

// Corners, face centres and centre of a box: 15 points.
std::vector<Eigen::Vector3d> Samples(const Box& b) {
  std::vector<Eigen::Vector3d> s;
  const Eigen::Vector3d c = 0.5 * (b.lo + b.hi);
  for (int i = 0; i < 8; ++i) {
    s.emplace_back(i & 1 ? b.hi.x() : b.lo.x(), i & 2 ? b.hi.y() : b.lo.y(),
                   i & 4 ? b.hi.z() : b.lo.z());
  }
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d lo = c, hi = c;
    lo[axis] = b.lo[axis];
    hi[axis] = b.hi[axis];
    s.push_back(lo);
    s.push_back(hi);
  }
  s.push_back(c);
  return s;
}

}  // namespace

std::vector<GraspCandidate> EvaluateGrasps(const Hypothesis& hypothesis,
                                           const ObjectClass& object_class,
                                           const Observation& observation,
                                           const GraspParams& params) {
  std::vector<GraspCandidate> out;
  const Eigen::Vector3d n = observation.table_plane_W.head<3>();
  const double n_norm = n.norm();
  for (size_t g = 0; g < object_class.grasps.size(); ++g) {
    const Grasp& grasp = object_class.grasps[g];
    GraspCandidate c;
    c.grasp_index = static_cast<int>(g);
    c.name = grasp.name;
    c.X_WG = hypothesis.X_WO * grasp.X_OG;
    const Eigen::Isometry3d X_GW = c.X_WG.inverse();
    const double z = c.X_WG.translation().z();
    const auto boxes = GripperBoxes(grasp.opening_m);
    if (!(z >= params.reach_z_min_m && z <= params.reach_z_max_m)) {
      c.reason = "reach";
    } else if (!(c.X_WG.linear().col(0).z() <= params.max_approach_up)) {
      c.reason = "approach";
    }
    if (c.reason.empty() && n_norm > 0.0) {
      for (const Box& b : boxes) {
        for (const auto& p_G : Samples(b)) {
          const Eigen::Vector3d p_W = c.X_WG * p_G;
          const double height = (n.dot(p_W) + observation.table_plane_W[3]) / n_norm;
          if (!(height >= params.table_clearance_m)) c.reason = "table";
        }
      }
    }
    if (c.reason.empty()) {
      int inside = 0;
      for (const auto& q_W : observation.obstacle_W) {
        const Eigen::Vector3d q_G = X_GW * q_W;
        for (const Box& b : boxes) {
          if ((q_G.array() >= b.lo.array()).all() && (q_G.array() <= b.hi.array()).all()) {
            ++inside;
            break;
          }
        }
      }
      if (inside > params.obstacle_max_points) c.reason = "obstacle_points";
    }
    if (c.reason.empty()) {
      for (const Box& b : boxes) {
        for (const auto& p_G : Samples(b)) {
          const Eigen::Vector3d p_W = c.X_WG * p_G;
          for (const auto& primitive : observation.primitives) {
            if (Contains(primitive, p_W)) c.reason = "obstacle_primitive";
          }
        }
      }
    }
    c.feasible = c.reason.empty();
    out.push_back(std::move(c));
  }
  return out;
}

bool SameGrasp(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const GraspParams& params) {
  if ((a.translation() - b.translation()).norm() > params.share_position_m) return false;
  const Eigen::AngleAxisd diff(a.linear().transpose() * b.linear());
  return std::abs(diff.angle()) <= params.share_angle_rad;
}

}  // namespace vantage::planner
