#include "gopla/geometry/object_descriptor.hpp"

#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

std::vector<float> object_descriptor(const Eigen::Matrix3Xf& support_points, const RgbPoints* colours,
                                     const ShapeDescriptorOptions& options) {
  std::vector<float> out = shape_descriptor(support_points, options);
  const bool coloured = colours != nullptr && colours->cols() > 0;
  if (coloured && colours->cols() != support_points.cols())
    throw InputError("object_descriptor: " + std::to_string(colours->cols()) + " colours for " +
                     std::to_string(support_points.cols()) + " points");
  const std::vector<float> appearance =
      coloured ? appearance_descriptor(*colours) : std::vector<float>(kAppearanceDescriptorSize, 0.0f);
  out.insert(out.end(), appearance.begin(), appearance.end());
  return out;
}

}  // namespace gopla::geometry
