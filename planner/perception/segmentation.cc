// Segmentation (paper Algorithm 1, step 1): table plane, object points, clusters with touching
// objects kept apart, the target, obstacle primitives. See perception.h for the contract.

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "common/parallel.h"
#include "common/point_grid.h"
#include "planner/perception/cloud_ops.h"
#include "planner/perception/perception.h"
#include "planner/perception/primitives.h"

namespace vantage::planner {
namespace {

using common::PointGrid;
constexpr double kDegToRad = std::numbers::pi / 180.0;

struct Plane {
  Eigen::Vector4d coeffs = Eigen::Vector4d::Zero();  // (n, d), n oriented by the caller's rule
  std::vector<int> inliers;                          // indices into the searched points
  double Distance(const Eigen::Vector3d& p) const { return coeffs.head<3>().dot(p) + coeffs(3); }
};

std::uint64_t Mix(std::uint64_t a, std::uint64_t b) {
  std::uint64_t x = a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2));
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Sequential RANSAC: up to `max_planes` planes, each with at least `min_points` inliers,
// removed from the pool in turn. `up` (if non-zero) orients normals and bounds their tilt;
// otherwise normals face `viewpoint`.
std::vector<Plane> FindPlanes(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& up,
                              const Eigen::Vector3d& viewpoint, const PerceptionParams& params,
                              int max_planes, std::uint64_t seed) {
  std::vector<Plane> planes;
  std::vector<int> pool(points.size());
  std::iota(pool.begin(), pool.end(), 0);
  std::mt19937_64 rng(seed);
  const bool constrained = up.squaredNorm() > 0.0;
  const double cos_tilt = std::cos(params.table_max_tilt_deg * kDegToRad);
  const double dist = params.table_distance_m;
  while (static_cast<int>(planes.size()) < max_planes &&
         static_cast<int>(pool.size()) >= params.table_min_points) {
    // Score hypotheses on a fixed random subset of the pool (at most 4000 points).
    std::vector<int> subset = pool;
    if (subset.size() > 4000) {
      std::shuffle(subset.begin(), subset.end(), rng);
      subset.resize(4000);
    }
    // The samples are drawn in sequence, scored in parallel, and the first best one wins:
    // the same plane for any thread count.
    const int iterations = std::max(params.table_ransac_iterations, 0);
    std::vector<std::array<int, 3>> samples(static_cast<std::size_t>(iterations));
    for (auto& sample : samples) {
      for (int& k : sample) k = pool[rng() % pool.size()];
    }
    std::vector<Eigen::Vector4d> candidate(samples.size(), Eigen::Vector4d::Zero());
    std::vector<std::size_t> support(samples.size(), 0);
    common::ParallelFor(iterations, params.threads, [&](int it) {
      const Eigen::Vector3d& a = points[samples[it][0]];
      const Eigen::Vector3d& b = points[samples[it][1]];
      const Eigen::Vector3d& c = points[samples[it][2]];
      Eigen::Vector3d n = (b - a).cross(c - a);
      if (n.norm() < 1e-9) return;
      n.normalize();
      if (constrained) {
        if (n.dot(up) < 0.0) n = -n;
        if (n.dot(up) < cos_tilt) return;
      } else if (n.dot(viewpoint - a) < 0.0) {
        n = -n;
      }
      const double d = -n.dot(a);
      std::size_t count = 0;
      for (const int i : subset) count += std::abs(n.dot(points[i]) + d) < dist ? 1 : 0;
      support[it] = count;
      candidate[it] << n, d;
    });
    Eigen::Vector4d best = Eigen::Vector4d::Zero();
    std::size_t best_count = 0;
    for (int it = 0; it < iterations; ++it) {
      if (support[it] > best_count) {
        best_count = support[it];
        best = candidate[it];
      }
    }
    if (best_count == 0) break;
    // Inliers on the whole pool, least-squares refinement, inliers again.
    Plane plane;
    plane.coeffs = best;
    // The last pass fits to the inner half of the band: objects' lowest points (just above the
    // table, inside the band) and outliers pull the least-squares plane less.
    for (int pass = 0; pass < 3; ++pass) {
      plane.inliers.clear();
      std::vector<Eigen::Vector3d> in;
      const double band = pass == 2 ? 0.5 * dist : dist;
      for (const int i : pool) {
        if (std::abs(plane.Distance(points[i])) < band) {
          plane.inliers.push_back(i);
          in.push_back(points[i]);
        }
      }
      if (in.size() < 3) break;
      Eigen::Vector4d refined = perception::FitPlane(in);
      const Eigen::Vector3d orient = constrained ? up : Eigen::Vector3d(best.head<3>());
      if (refined.head<3>().dot(orient) < 0.0) refined = -refined;
      plane.coeffs = refined;
    }
    plane.inliers.clear();
    for (const int i : pool) {
      if (std::abs(plane.Distance(points[i])) < dist) plane.inliers.push_back(i);
    }
    if (static_cast<int>(plane.inliers.size()) < params.table_min_points) break;
    if (constrained && plane.coeffs.head<3>().dot(up) < cos_tilt) break;
    const std::unordered_set<int> taken(plane.inliers.begin(), plane.inliers.end());
    std::vector<int> rest;
    for (const int i : pool) {
      if (!taken.count(i)) rest.push_back(i);
    }
    pool = std::move(rest);
    planes.push_back(std::move(plane));
  }
  return planes;
}

// A rotation taking W to the table frame (z along the normal).
Eigen::Matrix3d TableRotation(const Eigen::Vector3d& n) {
  return Eigen::Quaterniond::FromTwoVectors(n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// The inliers connected (2 cm cells, gaps of one cell bridged) to the cell nearest `seed_xy`.
std::vector<int> ConnectedTablePart(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<int>& inliers, const Eigen::Matrix3d& R_TW,
                                    const Eigen::Vector2d& seed_xy) {
  constexpr double kCell = 0.02;
  // Inliers sorted by cell (x, then y), so each cell is one run; `keys` holds the cells in order.
  using Cell = std::pair<int, int>;
  std::vector<std::pair<Cell, int>> by_cell;
  by_cell.reserve(inliers.size());
  for (const int i : inliers) {
    const Eigen::Vector2d q = (R_TW * points[i]).head<2>();
    by_cell.push_back(
        {{static_cast<int>(std::floor(q.x() / kCell)), static_cast<int>(std::floor(q.y() / kCell))},
         i});
  }
  if (by_cell.empty()) return {};
  std::sort(by_cell.begin(), by_cell.end());
  std::vector<Cell> keys;
  std::vector<std::size_t> run_start;
  for (std::size_t k = 0; k < by_cell.size(); ++k) {
    if (keys.empty() || by_cell[k].first != keys.back()) {
      keys.push_back(by_cell[k].first);
      run_start.push_back(k);
    }
  }
  run_start.push_back(by_cell.size());
  // The start: the cell whose centre is nearest the seed (ties: the first in cell order).
  std::size_t start = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < keys.size(); ++c) {
    const Eigen::Vector2d centre((keys[c].first + 0.5) * kCell, (keys[c].second + 0.5) * kCell);
    const double d = (centre - seed_xy).squaredNorm();
    if (d < best) {
      best = d;
      start = c;
    }
  }
  std::vector<char> seen(keys.size(), 0);
  seen[start] = 1;
  std::vector<std::size_t> stack{start};
  std::vector<int> out;
  while (!stack.empty()) {
    const std::size_t c = stack.back();
    stack.pop_back();
    for (std::size_t k = run_start[c]; k < run_start[c + 1]; ++k) out.push_back(by_cell[k].second);
    for (int dx = -2; dx <= 2; ++dx) {
      for (int dy = -2; dy <= 2; ++dy) {
        const Cell next{keys[c].first + dx, keys[c].second + dy};
        const auto it = std::lower_bound(keys.begin(), keys.end(), next);
        if (it == keys.end() || *it != next) continue;
        const auto n = static_cast<std::size_t>(it - keys.begin());
        if (!seen[n]) {
          seen[n] = 1;
          stack.push_back(n);
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void Unite(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Footprint holes (5 mm cells) of fewer cells are not filled.
constexpr int kMinHoleCells = 40;
// A point is in another cluster's shadow when the ray to it passes one of that cluster's points
// kShadowMargin_m or more before it, within a bin (kShadowBinRad of azimuth and elevation) of it.
constexpr double kShadowBinRad = 0.006;
constexpr double kShadowMargin_m = 0.01;

// The sensor's view of the object points as a range image: per angular bin (azimuth and
// elevation from the sensor origin) the nearest range and its group, and the nearest range of
// any other group, so that "is q hidden behind a group other than g" is a few look-ups.
class RangeImage {
 public:
  RangeImage(const std::vector<Eigen::Vector3d>& p_W, const std::vector<int>& group,
             const Eigen::Vector3d& origin_W, double bin_rad)
      : origin_W_(origin_W), bin_rad_(bin_rad) {
    for (std::size_t i = 0; i < p_W.size(); ++i) {
      const Eigen::Vector3d v = p_W[i] - origin_W_;
      const double r = v.norm();
      const auto [a, e] = BinOf(v);
      Bin& b = bins_[Key(a, e)];
      const int g = group[i];
      if (g == b.g1) {
        b.r1 = std::min(b.r1, r);
      } else if (r < b.r1) {
        b.r2 = b.r1;
        b.g2 = b.g1;
        b.r1 = r;
        b.g1 = g;
      } else if (r < b.r2) {
        b.r2 = r;
        b.g2 = g;
      }
    }
  }

  // Whether a point of a group other than `group` lies in front of q_W by more than
  // `margin_m`, within one bin of q's ray.
  bool HiddenByOther(const Eigen::Vector3d& q_W, int group, double margin_m) const {
    const Eigen::Vector3d v = q_W - origin_W_;
    const double limit = v.norm() - margin_m;
    const auto [a, e] = BinOf(v);
    for (int da = -1; da <= 1; ++da) {
      for (int de = -1; de <= 1; ++de) {
        const auto it = bins_.find(Key(a + da, e + de));
        if (it == bins_.end()) continue;
        const Bin& b = it->second;
        if ((b.g1 != group ? b.r1 : b.r2) < limit) return true;
      }
    }
    return false;
  }

 private:
  struct Bin {
    double r1 = std::numeric_limits<double>::infinity();  // nearest range, of group g1
    double r2 = std::numeric_limits<double>::infinity();  // nearest range of a group != g1
    int g1 = -1;
    int g2 = -1;
  };
  std::pair<int, int> BinOf(const Eigen::Vector3d& v) const {
    return {static_cast<int>(std::floor(std::atan2(v.y(), v.x()) / bin_rad_)),
            static_cast<int>(std::floor(std::atan2(v.z(), v.head<2>().norm()) / bin_rad_))};
  }
  static std::int64_t Key(int a, int e) {
    return (static_cast<std::int64_t>(a) << 32) ^ static_cast<std::uint32_t>(e);
  }
  Eigen::Vector3d origin_W_;
  double bin_rad_;
  std::unordered_map<std::int64_t, Bin> bins_;
};

// A cluster's footprint in the table plane: occupancy on a grid of `cell` m over its bounding
// box, padded by `pad` cells on every side. Cells are indexed y * w + x.
struct FootprintGrid {
  Eigen::Vector2d lo;
  int w = 0, h = 0;
  int pad = 4;
  double cell = 0.005;
  int size() const { return w * h; }
  int CellOf(const Eigen::Vector2d& p) const {
    const int cx = static_cast<int>((p.x() - lo.x()) / cell) + pad;
    const int cy = static_cast<int>((p.y() - lo.y()) / cell) + pad;
    return cy * w + cx;
  }
};

// One step of 3 × 3 dilation (or erosion) of the interior cells.
std::vector<char> Morph(const FootprintGrid& g, const std::vector<char>& in, bool dilate) {
  const int w = g.w, h = g.h;
  std::vector<char> out(in);
  for (int y = 1; y < h - 1; ++y) {
    for (int x = 1; x < w - 1; ++x) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const char v = in[(y + dy) * w + x + dx];
          if (dilate && v) out[y * w + x] = 1;
          if (!dilate && !v) out[y * w + x] = 0;
        }
      }
    }
  }
  return out;
}

// The empty cells (of `sealed`) in another cluster's shadow: where the cluster's top nearby
// (the highest point within 3 cm: had a wall or a rim gone on there at its neighbours' height,
// that is where the sensor would have hit it first) is hidden from the sensor.
std::vector<char> ShadowCells(const FootprintGrid& g, const std::vector<char>& sealed,
                              const std::vector<Eigen::Vector2d>& xy,
                              const std::vector<double>& z_T, const std::vector<int>& cluster,
                              const std::function<bool(const Eigen::Vector3d&)>& unseen) {
  const int w = g.w, h = g.h, n_cells = g.size();
  std::vector<char> shadow(n_cells, 0);
  if (!unseen) return shadow;
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  constexpr int kReach = 6;  // cells: 3 cm
  std::vector<double> top(n_cells, kNone), rows(n_cells, kNone);
  for (const int i : cluster) top[g.CellOf(xy[i])] = std::max(top[g.CellOf(xy[i])], z_T[i]);
  std::vector<double> zs;
  for (const int i : cluster) zs.push_back(z_T[i]);
  std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
  const double median_z_T = zs[zs.size() / 2];
  for (int y = 0; y < h; ++y) {  // separable max filter: rows, then columns
    for (int x = 0; x < w; ++x) {
      for (int k = std::max(0, x - kReach); k <= std::min(w - 1, x + kReach); ++k) {
        rows[y * w + x] = std::max(rows[y * w + x], top[y * w + k]);
      }
    }
  }
  for (int c = 0; c < n_cells; ++c) {
    if (sealed[c]) continue;
    const int x = c % w, y = c / w;
    double local = kNone;
    for (int k = std::max(0, y - kReach); k <= std::min(h - 1, y + kReach); ++k) {
      local = std::max(local, rows[k * w + x]);
    }
    if (local == kNone) local = median_z_T;
    const Eigen::Vector3d centre(g.lo.x() + (x - g.pad + 0.5) * g.cell,
                                 g.lo.y() + (y - g.pad + 0.5) * g.cell, local);
    shadow[c] = unseen(centre) ? 1 : 0;
  }
  return shadow;
}

// The cells the padded border reaches through empty cells that are neither sealed nor in a
// shadow, dilated back by two cells.
std::vector<char> OutsideCells(const FootprintGrid& g, const std::vector<char>& sealed,
                               const std::vector<char>& shadow) {
  const int w = g.w, h = g.h;
  std::vector<char> outside(g.size(), 0);
  std::vector<int> stack;
  for (int x = 0; x < w; ++x) {
    for (const int y : {0, h - 1}) stack.push_back(y * w + x);
  }
  for (int y = 0; y < h; ++y) {
    for (const int x : {0, w - 1}) stack.push_back(y * w + x);
  }
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    if (outside[c] || sealed[c] || shadow[c]) continue;
    outside[c] = 1;
    const int x = c % w, y = c / w;
    if (x > 0) stack.push_back(c - 1);
    if (x < w - 1) stack.push_back(c + 1);
    if (y > 0) stack.push_back(c - w);
    if (y < h - 1) stack.push_back(c + w);
  }
  return Morph(g, Morph(g, outside, true), true);
}

// Holes filled: empty cells that the outside (the padded border) does not reach through
// empty cells are enclosed by the cluster, such as the inside of a bowl or a pan that its
// near wall hides from the sensor. Unseen, not seen empty: an object's own, not a gap
// between two objects (which opens to the outside).
// The flood runs on the footprint dilated by two cells (a rim's 5 mm gaps do not let it
// in), and the outside it reaches is dilated back by two cells.
// Nor does it pass through another cluster's shadow: when a cup in front hides part of a
// pan's rim, the gap it leaves is unseen, not seen empty, and the pan's inside is still
// enclosed (by its walls and the shadow).
void FillHoles(const FootprintGrid& g, const std::vector<Eigen::Vector2d>& xy,
               const std::vector<double>& z_T, const std::vector<int>& cluster,
               const std::function<bool(const Eigen::Vector3d&)>& unseen, std::vector<char>& closed,
               int* filled_cells) {
  const int w = g.w, h = g.h, n_cells = g.size();
  const std::vector<char> sealed = Morph(g, Morph(g, closed, true), true);
  const std::vector<char> shadow = ShadowCells(g, sealed, xy, z_T, cluster, unseen);
  const std::vector<char> outside = OutsideCells(g, sealed, shadow);
  // Only holes of 10 cm² or more (kMinHoleCells): the sealing also encloses the tip of the
  // wedge between two touching round objects (a few cm²), which must stay empty.
  // A hole counts its cells seen empty (or hidden by the cluster itself); the shadow cells it
  // reaches are filled only inside the footprint's convex hull (a bowl's rim notched by a
  // cup's shadow is still a disc; the shadow beyond the bowl is not the bowl's).
  std::vector<Eigen::Vector2d> occupied;
  if (unseen) {
    for (int c = 0; c < n_cells; ++c) {
      if (closed[c]) occupied.emplace_back(c % w, c / w);
    }
  }
  const std::vector<Eigen::Vector2d> hull =
      occupied.size() >= 3 ? perception::ConvexHull(occupied) : std::vector<Eigen::Vector2d>{};
  const auto in_hull = [&](int c) {
    return hull.size() >= 3 &&
           perception::SignedDistanceToConvexPolygon(hull, Eigen::Vector2d(c % w, c / w)) <= 0.5;
  };
  std::vector<char> seen(n_cells, 0);
  std::vector<int> hole, stack;
  for (int start = 0; start < n_cells; ++start) {
    if (seen[start] || outside[start] || closed[start]) continue;
    hole.clear();
    int unshadowed = 0;
    stack.push_back(start);
    seen[start] = 1;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      hole.push_back(c);
      unshadowed += shadow[c] ? 0 : 1;
      const int x = c % w, y = c / w;
      for (const int next : {x > 0 ? c - 1 : -1, x < w - 1 ? c + 1 : -1, y > 0 ? c - w : -1,
                             y < h - 1 ? c + w : -1}) {
        if (next < 0 || seen[next] || outside[next] || closed[next]) continue;
        seen[next] = 1;
        stack.push_back(next);
      }
    }
    if (unshadowed >= kMinHoleCells) {
      for (const int c : hole) {
        if (!shadow[c] || in_hull(c)) closed[c] = 1;
      }
      if (filled_cells != nullptr) *filled_cells += unshadowed;
    }
  }
}

// Chamfer distance transform (1, √2) to the nearest empty cell, in cells.
std::vector<double> ChamferDistance(const FootprintGrid& g, const std::vector<char>& closed) {
  const int w = g.w, h = g.h;
  constexpr double kInf = 1e18;
  std::vector<double> dt(g.size(), kInf);
  for (int c = 0; c < g.size(); ++c) {
    if (!closed[c]) dt[c] = 0.0;
  }
  const double diag = std::sqrt(2.0);
  for (int y = 1; y < h; ++y) {
    for (int x = 1; x < w - 1; ++x) {
      double& d = dt[y * w + x];
      d = std::min({d, dt[(y - 1) * w + x] + 1, dt[y * w + x - 1] + 1,
                    dt[(y - 1) * w + x - 1] + diag, dt[(y - 1) * w + x + 1] + diag});
    }
  }
  for (int y = h - 2; y >= 0; --y) {
    for (int x = w - 2; x >= 1; --x) {
      double& d = dt[y * w + x];
      d = std::min({d, dt[(y + 1) * w + x] + 1, dt[y * w + x + 1] + 1,
                    dt[(y + 1) * w + x + 1] + diag, dt[(y + 1) * w + x - 1] + diag});
    }
  }
  return dt;
}

// Persistence watershed: cells from the highest distance down; each joins the basin it drains
// into, and basins that do not stand out by footprint_saddle_m (or are lower than
// footprint_min_core_m) merge into the highest one they meet.
void PersistenceWatershed(const FootprintGrid& g, const std::vector<char>& closed,
                          const std::vector<double>& dt, const PerceptionParams& params,
                          UnionFind& uf) {
  const int w = g.w, n_cells = g.size();
  std::vector<int> order;
  for (int c = 0; c < n_cells; ++c) {
    if (closed[c]) order.push_back(c);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return dt[a] > dt[b]; });
  std::vector<double> peak(n_cells, 0.0);
  std::vector<char> done(n_cells, 0);
  const double saddle = params.footprint_saddle_m / g.cell;
  const double min_core = params.footprint_min_core_m / g.cell;
  std::vector<int> roots;
  roots.reserve(8);
  for (const int c : order) {
    roots.clear();
    int steepest = -1;  // the done neighbour with the largest distance: c drains into it
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int r = c + dy * w + dx;
        if ((dx == 0 && dy == 0) || r < 0 || r >= n_cells || !done[r]) continue;
        if (steepest < 0 || dt[r] > dt[steepest]) steepest = r;
        const int root = uf.Find(r);
        if (std::find(roots.begin(), roots.end(), root) == roots.end()) roots.push_back(root);
      }
    }
    done[c] = 1;
    if (roots.empty()) {
      peak[c] = dt[c];
      continue;
    }
    std::sort(roots.begin(), roots.end(),
              [&](int a, int b) { return peak[a] > peak[b] || (peak[a] == peak[b] && a < b); });
    // c joins the basin it drains into (steepest ascent: a cell at the neck between two
    // objects goes with its own object's slope, not with the larger object); basins that do
    // not stand out merge into the highest one.
    const int top = roots[0];
    uf.parent[c] = uf.Find(steepest);
    for (std::size_t k = 1; k < roots.size(); ++k) {
      if (peak[roots[k]] - dt[c] < saddle || peak[roots[k]] < min_core) {
        uf.parent[roots[k]] = top;
      }
    }
  }
}

// A basin that fills less than footprint_min_solidity of its convex hull is no object's core
// but a part that wraps around another: a container's near wall and handle when an
// occluder's shadow breaks its rim (then its hidden inside is no hole). It joins the basin
// it shares the longest border with. Objects side by side have solid footprints.
void MergeHollowBasins(const FootprintGrid& g, const std::vector<char>& closed,
                       const PerceptionParams& params, UnionFind& uf) {
  const int w = g.w, n_cells = g.size();
  for (bool changed = params.footprint_min_solidity > 0.0; changed;) {
    changed = false;
    std::map<int, std::vector<Eigen::Vector2d>> cells_of;
    for (int c = 0; c < n_cells; ++c) {
      if (closed[c]) cells_of[uf.Find(c)].emplace_back(c % w, c / w);
    }
    if (cells_of.size() < 2) break;
    double worst = params.footprint_min_solidity;
    int worst_root = -1;
    for (const auto& [root, cells] : cells_of) {
      const std::vector<Eigen::Vector2d> hull = perception::ConvexHull(cells);
      if (hull.size() < 3) continue;
      Eigen::Vector2d lo_c = cells[0], hi_c = cells[0];
      for (const auto& q : cells) {
        lo_c = lo_c.cwiseMin(q);
        hi_c = hi_c.cwiseMax(q);
      }
      int in_hull = 0;
      for (int y = static_cast<int>(lo_c.y()); y <= static_cast<int>(hi_c.y()); ++y) {
        for (int x = static_cast<int>(lo_c.x()); x <= static_cast<int>(hi_c.x()); ++x) {
          in_hull += perception::SignedDistanceToConvexPolygon(hull, Eigen::Vector2d(x, y)) <= 0.5;
        }
      }
      const double solidity = static_cast<double>(cells.size()) / std::max(in_hull, 1);
      if (solidity < worst) {
        worst = solidity;
        worst_root = root;
      }
    }
    if (worst_root < 0) break;
    std::map<int, int> border;
    for (int c = 0; c < n_cells; ++c) {
      if (!closed[c] || uf.Find(c) != worst_root) continue;
      for (const int r : {c - 1, c + 1, c - w, c + w}) {
        if (r >= 0 && r < n_cells && closed[r] && uf.Find(r) != worst_root) ++border[uf.Find(r)];
      }
    }
    int best = -1, best_count = 0;
    for (const auto& [root, count] : border) {
      if (count > best_count) {
        best = root;
        best_count = count;
      }
    }
    if (best < 0) break;
    uf.parent[worst_root] = best;
    changed = true;
  }
}

// Touching objects whose tops meet (two cans side by side) have no concave crease between
// them, but in the table-plane projection their footprints meet at a neck. The cluster's
// footprint (occupancy on a 5 mm grid, closed by one cell, holes filled) gets a distance
// transform (distance to the nearest empty cell); a persistence watershed floods it from the
// highest values down: two basins that meet stay apart when the lower one's peak stands more
// than footprint_saddle_m above the meeting level (an object's core behind a neck), and merge
// otherwise (noise on a box's flat ridge, a handle's low spur). Points take their cell's basin.
// `unseen(p_T)`, when given, says whether the sensor could not have seen a point p_T (in the table
// frame T; `z_T` holds every point's T-frame height) because another cluster hides it.
std::vector<std::vector<int>> SplitByFootprint(
    const std::vector<Eigen::Vector2d>& xy, const std::vector<double>& z_T,
    const std::vector<int>& cluster, const PerceptionParams& params,
    const std::function<bool(const Eigen::Vector3d&)>& unseen, int* filled_cells = nullptr) {
  if (filled_cells != nullptr) *filled_cells = 0;
  if (!(params.footprint_saddle_m > 0.0) || cluster.size() < 2) return {cluster};
  FootprintGrid g;
  Eigen::Vector2d hi = xy[cluster[0]];
  g.lo = hi;
  for (const int i : cluster) {
    g.lo = g.lo.cwiseMin(xy[i]);
    hi = hi.cwiseMax(xy[i]);
  }
  g.w = static_cast<int>((hi.x() - g.lo.x()) / g.cell) + 1 + 2 * g.pad;
  g.h = static_cast<int>((hi.y() - g.lo.y()) / g.cell) + 1 + 2 * g.pad;
  if (static_cast<double>(g.w) * g.h > 4.0e6) return {cluster};
  const int n_cells = g.size();
  std::vector<char> occ(n_cells, 0);
  for (const int i : cluster) occ[g.CellOf(xy[i])] = 1;
  // Closing by one cell: dilate, then erode.
  std::vector<char> closed = Morph(g, Morph(g, occ, true), false);
  for (int c = 0; c < n_cells; ++c) closed[c] = closed[c] || occ[c];
  FillHoles(g, xy, z_T, cluster, unseen, closed, filled_cells);
  const std::vector<double> dt = ChamferDistance(g, closed);
  UnionFind uf(n_cells);
  PersistenceWatershed(g, closed, dt, params, uf);
  MergeHollowBasins(g, closed, params, uf);
  std::map<int, int> part_of_root;
  std::vector<std::vector<int>> out;
  for (const int i : cluster) {
    const int root = uf.Find(g.CellOf(xy[i]));
    const auto [it, inserted] = part_of_root.emplace(root, static_cast<int>(out.size()));
    if (inserted) out.emplace_back();
    out[it->second].push_back(i);
  }
  return out;
}

// Euclidean clustering with concave creases cut and small fragments merged back, then each
// cluster split at narrow footprint necks, with the shadows the others cast on it as seen from
// `origin_W` (the sweep's mean sensor origin) taken as unseen. Returns clusters (point indices,
// ascending) sorted by their smallest index.
std::vector<std::vector<int>> ClusterObjects(const std::vector<Eigen::Vector3d>& p,
                                             const std::vector<Eigen::Vector3d>& n,
                                             const std::vector<double>& variation,
                                             const Eigen::Matrix3d& R_TW,
                                             const Eigen::Vector3d& origin_W,
                                             const PerceptionParams& params) {
  const int count = static_cast<int>(p.size());
  UnionFind uf(count);
  std::vector<std::pair<int, int>> cut;
  const PointGrid grid(p, params.cluster_tolerance_m);
  const double cos_cut = std::cos(params.concave_cut_deg * kDegToRad);
  for (int i = 0; i < count; ++i) {
    grid.ForEachWithin(p[i], params.cluster_tolerance_m, [&](int j, double) {
      if (j <= i) return;
      const bool concave = (n[i] - n[j]).dot(p[i] - p[j]) < 0.0;
      // Creases blur normals over the PCA radius, so a concave link also breaks where either
      // end is crease-like (high surface variation), as region growing stops at such points.
      const bool crease =
          variation[i] > params.crease_variation || variation[j] > params.crease_variation;
      if (concave && (n[i].dot(n[j]) < cos_cut || crease)) {
        cut.emplace_back(i, j);
      } else {
        uf.Unite(i, j);
      }
    });
  }
  // Merge fragments: repeatedly, the smallest segment that touches (through cut links) a
  // segment more than 1/merge_fraction times its size joins the one it touches most.
  while (true) {
    std::vector<int> size(count, 0);
    for (int i = 0; i < count; ++i) ++size[uf.Find(i)];
    std::map<std::pair<int, int>, int> links;
    for (const auto& [i, j] : cut) {
      const int a = uf.Find(i), b = uf.Find(j);
      if (a == b) continue;
      ++links[{a, b}];
      ++links[{b, a}];
    }
    int best_small = -1, best_big = -1, best_links = 0;
    for (const auto& [key, k] : links) {
      const auto [a, b] = key;
      if (size[a] >= params.merge_fraction * size[b]) continue;
      const bool better =
          best_small < 0 || size[a] < size[best_small] || (a == best_small && k > best_links);
      if (better) {
        best_small = a;
        best_big = b;
        best_links = k;
      }
    }
    if (best_small < 0) break;
    uf.Unite(best_small, best_big);
  }
  std::map<int, std::vector<int>> groups;
  for (int i = 0; i < count; ++i) groups[uf.Find(i)].push_back(i);
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(p.size());
  for (const auto& q : p) xy.push_back((R_TW * q).head<2>());
  // The shadows: a point is unseen by a group when the ray from the sensor to it passes a point
  // of another group 1 cm or more before it. The one mean origin of the sweep stands for the
  // per-point origins (the PR2's tilting laser moves by a few cm; a bin and its neighbours span
  // 1.8 cm at 1 m).
  std::vector<int> group_of(count, 0);
  {
    int g = 0;
    for (const auto& [root, members] : groups) {
      for (const int i : members) group_of[i] = g;
      ++g;
    }
  }
  const RangeImage image(p, group_of, origin_W, kShadowBinRad);
  std::vector<double> z_T;
  z_T.reserve(p.size());
  for (const auto& q : p) z_T.push_back((R_TW * q).z());
  std::vector<std::vector<int>> out;
  int g = 0;
  for (auto& [root, members] : groups) {
    const auto unseen = [&, group = g](const Eigen::Vector3d& p_T) {
      return image.HiddenByOther(R_TW.transpose() * p_T, group, kShadowMargin_m);
    };
    for (auto& part : SplitByFootprint(xy, z_T, members, params, unseen))
      out.push_back(std::move(part));
    ++g;
  }
  std::sort(out.begin(), out.end());
  return out;
}

// What Segment and SegmentWithLabels share once the object points and clusters are known.
struct Prepared {
  std::vector<Eigen::Vector3d> points;  // finite, voxel-filtered, in W
  std::vector<int> labels;              // per point (SegmentWithLabels) or empty
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  int dropped = 0;      // non-finite
  int dropped_far = 0;  // beyond kMaxCoordinate_m
};

Prepared Prepare(const Scan& scan, const std::vector<int>* labels, const PerceptionParams& params) {
  Prepared out;
  std::vector<Eigen::Vector3d> finite;
  std::vector<int> finite_labels;
  Eigen::Vector3d origin_sum = Eigen::Vector3d::Zero();
  int origins = 0;
  for (std::size_t i = 0; i < scan.p_W.size(); ++i) {
    const bool origin_ok = i < scan.origin_W.size() && scan.origin_W[i].allFinite();
    if (!scan.p_W[i].allFinite() || !origin_ok) {
      ++out.dropped;
      continue;
    }
    if (scan.p_W[i].cwiseAbs().maxCoeff() > kMaxCoordinate_m ||
        scan.origin_W[i].cwiseAbs().maxCoeff() > kMaxCoordinate_m) {
      ++out.dropped_far;
      continue;
    }
    finite.push_back(scan.p_W[i]);
    origin_sum += scan.origin_W[i];
    ++origins;
    if (labels != nullptr) finite_labels.push_back((*labels)[i]);
  }
  if (origins > 0) out.origin = origin_sum / origins;
  if (labels == nullptr) {
    out.points = perception::VoxelCentroids(finite, params.voxel_m);
  } else {
    // Voxel-filter each label apart so that labels never mix.
    std::map<int, std::vector<Eigen::Vector3d>> by_label;
    for (std::size_t i = 0; i < finite.size(); ++i) by_label[finite_labels[i]].push_back(finite[i]);
    for (const auto& [label, pts] : by_label) {
      for (const auto& q : perception::VoxelCentroids(pts, params.voxel_m)) {
        out.points.push_back(q);
        out.labels.push_back(label);
      }
    }
  }
  return out;
}

// Chooses the table among horizontal planes: enough support, below `probe_W` (the hint or the
// target's centroid), the highest of those.
const Plane* ChooseTable(const std::vector<Plane>& planes, const Eigen::Vector3d& probe_W,
                         const PerceptionParams& params) {
  std::size_t most = 0;
  for (const Plane& pl : planes) most = std::max(most, pl.inliers.size());
  const Plane* table = nullptr;
  double table_height = -std::numeric_limits<double>::infinity();
  for (const Plane& pl : planes) {
    if (pl.inliers.size() * 10 < most) continue;
    if (pl.Distance(probe_W) < 0.5 * params.min_height_m) continue;  // not below the probe
    // The plane's height at the probe's position (planes are near-horizontal).
    const double height = probe_W.z() - pl.Distance(probe_W) / pl.coeffs.z();
    if (height > table_height) {
      table_height = height;
      table = &pl;
    }
  }
  return table;
}

// At the first scan, before any belief: an obstacle cluster that, with the target, encloses a
// hidden inside neither encloses alone joins the target. When a cup's shadow breaks a pan's rim
// and the near wall meets the far wall at a concave crease (cut), the near wall and handle are
// a cluster of their own; together with the far wall and the shadow they close the pan's
// outline. Tested on obstacle clusters within 2 × cluster_tolerance_m of the target: their union
// must be one object by the footprint rules (one basin, SplitByFootprint) and fill at least
// kMinHoleCells more hole cells than the two alone. Returns the target's new index.
int JoinAcrossShadows(const std::vector<Eigen::Vector3d>& points_W,
                      const std::vector<int>& object_points, const Eigen::Vector4d& table_plane,
                      const Eigen::Vector3d& origin_W, std::vector<std::vector<int>>* clusters,
                      int target, const PerceptionParams& params) {
  const Eigen::Matrix3d R_TW = TableRotation(table_plane.head<3>());
  const int n = static_cast<int>(object_points.size());
  std::vector<Eigen::Vector3d> p(n);
  std::vector<Eigen::Vector2d> xy(n);
  std::vector<double> z_T(n);
  for (int k = 0; k < n; ++k) {
    p[k] = points_W[object_points[k]];
    const Eigen::Vector3d q = R_TW * p[k];
    xy[k] = q.head<2>();
    z_T[k] = q.z();
  }
  auto& all = *clusters;
  // Points in no cluster (noise) are one group of their own.
  std::vector<int> group(n, static_cast<int>(all.size()));
  for (std::size_t c = 0; c < all.size(); ++c) {
    for (const int k : all[c]) group[k] = static_cast<int>(c);
  }
  // The hole cells `members` fill, with `groups` saying who casts shadows on whom.
  const auto filled = [&](const std::vector<int>& members, const std::vector<int>& groups,
                          int* parts) {
    const RangeImage image(p, groups, origin_W, kShadowBinRad);
    const int own = groups[members[0]];
    const auto unseen = [&](const Eigen::Vector3d& p_T) {
      return image.HiddenByOther(R_TW.transpose() * p_T, own, kShadowMargin_m);
    };
    int cells = 0;
    const std::size_t count = SplitByFootprint(xy, z_T, members, params, unseen, &cells).size();
    if (parts != nullptr) *parts = static_cast<int>(count);
    return cells;
  };
  const double reach = 2.0 * params.cluster_tolerance_m;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<Eigen::Vector3d> target_points;
    for (const int k : all[target]) target_points.push_back(p[k]);
    const PointGrid grid(target_points, reach);
    const int target_alone = filled(all[target], group, nullptr);
    for (std::size_t c = 0; c < all.size() && !changed; ++c) {
      if (static_cast<int>(c) == target || all[c].empty()) continue;
      const bool near = std::any_of(all[c].begin(), all[c].end(),
                                    [&](int k) { return grid.AnyWithin(p[k], reach); });
      if (!near) continue;
      const int alone = filled(all[c], group, nullptr);
      std::vector<int> joined = all[target];
      joined.insert(joined.end(), all[c].begin(), all[c].end());
      std::sort(joined.begin(), joined.end());
      std::vector<int> joined_group = group;
      for (const int k : all[c]) joined_group[k] = target;
      int parts = 0;
      const int together = filled(joined, joined_group, &parts);
      if (parts == 1 && together >= target_alone + alone + kMinHoleCells) {
        all[target] = std::move(joined);
        all[c].clear();
        group = std::move(joined_group);
        changed = true;
      }
    }
  }
  int new_target = target;
  std::vector<std::vector<int>> kept;
  for (std::size_t c = 0; c < all.size(); ++c) {
    if (all[c].empty()) continue;
    if (static_cast<int>(c) == target) new_target = static_cast<int>(kept.size());
    kept.push_back(std::move(all[c]));
  }
  all = std::move(kept);
  return new_target;
}

Segmentation Finish(const Prepared& prep, const Plane& table, const Eigen::Vector3d& probe_W,
                    const std::vector<int>& object_points,
                    const std::vector<Eigen::Vector3d>& normals,
                    std::vector<std::vector<int>> clusters, int target_cluster_or_hint,
                    const Eigen::Vector3d* hint_W, const Scan& scan,
                    const PerceptionParams& params) {
  (void)probe_W;
  Segmentation seg;
  seg.dropped_nonfinite = prep.dropped;
  seg.dropped_far = prep.dropped_far;
  Observation& obs = seg.observation;
  obs.view = scan.view;
  obs.sensor_origin_W = prep.origin;
  obs.table_plane_W = table.coeffs;
  for (const int i : table.inliers) obs.table_W.push_back(prep.points[i]);

  // Drop noise clusters (their points stay obstacle points).
  std::vector<std::vector<int>> kept;
  for (auto& c : clusters) {
    if (static_cast<int>(c.size()) >= params.min_cluster_points) kept.push_back(std::move(c));
  }
  int target = -1;
  if (hint_W != nullptr) {
    // A cluster's distance from the hint: the smaller of the 3D distance to its nearest point
    // and the table-plane distance to its footprint's convex hull (0 inside). A hint over a
    // hollow or flat object (a pan's or a plate's centre, whose bottom lies in the table band
    // and is not an object point) is inside that object's footprint though far from its walls.
    // Ties (a hint inside two footprints) go to the nearer point.
    const Eigen::Matrix3d R_TW = TableRotation(table.coeffs.head<3>());
    const Eigen::Vector2d hint_xy = (R_TW * *hint_W).head<2>();
    double best = std::numeric_limits<double>::infinity(), best_3d = best;
    for (std::size_t c = 0; c < kept.size(); ++c) {
      double d3 = std::numeric_limits<double>::infinity();
      std::vector<Eigen::Vector2d> xy;
      for (const int k : kept[c]) {
        d3 = std::min(d3, (prep.points[object_points[k]] - *hint_W).norm());
        xy.push_back((R_TW * prep.points[object_points[k]]).head<2>());
      }
      const double d2 = std::max(
          0.0, perception::SignedDistanceToConvexPolygon(perception::ConvexHull(xy), hint_xy));
      const double d = std::min(d3, d2);
      if (d < best || (d == best && d3 < best_3d)) {
        best = d;
        best_3d = d3;
        target = static_cast<int>(c);
      }
    }
    if (target < 0 || best > params.hint_max_distance_m) {
      seg.status = PerceptionStatus::kNoTargetCluster;
      seg.message =
          kept.empty()
              ? "no object cluster above the table"
              : "the hint is " + std::to_string(best) +
                    " m from the nearest cluster and its footprint (hint_max_distance_m = " +
                    std::to_string(params.hint_max_distance_m) + ")";
      return seg;
    }
  } else {
    target = target_cluster_or_hint;
    if (target < 0 || target >= static_cast<int>(kept.size())) {
      seg.status = PerceptionStatus::kNoTargetCluster;
      seg.message = "no point is labelled as the target above the table";
      return seg;
    }
  }
  if (hint_W != nullptr) {
    target = JoinAcrossShadows(prep.points, object_points, table.coeffs, prep.origin, &kept, target,
                               params);
  }
  std::vector<bool> in_cluster(object_points.size(), false);
  for (std::size_t c = 0; c < kept.size(); ++c) {
    if (static_cast<int>(c) == target) {
      for (const int k : kept[c]) {
        obs.target_W.push_back(prep.points[object_points[k]]);
        in_cluster[k] = true;
      }
    }
  }
  const Eigen::Vector3d n = table.coeffs.head<3>();
  for (std::size_t c = 0; c < kept.size(); ++c) {
    if (static_cast<int>(c) == target) continue;
    std::vector<int> indices;
    std::vector<Eigen::Vector3d> pts, nrm;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const int k : kept[c]) {
      indices.push_back(static_cast<int>(obs.obstacle_W.size()));
      obs.obstacle_W.push_back(prep.points[object_points[k]]);
      pts.push_back(prep.points[object_points[k]]);
      nrm.push_back(normals[k]);
      centroid += pts.back();
      in_cluster[k] = true;
    }
    centroid /= static_cast<double>(pts.size());
    const double table_z = -(table.coeffs(3) + n.x() * centroid.x() + n.y() * centroid.y()) / n.z();
    obs.obstacle_clusters.push_back(std::move(indices));
    obs.primitives.push_back(
        FitObstaclePrimitive(pts, nrm, table_z, params, Mix(params.seed, c)).primitive);
  }
  for (std::size_t k = 0; k < object_points.size(); ++k) {
    if (!in_cluster[k]) obs.obstacle_W.push_back(prep.points[object_points[k]]);
  }
  if (static_cast<int>(obs.target_W.size()) < params.min_target_points) {
    seg.status = PerceptionStatus::kTargetTooSmall;
    seg.message = "the target cluster has " + std::to_string(obs.target_W.size()) +
                  " points (min_target_points = " + std::to_string(params.min_target_points) + ")";
  }
  return seg;
}

// Object points: above the table within the height band and inside its (grown) hull.
std::vector<int> ObjectPoints(const std::vector<Eigen::Vector3d>& points, const Plane& table,
                              const std::vector<Eigen::Vector3d>& table_points,
                              const PerceptionParams& params, const std::vector<int>* labels) {
  const Eigen::Matrix3d R_TW = TableRotation(table.coeffs.head<3>());
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : table_points) xy.push_back((R_TW * p).head<2>());
  const std::vector<Eigen::Vector2d> hull = perception::ConvexHull(xy);
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (labels != nullptr && (*labels)[i] < 0) continue;
    const double h = table.Distance(points[i]);
    const bool labelled_object = labels != nullptr && (*labels)[i] > 0;
    if (!labelled_object && (h < params.min_height_m || h > params.max_height_m)) continue;
    if (labelled_object && h < 0.0) continue;
    if (perception::SignedDistanceToConvexPolygon(hull, (R_TW * points[i]).head<2>()) >
        params.table_hull_margin_m) {
      continue;
    }
    out.push_back(i);
  }
  return out;
}

// The area of the convex hull of the table points in the table's plane, m².
double TableArea(const std::vector<Eigen::Vector3d>& table_points, const Eigen::Matrix3d& R_TW) {
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(table_points.size());
  for (const auto& p : table_points) xy.push_back((R_TW * p).head<2>());
  const std::vector<Eigen::Vector2d> hull = perception::ConvexHull(xy);
  double twice = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(twice);
}

// Empty when the table is large enough to be one (table_min_area_m2), else the reason.
std::optional<std::string> TableTooSmall(const std::vector<Eigen::Vector3d>& table_points,
                                         const Eigen::Matrix3d& R_TW,
                                         const PerceptionParams& params) {
  if (params.table_min_area_m2 <= 0.0) return std::nullopt;
  const double area = TableArea(table_points, R_TW);
  if (area >= params.table_min_area_m2) return std::nullopt;
  std::ostringstream why;
  why << "the plane below the target (" << table_points.size() << " points, "
      << std::setprecision(3) << area
      << " m^2) is too small to be a table (table_min_area_m2 = " << params.table_min_area_m2
      << "): the cloud may hold the object alone";
  return why.str();
}

Segmentation Fail(PerceptionStatus status, std::string message, const Prepared& prep) {
  Segmentation seg;
  seg.status = status;
  seg.message = std::move(message);
  seg.dropped_nonfinite = prep.dropped;
  seg.dropped_far = prep.dropped_far;
  return seg;
}

}  // namespace

Segmentation Segment(const Scan& scan, const Eigen::Vector3d& hint_W,
                     const PerceptionParams& params) {
  const Prepared prep = Prepare(scan, nullptr, params);
  if (prep.points.empty()) {
    return Fail(PerceptionStatus::kEmptyCloud, "the scan has no finite point within 10 km", prep);
  }
  std::vector<Plane> planes = FindPlanes(prep.points, Eigen::Vector3d::UnitZ(), prep.origin, params,
                                         4, Mix(params.seed, 1));
  const Plane* chosen = ChooseTable(planes, hint_W, params);
  if (chosen == nullptr) {
    return Fail(PerceptionStatus::kNoTablePlane,
                "no horizontal plane with " + std::to_string(params.table_min_points) +
                    " or more inliers below the hint",
                prep);
  }
  Plane table = *chosen;
  const Eigen::Matrix3d R_TW = TableRotation(table.coeffs.head<3>());
  table.inliers = ConnectedTablePart(prep.points, table.inliers, R_TW, (R_TW * hint_W).head<2>());
  std::vector<Eigen::Vector3d> table_points;
  for (const int i : table.inliers) table_points.push_back(prep.points[i]);
  if (const auto why = TableTooSmall(table_points, R_TW, params)) {
    return Fail(PerceptionStatus::kNoTablePlane, *why, prep);
  }

  const std::vector<int> object_points =
      ObjectPoints(prep.points, table, table_points, params, nullptr);
  std::vector<Eigen::Vector3d> obj;
  for (const int i : object_points) obj.push_back(prep.points[i]);
  std::vector<double> variation;
  const std::vector<Eigen::Vector3d> normals = perception::EstimateNormals(
      obj, params.normal_radius_m, {prep.origin}, &variation, params.threads);
  std::vector<std::vector<int>> clusters =
      ClusterObjects(obj, normals, variation, R_TW, prep.origin, params);
  return Finish(prep, table, hint_W, object_points, normals, std::move(clusters), -1, &hint_W, scan,
                params);
}

Segmentation SegmentWithLabels(const Scan& scan, const std::vector<int>& object_label,
                               const PerceptionParams& params) {
  if (object_label.size() != scan.p_W.size()) {
    throw std::invalid_argument("SegmentWithLabels: " + std::to_string(object_label.size()) +
                                " labels for " + std::to_string(scan.p_W.size()) + " points");
  }
  const Prepared prep = Prepare(scan, &object_label, params);
  if (prep.points.empty()) {
    return Fail(PerceptionStatus::kEmptyCloud, "the scan has no finite point within 10 km", prep);
  }
  std::vector<Eigen::Vector3d> background;
  std::vector<int> background_index;
  Eigen::Vector3d target_centroid = Eigen::Vector3d::Zero();
  int target_count = 0;
  for (int i = 0; i < static_cast<int>(prep.points.size()); ++i) {
    if (prep.labels[i] == 0) {
      background.push_back(prep.points[i]);
      background_index.push_back(i);
    } else if (prep.labels[i] == 1) {
      target_centroid += prep.points[i];
      ++target_count;
    }
  }
  if (target_count == 0) {
    return Fail(PerceptionStatus::kNoTargetCluster, "no point is labelled as the target (1)", prep);
  }
  target_centroid /= target_count;
  std::vector<Plane> planes =
      FindPlanes(background, Eigen::Vector3d::UnitZ(), prep.origin, params, 4, Mix(params.seed, 1));
  const Plane* chosen = ChooseTable(planes, target_centroid, params);
  if (chosen == nullptr) {
    return Fail(PerceptionStatus::kNoTablePlane,
                "no horizontal plane with " + std::to_string(params.table_min_points) +
                    " or more inliers below the target",
                prep);
  }
  Plane table = *chosen;
  for (int& i : table.inliers) i = background_index[i];  // back to prep.points indices
  const Eigen::Matrix3d R_TW = TableRotation(table.coeffs.head<3>());
  table.inliers =
      ConnectedTablePart(prep.points, table.inliers, R_TW, (R_TW * target_centroid).head<2>());
  std::vector<Eigen::Vector3d> table_points;
  for (const int i : table.inliers) table_points.push_back(prep.points[i]);
  if (const auto why = TableTooSmall(table_points, R_TW, params)) {
    return Fail(PerceptionStatus::kNoTablePlane, *why, prep);
  }
  const std::unordered_set<int> is_table(table.inliers.begin(), table.inliers.end());

  std::vector<int> object_points =
      ObjectPoints(prep.points, table, table_points, params, &prep.labels);
  std::erase_if(object_points, [&](int i) { return is_table.count(i) > 0; });
  std::vector<Eigen::Vector3d> obj;
  for (const int i : object_points) obj.push_back(prep.points[i]);
  std::vector<double> variation;
  const std::vector<Eigen::Vector3d> normals = perception::EstimateNormals(
      obj, params.normal_radius_m, {prep.origin}, &variation, params.threads);
  // Clusters: one per label ≥ 1 (target first), then the unlabelled points clustered.
  std::map<int, std::vector<int>> by_label;
  std::vector<int> unlabelled;
  for (int k = 0; k < static_cast<int>(object_points.size()); ++k) {
    const int label = prep.labels[object_points[k]];
    if (label >= 1) {
      by_label[label].push_back(k);
    } else {
      unlabelled.push_back(k);
    }
  }
  std::vector<std::vector<int>> clusters;
  for (auto& [label, members] : by_label) clusters.push_back(std::move(members));
  std::vector<Eigen::Vector3d> un_p, un_n;
  std::vector<double> un_v;
  for (const int k : unlabelled) {
    un_p.push_back(obj[k]);
    un_n.push_back(normals[k]);
    un_v.push_back(variation[k]);
  }
  for (const auto& c : ClusterObjects(un_p, un_n, un_v, R_TW, prep.origin, params)) {
    std::vector<int> members;
    for (const int k : c) members.push_back(unlabelled[k]);
    clusters.push_back(std::move(members));
  }
  // The target cluster (label 1) is the first when present; keep it even if small.
  int target = by_label.count(1) ? 0 : -1;
  PerceptionParams finish_params = params;
  if (target == 0) {
    // Finish drops small clusters; keep the target's index stable by placing it first.
    finish_params.min_cluster_points =
        std::min<int>(params.min_cluster_points, static_cast<int>(clusters[0].size()));
  }
  return Finish(prep, table, target_centroid, object_points, normals, std::move(clusters), target,
                nullptr, scan, finish_params);
}

UpFrame EstimateUpFrame(const std::vector<Eigen::Vector3d>& p_C,
                        const Eigen::Vector3d& sensor_origin_C,
                        const std::optional<Eigen::Vector3d>& up_C,
                        const PerceptionParams& params) {
  UpFrame out;
  std::vector<Eigen::Vector3d> finite;
  for (const auto& p : p_C) {
    if (p.allFinite() && p.cwiseAbs().maxCoeff() <= kMaxCoordinate_m) finite.push_back(p);
  }
  // The sensor's own sampling, not a voxel grid: a voxel filter would give a far wall as much
  // weight per area as the near table. Every k-th point, at most 60000.
  std::vector<Eigen::Vector3d> points;
  const std::size_t stride = std::max<std::size_t>(1, finite.size() / 60000 + 1);
  for (std::size_t i = 0; i < finite.size(); i += stride) points.push_back(finite[i]);
  if (points.empty()) {
    out.status = PerceptionStatus::kEmptyCloud;
    out.message = "the cloud has no finite point";
    return out;
  }
  const Eigen::Vector3d up = up_C ? Eigen::Vector3d(up_C->normalized()) : Eigen::Vector3d::Zero();
  const std::vector<Plane> planes =
      FindPlanes(points, up, sensor_origin_C, params, 1, Mix(params.seed, 2));
  if (planes.empty()) {
    out.status = PerceptionStatus::kNoTablePlane;
    out.message = "no plane with " + std::to_string(params.table_min_points) + " or more inliers";
    return out;
  }
  Eigen::Vector4d plane = planes[0].coeffs;
  // The normal faces the sensor.
  if (plane.head<3>().dot(sensor_origin_C) + plane(3) < 0.0) plane = -plane;
  const Eigen::Vector3d z = plane.head<3>();
  Eigen::Vector3d x = Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(z) * z;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(z) * z;
  x.normalize();
  Eigen::Isometry3d X_CW = Eigen::Isometry3d::Identity();
  X_CW.linear().col(0) = x;
  X_CW.linear().col(1) = z.cross(x);
  X_CW.linear().col(2) = z;
  X_CW.translation() = sensor_origin_C - (z.dot(sensor_origin_C) + plane(3)) * z;
  out.X_WC = X_CW.inverse();
  out.plane_C = plane;
  out.inliers = static_cast<int>(planes[0].inliers.size());
  return out;
}

std::string_view ToString(PerceptionStatus status) {
  switch (status) {
    case PerceptionStatus::kOk:
      return "ok";
    case PerceptionStatus::kEmptyCloud:
      return "empty_cloud";
    case PerceptionStatus::kNoTablePlane:
      return "no_table_plane";
    case PerceptionStatus::kNoTargetCluster:
      return "no_target_cluster";
    case PerceptionStatus::kTargetTooSmall:
      return "target_too_small";
    case PerceptionStatus::kNoCandidateClass:
      return "no_candidate_class";
  }
  return "unknown";
}

}  // namespace vantage::planner
