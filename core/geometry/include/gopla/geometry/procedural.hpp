// The procedural mesh library (household objects, deterministic from a seed),
// a few closed primitives, and MeshLibrary: procedural categories and/or mesh
// folders given by the user (ShapeNet/ModelNet/YCB-style), as object models.
//
// Object frame of every procedural mesh: metres, z up, resting on z = 0,
// centred in x and y; x = width, y = depth, z = height (the object standing as
// usual), the front facing -y (towards the viewer). Elongated objects lying on
// the table (pen, cutlery, phone, remote) are long along y. Category names are
// those of data/categories.yaml ("cereal box", "wine glass", ...).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/geometry/mesh_io.hpp"
#include "gopla/types/mesh.hpp"

namespace gopla::geometry {

// The bounding-box size range of a category (x width, y depth, z height), from
// real objects (DESIGN §7, the YCB scans, product dimensions).
struct SizeRange {
  Eigen::Vector3f min = Eigen::Vector3f::Zero();
  Eigen::Vector3f max = Eigen::Vector3f::Zero();
  [[nodiscard]] bool contains(const Eigen::Vector3f& size, float tolerance = 1e-5f) const {
    return (size.array() >= min.array() - tolerance).all() && (size.array() <= max.array() + tolerance).all();
  }
};

struct ProceduralCategory {
  std::string name;
  SizeRange size;
  bool closed = true;  // every mesh of the category is a closed 2-manifold (Mesh::is_closed)
};

// The categories the procedural library builds, sorted by name.
[[nodiscard]] std::vector<std::string> procedural_categories();
[[nodiscard]] bool is_procedural_category(const std::string& name);
// Throws InputError listing the known categories for an unknown one.
[[nodiscard]] const ProceduralCategory& procedural_category(const std::string& name);
[[nodiscard]] SizeRange procedural_size_range(const std::string& category);

// One instance of the category: the same mesh for the same (category, seed)
// on every platform. Its size lies within procedural_size_range(category).
// Throws InputError listing the known categories for an unknown one.
[[nodiscard]] Mesh make_procedural_mesh(const std::string& category, std::uint64_t seed);

// Closed primitives (counter-clockwise faces, outward normals).
[[nodiscard]] Mesh make_box_mesh(const Eigen::Vector3f& size);  // centred at the origin
[[nodiscard]] Mesh make_sphere_mesh(float radius,
                                    int segments = 32);  // centred; segments around, segments/2 up
[[nodiscard]] Mesh make_cylinder_mesh(float radius, float height, int segments = 32);  // axis z, from z = 0
// Surface of revolution about z of a profile of (r, z) points whose first and
// last points lie on the axis (r = 0) and the others off it (r > 0).
[[nodiscard]] Mesh make_lathe_mesh(const std::vector<Eigen::Vector2f>& profile, int segments = 32);

// Signed volume enclosed by a closed mesh (positive when its faces point outwards).
[[nodiscard]] double signed_volume(const Mesh& mesh);

// Object models by category: from mesh folders where they hold the category,
// otherwise from the procedural library (when enabled).
class MeshLibrary {
 public:
  // `warn` receives the loaders' warnings (once per file: loaded meshes are cached).
  explicit MeshLibrary(bool procedural = true, WarningSink warn = warn_to_stderr);
  ~MeshLibrary();
  MeshLibrary(MeshLibrary&&) noexcept;
  MeshLibrary& operator=(MeshLibrary&&) noexcept;

  // Indexes `root`/<category>/.../<mesh file> (OBJ, PLY, STL, OFF; any depth
  // below the category folder, e.g. ShapeNet's <id>/models/model_normalized.obj,
  // ModelNet's train/*.off, YCB's mesh.obj): every mesh file is one instance of
  // the category named by the folder (underscores read as spaces: "wine_glass"
  // is "wine glass"). Vertices are multiplied by `scale` (1 for files in
  // metres). Throws InputError when `root` is not a folder or holds no mesh.
  void add_folder(const std::filesystem::path& root, float scale = 1.0f);

  [[nodiscard]] std::vector<std::string> categories() const;  // sorted
  [[nodiscard]] bool has(const std::string& category) const;
  // Mesh files of the category in the folders (0 where only procedural).
  [[nodiscard]] std::size_t file_count(const std::string& category) const;

  // An object model of the category: with mesh files, file number
  // `seed % file_count` (files sorted by path); else the procedural mesh of
  // `seed`. Its surface samples are deterministic from `seed` too. Loaded
  // meshes are cached. Throws InputError for an unknown category (listing
  // the known ones).
  [[nodiscard]] ObjectModel model(const std::string& category, std::uint64_t seed,
                                  Eigen::Index sample_count = 512) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace gopla::geometry
