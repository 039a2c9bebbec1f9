#include "planner/decision/utility.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "planner/decision/actions.h"
#include "planner/decision/parallel.h"

namespace vantage::planner {

namespace {

// Which cells of max_correspondence_m size, over a hypothesis' box, hold a visible point.
class CoarseOccupancy {
 public:
  void Build(const Eigen::AlignedBox3d& box, double cell_m, const std::vector<Eigen::Vector3d>& p,
             const std::vector<std::uint8_t>& mask) {
    lo_ = box.min();
    inv_ = 1.0 / cell_m;
    const Eigen::Vector3d extent = box.max() - box.min();
    nx_ = static_cast<int>(extent.x() * inv_) + 1;
    ny_ = static_cast<int>(extent.y() * inv_) + 1;
    nz_ = static_cast<int>(extent.z() * inv_) + 1;
    occupied_.assign(static_cast<size_t>(nx_) * ny_ * nz_, 0);
    for (size_t i = 0; i < p.size(); ++i) {
      if (!mask[i]) continue;
      const Eigen::Vector3d r = (p[i] - lo_) * inv_;
      const int x = std::clamp(static_cast<int>(r.x()), 0, nx_ - 1);
      const int y = std::clamp(static_cast<int>(r.y()), 0, ny_ - 1);
      const int z = std::clamp(static_cast<int>(r.z()), 0, nz_ - 1);
      occupied_[(static_cast<size_t>(z) * ny_ + y) * nx_ + x] = 1;
    }
  }
  // False only when no visible point lies within one cell size of q.
  bool AnyNear(const Eigen::Vector3d& q) const {
    const Eigen::Vector3d r = (q - lo_) * inv_;
    const int cx = static_cast<int>(std::floor(r.x()));
    const int cy = static_cast<int>(std::floor(r.y()));
    const int cz = static_cast<int>(std::floor(r.z()));
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, nz_ - 1); ++z) {
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny_ - 1); ++y) {
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, nx_ - 1); ++x) {
          if (occupied_[(static_cast<size_t>(z) * ny_ + y) * nx_ + x]) return true;
        }
      }
    }
    return false;
  }

 private:
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero();
  double inv_ = 1.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint8_t> occupied_;
};

}  // namespace

std::vector<double> Probabilities(const std::vector<Hypothesis>& belief) {
  std::vector<double> p(belief.size());
  for (size_t i = 0; i < belief.size(); ++i) p[i] = belief[i].p;
  return p;
}

ExpectedUtilityModel::ExpectedUtilityModel(const std::vector<Hypothesis>& hypotheses,
                                           const BeliefParams& params, int num_threads,
                                           int max_query_points,
                                           const std::vector<const HypothesisGeometry*>& geometries)
    : hypotheses_(hypotheses), params_(params) {
  const int n = static_cast<int>(hypotheses.size());
  geometries_.resize(hypotheses.size());
  decision::ParallelFor(n, num_threads, [&](int i) {
    const bool known = geometries.size() == hypotheses.size() && geometries[i] != nullptr;
    geometries_[i] = known ? *geometries[i] : MakeHypothesisGeometry(hypotheses[i], params_);
  });
  for (int i = 0; i < n; ++i) {
    const size_t points = hypotheses[i].cloud_W.size();
    if (points == 0) continue;
    slots_.push_back(i);
    const size_t cap = max_query_points > 0 ? static_cast<size_t>(max_query_points) : points;
    stride_.push_back(static_cast<int>((points + cap - 1) / cap));
  }
  const size_t h = slots_.size();
  auto queries = [&](size_t x) {
    const size_t points = hypotheses[slots_[x]].cloud_W.size();
    return (points + stride_[x] - 1) / stride_[x];
  };
  pair_offset_.assign(h * h, 0);
  size_t total = 0;
  for (size_t x = 0; x < h; ++x) {
    for (size_t y = 0; y < h; ++y) {
      pair_offset_[x * h + y] = total;
      if (x != y) total += queries(x);
    }
  }
  neighbours_.resize(total * kNeighbours);
  counts_.assign(total, 0);
  const double c = params_.max_correspondence_m;
  decision::ParallelFor(static_cast<int>(h), num_threads, [&](int x) {
    const auto& cloud_x = hypotheses[slots_[x]].cloud_W;
    const size_t stride = static_cast<size_t>(stride_[x]);
    decision::PointGrid::Hit hits[kNeighbours];
    for (size_t y = 0; y < h; ++y) {
      if (static_cast<size_t>(x) == y) continue;
      const HypothesisGeometry& gy = geometries_[slots_[y]];
      const size_t base = PairOffset(x, static_cast<int>(y));
      // Bounding boxes farther apart than c: no point of x has a neighbour in y.
      if (geometries_[slots_[x]].box_W.exteriorDistance(gy.box_W) > c) continue;
      for (size_t i = 0, row = 0; i < cloud_x.size(); i += stride, ++row) {
        const int k = gy.grid.KNearest(cloud_x[i], c, kNeighbours, hits);
        counts_[base + row] = static_cast<std::uint8_t>(k);
        for (int j = 0; j < k; ++j) {
          neighbours_[(base + row) * kNeighbours + j] = {hits[j].index,
                                                         static_cast<float>(hits[j].distance_m)};
        }
      }
    }
  });
}

bool ExpectedUtilityModel::BuiltFor(const std::vector<Hypothesis>& hypotheses) const {
  if (hypotheses.size() != hypotheses_.size()) return false;
  for (size_t i = 0; i < hypotheses.size(); ++i) {
    const Hypothesis& a = hypotheses[i];
    const Hypothesis& b = hypotheses_[i];
    if (a.cloud_W.size() != b.cloud_W.size() || !a.X_WO.isApprox(b.X_WO, 0.0)) return false;
  }
  return true;
}

ActionGain ExpectedUtilityModel::Evaluate(const std::vector<double>& p_all,
                                          const Eigen::Vector3d& sensor_W,
                                          const PrimitiveSet& primitives) const {
  ActionGain out;
  const auto& belief = hypotheses_;
  // Live slots (p > 0) and their probabilities.
  std::vector<int> live;  // slot indices
  std::vector<double> p_live;
  double mass = 0.0;
  for (size_t s = 0; s < slots_.size(); ++s) {
    const int i = slots_[s];
    const double p = static_cast<size_t>(i) < p_all.size() ? p_all[i] : 0.0;
    if (std::isfinite(p) && p > 0.0) {
      live.push_back(static_cast<int>(s));
      p_live.push_back(p);
      mass += p;
    }
  }
  const int h = static_cast<int>(live.size());
  if (h == 0 || !(mass > 0.0)) return out;
  const double c = params_.max_correspondence_m;
  const double r_vis = params_.visibility_radius_m;
  const double tol = params_.fitness_tolerance_m;

  std::vector<std::vector<std::uint8_t>> masks(static_cast<size_t>(h));
  std::vector<int> counts(static_cast<size_t>(h), 0);
  std::vector<CoarseOccupancy> coarse(static_cast<size_t>(h));
  // Grids over the visible points only, built the first time a search needs one.
  std::vector<std::unique_ptr<decision::PointGrid>> visible_grid(static_cast<size_t>(h));
  auto visible_grid_of = [&](int y) -> const decision::PointGrid& {
    if (!visible_grid[y]) {
      const auto& cloud = belief[slots_[live[y]]].cloud_W;
      std::vector<Eigen::Vector3d> points;
      points.reserve(static_cast<size_t>(counts[y]));
      for (size_t j = 0; j < cloud.size(); ++j) {
        if (masks[y][j]) points.push_back(cloud[j]);
      }
      visible_grid[y] = std::make_unique<decision::PointGrid>(points, c / 2.0);
    }
    return *visible_grid[y];
  };
  // Per live hypothesis its visible query points (the rows of its neighbour tables) and
  // their number, which the averages and prior fractions below are taken over.
  std::vector<std::vector<int>> visible_index(static_cast<size_t>(h));
  std::vector<std::vector<int>> visible_row(static_cast<size_t>(h));  // their table rows
  std::vector<int> queries(static_cast<size_t>(h), 0);
  for (int x = 0; x < h; ++x) {
    const int i = slots_[live[x]];
    masks[x] = PredictVisible(belief[i], geometries_[i], sensor_W, primitives, params_, &counts[x]);
    coarse[x].Build(geometries_[i].box_W, c, belief[i].cloud_W, masks[x]);
    if (counts[x] > 0) ++out.hypotheses_seen;
    const size_t stride = static_cast<size_t>(stride_[live[x]]);
    visible_index[x].reserve(static_cast<size_t>(counts[x]) / stride + 1);
    visible_row[x].reserve(static_cast<size_t>(counts[x]) / stride + 1);
    for (size_t j = 0, row = 0; j < masks[x].size(); j += stride, ++row) {
      if (!masks[x][j]) continue;
      visible_index[x].push_back(static_cast<int>(j));
      visible_row[x].push_back(static_cast<int>(row));
    }
    queries[x] = static_cast<int>(visible_index[x].size());
  }

  // Directed sums D[x][y] = Σ_{i ∈ V_x} min(d(i, V_y), c) and U[x][y] = #{i ∈ V_x: d > r_vis}.
  std::vector<double> sum(static_cast<size_t>(h) * h, 0.0);
  std::vector<int> unexplained(static_cast<size_t>(h) * h, 0);
  // S[x][y] = #{i ∈ V_x: no template point of y within r_vis} (the shape prior).
  std::vector<int> unshaped(static_cast<size_t>(h) * h, 0);
  for (int x = 0; x < h; ++x) {
    const auto& cloud_x = belief[slots_[live[x]]].cloud_W;
    for (int y = 0; y < h; ++y) {
      if (x == y || queries[x] == 0) continue;
      const auto& my = masks[y];
      const std::uint8_t* visible_y = my.data();
      const size_t base = PairOffset(live[x], live[y]);
      double s = 0.0;
      int u = 0;
      int shape = 0;
      const std::vector<int>& rows = visible_row[x];
      for (size_t v = 0; v < rows.size(); ++v) {
        const int i = visible_index[x][v];
        double d = c;
        const size_t row = static_cast<size_t>(rows[v]);
        const int k = counts_[base + row];
        const Neighbour* list = &neighbours_[(base + row) * kNeighbours];
        if (k == 0 || list[0].distance_m > r_vis) ++shape;
        bool found = false;
        for (int j = 0; j < k; ++j) {
          if (visible_y[list[j].index]) {
            d = list[j].distance_m;
            found = true;
            break;
          }
        }
        if (!found && k == kNeighbours && counts[y] > 0 && coarse[y].AnyNear(cloud_x[i])) {
          const decision::PointGrid::Hit hit = visible_grid_of(y).Nearest(cloud_x[i], c);
          if (hit.index >= 0) d = hit.distance_m;
        }
        s += std::max(d - tol, 0.0);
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
      if (queries[x] > 0) {
        e += sum[static_cast<size_t>(x) * h + y] / queries[x];
        ++terms;
      }
      if (queries[y] > 0) {
        e += sum[static_cast<size_t>(y) * h + x] / queries[y];
        ++terms;
      }
      if (terms > 0) e /= terms;
      double w = e_t > 0.0 ? 1.0 - std::min(e / e_t, 1.0) : 0.0;
      // The priors' point counts are estimated for every visible point from the query points.
      if (params_.use_priors && queries[y] > 0) {
        const int u = queries[x] > 0 ? unexplained[static_cast<size_t>(y) * h + x] : queries[y];
        const double fraction = double(u) / queries[y];
        const double points = queries[y] == counts[y] ? u : fraction * counts[y];
        if (points >= params_.visibility_min_points &&
            fraction >= params_.visibility_max_fraction) {
          w *= params_.prior_penalty;
        }
      }
      if (params_.use_priors && queries[x] > 0) {
        const int s = unshaped[static_cast<size_t>(x) * h + y];
        const double fraction = double(s) / queries[x];
        const double points = queries[x] == counts[x] ? s : fraction * counts[x];
        if (points >= params_.visibility_min_points &&
            fraction >= params_.visibility_max_fraction) {
          w *= params_.prior_penalty;
        }
      }
      loss += (1.0 - w) * p_live[y];
    }
    gain += p_live[x] / mass * loss;
  }
  out.gain = std::isfinite(gain) ? std::max(gain, 0.0) : 0.0;
  return out;
}

std::vector<ActionGain> ExpectedUtilityModel::EvaluateAll(
    const std::vector<double>& p, const std::vector<ViewPose>& views,
    const std::vector<ObstaclePrimitive>& primitives, const SensorRigParams& rig,
    int num_threads) const {
  const PrimitiveSet set(primitives);
  std::vector<ActionGain> out(views.size());
  decision::ParallelFor(static_cast<int>(views.size()), num_threads, [&](int a) {
    out[a] = Evaluate(p, SensorOrigin(views[a], rig), set);
    out[a].view = views[a];
  });
  return out;
}

}  // namespace vantage::planner
