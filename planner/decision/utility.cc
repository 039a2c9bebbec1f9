#include "planner/decision/utility.h"

#include <algorithm>
#include <cmath>

#include "planner/decision/actions.h"
#include "planner/decision/parallel.h"

namespace vantage::planner {

ExpectedUtilityModel::ExpectedUtilityModel(const std::vector<Hypothesis>& belief,
                                           const BeliefParams& params, int num_threads)
    : belief_(&belief), params_(params) {
  const int n = static_cast<int>(belief.size());
  geometries_.resize(belief.size());
  decision::ParallelFor(
      n, num_threads, [&](int i) { geometries_[i] = MakeHypothesisGeometry(belief[i], params_); });
  for (int i = 0; i < n; ++i) {
    const double p = belief[i].p;
    if (std::isfinite(p) && p > 0.0 && !belief[i].cloud_W.empty()) {
      live_.push_back(i);
      p_live_.push_back(p);
      mass_ += p;
    }
  }
  const size_t h = live_.size();
  pair_offset_.assign(h * h, 0);
  size_t total = 0;
  for (size_t x = 0; x < h; ++x) {
    for (size_t y = 0; y < h; ++y) {
      pair_offset_[x * h + y] = total;
      if (x != y) total += belief[live_[x]].cloud_W.size();
    }
  }
  neighbours_.resize(total * kNeighbours);
  counts_.assign(total, 0);
  const double c = params_.max_correspondence_m;
  decision::ParallelFor(static_cast<int>(h), num_threads, [&](int x) {
    const auto& cloud_x = belief[live_[x]].cloud_W;
    decision::PointGrid::Hit hits[kNeighbours];
    for (size_t y = 0; y < h; ++y) {
      if (static_cast<size_t>(x) == y) continue;
      const HypothesisGeometry& gy = geometries_[live_[y]];
      const size_t base = PairOffset(x, static_cast<int>(y));
      // Bounding boxes farther apart than c: no point of x has a neighbour in y.
      if (geometries_[live_[x]].box_W.exteriorDistance(gy.box_W) > c) continue;
      for (size_t i = 0; i < cloud_x.size(); ++i) {
        const int k = gy.grid.KNearest(cloud_x[i], c, kNeighbours, hits);
        counts_[base + i] = static_cast<std::uint8_t>(k);
        for (int j = 0; j < k; ++j) {
          neighbours_[(base + i) * kNeighbours + j] = {hits[j].index,
                                                       static_cast<float>(hits[j].distance_m)};
        }
      }
    }
  });
}

ActionGain ExpectedUtilityModel::Evaluate(const Eigen::Vector3d& sensor_W,
                                          const PrimitiveSet& primitives) const {
  ActionGain out;
  const int h = static_cast<int>(live_.size());
  if (h == 0 || !(mass_ > 0.0)) return out;
  const auto& belief = *belief_;
  const double c = params_.max_correspondence_m;
  const double r_vis = params_.visibility_radius_m;

  std::vector<std::vector<std::uint8_t>> masks(static_cast<size_t>(h));
  std::vector<int> counts(static_cast<size_t>(h), 0);
  for (int x = 0; x < h; ++x) {
    masks[x] = PredictVisible(belief[live_[x]], geometries_[live_[x]], sensor_W, primitives,
                              params_, &counts[x]);
    if (counts[x] > 0) ++out.hypotheses_seen;
  }

  // Directed sums D[x][y] = Σ_{i ∈ V_x} min(d(i, V_y), c) and U[x][y] = #{i ∈ V_x: d > r_vis}.
  std::vector<double> sum(static_cast<size_t>(h) * h, 0.0);
  std::vector<int> unexplained(static_cast<size_t>(h) * h, 0);
  // S[x][y] = #{i ∈ V_x: no template point of y within r_vis} (the shape prior).
  std::vector<int> unshaped(static_cast<size_t>(h) * h, 0);
  for (int x = 0; x < h; ++x) {
    const auto& mx = masks[x];
    const auto& cloud_x = belief[live_[x]].cloud_W;
    for (int y = 0; y < h; ++y) {
      if (x == y || counts[x] == 0) continue;
      const auto& my = masks[y];
      const std::uint8_t* visible_y = my.data();
      const HypothesisGeometry& gy = geometries_[live_[y]];
      const size_t base = PairOffset(x, y);
      double s = 0.0;
      int u = 0;
      int shape = 0;
      for (size_t i = 0; i < mx.size(); ++i) {
        if (!mx[i]) continue;
        double d = c;
        const int k = counts_[base + i];
        const Neighbour* list = &neighbours_[(base + i) * kNeighbours];
        if (k == 0 || list[0].distance_m > r_vis) ++shape;
        bool found = false;
        for (int j = 0; j < k; ++j) {
          if (visible_y[list[j].index]) {
            d = list[j].distance_m;
            found = true;
            break;
          }
        }
        if (!found && k == kNeighbours && counts[y] > 0) {
          const decision::PointGrid::Hit hit = gy.grid.Nearest(cloud_x[i], c, visible_y);
          if (hit.index >= 0) d = hit.distance_m;
        }
        s += d;
        if (d > r_vis) ++u;
      }
      sum[static_cast<size_t>(x) * h + y] = s;
      unexplained[static_cast<size_t>(x) * h + y] = u;
      unshaped[static_cast<size_t>(x) * h + y] = shape;
    }
  }

  const double e_t = params_.fitness_threshold_m;
  double gain = 0.0;
  for (int x = 0; x < h; ++x) {  // x: the hypothesis that would be true
    double loss = 0.0;
    for (int y = 0; y < h; ++y) {  // y: the hypothesis being weighed against o_x(a)
      if (x == y) continue;
      double e = 0.0;
      int terms = 0;
      if (counts[x] > 0) {
        e += sum[static_cast<size_t>(x) * h + y] / counts[x];
        ++terms;
      }
      if (counts[y] > 0) {
        e += sum[static_cast<size_t>(y) * h + x] / counts[y];
        ++terms;
      }
      if (terms > 0) e /= terms;
      double w = e_t > 0.0 ? 1.0 - std::min(e / e_t, 1.0) : 0.0;
      if (params_.use_priors && counts[y] > 0) {
        const int u = counts[x] > 0 ? unexplained[static_cast<size_t>(y) * h + x] : counts[y];
        const double fraction = double(u) / counts[y];
        if (u >= params_.visibility_min_points && fraction >= params_.visibility_max_fraction) {
          w *= params_.prior_penalty;
        }
      }
      if (params_.use_priors && counts[x] > 0) {
        const int s = unshaped[static_cast<size_t>(x) * h + y];
        if (s >= params_.visibility_min_points &&
            double(s) / counts[x] >= params_.visibility_max_fraction) {
          w *= params_.prior_penalty;
        }
      }
      loss += (1.0 - w) * p_live_[y];
    }
    gain += p_live_[x] / mass_ * loss;
  }
  out.gain = std::isfinite(gain) ? std::max(gain, 0.0) : 0.0;
  return out;
}

std::vector<ActionGain> ExpectedUtilityModel::EvaluateAll(
    const std::vector<ViewPose>& views, const std::vector<ObstaclePrimitive>& primitives,
    const SensorRigParams& rig, int num_threads) const {
  const PrimitiveSet set(primitives);
  std::vector<ActionGain> out(views.size());
  decision::ParallelFor(static_cast<int>(views.size()), num_threads, [&](int a) {
    out[a] = Evaluate(SensorOrigin(views[a], rig), set);
    out[a].view = views[a];
  });
  return out;
}

}  // namespace vantage::planner
