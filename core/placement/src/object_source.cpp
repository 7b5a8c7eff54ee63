#include "gopla/placement/object_source.hpp"

#include <vector>

#include "gopla/geometry/object_loading.hpp"
#include "gopla/geometry/sampling.hpp"

namespace gopla::placement {

std::shared_ptr<const ObjectModel> object_model_for(const Request& request) {
  if (request.object_model != nullptr) return request.object_model;
  return geometry::load_object_model(request.object);
}

}  // namespace gopla::placement

namespace gopla::placement {

Eigen::Matrix3Xf object_points(const ObjectModel& model, Eigen::Index count) {
  const std::vector<Eigen::Index> chosen = geometry::farthest_point_sample(model.surface, count, /*seed=*/0);
  Eigen::Matrix3Xf out(3, static_cast<Eigen::Index>(chosen.size()));
  for (std::size_t k = 0; k < chosen.size(); ++k)
    out.col(static_cast<Eigen::Index>(k)) = model.surface.col(chosen[k]);
  return out;
}

}  // namespace gopla::placement
