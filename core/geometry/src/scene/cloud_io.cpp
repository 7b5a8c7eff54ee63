#include "gopla/geometry/cloud_io.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include "scene/cloud_pcl2.hpp"
#include "gopla/kernel/error.hpp"
#include "scene/pcd_header.hpp"

namespace gopla::geometry {
namespace {

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

void write_point_cloud(const PointCloud& cloud, const std::filesystem::path& file, CloudEncoding encoding) {
  const std::string ext = lower_extension(file);
  if (ext != ".pcd" && ext != ".ply") {
    throw InputError(file.string() + ": unknown point cloud format '" + ext + "' (use .pcd or .ply)");
  }
  const pcl::PCLPointCloud2 data = detail::to_pcl2(cloud);
  const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int rc = 0;
  try {
    if (ext == ".pcd") {
      pcl::PCDWriter writer;
      switch (encoding) {
        case CloudEncoding::Ascii:
          rc = writer.writeASCII(file.string(), data, origin, orientation, 9);
          break;
        case CloudEncoding::Binary:
          rc = writer.writeBinary(file.string(), data, origin, orientation);
          break;
        case CloudEncoding::BinaryCompressed:
          rc = writer.writeBinaryCompressed(file.string(), data, origin, orientation);
          break;
      }
    } else {
      pcl::PLYWriter writer;
      // No camera element: MeshLab and CloudCompare expect only vertices.
      rc = writer.write(file.string(), data, origin, orientation, encoding != CloudEncoding::Ascii, false);
    }
  } catch (const std::exception& e) {
    throw Error(file.string() + ": cannot write the point cloud: " + e.what());
  }
  if (rc != 0)
    throw Error(file.string() + ": cannot write the point cloud (PCL error " + std::to_string(rc) + ")");
}

namespace detail {

void read_pcl2(const std::string& file, pcl::PCLPointCloud2& cloud, Eigen::Vector4f& origin,
               Eigen::Quaternionf& orientation) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file + ": no such file");
  const std::string ext = lower_extension(file);
  int rc = 0;
  try {
    int version = 0;
    if (ext == ".pcd") {
      check_pcd_header(file);
      pcl::PCDReader reader;
      int data_type = 0;
      unsigned int data_index = 0;
      rc = reader.readHeader(file, cloud, origin, orientation, version, data_type, data_index);
      if (rc == 0 && (cloud.fields.empty() || cloud.point_step == 0)) {
        throw InputError(file + ": not a PCD file (no FIELDS in the header)");
      }
      if (rc == 0) rc = reader.read(file, cloud, origin, orientation, version);
    } else if (ext == ".ply") {
      pcl::PLYReader reader;
      rc = reader.read(file, cloud, origin, orientation, version);
    } else {
      throw InputError(file + ": unknown point cloud format '" + ext + "' (use .pcd or .ply)");
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file + ": not a readable " + ext.substr(1) + " file: " + e.what());
  }
  if (rc < 0) {
    throw InputError(file + ": not a readable " + ext.substr(1) + " file (PCL error " + std::to_string(rc) +
                     ")");
  }
}

}  // namespace detail

PointCloud read_point_cloud(const std::filesystem::path& file) {
  pcl::PCLPointCloud2 data;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  detail::read_pcl2(file.string(), data, origin, orientation);
  return detail::from_pcl2(data, file.string(), false);
}

}  // namespace gopla::geometry
