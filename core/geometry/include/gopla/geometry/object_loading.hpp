// The object of a request, from the string a user gives: a mesh file or a
// category of the procedural library. One reader for every caller (the
// placement stages, arrange, the reports), so that they all read the same
// object from the same string.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "gopla/types/mesh.hpp"

namespace gopla::geometry {

// True when `object` is a mesh file: an existing path, or a name with a mesh
// extension (.obj .ply .stl .off .glb .gltf .dae .fbx); else it is a category.
[[nodiscard]] bool names_mesh_file(const std::string& object);

// The object model (make_object_model, `samples` surface samples, seed 0): a
// mesh file's category is its folder's name; a category is built with seed 0,
// in the frame `gopla mesh export CATEGORY` writes. Throws InputError naming
// the missing file, or listing the categories.
[[nodiscard]] std::shared_ptr<const ObjectModel> load_object_model(const std::string& object,
                                                                   Eigen::Index samples = 512);

}  // namespace gopla::geometry
