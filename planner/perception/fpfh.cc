#include "planner/perception/fpfh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/point_grid.h"

namespace vantage::planner::perception {

bool PairFeatures(const Eigen::Vector3d& p1, const Eigen::Vector3d& n1, const Eigen::Vector3d& p2,
                  const Eigen::Vector3d& n2, double* theta, double* alpha, double* phi) {
  Eigen::Vector3d d = p2 - p1;
  const double len = d.norm();
  if (len < 1e-12) return false;
  d /= len;
  Eigen::Vector3d u = n1, t = n2;
  double f3 = n1.dot(d);
  // The source is the point whose normal makes the smaller angle with the line.
  if (std::acos(std::clamp(std::abs(n1.dot(d)), 0.0, 1.0)) >
      std::acos(std::clamp(std::abs(n2.dot(d)), 0.0, 1.0))) {
    u = n2;
    t = n1;
    d = -d;
    f3 = u.dot(d);
  }
  Eigen::Vector3d v = d.cross(u);
  const double v_norm = v.norm();
  if (v_norm < 1e-12) return false;
  v /= v_norm;
  const Eigen::Vector3d w = u.cross(v);
  *alpha = v.dot(t);
  *phi = f3;
  *theta = std::atan2(w.dot(t), u.dot(t));
  return true;
}

namespace {

int Bin(double value, double lo, double hi) {
  const int b = static_cast<int>(std::floor(kFpfhBins * (value - lo) / (hi - lo)));
  return std::clamp(b, 0, kFpfhBins - 1);
}

void NormalizeParts(Fpfh* h) {
  for (int part = 0; part < 3; ++part) {
    const float sum = h->segment<kFpfhBins>(part * kFpfhBins).sum();
    if (sum > 0.0f) h->segment<kFpfhBins>(part * kFpfhBins) *= 100.0f / sum;
  }
}

}  // namespace

std::vector<Fpfh> ComputeFpfh(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<Eigen::Vector3d>& normals, double radius_m) {
  const std::size_t n = points.size();
  std::vector<Fpfh> spfh(n, Fpfh::Zero());
  std::vector<Fpfh> out(n, Fpfh::Zero());
  if (n == 0) return out;
  const common::PointGrid grid(points, radius_m);
  std::vector<std::vector<std::pair<int, float>>> neighbours(n);
  for (std::size_t i = 0; i < n; ++i) {
    grid.ForEachWithin(points[i], radius_m, [&](int j, double d2) {
      if (j == static_cast<int>(i) || d2 <= 0.0) return;
      neighbours[i].emplace_back(j, static_cast<float>(std::sqrt(d2)));
      double theta = 0, alpha = 0, phi = 0;
      if (!PairFeatures(points[i], normals[i], points[j], normals[j], &theta, &alpha, &phi)) {
        return;
      }
      spfh[i](Bin(theta, -std::numbers::pi, std::numbers::pi)) += 1.0f;
      spfh[i](kFpfhBins + Bin(alpha, -1.0, 1.0)) += 1.0f;
      spfh[i](2 * kFpfhBins + Bin(phi, -1.0, 1.0)) += 1.0f;
    });
    NormalizeParts(&spfh[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (neighbours[i].empty()) continue;
    Fpfh sum = Fpfh::Zero();
    for (const auto& [j, dist] : neighbours[i]) sum += spfh[j] / dist;
    out[i] = spfh[i] + sum / static_cast<float>(neighbours[i].size());
    NormalizeParts(&out[i]);
  }
  return out;
}

}  // namespace vantage::planner::perception
