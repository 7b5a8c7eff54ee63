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

std::vector<float> instance_descriptor(const std::map<int, Eigen::Matrix3Xd>& points,
                                       const std::map<int, RgbPoints>& colours, int id,
                                       const ShapeDescriptorOptions& options) {
  const auto found = points.find(id);
  if (found == points.end() || found->second.cols() < 10) return {};
  const auto coloured = colours.find(id);
  return object_descriptor(found->second.cast<float>(),
                           coloured != colours.end() ? &coloured->second : nullptr, options);
}

}  // namespace gopla::geometry
