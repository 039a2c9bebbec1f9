#pragma once
/// @file
/// Point clouds as PCD files (PCL I/O), the one place that reads and writes them:
/// - any PCL point layout with x, y, z fields (organised or not, with or without colour), read
///   as points; non-finite points are kept: perception drops and counts them;
/// - laser clouds with per point x y z (m, W), the sensor origin vp_x vp_y vp_z (m, W) and an
///   integer `label` (the simulator writes the id of the body the ray hit: ground truth for
///   scoring and viewing, never read by perception). Binary PCD; `pcl_viewer` opens it. The
///   PCD VIEWPOINT header is left at the identity: origins vary per scan line, so they live in
///   the per-point fields.

#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "planner/core/scan.h"

namespace vantage::planner {

/// The x, y, z of every point in the file, in the file's frame, m.
/// @throws std::runtime_error naming the file when it is missing, unreadable or has no x/y/z.
std::vector<Eigen::Vector3d> LoadPcdPoints(const std::filesystem::path& path);

/// A labelled cloud as read back from a PCD file. Invariant: the three vectors have equal size.
struct LabeledCloud {
  std::vector<Eigen::Vector3d> p_W;       ///< m, in W (stored as float: ~1e-7 m rounding)
  std::vector<Eigen::Vector3d> origin_W;  ///< m, in W
  std::vector<int> label;                 ///< per point (the simulator: body id of the hit body)
};

/// Writes the scan's points with their origins and labels (`label[i]` for point i) to `path`
/// atomically (a temporary in the same directory, then rename).
/// @throws std::invalid_argument if the sizes differ; std::runtime_error naming the path when it
/// cannot be written.
void WriteLabeledPcd(const std::filesystem::path& path, const Scan& scan,
                     const std::vector<int>& label);

/// Reads a file written by WriteLabeledPcd (or any PCD with x y z vp_x vp_y vp_z label).
/// @throws std::runtime_error naming the file and the missing field or the read failure.
LabeledCloud ReadLabeledPcd(const std::filesystem::path& path);

}  // namespace vantage::planner
