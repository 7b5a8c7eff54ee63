// Private: PointCloud <-> pcl::PCLPointCloud2 (the field-generic cloud that
// PCL's PCD and PLY readers and writers use).
#pragma once

#include <string>

#include <Eigen/Geometry>

#include <pcl/PCLPointCloud2.h>

#include "gopla/types/point_cloud.hpp"

namespace gopla::geometry::detail {

// x y z (float), `rgb` (packed, float) when the cloud has colour, `label`
// (uint32) for instance ids, then one float field per named field.
// Throws InputError on a negative instance id or an unusable field name.
[[nodiscard]] pcl::PCLPointCloud2 to_pcl2(const PointCloud& cloud);

// Every point (row-major for organized clouds), non-finite ones included when
// `keep_invalid`, else dropped. rgb/rgba -> rgb, label -> instance, any other
// scalar field (any numeric type, first element) -> a named float field.
// Throws InputError naming `file` when x, y or z is missing.
[[nodiscard]] PointCloud from_pcl2(const pcl::PCLPointCloud2& cloud, const std::string& file,
                                   bool keep_invalid);

// Reads a PCD or PLY file (by extension) into `cloud`, with the sensor pose of
// its header. PCD headers are checked first: PCL 1.13 crashes on a file
// without fields. Throws InputError naming `file`.
void read_pcl2(const std::string& file, pcl::PCLPointCloud2& cloud, Eigen::Vector4f& origin,
               Eigen::Quaternionf& orientation);

}  // namespace gopla::geometry::detail
