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

#include "planner/objects/object_database.h"
#include "planner/perception/pcd_write.h"

namespace vantage::planner {

TemplateCloud ReadTemplateCloud(const std::filesystem::path& pcd_file) {
  const std::string name = pcd_file.string();
  if (!std::filesystem::is_regular_file(pcd_file)) {
    throw std::runtime_error(name + ": file not found");
  }
  // PCL's reader trusts its input (it crashes on some garbage), so check the header first:
  // every PCD header names its fields and its points before a DATA line.
  {
    std::ifstream in(pcd_file, std::ios::binary);
    std::string line;
    bool fields = false, points = false, data = false;
    for (int i = 0; i < 64 && !data && std::getline(in, line); ++i) {
      if (line.empty() || line[0] == '#') continue;
      const std::string key = line.substr(0, line.find(' '));
      fields = fields || key == "FIELDS";
      points = points || key == "POINTS";
      data = key == "DATA";
      static const char* const kKeys[] = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                          "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
      if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
        throw std::runtime_error(name + ": not a PCD file (unexpected header line '" +
                                 line.substr(0, 40) + "')");
      }
    }
    if (!fields || !points || !data) {
      throw std::runtime_error(name + ": not a PCD file (no FIELDS, POINTS and DATA header)");
    }
  }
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
  // PCL's conversion takes &data[0] even of no data (undefined behaviour): no points, no call.
  if (!blob.data.empty()) pcl::fromPCLPointCloud2(blob, points);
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
  // Not PCL's writer, which opens `pcd_file.tmp` following a symlink there: the same bytes
  // through a random O_EXCL temporary.
  WritePcdAtomically(pcd_file, points);
}

}  // namespace vantage::planner
