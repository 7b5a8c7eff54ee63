// Shared by the example plugins: the object sizes they know and the oriented
// footprint rectangles they reason with. Example code, not the geometry layer.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "gopla/types/detections.hpp"
#include "gopla/types/request.hpp"

namespace gopla::plugins::examples {

// Corners of a footprint (centre, size x/y, yaw) counter-clockwise.
std::array<Eigen::Vector2d, 4> footprint_corners(const Eigen::Vector2d& center, const Eigen::Vector2d& size,
                                                 double yaw);

// Area of the intersection of two convex polygons given counter-clockwise.
double overlap_area(const std::array<Eigen::Vector2d, 4>& a, const std::array<Eigen::Vector2d, 4>& b);

// Size (x, y, z) of the object to place: request option `object_size`
// ("0.1,0.1,0.1"), else the typical size of its category (DESIGN §7).
// Throws InputError for an unknown category without a size.
Eigen::Vector3d object_size(const Request& request);

}  // namespace gopla::plugins::examples
