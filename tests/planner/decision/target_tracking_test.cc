// AbsorbTargetFragments: an obstacle cluster inside the footprint the belief gives the target
// joins the target (points and primitive leave the obstacles); a neighbour outside it, a cluster
// only partly inside, a belief with no mass there, and the switch off leave everything as it was.
#include "planner/decision/target_tracking.h"

#include <gtest/gtest.h>

namespace vantage::planner {
namespace {

// A hypothesis whose template is a filled disc of radius r at (x, y), z in [0.75, 0.85].
Hypothesis Disc(double x, double y, double r, double p) {
  Hypothesis h;
  h.p = p;
  for (double dx = -r; dx <= r; dx += 0.004) {
    for (double dy = -r; dy <= r; dy += 0.004) {
      if (dx * dx + dy * dy > r * r) continue;
      h.cloud_W.emplace_back(x + dx, y + dy, 0.8);
    }
  }
  return h;
}

// Points of a small blob around (x, y).
std::vector<Eigen::Vector3d> Blob(double x, double y, double half) {
  std::vector<Eigen::Vector3d> out;
  for (double dx = -half; dx <= half; dx += 0.004) {
    for (double dy = -half; dy <= half; dy += 0.004) out.emplace_back(x + dx, y + dy, 0.8);
  }
  return out;
}

Observation Scene() {
  Observation o;
  o.target_W = Blob(0.0, 0.0, 0.02);
  // Cluster 0: a fragment inside the target's footprint. Cluster 1: a neighbour 20 cm away.
  // Cluster 2: straddles the footprint's edge (a third inside). Point 3: an unclustered one.
  for (const auto& [x, y, half] :
       {std::tuple{0.035, 0.0, 0.008}, std::tuple{0.2, 0.0, 0.03}, std::tuple{0.08, 0.0, 0.03}}) {
    std::vector<int> cluster;
    for (const auto& q : Blob(x, y, half)) {
      cluster.push_back(static_cast<int>(o.obstacle_W.size()));
      o.obstacle_W.push_back(q);
    }
    o.obstacle_clusters.push_back(cluster);
    ObstaclePrimitive prim;
    prim.kind = ObstaclePrimitive::Kind::kSphere;
    prim.center_W = Eigen::Vector3d(x, y, 0.8);
    prim.radius_m = half;
    o.primitives.push_back(prim);
  }
  o.obstacle_W.emplace_back(0.0, 0.3, 0.8);
  return o;
}

TEST(AbsorbTargetFragments, AFragmentInsideTheBeliefsFootprintJoinsTheTarget) {
  Observation o = Scene();
  const size_t target_before = o.target_W.size();
  const size_t fragment = o.obstacle_clusters[0].size();
  const size_t obstacles_before = o.obstacle_W.size();
  const std::vector<Hypothesis> belief = {Disc(0.0, 0.0, 0.05, 0.3), Disc(0.005, 0.0, 0.05, 0.2)};
  const TrackingRecord r = AbsorbTargetFragments(o, belief, {0.6, 0.4}, TargetTrackingParams{});
  EXPECT_EQ(r.absorbed_clusters, 1);
  EXPECT_EQ(r.absorbed_points, static_cast<int>(fragment));
  EXPECT_EQ(o.target_W.size(), target_before + fragment);
  EXPECT_EQ(o.obstacle_W.size(), obstacles_before - fragment);
  ASSERT_EQ(o.obstacle_clusters.size(), 2u);
  ASSERT_EQ(o.primitives.size(), 2u);
  // The remaining clusters index the rebuilt obstacle_W and keep their own primitives.
  EXPECT_NEAR(o.primitives[0].center_W.x(), 0.2, 1e-12);
  EXPECT_NEAR(o.primitives[1].center_W.x(), 0.08, 1e-12);
  for (size_t k = 0; k < o.obstacle_clusters.size(); ++k) {
    for (const int i : o.obstacle_clusters[k]) {
      ASSERT_LT(i, static_cast<int>(o.obstacle_W.size()));
      EXPECT_NEAR(o.obstacle_W[i].x(), o.primitives[k].center_W.x(), 0.031);
    }
  }
  EXPECT_EQ(o.obstacle_W.back(), Eigen::Vector3d(0.0, 0.3, 0.8));  // the unclustered point stays
}

TEST(AbsorbTargetFragments, NothingMovesWithoutMassThereOrWhenOff) {
  const Observation scene = Scene();
  const std::vector<Hypothesis> belief = {Disc(0.0, 0.0, 0.05, 0.3), Disc(0.0, -0.3, 0.05, 0.2)};
  {
    // The hypothesis covering the fragment holds only 3 % of the mass (< min_coverage 5 %).
    Observation o = scene;
    const TrackingRecord r = AbsorbTargetFragments(o, belief, {0.03, 0.97}, {});
    EXPECT_EQ(r.absorbed_clusters, 0);
    EXPECT_EQ(o.obstacle_W.size(), scene.obstacle_W.size());
  }
  {
    Observation o = scene;
    TargetTrackingParams off;
    off.enabled = false;
    EXPECT_EQ(AbsorbTargetFragments(o, belief, {0.6, 0.4}, off).absorbed_clusters, 0);
    EXPECT_EQ(o.primitives.size(), scene.primitives.size());
  }
  {
    Observation o = scene;
    EXPECT_EQ(AbsorbTargetFragments(o, {}, {}, {}).absorbed_clusters, 0);
    EXPECT_EQ(AbsorbTargetFragments(o, belief, {0.0, 0.0}, {}).absorbed_clusters, 0);
    EXPECT_EQ(o.obstacle_clusters.size(), scene.obstacle_clusters.size());
  }
}

}  // namespace
}  // namespace vantage::planner
