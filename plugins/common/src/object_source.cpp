#include "gopla/plugins/object_source.hpp"

#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "gopla/geometry/object_loading.hpp"
#include "gopla/geometry/sampling.hpp"

namespace gopla::plugins {

std::shared_ptr<const ObjectModel> object_model_for(const Request& request, Eigen::Index samples) {
  if (request.object_model != nullptr) return request.object_model;
  static std::mutex mutex;
  static std::map<std::pair<std::string, Eigen::Index>, std::shared_ptr<const ObjectModel>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{request.object, samples}];
  if (slot == nullptr) slot = geometry::load_object_model(request.object, samples);
  return slot;
}

}  // namespace gopla::plugins

namespace gopla::plugins {

Eigen::Matrix3Xf object_points(const ObjectModel& model, Eigen::Index count) {
  const std::vector<Eigen::Index> chosen = geometry::farthest_point_sample(model.surface, count, /*seed=*/0);
  Eigen::Matrix3Xf out(3, static_cast<Eigen::Index>(chosen.size()));
  for (std::size_t k = 0; k < chosen.size(); ++k)
    out.col(static_cast<Eigen::Index>(k)) = model.surface.col(chosen[k]);
  return out;
}

}  // namespace gopla::plugins
