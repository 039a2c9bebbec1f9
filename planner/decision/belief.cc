#include "planner/decision/belief.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/parallel.h"

namespace vantage::planner {
namespace {

double Finite(double v) { return std::isfinite(v) ? v : 0.0; }

// Signed distance of q from the template surface along the nearest point's outward normal
// (negative inside). When no template point is within `radius_m`, the search goes on to the
// whole box (q lies inside it), which finds the same nearest point a full scan would.
double SignedDistance(const Hypothesis& h, const HypothesisGeometry& g, const Eigen::Vector3d& q,
                      double radius_m) {
  common::PointGrid::Hit hit = g.grid.Nearest(q, radius_m);
  if (hit.index < 0) {
    const double everything = (g.box_W.max() - g.box_W.min()).norm() + (q - g.center_W).norm();
    hit = g.grid.Nearest(q, 2.0 * everything + radius_m);
    if (hit.index < 0) return std::numeric_limits<double>::infinity();
  }
  if (static_cast<size_t>(hit.index) >= h.normals_W.size()) {
    return std::numeric_limits<double>::infinity();
  }
  return (q - h.cloud_W[hit.index]).dot(h.normals_W[hit.index]);
}

}  // namespace

std::string WeightRecord::PenaltyReasons() const {
  std::string s;
  auto add = [&](bool on, const char* name) {
    if (!on) return;
    if (!s.empty()) s += ',';
    s += name;
  };
  add(collision, "collision");
  add(visibility, "visibility");
  add(free_space, "free_space");
  add(shape, "shape");
  return s;
}

double Mass(const std::vector<Hypothesis>& belief) {
  double m = 0.0;
  for (const auto& h : belief) {
    if (std::isfinite(h.p) && h.p > 0.0) m += h.p;
  }
  return m;
}

double Utility(const std::vector<Hypothesis>& belief) {
  return std::clamp(1.0 - Mass(belief), 0.0, 1.0);
}

namespace {

int Violations(const WeightRecord& r) {
  return int(r.collision) + int(r.visibility) + int(r.free_space) + int(r.shape);
}

// The hypothesis turned by `turn` about its sector's axis (Hypothesis::sector_axis_W).
Hypothesis TurnedAboutSector(const Hypothesis& h, double turn) {
  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  R.linear() = Eigen::AngleAxisd(turn, h.sector_axis_W).toRotationMatrix();
  R.translation() = h.sector_point_W - R.linear() * h.sector_point_W;
  Hypothesis out;
  out.class_name = h.class_name;
  out.class_index = h.class_index;
  out.X_WO = R * h.X_WO;
  out.cloud_W.reserve(h.cloud_W.size());
  for (const auto& p : h.cloud_W) out.cloud_W.push_back(R * p);
  out.normals_W.reserve(h.normals_W.size());
  for (const auto& n : h.normals_W) out.normals_W.push_back(R.linear() * n);
  out.p = h.p;
  return out;
}

// Prior (d): `unexplained_target` of `observed` target points have no template point near.
bool ShapeViolated(int unexplained_target, int observed, const BeliefParams& params) {
  const double fraction = observed > 0 ? double(unexplained_target) / observed : 0.0;
  return unexplained_target >= params.visibility_min_points &&
         fraction >= params.visibility_max_fraction;
}

// Prior (b): `unexplained` of `visible` predicted-visible points have no observed point near.
bool VisibilityViolated(int unexplained, int visible, const BeliefParams& params) {
  const double fraction = visible > 0 ? double(unexplained) / visible : 0.0;
  return unexplained >= params.visibility_min_points && fraction >= params.visibility_max_fraction;
}

// Observed obstacle points deeper than the margin inside φ (prior (a)); counting stops at
// `stop` > 0.
int CollisionPoints(const Hypothesis& hypothesis, const HypothesisGeometry& geometry,
                    const Observation& observation, const BeliefParams& params, int stop) {
  int count = 0;
  for (const auto& q : observation.obstacle_W) {
    if (stop > 0 && count >= stop) break;
    if (!q.allFinite() || !geometry.box_W.contains(q)) continue;
    if (SignedDistance(hypothesis, geometry, q, params.max_correspondence_m) <
        -params.collision_margin_m) {
      ++count;
    }
  }
  return count;
}

// Per image cell, the nearest range of the template points that project into that very cell
// (no splat growth); +inf where none does. Cells are the image's (PointCell).
class DirectDepth {
 public:
  DirectDepth(const Hypothesis& hypothesis, const DepthImage& image,
              const Eigen::Vector3d& sensor) {
    if (!image.valid()) return;
    int top = -1;
    for (size_t i = 0; i < hypothesis.cloud_W.size(); ++i) top = std::max(top, image.PointCell(i));
    depth_.assign(static_cast<size_t>(top + 1), std::numeric_limits<float>::infinity());
    for (size_t i = 0; i < hypothesis.cloud_W.size(); ++i) {
      const int cell = image.PointCell(i);
      if (cell < 0) continue;
      float& d = depth_[static_cast<size_t>(cell)];
      d = std::min(d, static_cast<float>((hypothesis.cloud_W[i] - sensor).norm()));
    }
  }
  float at(int cell) const {
    return cell >= 0 && static_cast<size_t>(cell) < depth_.size()
               ? depth_[static_cast<size_t>(cell)]
               : std::numeric_limits<float>::infinity();
  }

 private:
  std::vector<float> depth_;
};

// Table and obstacle points seen through φ's body (prior (c)); counting stops at `stop` > 0.
// A witness counts when it lies more than the margin behind φ's eroded surface (`solid`, so
// rays grazing the silhouette do not count) and behind a template point that projects into its
// own cell: the splat's growth closes openings narrower than two cells (a mug handle's loop
// seen obliquely, the crescent of a pitcher's inner bottom seen past its rim), and the table
// seen through such an opening is not seen through φ's body.
int FreeSpacePoints(const DepthImage& image, const DirectDepth& direct,
                    const DirectionIndex& witnesses, const Eigen::Vector3d& sensor,
                    const BeliefParams& params, int stop,
                    std::vector<FreeSpaceWitness>* listed = nullptr, bool table = false) {
  if (!image.valid()) return 0;
  int count = 0;
  // Only the table and obstacle points seen within the image's cone can lie behind φ.
  witnesses.ForEachNear(image.axis(), image.MaxAngleRad(), [&](const Eigen::Vector3d& q) {
    if (stop > 0 && count >= stop) return;
    const int cell = image.CellOf(q);
    if (cell < 0) return;
    const double range = (q - sensor).norm();
    const double limit = range - params.free_space_margin_m;
    if (image.solid(cell) < limit && direct.at(cell) < limit) {
      ++count;
      if (listed != nullptr) listed->push_back({q, range - image.solid(cell), table});
    }
  });
  return count;
}

}  // namespace

WeightRecord WeighHypothesis(const Hypothesis& hypothesis, const HypothesisGeometry& geometry,
                             const Observation& observation, const PrimitiveSet& primitives,
                             const common::PointGrid& target_grid,
                             const common::PointGrid& explained_grid,
                             const DirectionIndex& witnesses, const BeliefParams& params,
                             bool with_fitness) {
  WeightRecord r;
  const Eigen::Vector3d& sensor = observation.sensor_origin_W;
  const double c = params.max_correspondence_m;
  const double tol = params.fitness_tolerance_m;
  int visible_count = 0;
  const DepthImage image(hypothesis, geometry, sensor);
  const std::vector<std::uint8_t> visible =
      PredictVisible(hypothesis, image, sensor, primitives, params, &visible_count);
  r.predicted_visible = visible_count;
  // The predicted-visible points on a grid of their own (a masked search of the whole
  // template would visit the hidden points too).
  std::vector<Eigen::Vector3d> visible_points;
  if (with_fitness) {
    visible_points.reserve(static_cast<size_t>(visible_count));
    for (size_t i = 0; i < visible.size(); ++i) {
      if (visible[i]) visible_points.push_back(hypothesis.cloud_W[i]);
    }
  }
  const common::PointGrid visible_grid(visible_points, geometry.grid.cell_m(),
                                       common::kManyQueries);

  // Fitness (eq. 13): observed → predicted and predicted → observed.
  // A neighbour nearer than the dead band adds exactly 0 to a sum and, the band lying inside
  // the visibility radius, explains the point: an early-exit search for one comes first (a
  // hair inside the band, so that sqrt's rounding can never put it outside).
  const double near_m = tol * (1.0 - 1e-9);
  const bool near_first = with_fitness && near_m > 0.0 && near_m <= params.visibility_radius_m;
  double sum_obs = 0.0;
  int n_obs = 0;
  int unexplained_target = 0;
  for (const auto& o : observation.target_W) {
    if (!o.allFinite()) continue;
    // A visible point within the visibility radius is a template point within it too.
    bool explained = false;
    if (near_first && visible_grid.AnyWithin(o, near_m)) {
      explained = true;
    } else if (with_fitness) {
      const common::PointGrid::Hit hit = visible_grid.Nearest(o, c);
      sum_obs += std::max((hit.index >= 0 ? hit.distance_m : c) - tol, 0.0);
      explained = hit.index >= 0 && hit.distance_m <= params.visibility_radius_m;
    }
    ++n_obs;
    if (!explained && !geometry.grid.AnyWithin(o, params.visibility_radius_m)) {
      ++unexplained_target;
    }
  }
  r.observed_points = n_obs;
  double sum_pred = 0.0;
  int unexplained = 0;
  for (size_t i = 0; i < visible.size(); ++i) {
    if (!visible[i]) continue;
    // A target point within the visibility radius is an explaining point within it too.
    bool explained = false;
    if (near_first && target_grid.AnyWithin(hypothesis.cloud_W[i], near_m)) {
      explained = true;
    } else if (with_fitness) {
      const common::PointGrid::Hit hit = target_grid.Nearest(hypothesis.cloud_W[i], c);
      sum_pred += std::max((hit.index >= 0 ? hit.distance_m : c) - tol, 0.0);
      explained = hit.index >= 0 && hit.distance_m <= params.visibility_radius_m;
    }
    if (!explained &&
        !explained_grid.AnyWithin(hypothesis.cloud_W[i], params.visibility_radius_m)) {
      ++unexplained;
    }
  }
  double e = 0.0;
  int terms = 0;
  if (n_obs > 0) {
    e += sum_obs / n_obs;
    ++terms;
  }
  if (visible_count > 0) {
    e += sum_pred / visible_count;
    ++terms;
  }
  if (terms > 0) e /= terms;
  r.fitness_m = Finite(e);
  const double e_t = params.fitness_threshold_m;
  r.fitness_weight = e_t > 0.0 ? 1.0 - std::min(r.fitness_m / e_t, 1.0) : 0.0;

  // Priors (eq. 14).
  r.unexplained_points = unexplained;
  r.unexplained_fraction = visible_count > 0 ? double(unexplained) / visible_count : 0.0;
  r.unexplained_target_points = unexplained_target;
  r.unexplained_target_fraction = n_obs > 0 ? double(unexplained_target) / n_obs : 0.0;
  if (params.use_priors) {
    r.shape = ShapeViolated(unexplained_target, n_obs, params);
    r.visibility = VisibilityViolated(unexplained, visible_count, params);
    r.collision_points = CollisionPoints(hypothesis, geometry, observation, params, -1);
    r.collision = r.collision_points >= params.collision_min_points;
    r.free_space_points = FreeSpacePoints(image, DirectDepth(hypothesis, image, sensor), witnesses,
                                          sensor, params, -1);
    r.free_space = r.free_space_points >= params.free_space_min_points;
  }
  double w = r.fitness_weight;
  const int violations = int(r.collision) + int(r.visibility) + int(r.free_space) + int(r.shape);
  for (int i = 0; i < violations; ++i) w *= params.prior_penalty;
  r.weight = std::clamp(Finite(w), 0.0, 1.0);
  return r;
}

bool ViolatesFewerPriors(const Hypothesis& hypothesis, const HypothesisGeometry& geometry,
                         const Observation& observation, const PrimitiveSet& primitives,
                         const common::PointGrid& explained_grid, const DirectionIndex& witnesses,
                         const BeliefParams& params, int limit) {
  if (!params.use_priors) return 0 < limit;
  int violations = 0;
  // (d) shape: observed target points with no template point near.
  int n_obs = 0;
  for (const auto& o : observation.target_W) n_obs += o.allFinite() ? 1 : 0;
  int unexplained_target = 0;
  for (const auto& o : observation.target_W) {
    if (!o.allFinite()) continue;
    if (!geometry.grid.AnyWithin(o, params.visibility_radius_m) &&
        ShapeViolated(++unexplained_target, n_obs, params)) {
      break;
    }
  }
  if (ShapeViolated(unexplained_target, n_obs, params) && ++violations >= limit) return false;
  // (a) collision.
  if (CollisionPoints(hypothesis, geometry, observation, params, params.collision_min_points) >=
          params.collision_min_points &&
      ++violations >= limit) {
    return false;
  }
  // (b) visibility.
  const Eigen::Vector3d& sensor = observation.sensor_origin_W;
  int visible_count = 0;
  const DepthImage image(hypothesis, geometry, sensor);
  const std::vector<std::uint8_t> visible =
      PredictVisible(hypothesis, image, sensor, primitives, params, &visible_count);
  int unexplained = 0;
  for (size_t i = 0; i < visible.size(); ++i) {
    if (!visible[i]) continue;
    if (!explained_grid.AnyWithin(hypothesis.cloud_W[i], params.visibility_radius_m) &&
        VisibilityViolated(++unexplained, visible_count, params)) {
      break;
    }
  }
  if (VisibilityViolated(unexplained, visible_count, params) && ++violations >= limit) {
    return false;
  }
  // (c) free space.
  if (FreeSpacePoints(image, DirectDepth(hypothesis, image, sensor), witnesses, sensor, params,
                      params.free_space_min_points) >= params.free_space_min_points &&
      ++violations >= limit) {
    return false;
  }
  return violations < limit;
}

std::vector<FreeSpaceWitness> FreeSpaceWitnesses(const Hypothesis& hypothesis,
                                                 const Observation& observation,
                                                 const BeliefParams& params) {
  std::vector<FreeSpaceWitness> out;
  const HypothesisGeometry geometry = MakeHypothesisGeometry(hypothesis, params);
  const Eigen::Vector3d& sensor = observation.sensor_origin_W;
  const DepthImage image(hypothesis, geometry, sensor);
  const DirectDepth direct(hypothesis, image, sensor);
  for (const bool table : {true, false}) {
    const DirectionIndex witnesses(sensor,
                                   {table ? &observation.table_W : &observation.obstacle_W});
    FreeSpacePoints(image, direct, witnesses, sensor, params, -1, &out, table);
  }
  return out;
}

BeliefUpdate UpdateBelief(std::vector<Hypothesis> belief, const Observation& observation,
                          const BeliefParams& params, BeliefCache* cache, int num_threads) {
  BeliefUpdate out;
  out.mass_before = Mass(belief);
  const int n = static_cast<int>(belief.size());
  BeliefCache local;
  BeliefCache& kept = cache != nullptr ? *cache : local;
  if (static_cast<int>(kept.geometries.size()) != n) {
    kept.geometries.assign(belief.size(), HypothesisGeometry());
    kept.turned.assign(belief.size(), {});
    // Hypotheses of one class hold the same template points, moved: the point spacing is
    // measured once per class (on its first hypothesis) and shared.
    std::vector<int> measured;  // per hypothesis: the one whose spacing it takes
    measured.reserve(belief.size());
    for (int i = 0; i < n; ++i) {
      int first = i;
      for (int j = 0; j < i; ++j) {
        if (measured[j] == j && belief[j].class_index == belief[i].class_index &&
            belief[i].class_index >= 0 && belief[j].cloud_W.size() == belief[i].cloud_W.size()) {
          first = j;
          break;
        }
      }
      measured.push_back(first);
    }
    common::ParallelFor(n, num_threads, [&](int i) {
      if (measured[i] == i) kept.geometries[i] = MakeHypothesisGeometry(belief[i], params);
    });
    common::ParallelFor(n, num_threads, [&](int i) {
      if (measured[i] == i) return;
      kept.geometries[i] =
          MakeHypothesisGeometry(belief[i], params, kept.geometries[measured[i]].spacing_m);
    });
  }
  const PrimitiveSet primitives(observation.primitives);
  const double cell = std::max(params.visibility_radius_m / 1.5, 1e-3);
  // What a predicted-visible point is matched against (the fitness' predicted → observed
  // direction): the target's points, and with table_explains the table's (a container's inner
  // bottom lies in the table band). What explains it for prior (b): those and the obstacles'.
  std::vector<Eigen::Vector3d> surface = observation.target_W;
  if (params.table_explains) {
    surface.insert(surface.end(), observation.table_W.begin(), observation.table_W.end());
  }
  const common::PointGrid target_grid(surface, cell, common::kManyQueries);
  std::vector<Eigen::Vector3d> explained = std::move(surface);
  explained.insert(explained.end(), observation.obstacle_W.begin(), observation.obstacle_W.end());
  const common::PointGrid explained_grid(std::move(explained), cell, common::kManyQueries);
  const DirectionIndex witnesses(observation.sensor_origin_W,
                                 {&observation.table_W, &observation.obstacle_W});

  out.weights.resize(belief.size());
  common::ParallelFor(n, num_threads, [&](int i) {
    if (!(std::isfinite(belief[i].p) && belief[i].p > 0.0)) {
      WeightRecord dead;
      dead.weighed = false;
      dead.fitness_weight = 0.0;
      dead.weight = 0.0;
      out.weights[i] = dead;
      return;
    }
    WeightRecord r = WeighHypothesis(belief[i], kept.geometries[i], observation, primitives,
                                     target_grid, explained_grid, witnesses, params);
    const Hypothesis& h = belief[i];
    if (params.use_priors && params.sector_priors && h.sector_rad > 0.0 && Violations(r) > 0) {
      // The sector's other rotations: the fewest violated priors count, the fitness stays.
      std::vector<BeliefCache::Turned>& turned = kept.turned[i];
      if (turned.empty()) {
        for (const double turn : {0.25 * h.sector_rad, -0.25 * h.sector_rad}) {
          BeliefCache::Turned t;
          t.turn_rad = turn;
          t.hypothesis = TurnedAboutSector(h, turn);
          t.geometry = MakeHypothesisGeometry(t.hypothesis, params, kept.geometries[i].spacing_m);
          turned.push_back(std::move(t));
        }
      }
      for (const BeliefCache::Turned& copy : turned) {
        const double turn = copy.turn_rad;
        // Most copies violate as many priors: decide that first, with the least work.
        if (!ViolatesFewerPriors(copy.hypothesis, copy.geometry, observation, primitives,
                                 explained_grid, witnesses, params, Violations(r))) {
          continue;
        }
        // Only the priors are taken from the turned copy: its fitness is not computed.
        WeightRecord t = WeighHypothesis(copy.hypothesis, copy.geometry, observation, primitives,
                                         target_grid, explained_grid, witnesses, params,
                                         /*with_fitness=*/false);
        if (Violations(t) < Violations(r)) {
          const double fitness_weight = r.fitness_weight;
          const double fitness = r.fitness_m;
          const int visible = r.predicted_visible, observed = r.observed_points;
          r = t;
          r.fitness_weight = fitness_weight;
          r.fitness_m = fitness;
          r.predicted_visible = visible;
          r.observed_points = observed;
          r.prior_turn_rad = turn;
        }
      }
      double w = r.fitness_weight;
      for (int k = 0; k < Violations(r); ++k) w *= params.prior_penalty;
      r.weight = std::clamp(Finite(w), 0.0, 1.0);
    }
    out.weights[i] = r;
  });
  for (int i = 0; i < n; ++i) {
    WeightRecord& r = out.weights[i];
    r.p_before = std::isfinite(belief[i].p) ? std::max(belief[i].p, 0.0) : 0.0;
    r.p_after = r.weight * r.p_before;
    belief[i].p = r.p_after;
  }
  out.belief = std::move(belief);
  out.mass_after = Mass(out.belief);
  out.utility = std::clamp(1.0 - out.mass_after, 0.0, 1.0);
  return out;
}

}  // namespace vantage::planner
