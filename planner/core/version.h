#pragma once
/// @file
/// Versions of the libraries the planner links, as compiled in.

#include <string>

namespace vantage::planner {

/// PCL's version, e.g. "1.13.0".
std::string PclVersion();
/// Eigen's version, e.g. "3.4.0".
std::string EigenVersion();

}  // namespace vantage::planner
