// Mesh files (OBJ, PLY, STL and the other formats assimp reads) and the
// object models built from them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "gopla/types/mesh.hpp"

namespace gopla::geometry {

// Receives the non-fatal findings of a reader (e.g. a missing material library).
using WarningSink = std::function<void(const std::string&)>;

// Writes "gopla: warning: MESSAGE" to stderr.
void warn_to_stderr(const std::string& message);

// Reads every mesh of the file into one (triangulated, identical vertices
// joined), with vertex colours where the file has them. Units are kept as they
// are (the project's meshes are in metres). A missing material library is a
// warning. Throws InputError naming the file when it is missing, unreadable, in
// an unsupported format, or holds no triangle.
[[nodiscard]] Mesh load_mesh(const std::filesystem::path& file, const WarningSink& warn = warn_to_stderr);

// Binary little-endian PLY: vertices (float x y z, uchar red green blue when the
// mesh has vertex colours) and triangles. Throws Error when it cannot write.
void save_mesh_ply(const Mesh& mesh, const std::filesystem::path& file);

// The translation that centres the mesh's bounding box in x and y and puts its
// lowest vertex on z = 0 (zero for an empty mesh).
[[nodiscard]] Eigen::Vector3f ground_shift(const Mesh& mesh);

// The mesh moved by ground_shift: centred in x and y, resting on z = 0.
[[nodiscard]] Mesh rest_on_ground(Mesh mesh);

// An object model: the mesh rested on the ground (the model frame), the file's
// frame in it (T_model_file: the shift of rest_on_ground) and `sample_count`
// area-weighted surface samples with their normals (deterministic from
// `seed`). Throws InputError for an empty mesh.
[[nodiscard]] ObjectModel make_object_model(Mesh mesh, std::string category, std::string source,
                                            Eigen::Index sample_count = 512, std::uint64_t seed = 0);

}  // namespace gopla::geometry
