#pragma once
/// @file
/// The observation a hypothesis predicts from a sensor position (paper V-E, Algorithm 1 line 31):
/// which of its template points the laser would hit. A point is predicted visible when it faces
/// the sensor (incidence ≤ max_incidence_rad), is not hidden by the hypothesis' own surface
/// (a z-buffer of the template points splatted from the sensor) and the segment from it to the
/// sensor misses every obstacle primitive (virtual occlusion).

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "common/point_grid.h"
#include "planner/core/hypothesis.h"
#include "planner/core/primitive.h"
#include "planner/decision/params.h"

namespace vantage::planner {

/// What the decision step keeps of a hypothesis independently of any view.
struct HypothesisGeometry {
  common::PointGrid grid;  ///< over cloud_W, cell = max_correspondence_m / 3
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();  ///< centre of the bounding box
  double radius_m = 0.0;                               ///< bounding-sphere radius about center_W
  double spacing_m = 0.0;     ///< median distance between neighbouring template points
  double splat_m = 0.0;       ///< z-buffer cell size at the object's distance
  Eigen::AlignedBox3d box_W;  ///< axis-aligned bounds of cloud_W
};

/// `spacing_m` > 0 takes the point spacing as known (a rigid copy of a hypothesis whose
/// geometry was built has the same) instead of measuring it.
HypothesisGeometry MakeHypothesisGeometry(const Hypothesis& hypothesis, const BeliefParams& params,
                                          double spacing_m = 0.0);

/// A depth image of a hypothesis' template points as seen from `sensor_W`, on a gnomonic grid
/// around the direction to its centre. `splat` holds, per cell, the nearest range of any point
/// whose 3×3 neighbourhood covers it (for self-occlusion); `solid` the largest splat range over
/// the cell's 5×5 neighbourhood (for the free-space prior: the silhouette is eroded by a cell
/// beyond the splat's growth, so rays grazing the object are not counted as passing through).
class DepthImage {
 public:
  DepthImage(const Hypothesis& hypothesis, const HypothesisGeometry& geometry,
             const Eigen::Vector3d& sensor_W);
  /// False when the sensor is inside (or almost inside) the hypothesis' bounding sphere.
  bool valid() const { return valid_; }
  /// Cell of `p_W` or −1 when it projects outside the image or behind the sensor.
  int CellOf(const Eigen::Vector3d& p_W) const;
  /// CellOf(hypothesis.cloud_W[i]) of the hypothesis the image was built from, kept from the
  /// splatting (−1 for an invalid image).
  int PointCell(size_t i) const { return i < point_cell_.size() ? point_cell_[i] : -1; }
  float splat(int cell) const { return splat_[cell]; }
  float solid(int cell) const;
  /// The image's optical axis (towards the hypothesis' centre) and the largest angle from it
  /// of any direction that projects into the image (its corners); valid() images only.
  const Eigen::Vector3d& axis() const { return u_; }
  double MaxAngleRad() const;
  /// Width of one cell, m, at range `range_m`.
  double CellWidthAt(double range_m) const { return cell_tan_ * range_m; }

 private:
  bool valid_ = false;
  Eigen::Vector3d sensor_W_, u_, e1_, e2_;
  double half_ = 0.0, cell_tan_ = 1.0, inv_cell_tan_ = 1.0;
  int n_ = 0;
  std::vector<float> splat_;
  std::vector<std::int32_t> point_cell_;
};

/// Points bucketed by their direction from one sensor position (1° azimuth × elevation bins),
/// so the points within a cone about some axis are found without visiting all the others.
/// Non-finite points are left out.
class DirectionIndex {
 public:
  DirectionIndex(const Eigen::Vector3d& sensor_W,
                 const std::vector<const std::vector<Eigen::Vector3d>*>& sets);
  /// Calls visit(point) for every point whose direction from the sensor lies within
  /// `half_angle_rad` of `axis` (and for some a little beyond: a superset, never fewer).
  template <typename Visit>
  void ForEachNear(const Eigen::Vector3d& axis, double half_angle_rad, Visit&& visit) const {
    int el0 = 0, el1 = 0;
    std::vector<std::pair<int, int>> spans;
    Window(axis, half_angle_rad, el0, el1, spans);
    for (int e = el0; e <= el1; ++e) {
      for (const auto& [a0, a1] : spans) {
        const size_t first = static_cast<size_t>(e) * kAzimuthBins + a0;
        const size_t last = static_cast<size_t>(e) * kAzimuthBins + a1;
        for (std::int32_t i = start_[first]; i < start_[last + 1]; ++i) visit(points_[i]);
      }
    }
  }
  size_t size() const { return points_.size(); }

 private:
  static constexpr int kAzimuthBins = 360;
  static constexpr int kElevationBins = 180;
  int Bin(const Eigen::Vector3d& v) const;
  /// Elevation bins [el0, el1] and, per bin, azimuth bin spans [a0, a1] (wrapping split in two).
  void Window(const Eigen::Vector3d& axis, double half_angle_rad, int& el0, int& el1,
              std::vector<std::pair<int, int>>& spans) const;
  Eigen::Vector3d sensor_W_;
  std::vector<std::int32_t> start_;  ///< CSR over bins (elevation-major)
  std::vector<Eigen::Vector3d> points_;
};

/// Precomputed bounds that let ray tests skip primitives a segment cannot reach.
struct PrimitiveSet {
  std::vector<ObstaclePrimitive> primitives;
  std::vector<Eigen::Vector3d> bound_center_W;
  std::vector<double> bound_radius_m;  ///< +inf when no bound is known
  explicit PrimitiveSet(const std::vector<ObstaclePrimitive>& primitives);
  /// Whether the segment from `from_W` to `to_W` touches any primitive.
  bool Blocks(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const;
};

/// Mask over hypothesis.cloud_W: 1 where the point is predicted visible from `sensor_W`.
/// Writes the number of visible points to `*count` when not null.
std::vector<std::uint8_t> PredictVisible(const Hypothesis& hypothesis,
                                         const HypothesisGeometry& geometry,
                                         const Eigen::Vector3d& sensor_W,
                                         const PrimitiveSet& primitives, const BeliefParams& params,
                                         int* count = nullptr);
/// The same, with the hypothesis' depth image from `sensor_W` already built (from this
/// hypothesis: its point cells are used).
std::vector<std::uint8_t> PredictVisible(const Hypothesis& hypothesis, const DepthImage& image,
                                         const Eigen::Vector3d& sensor_W,
                                         const PrimitiveSet& primitives, const BeliefParams& params,
                                         int* count = nullptr);

}  // namespace vantage::planner
