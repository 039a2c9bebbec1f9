#include "planner/decision/target_tracking.h"

#include <algorithm>
#include <cmath>

namespace vantage::planner {

TrackingRecord AbsorbTargetFragments(Observation& observation,
                                     const std::vector<Hypothesis>& belief,
                                     const std::vector<double>& p_normalised,
                                     const TargetTrackingParams& params) {
  TrackingRecord record;
  if (!params.enabled || observation.obstacle_clusters.empty() || !(params.cell_m > 0.0)) {
    return record;
  }
  // The grid spans the hypotheses' points (those with mass), grown by two cells.
  double lo_x = 0.0, lo_y = 0.0, hi_x = 0.0, hi_y = 0.0;
  bool any = false;
  for (size_t h = 0; h < belief.size() && h < p_normalised.size(); ++h) {
    if (!(p_normalised[h] > 0.0)) continue;
    for (const Eigen::Vector3d& q : belief[h].cloud_W) {
      if (!any) {
        lo_x = hi_x = q.x();
        lo_y = hi_y = q.y();
        any = true;
      }
      lo_x = std::min(lo_x, q.x());
      hi_x = std::max(hi_x, q.x());
      lo_y = std::min(lo_y, q.y());
      hi_y = std::max(hi_y, q.y());
    }
  }
  if (!any) return record;
  const double cell = params.cell_m;
  lo_x -= 2.0 * cell;
  lo_y -= 2.0 * cell;
  const int w = static_cast<int>((hi_x - lo_x) / cell) + 3;
  const int hgt = static_cast<int>((hi_y - lo_y) / cell) + 3;
  if (w <= 0 || hgt <= 0 || static_cast<double>(w) * hgt > 4.0e6) return record;
  const auto cell_of = [&](const Eigen::Vector3d& q) {
    const int cx = static_cast<int>(std::floor((q.x() - lo_x) / cell));
    const int cy = static_cast<int>(std::floor((q.y() - lo_y) / cell));
    if (cx < 0 || cy < 0 || cx >= w || cy >= hgt) return -1;
    return cy * w + cx;
  };

  // Coverage: the normalised mass of the hypotheses whose (grown) footprint holds each cell.
  std::vector<double> coverage(static_cast<size_t>(w) * hgt, 0.0);
  std::vector<int> stamp(coverage.size(), -1);
  for (size_t h = 0; h < belief.size() && h < p_normalised.size(); ++h) {
    const double p = p_normalised[h];
    if (!(p > 0.0)) continue;
    for (const Eigen::Vector3d& q : belief[h].cloud_W) {
      const int c = cell_of(q);
      if (c < 0) continue;
      const int cx = c % w, cy = c / w;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cx + dx, y = cy + dy;
          if (x < 0 || y < 0 || x >= w || y >= hgt) continue;
          const int k = y * w + x;
          if (stamp[k] == static_cast<int>(h)) continue;
          stamp[k] = static_cast<int>(h);
          coverage[k] += p;
        }
      }
    }
  }

  std::vector<char> absorb(observation.obstacle_clusters.size(), 0);
  for (size_t k = 0; k < observation.obstacle_clusters.size(); ++k) {
    const std::vector<int>& cluster = observation.obstacle_clusters[k];
    if (cluster.empty()) continue;
    int inside = 0;
    for (const int i : cluster) {
      if (i < 0 || i >= static_cast<int>(observation.obstacle_W.size())) continue;
      const int c = cell_of(observation.obstacle_W[i]);
      if (c >= 0 && coverage[c] >= params.min_coverage) ++inside;
    }
    if (inside >= params.min_inside_share * static_cast<double>(cluster.size())) absorb[k] = 1;
  }
  if (std::none_of(absorb.begin(), absorb.end(), [](char a) { return a != 0; })) return record;

  // Rebuild the obstacles without the absorbed clusters; their points join the target.
  std::vector<char> leaves(observation.obstacle_W.size(), 0);
  for (size_t k = 0; k < absorb.size(); ++k) {
    if (!absorb[k]) continue;
    ++record.absorbed_clusters;
    for (const int i : observation.obstacle_clusters[k]) {
      if (i < 0 || i >= static_cast<int>(leaves.size()) || leaves[i]) continue;
      leaves[i] = 1;
      observation.target_W.push_back(observation.obstacle_W[i]);
      ++record.absorbed_points;
    }
  }
  std::vector<int> new_index(observation.obstacle_W.size(), -1);
  std::vector<Eigen::Vector3d> obstacle_W;
  for (size_t i = 0; i < observation.obstacle_W.size(); ++i) {
    if (leaves[i]) continue;
    new_index[i] = static_cast<int>(obstacle_W.size());
    obstacle_W.push_back(observation.obstacle_W[i]);
  }
  std::vector<std::vector<int>> clusters;
  std::vector<ObstaclePrimitive> primitives;
  for (size_t k = 0; k < observation.obstacle_clusters.size(); ++k) {
    if (absorb[k]) continue;
    std::vector<int> remapped;
    for (const int i : observation.obstacle_clusters[k]) {
      if (i >= 0 && i < static_cast<int>(new_index.size()) && new_index[i] >= 0) {
        remapped.push_back(new_index[i]);
      }
    }
    clusters.push_back(std::move(remapped));
    if (k < observation.primitives.size()) primitives.push_back(observation.primitives[k]);
  }
  observation.obstacle_W = std::move(obstacle_W);
  observation.obstacle_clusters = std::move(clusters);
  observation.primitives = std::move(primitives);
  return record;
}

}  // namespace vantage::planner
