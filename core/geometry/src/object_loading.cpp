#include "gopla/geometry/object_loading.hpp"

#include <filesystem>
#include <system_error>
#include <utility>

#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

namespace fs = std::filesystem;

bool names_mesh_file(const std::string& object) {
  const fs::path p(object);
  std::error_code ec;
  if (fs::exists(p, ec)) return true;
  const std::string ext = p.extension().string();
  return ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".off" || ext == ".glb" ||
         ext == ".gltf" || ext == ".dae" || ext == ".fbx";
}

std::shared_ptr<const ObjectModel> load_object_model(const std::string& object, Eigen::Index samples) {
  if (object.empty()) throw InputError("no object to place (a mesh file or a category)");
  if (names_mesh_file(object)) {
    std::error_code ec;
    if (!fs::is_regular_file(object, ec)) throw InputError(object + ": no such mesh file");
    Mesh mesh = load_mesh(object);
    const std::string category = fs::path(object).parent_path().filename().string();
    return std::make_shared<ObjectModel>(make_object_model(std::move(mesh), category, object, samples, 0));
  }
  Mesh mesh = make_procedural_mesh(object, /*seed=*/0);  // throws listing the categories
  return std::make_shared<ObjectModel>(
      make_object_model(std::move(mesh), object, "procedural:" + object + ":0", samples, 0));
}

}  // namespace gopla::geometry
