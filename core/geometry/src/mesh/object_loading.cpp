#include "gopla/geometry/object_loading.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>
#include <utility>

#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

namespace fs = std::filesystem;

namespace {

// Sizes of a graspable object, largest extent in metres: outside the refused
// range a mesh is in the wrong unit (a mug in millimetres is 95 m long), just
// inside it probably so (docs/data-formats.md, "Object meshes").
constexpr double kRefuseBelow = 0.001, kWarnBelow = 0.005, kWarnAbove = 2.0, kRefuseAbove = 20.0;

std::string in_units(double metres) {
  char text[64];
  std::snprintf(text, sizeof text, metres < 0.01 ? "%.2g mm" : "%.3g m",
                metres < 0.01 ? metres * 1000 : metres);
  return text;
}

void check_object_size(const Mesh& mesh, const std::string& file) {
  const double extent = mesh.bounds().sizes().maxCoeff();
  const std::string hint = extent > kWarnAbove ? " (a mesh in millimetres? gopla reads metres)" : "";
  if (!(extent >= kRefuseBelow && extent <= kRefuseAbove)) {
    throw InputError(file + ": the object is " + in_units(extent) + " across, outside the " +
                     in_units(kRefuseBelow) + " to " + in_units(kRefuseAbove) + " gopla places" + hint);
  }
  if (extent < kWarnBelow || extent > kWarnAbove) {
    warn_to_stderr(file + ": the object is " + in_units(extent) + " across" + hint);
  }
}

}  // namespace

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
    check_object_size(mesh, object);
    const std::string category = fs::path(object).parent_path().filename().string();
    return std::make_shared<ObjectModel>(make_object_model(std::move(mesh), category, object, samples, 0));
  }
  Mesh mesh = make_procedural_mesh(object, /*seed=*/0);  // throws listing the categories
  return std::make_shared<ObjectModel>(
      make_object_model(std::move(mesh), object, "procedural:" + object + ":0", samples, 0));
}

}  // namespace gopla::geometry
