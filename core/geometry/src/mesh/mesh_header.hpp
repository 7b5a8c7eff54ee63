// Private: what a mesh file declares, checked before assimp reads it. assimp
// reserves what a PLY header declares: a 300-byte ASCII PLY claiming 10^9
// vertices took 24 GB and a minute before it failed.
#pragma once

#include <filesystem>

namespace gopla::geometry::detail {

// Throws InputError naming the file and the limit when the file is larger
// than limits::kMeshBytes, or when a PLY header declares more elements than
// limits::kMeshElements or than its data can hold.
void check_mesh_file(const std::filesystem::path& file);

}  // namespace gopla::geometry::detail
