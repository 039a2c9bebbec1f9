#pragma once
/// @file
/// PCD files written safely: the bytes PCL's writer would produce, built in memory and written
/// with WriteFileAtomically (a random O_EXCL temporary, fsync, rename), never through PCL's own
/// open of a path (which follows a symlink planted where it writes). Include only where PCL's
/// I/O headers are included already (they compile slowly).

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "common/atomic_file.h"

namespace vantage::planner {

/// The file pcl::PCDWriter::writeBinary writes for `cloud` (header, "DATA binary", then each
/// point's fields packed without padding), or for an empty cloud, which PCL refuses to write in
/// binary, the one pcl::PCDWriter::writeASCII writes (header and "DATA ascii", no points).
template <typename PointT>
std::string PcdFileBytes(const pcl::PointCloud<PointT>& cloud) {
  std::string bytes = pcl::PCDWriter::generateHeader<PointT>(cloud);
  if (cloud.empty()) return bytes + "DATA ascii\n";
  bytes += "DATA binary\n";
  std::vector<pcl::PCLPointField> fields;
  std::size_t point_size = 0;
  for (const pcl::PCLPointField& field : pcl::getFields<PointT>()) {
    if (field.name == "_") continue;  // padding
    fields.push_back(field);
    point_size += field.count * pcl::getFieldSize(field.datatype);
  }
  const std::size_t header_size = bytes.size();
  bytes.resize(header_size + cloud.size() * point_size);
  char* out = bytes.data() + header_size;
  for (const PointT& point : cloud) {
    for (const pcl::PCLPointField& field : fields) {
      const std::size_t size = field.count * pcl::getFieldSize(field.datatype);
      std::memcpy(out, reinterpret_cast<const char*>(&point) + field.offset, size);
      out += size;
    }
  }
  return bytes;
}

/// Writes PcdFileBytes(cloud) to `path` atomically. @throws std::runtime_error naming the path.
template <typename PointT>
void WritePcdAtomically(const std::filesystem::path& path, const pcl::PointCloud<PointT>& cloud) {
  common::WriteFileAtomically(path, PcdFileBytes(cloud));
}

}  // namespace vantage::planner
