#include "planner/decision/utility.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/parallel.h"
#include "planner/decision/actions.h"

namespace vantage::planner {

namespace {

// Per cell of max_correspondence_m size over a hypothesis' box, the views (one bit each) from
// which the cell holds a predicted-visible point.
class CoarseOccupancy {
 public:
  void Build(const Eigen::AlignedBox3d& box, double cell_m, const std::vector<Eigen::Vector3d>& p,
             const std::vector<std::uint64_t>& bits) {
    lo_ = box.min();
    inv_ = 1.0 / cell_m;
    const Eigen::Vector3d extent = box.max() - box.min();
    nx_ = static_cast<int>(extent.x() * inv_) + 1;
    ny_ = static_cast<int>(extent.y() * inv_) + 1;
    nz_ = static_cast<int>(extent.z() * inv_) + 1;
    occupied_.assign(static_cast<size_t>(nx_) * ny_ * nz_, 0);
    for (size_t i = 0; i < p.size(); ++i) {
      if (bits[i] == 0) continue;
      const Eigen::Vector3d r = (p[i] - lo_) * inv_;
      const int x = std::clamp(static_cast<int>(r.x()), 0, nx_ - 1);
      const int y = std::clamp(static_cast<int>(r.y()), 0, ny_ - 1);
      const int z = std::clamp(static_cast<int>(r.z()), 0, nz_ - 1);
      occupied_[(static_cast<size_t>(z) * ny_ + y) * nx_ + x] |= bits[i];
    }
  }
  // The views from which some visible point may lie within one cell size of q (a view left
  // out has none there).
  std::uint64_t AnyNear(const Eigen::Vector3d& q) const {
    const Eigen::Vector3d r = (q - lo_) * inv_;
    const int cx = static_cast<int>(std::floor(r.x()));
    const int cy = static_cast<int>(std::floor(r.y()));
    const int cz = static_cast<int>(std::floor(r.z()));
    std::uint64_t any = 0;
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, nz_ - 1); ++z) {
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny_ - 1); ++y) {
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, nx_ - 1); ++x) {
          any |= occupied_[(static_cast<size_t>(z) * ny_ + y) * nx_ + x];
        }
      }
    }
    return any;
  }

 private:
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero();
  double inv_ = 1.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint64_t> occupied_;
};

// Calls fn(k) for every set bit k of `bits`, lowest first.
template <typename Fn>
void ForEachBit(std::uint64_t bits, Fn&& fn) {
  for (; bits != 0; bits &= bits - 1) fn(__builtin_ctzll(bits));
}

constexpr int kViewsPerPass = 64;  // views evaluated together: one bit of a word each

constexpr double kMaxCells = 2.0e6;

// Nearest-neighbour lists of every ordered pair of hypotheses, computed block by block. All
// hypotheses' template points go into one grid of cubic cells; for each cell holding query
// points, the points of every hypothesis in the cells up to kShells away are gathered once and
// ordered, per hypothesis, by distance to the cell's centre. A query point q in the cell then
// scans another hypothesis' list in that order and stops once the centre distance less
// |q − centre| exceeds its current k-th nearest distance (triangle inequality). When that bound
// reaches past what the shells hold (a hypothesis with fewer than k points near q, or far ones),
// the list is the per-pair search's instead. With sparse templates a per-pair grid search spends
// most of its time walking cells, and the 31 (or 119) per-pair walks around one query point
// walk the same cells; here one walk serves every query point of the cell and every pair.
class PairNeighbourBlocks {
 public:
  static constexpr int kK = ExpectedUtilityModel::kNeighbours;
  static constexpr int kShells = 2;  // cells gathered around a block: up to this many away

  // `clouds` per slot; non-finite points are left out (as PointGrid does).
  PairNeighbourBlocks(const std::vector<const std::vector<Eigen::Vector3d>*>& clouds,
                      double cell_m);

  int cells() const { return static_cast<int>(start_.empty() ? 0 : start_.size() - 1); }

  // For every query point q of cell `cell` (point i of slot x with i % stride[x] == 0) and
  // every slot y of near[x], exactly what grids[y]->KNearest(q, r, kK) returns (the up to kK
  // least (d², index) pairs of y's points with d² ≤ r², nearest first), computed here or by
  // that call: emit(x, i, y, count, distance, index).
  template <typename Emit>
  void Block(int cell, double r, const std::vector<int>& stride,
             const std::vector<std::vector<int>>& near,
             const std::vector<const common::PointGrid*>& grids, Emit&& emit) const;

 private:
  struct Entry {
    Eigen::Vector3d p;
    std::int32_t slot;
    std::int32_t index;  // into the slot's cloud
  };
  struct Candidate {
    double centre_m;     // distance to the block's centre
    std::int32_t entry;  // into entries_
  };
  int slots_ = 0;
  double cell_m_ = 1.0, inv_cell_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::int32_t> start_;  // CSR: entries of cell c are [start_[c], start_[c + 1])
  std::vector<Entry> entries_;       // by cell, then slot, then index
};

PairNeighbourBlocks::PairNeighbourBlocks(
    const std::vector<const std::vector<Eigen::Vector3d>*>& clouds, double cell_m)
    : slots_(static_cast<int>(clouds.size())),
      cell_m_(cell_m > 0.0 && std::isfinite(cell_m) ? cell_m : 1.0) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  size_t finite = 0;
  for (const auto* cloud : clouds) {
    for (const auto& p : *cloud) {
      if (!p.allFinite()) continue;
      ++finite;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (finite == 0) return;
  const common::GridShape shape = common::ShapeGrid(hi - lo, cell_m_, kMaxCells);
  cell_m_ = shape.cell_m;
  inv_cell_ = shape.inv_cell;
  origin_ = lo;
  nx_ = shape.nx;
  ny_ = shape.ny;
  nz_ = shape.nz;
  const size_t cells = shape.cells();
  std::vector<std::int32_t> cell_of;
  cell_of.reserve(finite);
  start_.assign(cells + 1, 0);
  for (const auto* cloud : clouds) {
    for (const auto& p : *cloud) {
      if (!p.allFinite()) continue;
      const Eigen::Vector3d r = (p - origin_) * inv_cell_;
      const int x = std::min(static_cast<int>(r.x()), nx_ - 1);
      const int y = std::min(static_cast<int>(r.y()), ny_ - 1);
      const int z = std::min(static_cast<int>(r.z()), nz_ - 1);
      cell_of.push_back((z * ny_ + y) * nx_ + x);
      ++start_[cell_of.back() + 1];
    }
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  // Counting sort: slots and indices enter in ascending order.
  std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
  entries_.resize(finite);
  for (size_t s = 0, j = 0; s < clouds.size(); ++s) {
    const auto& cloud = *clouds[s];
    for (size_t i = 0; i < cloud.size(); ++i) {
      if (!cloud[i].allFinite()) continue;
      entries_[fill[cell_of[j++]]++] = {cloud[i], static_cast<std::int32_t>(s),
                                        static_cast<std::int32_t>(i)};
    }
  }
}

template <typename Emit>
void PairNeighbourBlocks::Block(int cell, double r, const std::vector<int>& stride,
                                const std::vector<std::vector<int>>& near,
                                const std::vector<const common::PointGrid*>& grids,
                                Emit&& emit) const {
  const std::int32_t first = start_[cell], last = start_[cell + 1];
  bool any_query = false;
  for (std::int32_t e = first; e < last && !any_query; ++e) {
    const Entry& entry = entries_[e];
    any_query = entry.index % stride[entry.slot] == 0 && !near[entry.slot].empty();
  }
  if (!any_query || !(r >= 0.0)) return;
  const int cx = cell % nx_, cy = (cell / nx_) % ny_, cz = cell / (nx_ * ny_);
  const Eigen::Vector3d centre = origin_ + cell_m_ * Eigen::Vector3d(cx + 0.5, cy + 0.5, cz + 0.5);
  // A nanometre of slack on every bound keeps rounding from dropping a point.
  constexpr double kSlack = 1e-9;
  // A point within r of the cell lies at most floor(r / cell) + 1 cells away on each axis
  // (r / cell rounded up a little, so that a quotient that should be whole is not one less).
  const int max_ring = static_cast<int>(std::min(std::floor(r * inv_cell_ * (1.0 + 1e-12)) + 1.0,
                                                 static_cast<double>(std::max({nx_, ny_, nz_}))));
  // Per slot the points of the cells up to `shells` away. Every point not gathered lies at
  // least `complete` from the centre, or (all shells that can hold a point within r of the
  // cell gathered) none is within r of a query point.
  thread_local std::vector<std::vector<Candidate>> lists;
  lists.resize(static_cast<size_t>(slots_));
  for (auto& l : lists) l.clear();
  const int shells = std::min(kShells, max_ring);
  const double complete = shells >= max_ring ? std::numeric_limits<double>::infinity()
                                             : (shells + 0.5) * cell_m_ - kSlack;
  for (int z = std::max(cz - shells, 0); z <= std::min(cz + shells, nz_ - 1); ++z) {
    for (int y = std::max(cy - shells, 0); y <= std::min(cy + shells, ny_ - 1); ++y) {
      const int row = (z * ny_ + y) * nx_;
      const std::int32_t from = start_[row + std::max(cx - shells, 0)];
      const std::int32_t to = start_[row + std::min(cx + shells, nx_ - 1) + 1];
      for (std::int32_t e = from; e < to; ++e) {
        lists[entries_[e].slot].push_back({(entries_[e].p - centre).norm(), e});
      }
    }
  }
  // Per slot how many of its list's first entries are in order and no farther from the centre
  // than any later one: a scan rarely goes far, so a list is ordered a piece at a time.
  thread_local std::vector<size_t> sorted;
  sorted.assign(static_cast<size_t>(slots_), 0);
  const auto nearer = [](const Candidate& a, const Candidate& b) {
    return a.centre_m < b.centre_m;
  };

  const double r2 = r * r;
  double d2[kK], distance[kK];
  std::int32_t index[kK];
  common::PointGrid::Hit hits[kK];
  for (std::int32_t e = first; e < last; ++e) {
    const Entry& query = entries_[e];
    if (query.index % stride[query.slot] != 0) continue;
    const Eigen::Vector3d& q = query.p;
    const double offset = (q - centre).norm() + kSlack;
    for (int y : near[query.slot]) {
      int count = 0;
      double bound2 = r2;
      double stop = offset + r + kSlack;  // candidates farther from the centre are beyond bound
      std::vector<Candidate>& list = lists[y];
      for (size_t j = 0; j < list.size(); ++j) {
        if (j == sorted[y]) {
          const size_t piece = std::min(list.size() - j, std::max<size_t>(8, j));
          const auto from = list.begin() + static_cast<std::ptrdiff_t>(j);
          const auto to = from + static_cast<std::ptrdiff_t>(piece);
          if (to != list.end()) std::nth_element(from, to - 1, list.end(), nearer);
          std::sort(from, to, nearer);
          sorted[y] = j + piece;
        }
        if (list[j].centre_m > stop) break;
        const Entry& cand = entries_[list[j].entry];
        const double dd = (cand.p - q).squaredNorm();
        if (dd > bound2) continue;
        // Full: only a strictly better (d², index) enters (KNearest's rule).
        if (count == kK && dd == bound2 && cand.index >= index[kK - 1]) continue;
        int pos = count < kK ? count++ : kK - 1;
        while (pos > 0 &&
               (dd < d2[pos - 1] || (dd == d2[pos - 1] && cand.index < index[pos - 1]))) {
          d2[pos] = d2[pos - 1];
          index[pos] = index[pos - 1];
          --pos;
        }
        d2[pos] = dd;
        index[pos] = cand.index;
        if (count == kK) {
          bound2 = d2[kK - 1];
          stop = offset + std::sqrt(bound2) + kSlack;
        }
      }
      if (complete > stop) {
        // Every point that could still enter (centre distance ≤ stop) was in the list.
        for (int j = 0; j < count; ++j) distance[j] = std::sqrt(d2[j]);
      } else {
        count = grids[y]->KNearest(q, r, kK, hits);
        for (int j = 0; j < count; ++j) {
          distance[j] = hits[j].distance_m;
          index[j] = hits[j].index;
        }
      }
      emit(query.slot, query.index, y, count, distance, index);
    }
  }
}

// One view's figures over the live hypotheses (h of them; pairs at x * h + y): per hypothesis
// its visible points and query points; per directed pair the sum of capped distances, the
// points farther than r_vis, and the points no template point of the other explains.
struct ViewSums {
  const int* count;
  const int* query;
  const double* sum;
  const int* unexplained;
  const int* unshaped;
};

// Δ_f of one view from its directed sums (eq. 19–23): for each hypothesis x that would be true
// (weighted by its normalised probability), the probability the update would take from the
// others: (1 − w) p_y with w the weight (eq. 13, and the priors of eq. 14) of y against x's
// predicted observation.
double GainOfView(const BeliefParams& params, const std::vector<double>& p_live, double mass,
                  const ViewSums& v) {
  const int h = static_cast<int>(p_live.size());
  const double e_t = params.fitness_threshold_m;
  double gain = 0.0;
  for (int x = 0; x < h; ++x) {  // x: the hypothesis that would be true
    double loss = 0.0;
    for (int y = 0; y < h; ++y) {  // y: the hypothesis being weighed against o_x(a)
      if (x == y) continue;
      const size_t xy = static_cast<size_t>(x) * h + y;
      const size_t yx = static_cast<size_t>(y) * h + x;
      double e = 0.0;
      int terms = 0;
      if (v.query[x] > 0) {
        e += v.sum[xy] / v.query[x];
        ++terms;
      }
      if (v.query[y] > 0) {
        e += v.sum[yx] / v.query[y];
        ++terms;
      }
      if (terms > 0) e /= terms;
      double w = e_t > 0.0 ? 1.0 - std::min(e / e_t, 1.0) : 0.0;
      // The priors' point counts are estimated for every visible point from the query
      // points.
      if (params.use_priors && v.query[y] > 0) {
        const int un = v.query[x] > 0 ? v.unexplained[yx] : v.query[y];
        const double fraction = double(un) / v.query[y];
        const double points = v.query[y] == v.count[y] ? un : fraction * v.count[y];
        if (points >= params.visibility_min_points && fraction >= params.visibility_max_fraction) {
          w *= params.prior_penalty;
        }
      }
      if (params.use_priors && v.query[x] > 0) {
        const int sh = v.unshaped[xy];
        const double fraction = double(sh) / v.query[x];
        const double points = v.query[x] == v.count[x] ? sh : fraction * v.count[x];
        if (points >= params.visibility_min_points && fraction >= params.visibility_max_fraction) {
          w *= params.prior_penalty;
        }
      }
      loss += (1.0 - w) * p_live[y];
    }
    gain += p_live[x] / mass * loss;
  }
  return std::isfinite(gain) ? std::max(gain, 0.0) : 0.0;
}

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
  common::ParallelFor(n, num_threads, [&](int i) {
    const bool known = geometries.size() == hypotheses.size() && geometries[i] != nullptr;
    geometries_[i] = known ? *geometries[i] : MakeHypothesisGeometry(hypotheses[i], params_);
  });
  slot_of_.assign(hypotheses.size(), -1);
  for (int i = 0; i < n; ++i) {
    const size_t points = hypotheses[i].cloud_W.size();
    if (points == 0) continue;
    slot_of_[i] = static_cast<int>(slots_.size());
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
  std::vector<const std::vector<Eigen::Vector3d>*> clouds(h);
  for (size_t x = 0; x < h; ++x) clouds[x] = &hypotheses[slots_[x]].cloud_W;
  // Per slot the others whose bounding boxes are within c: no point of x has a neighbour in
  // a hypothesis farther away.
  std::vector<std::vector<int>> near(h);
  for (size_t x = 0; x < h; ++x) {
    for (size_t y = 0; y < h; ++y) {
      if (x == y) continue;
      if (geometries_[slots_[x]].box_W.exteriorDistance(geometries_[slots_[y]].box_W) > c) continue;
      near[x].push_back(static_cast<int>(y));
    }
  }
  wide_grids_.resize(h);
  common::ParallelFor(static_cast<int>(h), num_threads, [&](int x) {
    wide_grids_[x] = common::PointGrid(*clouds[x], std::max(c, 1e-4), common::kManyQueries);
  });
  std::vector<const common::PointGrid*> grids(h);
  for (size_t y = 0; y < h; ++y) grids[y] = &geometries_[slots_[y]].grid;
  const PairNeighbourBlocks blocks(clouds, std::max(c / 3.0, 1e-4));
  common::ParallelFor(blocks.cells(), num_threads, [&](int cell) {
    blocks.Block(
        cell, c, stride_, near, grids,
        [&](int x, int i, int y, int count, const double* distance, const std::int32_t* index) {
          const size_t at = PairOffset(x, y) + static_cast<size_t>(i / stride_[x]);
          counts_[at] = static_cast<std::uint8_t>(count);
          for (int j = 0; j < count; ++j) {
            neighbours_[at * kNeighbours + j] = {index[j], static_cast<float>(distance[j])};
          }
        });
  });
}

int ExpectedUtilityModel::QueryStride(int x) const {
  if (x < 0 || static_cast<size_t>(x) >= slot_of_.size() || slot_of_[x] < 0) return 0;
  return stride_[slot_of_[x]];
}

std::vector<ExpectedUtilityModel::Neighbour> ExpectedUtilityModel::Neighbours(int x, int y,
                                                                              int row) const {
  const int stride = QueryStride(x);
  if (x == y || stride == 0 || QueryStride(y) == 0 || row < 0) return {};
  const size_t points = hypotheses_[x].cloud_W.size();
  if (static_cast<size_t>(row) >= (points + stride - 1) / stride) return {};
  const size_t at = PairOffset(slot_of_[x], slot_of_[y]) + static_cast<size_t>(row);
  return {neighbours_.begin() + static_cast<std::ptrdiff_t>(at * kNeighbours),
          neighbours_.begin() + static_cast<std::ptrdiff_t>(at * kNeighbours + counts_[at])};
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
  return EvaluateSensors(p_all, {sensor_W}, primitives, 1).front();
}

std::vector<ActionGain> ExpectedUtilityModel::EvaluateSensors(
    const std::vector<double>& p_all, const std::vector<Eigen::Vector3d>& sensors_W,
    const PrimitiveSet& primitives, int num_threads) const {
  std::vector<ActionGain> out(sensors_W.size());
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
  const size_t hh = static_cast<size_t>(h) * h;

  for (size_t first = 0; first < sensors_W.size(); first += kViewsPerPass) {
    const int views = static_cast<int>(std::min<size_t>(kViewsPerPass, sensors_W.size() - first));
    // Per view and live hypothesis: the prediction's mask and its visible point count.
    std::vector<std::vector<std::uint8_t>> masks(static_cast<size_t>(views) * h);
    std::vector<int> counts(static_cast<size_t>(views) * h, 0);
    common::ParallelFor(views * h, num_threads, [&](int item) {
      const int a = item / h, x = item % h;
      const int i = slots_[live[x]];
      masks[item] = PredictVisible(belief[i], geometries_[i], sensors_W[first + a], primitives,
                                   params_, &counts[item]);
    });
    // Per live hypothesis and template point the views that see it (bit a: view first + a),
    // which cells near it hold a seen point per view, and per view the number of its seen
    // query points (the rows of its neighbour tables), which the averages and prior fractions
    // below are taken over.
    std::vector<std::vector<std::uint64_t>> seen(static_cast<size_t>(h));
    std::vector<CoarseOccupancy> coarse(static_cast<size_t>(h));
    std::vector<int> queries(static_cast<size_t>(views) * h, 0);
    common::ParallelFor(h, num_threads, [&](int x) {
      const int i = slots_[live[x]];
      const size_t n = belief[i].cloud_W.size();
      seen[x].assign(n, 0);
      for (int a = 0; a < views; ++a) {
        const std::uint8_t* mask = masks[static_cast<size_t>(a) * h + x].data();
        const std::uint64_t bit = std::uint64_t{1} << a;
        for (size_t j = 0; j < n; ++j) {
          if (mask[j]) seen[x][j] |= bit;
        }
      }
      coarse[x].Build(geometries_[i].box_W, c, belief[i].cloud_W, seen[x]);
      const size_t stride = static_cast<size_t>(stride_[live[x]]);
      for (size_t j = 0; j < n; j += stride) {
        ForEachBit(seen[x][j], [&](int a) { ++queries[static_cast<size_t>(a) * h + x]; });
      }
    });
    masks.clear();

    // Directed sums, per view: D[x][y] = Σ_{i ∈ V_x} min(d(i, V_y), c) and
    // U[x][y] = #{i ∈ V_x: d > r_vis}; S[x][y] = #{i ∈ V_x: no template point of y within
    // r_vis} (the shape prior). A pair's neighbour lists are read once for all the views; each
    // view's sum still adds its rows in order, so it is the same number as one view alone.
    std::vector<double> sum(hh * views, 0.0);
    std::vector<int> unexplained(hh * views, 0);
    std::vector<int> unshaped(hh * views, 0);
    common::ParallelFor(static_cast<int>(hh), num_threads, [&](int pair) {
      const int x = pair / h, y = pair % h;
      if (x == y) return;
      const auto& cloud_x = belief[slots_[live[x]]].cloud_W;
      const std::uint64_t* seen_x = seen[x].data();
      const std::uint64_t* seen_y = seen[y].data();
      const common::PointGrid& grid_y = wide_grids_[live[y]];
      const size_t base = PairOffset(live[x], live[y]);
      const size_t stride = static_cast<size_t>(stride_[live[x]]);
      double s[kViewsPerPass] = {};
      int u[kViewsPerPass] = {};
      int shape[kViewsPerPass] = {};
      double best_d2[kViewsPerPass];
      const auto add = [&](std::uint64_t bits, double d) {
        const double term = std::max(d - tol, 0.0);
        const int far = d > r_vis ? 1 : 0;
        ForEachBit(bits, [&](int a) {
          s[a] += term;
          u[a] += far;
        });
      };
      for (size_t j = 0, row = 0; j < cloud_x.size(); j += stride, ++row) {
        const std::uint64_t views_x = seen_x[j];
        if (views_x == 0) continue;
        const int k = counts_[base + row];
        const Neighbour* list = &neighbours_[(base + row) * kNeighbours];
        if (k == 0 || list[0].distance_m > r_vis) ForEachBit(views_x, [&](int a) { ++shape[a]; });
        // Per view the nearest seen neighbour is the first seen entry of the sorted list.
        std::uint64_t open = views_x;
        for (int e = 0; e < k && open != 0; ++e) {
          const std::uint64_t hit = open & seen_y[list[e].index];
          if (hit == 0) continue;
          add(hit, list[e].distance_m);
          open &= ~hit;
        }
        if (open == 0) continue;
        // Every listed point hidden: a full list may have missed a seen one within c.
        std::uint64_t found = 0;
        if (k == kNeighbours) {
          const std::uint64_t look = open & coarse[y].AnyNear(cloud_x[j]);
          if (look != 0) found = grid_y.NearestPerBit(cloud_x[j], c, seen_y, look, best_d2);
        }
        ForEachBit(found, [&](int a) { add(std::uint64_t{1} << a, std::sqrt(best_d2[a])); });
        add(open & ~found, c);
      }
      for (int a = 0; a < views; ++a) {
        const size_t at = static_cast<size_t>(a) * hh + pair;
        sum[at] = s[a];
        unexplained[at] = u[a];
        unshaped[at] = shape[a];
      }
    });

    for (int a = 0; a < views; ++a) {
      ActionGain& g = out[first + a];
      const int* count = &counts[static_cast<size_t>(a) * h];
      const size_t at = static_cast<size_t>(a) * hh;
      for (int x = 0; x < h; ++x) {
        if (count[x] > 0) ++g.hypotheses_seen;
      }
      const ViewSums view_sums{count, &queries[static_cast<size_t>(a) * h], &sum[at],
                               &unexplained[at], &unshaped[at]};
      g.gain = GainOfView(params_, p_live, mass, view_sums);
    }
  }
  return out;
}

std::vector<ActionGain> ExpectedUtilityModel::EvaluateAll(
    const std::vector<double>& p, const std::vector<ViewPose>& views,
    const std::vector<ObstaclePrimitive>& primitives, const SensorRigParams& rig,
    int num_threads) const {
  std::vector<Eigen::Vector3d> sensors(views.size());
  for (size_t a = 0; a < views.size(); ++a) sensors[a] = SensorOrigin(views[a], rig);
  std::vector<ActionGain> out = EvaluateSensors(p, sensors, PrimitiveSet(primitives), num_threads);
  for (size_t a = 0; a < views.size(); ++a) out[a].view = views[a];
  return out;
}

}  // namespace vantage::planner
