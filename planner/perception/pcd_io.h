#pragma once
/// @file
/// Reading point clouds from PCD files (any PCL point layout with x, y, z fields: organised or
/// not, with or without colour). Non-finite points are kept: perception drops and counts them.

#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace vantage::planner {

/// The x, y, z of every point in the file, in the file's frame, m.
/// @throws std::runtime_error naming the file when it is missing, unreadable or has no x/y/z.
std::vector<Eigen::Vector3d> LoadPcdPoints(const std::filesystem::path& path);

}  // namespace vantage::planner
