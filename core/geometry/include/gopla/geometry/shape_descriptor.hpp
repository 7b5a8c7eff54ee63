// A fixed-length description of one object's visible points, the input of
// the category recogniser (gopla/nn/recogniser.hpp): what a partial view from
// an RGB-D camera says about an object's size and shape, independent of its
// yaw on the support and of where it stands. Computed the same way from a
// generated scene's ground-truth mask (training) and from a detector's
// segment of a real frame (inference), so the two can only differ by what the
// sensor and the segmentation do.
//
// Entries (points in the support frame, z = height above the plane, metres):
//   0-2   extents along the points' principal axes, longest first (2 %-98 % range)
//   3-4   the footprint's minimum-area rectangle, longer side first
//   5-7   height range, lowest and highest point (2 % / 98 % quantiles)
//   8     footprint hull area / rectangle area (1 for a box, pi/4 for a cylinder)
//   9     |cos| of the longest principal axis with the vertical (lying or standing)
//   10-14 share of points by |n . z| of their normals (5 bins: side .. top faces)
//   15-19 share of points by surface variation (5 bins, 0 .. 1/3)
//   20-24 share of points by height (5 equal bands of the height range)
//   25-29 footprint radius per height band / the largest (neck, flare, handle)
//   30-33 side normals' azimuth relative to the rectangle, mod 90 deg (4 bins):
//         a box's faces gather in the first, a cylinder's spread evenly
//   34    share of points on a flat top (within 1 cm of the top, |n . z| > 0.9)
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gopla::geometry {

inline constexpr int kShapeDescriptorSize = 35;

struct ShapeDescriptorOptions {
  double voxel = 0.004;          // m: the points are thinned to this grid first
  double normal_radius = 0.015;  // m: neighbourhood of a point's normal and variation
  int max_normals = 1500;        // normals of at most this many points, evenly spread
};

// Throws InputError for fewer than 10 points or a non-finite one.
[[nodiscard]] std::vector<float> shape_descriptor(const Eigen::Matrix3Xf& support_points,
                                                  const ShapeDescriptorOptions& options = {});

}  // namespace gopla::geometry
