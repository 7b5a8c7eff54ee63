// Point clouds with per-point values to and from PCD and PLY files, in the
// layouts PCL, Open3D, CloudCompare and MeshLab read (DESIGN §5).
#pragma once

#include <filesystem>

#include "gopla/types/point_cloud.hpp"

namespace gopla::geometry {

enum class CloudEncoding { Binary, Ascii, BinaryCompressed /* PCD only; PLY writes Binary */ };

// Writes x y z (float), colour (PCD: packed float `rgb`; PLY: uchar red green
// blue), instance ids as `label` (uint32, PCL's name: pcl::PointXYZRGBL reads
// it) and every named field as a float field of the same name. The format
// follows the extension (.pcd or .ply; binary PLY is little-endian). Throws
// InputError on an unknown extension or an unwritable field, Error when the
// file cannot be written.
void write_point_cloud(const PointCloud& cloud, const std::filesystem::path& file,
                       CloudEncoding encoding = CloudEncoding::Binary);

// Reads a PCD or PLY file (any encoding PCL reads): x y z, rgb/rgba or
// red/green/blue, `label` -> instance, other scalar fields -> named fields.
// Points with a non-finite coordinate are dropped. Throws InputError naming the
// file when it is missing, unreadable, or has no x y z.
[[nodiscard]] PointCloud read_point_cloud(const std::filesystem::path& file);

}  // namespace gopla::geometry
