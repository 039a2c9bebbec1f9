#include "planner/decision/prediction.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vantage::planner {
namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();
constexpr int kMaxImageCells = 256;  // per side

}  // namespace

HypothesisGeometry MakeHypothesisGeometry(const Hypothesis& hypothesis, const BeliefParams& params,
                                          double spacing_m) {
  HypothesisGeometry g;
  const auto& cloud = hypothesis.cloud_W;
  // Cells of a third of the correspondence radius: a query usually touches 27 small cells.
  g.grid = common::PointGrid(cloud, std::max(params.max_correspondence_m / 3.0, 1e-4),
                             common::kManyQueries);
  g.box_W.setEmpty();
  for (const auto& p : cloud) g.box_W.extend(p);
  if (cloud.empty()) {
    g.splat_m = params.min_splat_m;
    return g;
  }
  g.center_W = g.box_W.center();
  for (const auto& p : cloud) g.radius_m = std::max(g.radius_m, (p - g.center_W).norm());
  if (spacing_m > 0.0) {
    g.spacing_m = spacing_m;
  } else {
    // Median nearest-neighbour spacing (the point itself is the first hit).
    std::vector<double> spacing;
    spacing.reserve(cloud.size());
    common::PointGrid::Hit hits[2];
    for (const auto& p : cloud) {
      if (g.grid.KNearest(p, params.max_correspondence_m, 2, hits) == 2)
        spacing.push_back(hits[1].distance_m);
    }
    if (!spacing.empty()) {
      auto mid = spacing.begin() + static_cast<std::ptrdiff_t>(spacing.size() / 2);
      std::nth_element(spacing.begin(), mid, spacing.end());
      g.spacing_m = *mid;
    }
  }
  g.splat_m = std::max(params.min_splat_m, params.splat_spacing_factor * g.spacing_m);
  return g;
}

DepthImage::DepthImage(const Hypothesis& hypothesis, const HypothesisGeometry& geometry,
                       const Eigen::Vector3d& sensor_W)
    : sensor_W_(sensor_W) {
  const Eigen::Vector3d to_center = geometry.center_W - sensor_W;
  const double d_c = to_center.norm();
  const double radius = geometry.radius_m;
  if (hypothesis.cloud_W.empty() || !std::isfinite(d_c) || d_c <= 1.05 * radius || d_c <= 0.0) {
    return;
  }
  u_ = to_center / d_c;
  // A fixed orthonormal basis perpendicular to u (no dependence on anything but u).
  const Eigen::Vector3d helper =
      std::abs(u_.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  e1_ = u_.cross(helper).normalized();
  e2_ = u_.cross(e1_);
  cell_tan_ = geometry.splat_m / d_c;
  half_ = radius / std::sqrt(d_c * d_c - radius * radius) + 2.0 * cell_tan_;
  n_ = static_cast<int>(std::ceil(2.0 * half_ / cell_tan_));
  if (n_ > kMaxImageCells) {
    n_ = kMaxImageCells;
    cell_tan_ = 2.0 * half_ / n_;
  }
  inv_cell_tan_ = 1.0 / cell_tan_;
  splat_.assign(static_cast<size_t>(n_) * n_, kFar);
  point_cell_.assign(hypothesis.cloud_W.size(), -1);
  for (size_t i = 0; i < hypothesis.cloud_W.size(); ++i) {
    // The same arithmetic as CellOf, so point_cell_[i] is CellOf(cloud_W[i]).
    const Eigen::Vector3d v = hypothesis.cloud_W[i] - sensor_W_;
    const double z = v.dot(u_);
    if (!(z > 1e-9)) continue;
    const double fx = (v.dot(e1_) / z + half_) * inv_cell_tan_;
    const double fy = (v.dot(e2_) / z + half_) * inv_cell_tan_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < n_ && fy < n_)) continue;
    const int ix = static_cast<int>(fx);
    const int iy = static_cast<int>(fy);
    point_cell_[i] = iy * n_ + ix;
    const float range = static_cast<float>(v.norm());
    for (int y = std::max(iy - 1, 0); y <= std::min(iy + 1, n_ - 1); ++y) {
      for (int x = std::max(ix - 1, 0); x <= std::min(ix + 1, n_ - 1); ++x) {
        float& s = splat_[static_cast<size_t>(y) * n_ + x];
        s = std::min(s, range);
      }
    }
  }
  valid_ = true;
}

int DepthImage::CellOf(const Eigen::Vector3d& p_W) const {
  if (!valid_) return -1;
  const Eigen::Vector3d v = p_W - sensor_W_;
  const double z = v.dot(u_);
  if (!(z > 1e-9)) return -1;
  const double fx = (v.dot(e1_) / z + half_) * inv_cell_tan_;
  const double fy = (v.dot(e2_) / z + half_) * inv_cell_tan_;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < n_ && fy < n_)) return -1;
  return static_cast<int>(fy) * n_ + static_cast<int>(fx);
}

double DepthImage::MaxAngleRad() const { return std::atan(std::sqrt(2.0) * half_); }

namespace {
constexpr double kPiD = 3.14159265358979323846;
constexpr double kBinRad = kPiD / 180.0;
}  // namespace

DirectionIndex::DirectionIndex(const Eigen::Vector3d& sensor_W,
                               const std::vector<const std::vector<Eigen::Vector3d>*>& sets)
    : sensor_W_(sensor_W) {
  const size_t bins = static_cast<size_t>(kAzimuthBins) * kElevationBins;
  start_.assign(bins + 1, 0);
  std::vector<int> bin_of;
  std::vector<const Eigen::Vector3d*> kept;
  for (const auto* set : sets) {
    for (const auto& p : *set) {
      if (!p.allFinite()) continue;
      const int b = Bin(p - sensor_W_);
      if (b < 0) continue;
      kept.push_back(&p);
      bin_of.push_back(b);
      ++start_[b + 1];
    }
  }
  for (size_t b = 0; b < bins; ++b) start_[b + 1] += start_[b];
  std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
  points_.resize(kept.size());
  for (size_t i = 0; i < kept.size(); ++i) points_[fill[bin_of[i]]++] = *kept[i];
}

int DirectionIndex::Bin(const Eigen::Vector3d& v) const {
  if (!v.allFinite()) return -1;
  const double horizontal = std::hypot(v.x(), v.y());
  if (!(horizontal > 0.0 || v.z() != 0.0)) return -1;      // the sensor itself
  const double azimuth = std::atan2(v.y(), v.x());         // [−π, π]
  const double elevation = std::atan2(v.z(), horizontal);  // [−π/2, π/2]
  const int a =
      std::clamp(static_cast<int>(std::floor((azimuth + kPiD) / kBinRad)), 0, kAzimuthBins - 1);
  const int e = std::clamp(static_cast<int>(std::floor((elevation + 0.5 * kPiD) / kBinRad)), 0,
                           kElevationBins - 1);
  return e * kAzimuthBins + a;
}

void DirectionIndex::Window(const Eigen::Vector3d& axis, double half_angle_rad, int& el0, int& el1,
                            std::vector<std::pair<int, int>>& spans) const {
  spans.clear();
  const double horizontal = std::hypot(axis.x(), axis.y());
  const double elevation = std::atan2(axis.z(), horizontal);
  const double azimuth = std::atan2(axis.y(), axis.x());
  // One bin of slack on every side for rounding.
  const double alpha = std::max(half_angle_rad, 0.0) + kBinRad;
  el0 = std::clamp(static_cast<int>(std::floor((elevation - alpha + 0.5 * kPiD) / kBinRad)), 0,
                   kElevationBins - 1);
  el1 = std::clamp(static_cast<int>(std::floor((elevation + alpha + 0.5 * kPiD) / kBinRad)), 0,
                   kElevationBins - 1);
  // Directions within α of the axis differ from it in azimuth by at most
  // 2·asin(sin(α/2) / cos(|elevation| + α)): the whole circle near the poles.
  const double top = std::abs(elevation) + alpha;
  double spread = 2.0 * kPiD;
  if (top < 0.5 * kPiD) {
    const double s = std::sin(0.5 * alpha) / std::cos(top);
    if (s < 1.0) spread = 2.0 * std::asin(s) + kBinRad;
  }
  if (spread >= kPiD) {
    spans.emplace_back(0, kAzimuthBins - 1);
    return;
  }
  const int a0 = static_cast<int>(std::floor((azimuth - spread + kPiD) / kBinRad));
  const int a1 = static_cast<int>(std::floor((azimuth + spread + kPiD) / kBinRad));
  if (a0 < 0) {
    spans.emplace_back(a0 + kAzimuthBins, kAzimuthBins - 1);
    spans.emplace_back(0, std::min(a1, kAzimuthBins - 1));
  } else if (a1 >= kAzimuthBins) {
    spans.emplace_back(a0, kAzimuthBins - 1);
    spans.emplace_back(0, a1 - kAzimuthBins);
  } else {
    spans.emplace_back(a0, a1);
  }
}

float DepthImage::solid(int cell) const {
  const int x = cell % n_;
  const int y = cell / n_;
  if (x < 2 || y < 2 || x >= n_ - 2 || y >= n_ - 2) return kFar;
  float depth = 0.0f;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) depth = std::max(depth, splat_[cell + dy * n_ + dx]);
  }
  return depth;
}

PrimitiveSet::PrimitiveSet(const std::vector<ObstaclePrimitive>& prims) : primitives(prims) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (const auto& p : primitives) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double r = kInf;
    switch (p.kind) {
      case ObstaclePrimitive::Kind::kSphere:
        c = p.center_W;
        r = p.radius_m;
        break;
      case ObstaclePrimitive::Kind::kCylinder: {
        const Eigen::Vector3d axis = p.axis_W.normalized();
        if (std::abs(axis.z()) > 1.0 - 1e-12) {
          const double z_mid = 0.5 * (p.z_min_m + p.z_max_m);
          c = p.center_W + (z_mid - p.center_W.z()) / axis.z() * axis;
          const double half_h = 0.5 * (p.z_max_m - p.z_min_m);
          r = std::sqrt(p.radius_m * p.radius_m + half_h * half_h);
        }
        break;
      }
      case ObstaclePrimitive::Kind::kBox:
        c = p.X_WB.translation();
        r = p.half_extents_m.norm();
        break;
    }
    if (!std::isfinite(r) || !c.allFinite()) r = kInf;
    bound_center_W.push_back(c);
    bound_radius_m.push_back(r * (1.0 + 1e-9) + 1e-9);
  }
}

bool PrimitiveSet::Blocks(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const {
  const Eigen::Vector3d d = to_W - from_W;
  const double dd = d.squaredNorm();
  for (size_t i = 0; i < primitives.size(); ++i) {
    const double r = bound_radius_m[i];
    if (std::isfinite(r)) {
      // Distance from the bound's centre to the segment.
      const Eigen::Vector3d w = bound_center_W[i] - from_W;
      const double t = dd > 0.0 ? std::clamp(w.dot(d) / dd, 0.0, 1.0) : 0.0;
      if ((w - t * d).squaredNorm() > r * r) continue;
    }
    if (IntersectRay(primitives[i], from_W, d, 1.0)) return true;
  }
  return false;
}

std::vector<std::uint8_t> PredictVisible(const Hypothesis& hypothesis,
                                         const HypothesisGeometry& geometry,
                                         const Eigen::Vector3d& sensor_W,
                                         const PrimitiveSet& primitives, const BeliefParams& params,
                                         int* count) {
  return PredictVisible(hypothesis, DepthImage(hypothesis, geometry, sensor_W), sensor_W,
                        primitives, params, count);
}

std::vector<std::uint8_t> PredictVisible(const Hypothesis& hypothesis, const DepthImage& image,
                                         const Eigen::Vector3d& sensor_W,
                                         const PrimitiveSet& primitives, const BeliefParams& params,
                                         int* count) {
  const auto& cloud = hypothesis.cloud_W;
  const auto& normals = hypothesis.normals_W;
  std::vector<std::uint8_t> mask(cloud.size(), 0);
  const double cos_max = std::cos(params.max_incidence_rad);
  int visible = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d to_sensor = sensor_W - cloud[i];
    const double range = to_sensor.norm();
    if (!(range > 0.0)) continue;
    const Eigen::Vector3d dir = to_sensor / range;
    const double cos_inc = i < normals.size() ? normals[i].dot(dir) : 1.0;
    if (!(cos_inc >= cos_max) || cos_inc <= 0.0) continue;
    if (image.valid()) {
      const int cell = image.PointCell(i);
      if (cell >= 0) {
        const double tan_inc = std::sqrt(std::max(1.0 - cos_inc * cos_inc, 0.0)) / cos_inc;
        const double tolerance =
            params.depth_tolerance_m + 2.0 * image.CellWidthAt(range) * tan_inc;
        if (range > image.splat(cell) + tolerance) continue;
      }
    }
    const double offset = std::min(params.occlusion_start_offset_m, 0.5 * range);
    if (primitives.Blocks(cloud[i] + offset * dir, sensor_W)) continue;
    mask[i] = 1;
    ++visible;
  }
  if (count != nullptr) *count = visible;
  return mask;
}

}  // namespace vantage::planner
