// What the category recogniser reads of one segmented object: its shape
// descriptor (shape_descriptor.hpp) followed by its appearance descriptor
// (appearance_descriptor.hpp). A recogniser trained on the shape alone
// reads the first kShapeDescriptorSize entries.
#pragma once

#include <map>
#include <vector>

#include <Eigen/Core>

#include "gopla/geometry/appearance_descriptor.hpp"
#include "gopla/geometry/shape_descriptor.hpp"

namespace gopla::geometry {

inline constexpr int kObjectDescriptorSize = kShapeDescriptorSize + kAppearanceDescriptorSize;

// `support_points` in the support frame; `colours` one column per point, or
// nullptr / empty for a cloud without colours (the appearance entries are then
// 0: a plain surface). InputError as shape_descriptor, and when the colours
// do not match the points.
[[nodiscard]] std::vector<float> object_descriptor(const Eigen::Matrix3Xf& support_points,
                                                   const RgbPoints* colours,
                                                   const ShapeDescriptorOptions& options = {});

// The descriptor of instance `id`, from one scene's instance_points and
// instance_colours (footprint.hpp; its colours when it has them): how the
// recogniser's training, the detector and the benchmark describe a segment
// alike. Empty when the instance is absent or has fewer than 10 points.
[[nodiscard]] std::vector<float> instance_descriptor(const std::map<int, Eigen::Matrix3Xd>& points,
                                                     const std::map<int, RgbPoints>& colours, int id,
                                                     const ShapeDescriptorOptions& options = {});

}  // namespace gopla::geometry
