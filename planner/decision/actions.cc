#include "planner/decision/actions.h"

#include <cmath>
#include <deque>

#include "planner/core/pose.h"

namespace vantage::planner {

Eigen::Vector3d BaseOrigin(const ViewPose& view, const SensorRigParams& rig) {
  const double c = std::cos(view.base_angle_rad);
  const double s = std::sin(view.base_angle_rad);
  return {rig.table_center_xy_W.x() + rig.base_circle_radius_m * c,
          rig.table_center_xy_W.y() + rig.base_circle_radius_m * s, 0.0};
}

Eigen::Vector3d SensorOrigin(const ViewPose& view, const SensorRigParams& rig) {
  const double c = std::cos(view.base_angle_rad);
  const double s = std::sin(view.base_angle_rad);
  // Base +x faces the table centre, base +y is +x rotated by +90° about z.
  const Eigen::Vector2d x_B(-c, -s);
  const Eigen::Vector2d y_B(s, -c);
  const Eigen::Vector3d p_WB = BaseOrigin(view, rig);
  const Eigen::Vector2d xy = p_WB.head<2>() + rig.laser_forward_m * x_B + rig.laser_lateral_m * y_B;
  return {xy.x(), xy.y(), rig.laser_height_m + view.torso_m};
}

std::vector<ViewPose> MakeActionGrid(const ActionGridParams& grid, const ViewPose& start) {
  std::vector<ViewPose> views;
  const int n = std::max(grid.base_steps_each_side, 0);
  for (int k = -n; k <= n; ++k) {
    const double angle = WrapAngle(start.base_angle_rad + k * grid.base_step_rad);
    if (!std::isfinite(angle)) continue;
    for (double h : grid.torso_levels_m) {
      if (!std::isfinite(h) || h < grid.torso_min_m || h > grid.torso_max_m) continue;
      views.push_back({angle, h});
    }
  }
  return views;
}

double ActionCost(const ViewPose& from, const ViewPose& to, const CostParams& cost) {
  const double d_theta = std::abs(AngleDifference(to.base_angle_rad, from.base_angle_rad));
  const double d_h = std::abs(to.torso_m - from.torso_m);
  return cost.c_theta_per_rad * d_theta + cost.c_h_per_m * d_h + cost.c_0;
}

MoveCost CostOfMove(const ViewPose& from, const ViewPose& to, const CostParams& cost) {
  const double d_theta = std::abs(AngleDifference(to.base_angle_rad, from.base_angle_rad));
  const double d_h = std::abs(to.torso_m - from.torso_m);
  return MoveCost{cost.c_theta_per_rad * d_theta, cost.c_h_per_m * d_h, cost.c_0,
                  ActionCost(from, to, cost)};
}

bool SameView(const ViewPose& a, const ViewPose& b) {
  return std::abs(AngleDifference(a.base_angle_rad, b.base_angle_rad)) <= 1e-9 &&
         std::abs(a.torso_m - b.torso_m) <= 1e-9;
}

std::vector<int> BreadthFirstOrder(const ActionGridParams& grid, const ViewPose& start) {
  const int n = std::max(grid.base_steps_each_side, 0);
  // The usable torso levels, in the order given, and the grid's index of each (k, level).
  std::vector<int> levels;
  for (int i = 0; i < static_cast<int>(grid.torso_levels_m.size()); ++i) {
    const double h = grid.torso_levels_m[i];
    if (std::isfinite(h) && h >= grid.torso_min_m && h <= grid.torso_max_m) levels.push_back(i);
  }
  const int nl = static_cast<int>(levels.size());
  const int nb = 2 * n + 1;
  if (nl == 0 || !std::isfinite(start.base_angle_rad)) return {};
  auto index = [&](int b, int l) { return b * nl + l; };
  // The start node: base index 0; the usable level nearest the start's torso height.
  int start_level = 0;
  double best = std::abs(grid.torso_levels_m[levels[0]] - start.torso_m);
  for (int l = 1; l < nl; ++l) {
    const double d = std::abs(grid.torso_levels_m[levels[l]] - start.torso_m);
    if (d < best) {
      best = d;
      start_level = l;
    }
  }
  std::vector<int> order;
  std::vector<char> seen(static_cast<size_t>(nb * nl), 0);
  std::deque<std::pair<int, int>> queue;
  queue.emplace_back(n, start_level);
  seen[index(n, start_level)] = 1;
  while (!queue.empty()) {
    const auto [b, l] = queue.front();
    queue.pop_front();
    order.push_back(index(b, l));
    const std::pair<int, int> next[] = {{b + 1, l}, {b - 1, l}, {b, l + 1}, {b, l - 1}};
    for (const auto& [nb_b, nb_l] : next) {
      if (nb_b < 0 || nb_b >= nb || nb_l < 0 || nb_l >= nl) continue;
      if (seen[index(nb_b, nb_l)]) continue;
      seen[index(nb_b, nb_l)] = 1;
      queue.emplace_back(nb_b, nb_l);
    }
  }
  return order;
}

}  // namespace vantage::planner
