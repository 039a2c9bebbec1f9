// Laser cloud PCD I/O: the only sim file that includes PCL's I/O headers (they compile slowly).

#include "sim/laser/pcd_io.h"

#define PCL_NO_PRECOMPILE
#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "planner/core/pcd_check.h"

namespace vantage::sim::pcd {

// x y z, the sensor origin and the ground-truth label of one laser return.
struct LaserPoint {
  PCL_ADD_POINT4D;
  float vp_x;
  float vp_y;
  float vp_z;
  std::uint32_t label;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace vantage::sim::pcd

POINT_CLOUD_REGISTER_POINT_STRUCT(vantage::sim::pcd::LaserPoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, vp_x, vp_x)(
                                      float, vp_y, vp_y)(float, vp_z, vp_z)(std::uint32_t, label,
                                                                            label))

namespace vantage::sim {

void WriteLabeledPcd(const std::filesystem::path& path, const planner::Scan& scan,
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
  const std::filesystem::path tmp = path.string() + ".tmp";
  pcl::PCDWriter writer;
  int status = -1;
  try {
    // PCL refuses to write an empty cloud in binary; the ASCII form of no points is valid PCD.
    status = cloud.empty() ? writer.writeASCII(tmp.string(), cloud)
                           : writer.writeBinary(tmp.string(), cloud);
  } catch (const std::exception&) {  // PCL throws pcl::IOException when it cannot open
    status = -1;
  }
  if (status != 0) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path.string() + " (PCD writer failed)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path.string() + " (rename failed)");
  }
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
  pcl::fromPCLPointCloud2(blob, cloud);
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

}  // namespace vantage::sim
