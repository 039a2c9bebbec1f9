// Template cloud PCD I/O: the only object-database file that includes PCL headers (they compile
// slowly).

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "planner/core/pcd_check.h"
#include "planner/objects/object_database.h"

namespace vantage::planner {

TemplateCloud ReadTemplateCloud(const std::filesystem::path& pcd_file) {
  const std::string name = pcd_file.string();
  // PCL trusts the header (garbage crashed it): check it, and the sizes against the file, first.
  CheckPcdFile(pcd_file, {{"x", 'F', 4},
                          {"y", 'F', 4},
                          {"z", 'F', 4},
                          {"normal_x", 'F', 4},
                          {"normal_y", 'F', 4},
                          {"normal_z", 'F', 4},
                          {"label", 'U', 4}});
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  if (reader.read(name, blob) != 0) {
    throw std::runtime_error(name + ": cannot read as PCD");
  }
  for (const char* field : {"x", "y", "z", "normal_x", "normal_y", "normal_z", "label"}) {
    bool found = false;
    for (const pcl::PCLPointField& f : blob.fields) found = found || f.name == field;
    if (!found) throw std::runtime_error(name + ": PCD field '" + field + "' missing");
  }
  pcl::PointCloud<pcl::PointXYZLNormal> points;
  pcl::fromPCLPointCloud2(blob, points);
  if (points.empty()) throw std::runtime_error(name + ": the cloud holds no points");

  TemplateCloud cloud;
  cloud.p_O.reserve(points.size());
  cloud.n_O.reserve(points.size());
  cloud.label.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const pcl::PointXYZLNormal& q = points[i];
    const Eigen::Vector3d p(q.x, q.y, q.z);
    const Eigen::Vector3d n(q.normal_x, q.normal_y, q.normal_z);
    if (!p.allFinite() || !n.allFinite() || n.norm() < 0.5) {
      throw std::runtime_error(name + ": point " + std::to_string(i) +
                               " has a non-finite coordinate or a normal that is not unit");
    }
    cloud.p_O.push_back(p);
    cloud.n_O.push_back(n.normalized());
    cloud.label.push_back(static_cast<int>(q.label));
  }
  return cloud;
}

void WriteTemplateCloud(const TemplateCloud& cloud, const std::filesystem::path& pcd_file) {
  if (cloud.p_O.size() != cloud.n_O.size() || cloud.p_O.size() != cloud.label.size()) {
    throw std::runtime_error("template cloud for " + pcd_file.string() +
                             ": points, normals and labels differ in number");
  }
  pcl::PointCloud<pcl::PointXYZLNormal> points;
  points.resize(cloud.p_O.size());
  for (std::size_t i = 0; i < cloud.p_O.size(); ++i) {
    pcl::PointXYZLNormal q;  // value-initialised: padding bytes are zero
    q.x = static_cast<float>(cloud.p_O[i].x());
    q.y = static_cast<float>(cloud.p_O[i].y());
    q.z = static_cast<float>(cloud.p_O[i].z());
    q.normal_x = static_cast<float>(cloud.n_O[i].x());
    q.normal_y = static_cast<float>(cloud.n_O[i].y());
    q.normal_z = static_cast<float>(cloud.n_O[i].z());
    q.curvature = 0.0F;
    q.label = static_cast<std::uint32_t>(cloud.label[i]);
    points[i] = q;
  }
  points.width = static_cast<std::uint32_t>(points.size());
  points.height = 1;
  points.is_dense = true;
  const std::filesystem::path tmp = pcd_file.string() + ".tmp";
  pcl::PCDWriter writer;
  if (writer.writeBinary(tmp.string(), points) != 0) {
    throw std::runtime_error(pcd_file.string() + ": cannot write PCD");
  }
  std::filesystem::rename(tmp, pcd_file);
}

}  // namespace vantage::planner
