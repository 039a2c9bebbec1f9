#include "planner/core/version.h"

#include <pcl/pcl_config.h>
#include <Eigen/Core>

namespace vantage::planner {

std::string PclVersion() { return PCL_VERSION_PRETTY; }

std::string EigenVersion() {
  return std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION);
}

}  // namespace vantage::planner
