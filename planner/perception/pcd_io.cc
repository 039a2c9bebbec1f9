#include "planner/perception/pcd_io.h"

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <stdexcept>

#include "planner/core/pcd_check.h"

namespace vantage::planner {

std::vector<Eigen::Vector3d> LoadPcdPoints(const std::filesystem::path& path) {
  // PCL trusts the header (garbage crashed it): check it, and the sizes against the file, first.
  CheckPcdFile(path, {{"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}});
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  if (reader.read(path.string(), blob) < 0) {
    throw std::runtime_error(path.string() + ": not a readable PCD file");
  }
  bool has_x = false, has_y = false, has_z = false;
  for (const auto& f : blob.fields) {
    has_x |= f.name == "x";
    has_y |= f.name == "y";
    has_z |= f.name == "z";
  }
  if (!has_x || !has_y || !has_z) {
    throw std::runtime_error(path.string() + ": field 'x', 'y' or 'z' is missing");
  }
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  std::vector<Eigen::Vector3d> out;
  out.reserve(cloud.size());
  for (const auto& p : cloud) out.emplace_back(p.x, p.y, p.z);
  return out;
}

}  // namespace vantage::planner
