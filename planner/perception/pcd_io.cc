// PCD I/O: the only planner file besides the template-cloud reader that includes PCL's I/O
// headers (they compile slowly).

#include "planner/perception/pcd_io.h"

#define PCL_NO_PRECOMPILE
#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "planner/core/pcd_check.h"
#include "planner/perception/pcd_write.h"

namespace vantage::planner::pcd {

// x y z, the sensor origin and the label of one laser return.
struct LaserPoint {
  PCL_ADD_POINT4D;
  float vp_x;
  float vp_y;
  float vp_z;
  std::uint32_t label;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace vantage::planner::pcd

POINT_CLOUD_REGISTER_POINT_STRUCT(vantage::planner::pcd::LaserPoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, vp_x, vp_x)(
                                      float, vp_y, vp_y)(float, vp_z, vp_z)(std::uint32_t, label,
                                                                            label))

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
  // PCL's conversion takes &data[0] even of no data (undefined behaviour): no points, no call.
  if (!blob.data.empty()) pcl::fromPCLPointCloud2(blob, cloud);
  std::vector<Eigen::Vector3d> out;
  out.reserve(cloud.size());
  for (const auto& p : cloud) out.emplace_back(p.x, p.y, p.z);
  return out;
}

void WriteLabeledPcd(const std::filesystem::path& path, const Scan& scan,
                     const std::vector<int>& label) {
  if (scan.p_W.size() != scan.origin_W.size() || scan.p_W.size() != label.size()) {
    throw std::invalid_argument("WriteLabeledPcd: points, origins and labels differ in number");
  }
  pcl::PointCloud<pcd::LaserPoint> cloud;
  cloud.resize(scan.p_W.size());
  for (std::size_t i = 0; i < scan.p_W.size(); ++i) {
    pcd::LaserPoint q{};  // value-initialised: padding bytes are zero, so output is repeatable
    q.x = static_cast<float>(scan.p_W[i].x());
    q.y = static_cast<float>(scan.p_W[i].y());
    q.z = static_cast<float>(scan.p_W[i].z());
    q.data[3] = 1.0F;
    q.vp_x = static_cast<float>(scan.origin_W[i].x());
    q.vp_y = static_cast<float>(scan.origin_W[i].y());
    q.vp_z = static_cast<float>(scan.origin_W[i].z());
    q.label = static_cast<std::uint32_t>(label[i]);
    cloud[i] = q;
  }
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  cloud.is_dense = true;
  const std::filesystem::path parent =
      path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (!std::filesystem::is_directory(parent)) {
    throw std::runtime_error(
        "cannot write " + path.string() + ": " + parent.string() +
        (std::filesystem::exists(parent) ? " is not a directory" : " does not exist"));
  }
  // PCL's writer opens a path it is given, following a symlink there: the bytes are built here
  // and written through a random O_EXCL temporary instead (same file as PCL writes).
  WritePcdAtomically(path, cloud);
}

LabeledCloud ReadLabeledPcd(const std::filesystem::path& path) {
  const std::string name = path.string();
  // PCL trusts the header (garbage crashed it): check it, and the sizes against the file, first.
  CheckPcdFile(path, {{"x", 'F', 4},
                      {"y", 'F', 4},
                      {"z", 'F', 4},
                      {"vp_x", 'F', 4},
                      {"vp_y", 'F', 4},
                      {"vp_z", 'F', 4},
                      {"label", 'U', 4}});
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  if (reader.read(name, blob) != 0) throw std::runtime_error(name + ": cannot read as PCD");
  for (const char* field : {"x", "y", "z", "vp_x", "vp_y", "vp_z", "label"}) {
    bool found = false;
    for (const pcl::PCLPointField& f : blob.fields) found = found || f.name == field;
    if (!found) throw std::runtime_error(name + ": PCD field '" + field + "' missing");
  }
  pcl::PointCloud<pcd::LaserPoint> cloud;
  // PCL's conversion takes &data[0] even of no data (undefined behaviour): no points, no call.
  if (!blob.data.empty()) pcl::fromPCLPointCloud2(blob, cloud);
  LabeledCloud out;
  out.p_W.reserve(cloud.size());
  out.origin_W.reserve(cloud.size());
  out.label.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcd::LaserPoint& q = cloud[i];
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) ||
        !std::isfinite(q.vp_x) || !std::isfinite(q.vp_y) || !std::isfinite(q.vp_z)) {
      throw std::runtime_error(name + ": point " + std::to_string(i) +
                               " has a non-finite coordinate or sensor origin (a laser cloud "
                               "holds only hits)");
    }
    out.p_W.emplace_back(q.x, q.y, q.z);
    out.origin_W.emplace_back(q.vp_x, q.vp_y, q.vp_z);
    out.label.push_back(static_cast<int>(q.label));
  }
  return out;
}

}  // namespace vantage::planner
