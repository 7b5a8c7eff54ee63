#include "gopla/plugins/object_source.hpp"

#include <filesystem>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/sampling.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::plugins {

namespace {

bool names_a_file(const std::string& object) {
  const std::filesystem::path p(object);
  if (std::filesystem::exists(p)) return true;
  const std::string ext = p.extension().string();
  return ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".off" || ext == ".glb" ||
         ext == ".gltf" || ext == ".dae" || ext == ".fbx";
}

std::shared_ptr<const ObjectModel> load(const std::string& object, Eigen::Index samples) {
  if (object.empty()) throw InputError("the request names no object to place (a mesh file or a category)");
  if (names_a_file(object)) {
    if (!std::filesystem::is_regular_file(object)) throw InputError(object + ": no such mesh file");
    Mesh mesh = geometry::load_mesh(object);
    const std::string category = std::filesystem::path(object).parent_path().filename().string();
    return std::make_shared<ObjectModel>(
        geometry::make_object_model(std::move(mesh), category, object, samples, /*seed=*/0));
  }
  Mesh mesh = geometry::make_procedural_mesh(object, /*seed=*/0);  // throws listing the categories
  return std::make_shared<ObjectModel>(
      geometry::make_object_model(std::move(mesh), object, "procedural:" + object + ":0", samples, 0));
}

}  // namespace

std::shared_ptr<const ObjectModel> object_model_for(const Request& request, Eigen::Index samples) {
  if (request.object_model != nullptr) return request.object_model;
  static std::mutex mutex;
  static std::map<std::pair<std::string, Eigen::Index>, std::shared_ptr<const ObjectModel>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{request.object, samples}];
  if (slot == nullptr) slot = load(request.object, samples);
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
