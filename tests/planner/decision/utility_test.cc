#include "planner/decision/utility.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <random>

#include "planner/decision/actions.h"
#include "tests/planner/decision/decision_fixtures.h"

namespace vantage::planner {
namespace {

// Eq. 13 exactly as the paper writes it: no per-point dead band in the fitness error.
BeliefParams Eq13Params() {
  BeliefParams p;
  p.fitness_tolerance_m = 0.0;
  return p;
}

using testing::kPi;

// Δ_f straight from its definition, with brute-force nearest neighbours.
double ReferenceGain(const std::vector<Hypothesis>& belief, const Eigen::Vector3d& sensor,
                     const std::vector<ObstaclePrimitive>& primitives, const BeliefParams& params) {
  const PrimitiveSet set(primitives);
  std::vector<int> live;
  double mass = 0.0;
  for (size_t i = 0; i < belief.size(); ++i) {
    if (belief[i].p > 0.0) {
      live.push_back(static_cast<int>(i));
      mass += belief[i].p;
    }
  }
  std::vector<std::vector<std::uint8_t>> masks;
  std::vector<int> counts;
  for (int i : live) {
    int c = 0;
    masks.push_back(PredictVisible(belief[i], MakeHypothesisGeometry(belief[i], params), sensor,
                                   set, params, &c));
    counts.push_back(c);
  }
  const double cmax = params.max_correspondence_m;
  // Directed mean of clamped distances from V_a to V_b, and counts beyond the radius.
  auto directed = [&](int a, int b, int* unexplained, int* unshaped) {
    double sum = 0.0;
    *unexplained = 0;
    *unshaped = 0;
    const auto& ca = belief[live[a]].cloud_W;
    const auto& cb = belief[live[b]].cloud_W;
    for (size_t i = 0; i < ca.size(); ++i) {
      if (!masks[a][i]) continue;
      double best = cmax, any = cmax + 1;
      for (size_t j = 0; j < cb.size(); ++j) {
        const double d = (ca[i] - cb[j]).norm();
        if (d <= cmax) any = std::min(any, d);
        if (masks[b][j] && d < best) best = d;
      }
      sum += best;
      if (best > params.visibility_radius_m) ++*unexplained;
      if (any > params.visibility_radius_m) ++*unshaped;
    }
    return sum;
  };
  double gain = 0.0;
  for (size_t x = 0; x < live.size(); ++x) {
    double loss = 0.0;
    for (size_t y = 0; y < live.size(); ++y) {
      if (x == y) continue;
      int u_xy, s_xy, u_yx, s_yx;
      const double d_xy = directed(x, y, &u_xy, &s_xy);
      const double d_yx = directed(y, x, &u_yx, &s_yx);
      double e = 0.0;
      int terms = 0;
      if (counts[x] > 0) e += d_xy / counts[x], ++terms;
      if (counts[y] > 0) e += d_yx / counts[y], ++terms;
      if (terms) e /= terms;
      double w = 1.0 - std::min(e / params.fitness_threshold_m, 1.0);
      if (counts[y] > 0) {
        const int u = counts[x] > 0 ? u_yx : counts[y];
        if (u >= params.visibility_min_points &&
            double(u) / counts[y] >= params.visibility_max_fraction) {
          w *= params.prior_penalty;
        }
      }
      if (counts[x] > 0 && s_xy >= params.visibility_min_points &&
          double(s_xy) / counts[x] >= params.visibility_max_fraction) {
        w *= params.prior_penalty;
      }
      loss += (1.0 - w) * belief[live[y]].p;
    }
    gain += belief[live[x]].p / mass * loss;
  }
  return gain;
}

// Δ_f as the model defines it bit for bit, from the straightforward per-pair lists (brute
// force): a visible point of x takes the first visible of y's four nearest template points
// (least (d², index) within c) at its distance rounded to float; when all four are hidden, the
// nearest visible point of y within c (double); otherwise c. Every sum is taken in the model's
// order, so a build whose lists differ in any entry, or keep another number of neighbours,
// changes the result.
double ListGain(const std::vector<Hypothesis>& belief, const Eigen::Vector3d& sensor,
                const std::vector<ObstaclePrimitive>& primitives, const BeliefParams& params) {
  const PrimitiveSet set(primitives);
  std::vector<int> live;
  double mass = 0.0;
  for (size_t i = 0; i < belief.size(); ++i) {
    if (belief[i].p > 0.0 && !belief[i].cloud_W.empty()) {
      live.push_back(static_cast<int>(i));
      mass += belief[i].p;
    }
  }
  std::vector<std::vector<std::uint8_t>> masks;
  std::vector<int> counts;
  for (int i : live) {
    int n = 0;
    masks.push_back(PredictVisible(belief[i], MakeHypothesisGeometry(belief[i], params), sensor,
                                   set, params, &n));
    counts.push_back(n);
  }
  const double c = params.max_correspondence_m;
  const int h = static_cast<int>(live.size());
  std::vector<double> sum(h * h, 0.0);
  std::vector<int> unexplained(h * h, 0), unshaped(h * h, 0);
  for (int x = 0; x < h; ++x) {
    for (int y = 0; y < h; ++y) {
      if (x == y) continue;
      const auto& cx = belief[live[x]].cloud_W;
      const auto& cy = belief[live[y]].cloud_W;
      for (size_t i = 0; i < cx.size(); ++i) {
        if (!masks[x][i]) continue;
        std::vector<std::pair<double, int>> near;
        double nearest_visible2 = -1.0;
        for (size_t j = 0; j < cy.size(); ++j) {
          const double d2 = (cy[j] - cx[i]).squaredNorm();
          if (!(d2 <= c * c)) continue;
          near.emplace_back(d2, static_cast<int>(j));
          if (masks[y][j] && (nearest_visible2 < 0.0 || d2 < nearest_visible2))
            nearest_visible2 = d2;
        }
        std::sort(near.begin(), near.end());
        const size_t listed = std::min<size_t>(near.size(), 4);
        double d = c;
        bool found = false;
        for (size_t j = 0; j < listed && !found; ++j) {
          if (masks[y][near[j].second]) {
            d = static_cast<float>(std::sqrt(near[j].first));
            found = true;
          }
        }
        if (!found && listed == 4 && nearest_visible2 >= 0.0) d = std::sqrt(nearest_visible2);
        sum[x * h + y] += std::max(d - params.fitness_tolerance_m, 0.0);
        if (d > params.visibility_radius_m) ++unexplained[x * h + y];
        if (listed == 0 ||
            static_cast<float>(std::sqrt(near[0].first)) > params.visibility_radius_m)
          ++unshaped[x * h + y];
      }
    }
  }
  auto penalised = [&](int bad, int of) {
    return bad >= params.visibility_min_points &&
           double(bad) / of >= params.visibility_max_fraction;
  };
  double gain = 0.0;
  for (int x = 0; x < h; ++x) {
    double loss = 0.0;
    for (int y = 0; y < h; ++y) {
      if (x == y) continue;
      double e = 0.0;
      int terms = 0;
      if (counts[x] > 0) e += sum[x * h + y] / counts[x], ++terms;
      if (counts[y] > 0) e += sum[y * h + x] / counts[y], ++terms;
      if (terms > 0) e /= terms;
      double w = 1.0 - std::min(e / params.fitness_threshold_m, 1.0);
      if (counts[y] > 0 && penalised(counts[x] > 0 ? unexplained[y * h + x] : counts[y], counts[y]))
        w *= params.prior_penalty;
      if (counts[x] > 0 && penalised(unshaped[x * h + y], counts[x])) w *= params.prior_penalty;
      loss += (1.0 - w) * belief[live[y]].p;
    }
    gain += belief[live[x]].p / mass * loss;
  }
  return std::isfinite(gain) ? std::max(gain, 0.0) : 0.0;
}

std::vector<ObstaclePrimitive> Obstacles() {
  return {testing::BoxPrimitive({-0.02, 0.13, 0.8}, 0.2, {0.03, 0.03, 0.05})};
}

TEST(ExpectedUtilityModel, MatchesTheDefinition) {
  const BeliefParams params = Eq13Params();
  auto belief = testing::CupVsMugBelief();
  // Uneven probabilities and one dead hypothesis.
  for (size_t i = 0; i < belief.size(); ++i) belief[i].p = 0.02 * (i + 1);
  belief[6].p = 0.0;
  const ExpectedUtilityModel model(belief, params, 2);
  EXPECT_TRUE(model.BuiltFor(belief));
  const SensorRigParams rig;
  for (const ViewPose v : {ViewPose{kPi, 0.0}, ViewPose{kPi - 0.8, 0.1}, ViewPose{kPi + 1.2, 0.3},
                           ViewPose{kPi / 2, 0.2}}) {
    const Eigen::Vector3d s = SensorOrigin(v, rig);
    const double expected = ReferenceGain(belief, s, Obstacles(), params);
    const ActionGain got = model.Evaluate(Probabilities(belief), s, PrimitiveSet(Obstacles()));
    // The model stores neighbour distances as float (relative error 2^-24, so ≤ 2e-9 m per
    // distance and ≤ 2e-7 on a weight); the reference uses doubles throughout.
    EXPECT_NEAR(got.gain, expected, 2e-7) << v.base_angle_rad;
    EXPECT_GT(got.gain, 0.0);
  }
}

// Bit for bit the gain of the four-nearest lists, on the mug-vs-cup belief (with and without
// the per-point dead band) from several views, for 1 and 3 threads.
TEST(ExpectedUtilityModel, GainIsThatOfTheFourNearestListsExactly) {
  ASSERT_EQ(ExpectedUtilityModel::kNeighbours, 4);
  auto belief = testing::CupVsMugBelief();
  for (size_t i = 0; i < belief.size(); ++i) belief[i].p = 0.02 * (i + 1);
  belief[6].p = 0.0;
  const SensorRigParams rig;
  int compared = 0;
  for (const BeliefParams& params : {Eq13Params(), BeliefParams{}}) {
    for (int threads : {1, 3}) {
      const ExpectedUtilityModel model(belief, params, threads);
      for (const ViewPose v : {ViewPose{kPi, 0.0}, ViewPose{kPi - 0.8, 0.1},
                               ViewPose{kPi + 1.2, 0.3}, ViewPose{kPi / 2, 0.2}}) {
        const Eigen::Vector3d s = SensorOrigin(v, rig);
        const double got = model.Evaluate(Probabilities(belief), s, PrimitiveSet(Obstacles())).gain;
        EXPECT_EQ(got, ListGain(belief, s, Obstacles(), params)) << v.base_angle_rad;
        EXPECT_GT(got, 0.0);
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 16);
}

TEST(ExpectedUtilityModel, IdenticalForOneOrTwoThreads) {
  const BeliefParams params = Eq13Params();
  const auto belief = testing::CupVsMugBelief();
  ActionGridParams grid;
  const auto views = MakeActionGrid(grid, {kPi, 0.0});
  const ExpectedUtilityModel m1(belief, params, 1);
  const ExpectedUtilityModel m2(belief, params, 2);
  const auto a = m1.EvaluateAll(Probabilities(belief), views, Obstacles(), SensorRigParams{}, 1);
  const auto b = m2.EvaluateAll(Probabilities(belief), views, Obstacles(), SensorRigParams{}, 2);
  ASSERT_EQ(a.size(), views.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].gain, b[i].gain);
    EXPECT_EQ(a[i].hypotheses_seen, b[i].hypotheses_seen);
    EXPECT_TRUE(SameView(a[i].view, views[i]));
  }
}

// Views are evaluated 64 at a time, each view one bit of a word; every view's gain must be the
// one it gets alone (Evaluate, which the tests above hold to the definition), bit for bit, also
// past the first 64 and for a view repeated within a pass.
TEST(ExpectedUtilityModel, ManyViewsAtOnceGiveEachViewsOwnGain) {
  const BeliefParams params = Eq13Params();
  auto belief = testing::CupVsMugBelief();
  for (size_t i = 0; i < belief.size(); ++i) belief[i].p = 0.02 * (i + 1);
  belief[2].p = 0.0;
  ActionGridParams grid;
  grid.base_steps_each_side = 12;  // 25 angles × 4 torso levels
  grid.base_step_rad = 0.25;
  auto views = MakeActionGrid(grid, {kPi, 0.0});
  ASSERT_EQ(views.size(), 100u);
  views.push_back(views[3]);
  const SensorRigParams rig;
  const ExpectedUtilityModel model(belief, params, 2);
  const PrimitiveSet primitives(Obstacles());
  std::vector<ActionGain> alone;
  for (const ViewPose& v : views) {
    alone.push_back(model.Evaluate(Probabilities(belief), SensorOrigin(v, rig), primitives));
  }
  int positive = 0;
  for (int threads : {1, 2}) {
    const auto all = model.EvaluateAll(Probabilities(belief), views, Obstacles(), rig, threads);
    ASSERT_EQ(all.size(), views.size());
    for (size_t a = 0; a < views.size(); ++a) {
      EXPECT_EQ(all[a].gain, alone[a].gain) << a;
      EXPECT_EQ(all[a].hypotheses_seen, alone[a].hypotheses_seen) << a;
      EXPECT_TRUE(SameView(all[a].view, views[a]));
      if (all[a].gain > 0.0) ++positive;
    }
  }
  EXPECT_GT(positive, 150);
  EXPECT_EQ(model.EvaluateAll(Probabilities(belief), {}, Obstacles(), rig, 2).size(), 0u);
}

// utility_query_points: averaging over every k-th point is exact when k = 1 (a cap at or above
// the cloud size) and close to the full average otherwise, with the same best view. Measured
// here: clouds of up to 519 points, every 3rd one, worst gain error 0.072 of a best gain 0.81.
TEST(ExpectedUtilityModel, QueryPointsApproximateTheFullAverage) {
  const BeliefParams params = Eq13Params();
  const auto belief = testing::CupVsMugBelief();
  size_t largest = 0;
  for (const Hypothesis& h : belief) largest = std::max(largest, h.cloud_W.size());
  ASSERT_GT(largest, 300u);
  const auto views = MakeActionGrid(ActionGridParams{}, {kPi, 0.0});
  const auto p = Probabilities(belief);
  const auto full = ExpectedUtilityModel(belief, params, 2, 0)
                        .EvaluateAll(p, views, Obstacles(), SensorRigParams{}, 2);
  const auto capped = ExpectedUtilityModel(belief, params, 2, static_cast<int>(largest))
                          .EvaluateAll(p, views, Obstacles(), SensorRigParams{}, 2);
  const auto thinned = ExpectedUtilityModel(belief, params, 2, static_cast<int>(largest / 3))
                           .EvaluateAll(p, views, Obstacles(), SensorRigParams{}, 2);
  double best_full = 0.0, best_thinned = 0.0, worst_error = 0.0;
  size_t arg_full = 0, arg_thinned = 0;
  for (size_t a = 0; a < views.size(); ++a) {
    EXPECT_EQ(capped[a].gain, full[a].gain);
    worst_error = std::max(worst_error, std::abs(thinned[a].gain - full[a].gain));
    if (full[a].gain > best_full) best_full = full[a].gain, arg_full = a;
    if (thinned[a].gain > best_thinned) best_thinned = thinned[a].gain, arg_thinned = a;
  }
  ASSERT_GT(best_full, 0.0);
  EXPECT_LT(worst_error, 0.15 * best_full);
  EXPECT_NE(worst_error, 0.0);  // thinning did change the sums
  EXPECT_EQ(arg_thinned, arg_full);
}

// Seeded random hypotheses for the neighbour-list test: clouds on a dyadic lattice (1/256 m, so
// differences and squared distances are exact and equal distances really tie), with duplicated
// points, a non-finite point, an empty cloud, one- and few-point clouds, and two hypotheses far
// from the rest (their boxes more than max_correspondence_m away).
std::vector<Hypothesis> RandomLatticeBelief(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> cell(-20, 20);
  const int sizes[] = {60, 0, 1, 3, 150, 37, 90, 200, 12, 75, 130, 5};
  std::vector<Hypothesis> belief;
  for (size_t h = 0; h < std::size(sizes); ++h) {
    Hypothesis hyp;
    hyp.p = 1.0 / std::size(sizes);
    const Eigen::Vector3d shift = h == 3   ? Eigen::Vector3d(1.0, 0.0, 0.0)
                                  : h == 8 ? Eigen::Vector3d(0.0, 0.0, -0.5)
                                           : Eigen::Vector3d::Zero();
    for (int i = 0; i < sizes[h]; ++i) {
      Eigen::Vector3d p(cell(rng), cell(rng), cell(rng) / 4);
      p /= 256.0;
      hyp.cloud_W.push_back(p + shift);
      hyp.normals_W.push_back(Eigen::Vector3d::UnitZ());
      if (i % 7 == 3) {  // an exact duplicate: a tie broken by index
        hyp.cloud_W.push_back(p + shift);
        hyp.normals_W.push_back(Eigen::Vector3d::UnitZ());
      }
    }
    if (h == 6) hyp.cloud_W[10].x() = std::numeric_limits<double>::quiet_NaN();
    belief.push_back(std::move(hyp));
  }
  return belief;
}

// The model's neighbour lists are exactly those of the straightforward per-pair search (each
// query point of x against y's own PointGrid, pairs with boxes farther apart than c skipped),
// which is checked against brute force too; for any thread count and query stride.
TEST(ExpectedUtilityModel, NeighbourListsMatchThePerPairSearch) {
  const BeliefParams params = Eq13Params();
  const double c = params.max_correspondence_m;
  const int k = ExpectedUtilityModel::kNeighbours;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto belief = RandomLatticeBelief(seed);
    const int n = static_cast<int>(belief.size());
    for (int max_query_points : {0, 7}) {
      int ties = 0, full = 0, partial = 0, far = 0, lists = 0;
      for (int threads : {1, 2, 3, 5}) {
        const ExpectedUtilityModel model(belief, params, threads, max_query_points);
        for (int x = 0; x < n; ++x) {
          const auto& cloud_x = belief[x].cloud_W;
          const int stride = model.QueryStride(x);
          ASSERT_EQ(stride == 0, cloud_x.empty());
          if (stride == 0) continue;
          const int rows = static_cast<int>((cloud_x.size() + stride - 1) / stride);
          for (int y = 0; y < n; ++y) {
            const HypothesisGeometry& gy = model.geometries()[y];
            const bool skipped = x == y || belief[y].cloud_W.empty() ||
                                 model.geometries()[x].box_W.exteriorDistance(gy.box_W) > c;
            if (x != y && !belief[y].cloud_W.empty() && skipped) ++far;
            EXPECT_TRUE(model.Neighbours(x, y, rows).empty());
            for (int row = 0; row < rows; ++row) {
              const Eigen::Vector3d& q = cloud_x[static_cast<size_t>(row) * stride];
              const auto got = model.Neighbours(x, y, row);
              common::PointGrid::Hit hits[ExpectedUtilityModel::kNeighbours];
              const int expected = skipped ? 0 : gy.grid.KNearest(q, c, k, hits);
              ASSERT_EQ(static_cast<int>(got.size()), expected)
                  << "seed " << seed << " x " << x << " y " << y << " row " << row;
              for (int j = 0; j < expected; ++j) {
                ASSERT_EQ(got[j].index, hits[j].index) << x << " " << y << " " << row << " " << j;
                ASSERT_EQ(got[j].distance_m, static_cast<float>(hits[j].distance_m));
              }
              ++lists;
              if (expected == k) ++full;
              if (expected > 0 && expected < k) ++partial;
              // Brute force: the least (d², index) within c.
              if (skipped) continue;
              std::vector<std::pair<double, int>> all;
              const auto& cloud_y = belief[y].cloud_W;
              for (size_t j = 0; j < cloud_y.size(); ++j) {
                if (!cloud_y[j].allFinite() || !q.allFinite()) continue;
                const double d2 = (cloud_y[j] - q).squaredNorm();
                if (d2 <= c * c) all.emplace_back(d2, static_cast<int>(j));
              }
              std::sort(all.begin(), all.end());
              ASSERT_EQ(expected, std::min<int>(k, static_cast<int>(all.size())));
              for (int j = 0; j < expected; ++j) {
                ASSERT_EQ(hits[j].index, all[j].second);
                if (j > 0 && all[j].first == all[j - 1].first) ++ties;
              }
            }
          }
        }
      }
      // The instances do exercise what the comparison is about.
      EXPECT_GT(ties, 100) << seed;
      EXPECT_GT(full, 500) << seed;
      EXPECT_GT(partial, 20) << seed;
      EXPECT_GT(far, 0) << seed;
      EXPECT_GT(lists, 2000) << seed;
    }
    // Δ_f is the same bit for bit for any thread count.
    const auto views = MakeActionGrid(ActionGridParams{}, {kPi, 0.0});
    const ExpectedUtilityModel one(belief, params, 1);
    const auto a = one.EvaluateAll(Probabilities(belief), views, {}, SensorRigParams{}, 1);
    for (int threads : {2, 3}) {
      const ExpectedUtilityModel m(belief, params, threads);
      const auto b = m.EvaluateAll(Probabilities(belief), views, {}, SensorRigParams{}, threads);
      for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].gain, b[i].gain);
    }
  }
}

TEST(ExpectedUtilityModel, NothingToLearnGivesZero) {
  const BeliefParams params = Eq13Params();
  // One hypothesis: no other to prune.
  const auto full = testing::CupVsMugBelief();
  const std::vector<Hypothesis> one = {full[1]};
  EXPECT_EQ(ExpectedUtilityModel(one, params).Evaluate({1.0}, {-1, 0, 1.05}, PrimitiveSet({})).gain,
            0.0);
  // Two copies of the same hypothesis: indistinguishable from every view.
  const std::vector<Hypothesis> twins = {full[1], full[1]};
  const ExpectedUtilityModel m(twins, params);
  for (double a : {0.0, 1.0, 2.0, 3.0}) {
    EXPECT_EQ(
        m.Evaluate({0.5, 0.5}, SensorOrigin({a, 0.0}, SensorRigParams{}), PrimitiveSet({})).gain,
        0.0);
  }
  // Nothing alive.
  const ExpectedUtilityModel all(full, params);
  EXPECT_EQ(
      all.Evaluate(std::vector<double>(full.size(), 0.0), {-1, 0, 1.05}, PrimitiveSet({})).gain,
      0.0);
  EXPECT_EQ(all.Evaluate({}, {-1, 0, 1.05}, PrimitiveSet({})).gain, 0.0);
  // Only one alive among many: nothing to prune either.
  std::vector<double> p(full.size(), 0.0);
  p[3] = 0.2;
  EXPECT_EQ(all.Evaluate(p, {-1, 0, 1.05}, PrimitiveSet({})).gain, 0.0);
}

TEST(ExpectedUtilityModel, ShrinksAsTheBeliefIsPrunedUniformly) {
  // Scaling every p by α scales Δ_f by α (P is normalised, the losses are linear in p).
  const BeliefParams params = Eq13Params();
  auto belief = testing::CupVsMugBelief();
  const Eigen::Vector3d s = SensorOrigin({kPi - 1.0, 0.0}, SensorRigParams{});
  const ExpectedUtilityModel model(belief, params);
  const double g1 = model.Evaluate(Probabilities(belief), s, PrimitiveSet({})).gain;
  for (auto& h : belief) h.p *= 0.25;
  const double g2 = model.Evaluate(Probabilities(belief), s, PrimitiveSet({})).gain;
  EXPECT_NEAR(g2, 0.25 * g1, 1e-15);
  EXPECT_GT(g1, 0.0);
}

}  // namespace
}  // namespace vantage::planner
