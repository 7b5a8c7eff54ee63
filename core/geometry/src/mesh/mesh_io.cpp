#include "gopla/geometry/mesh_io.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/input_limits.hpp"
#include "mesh/mesh_header.hpp"

namespace gopla::geometry {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

// assimp does not report a missing material library through its API (only
// to its logger), so the OBJ's `mtllib` lines are checked here.
void warn_missing_material_libraries(const std::filesystem::path& file, const WarningSink& warn) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("mtllib", 0) != 0 || line.size() < 7 ||
        !std::isspace(static_cast<unsigned char>(line[6]))) {
      continue;
    }
    std::string name = line.substr(7);
    const auto first = name.find_first_not_of(" \t");
    const auto last = name.find_last_not_of(" \t\r");
    if (first == std::string::npos) continue;
    name = name.substr(first, last - first + 1);
    if (!std::filesystem::exists(file.parent_path() / name) && warn) {
      warn(file.string() + ": material library '" + name + "' not found; using the default colour");
    }
  }
}

}  // namespace

void warn_to_stderr(const std::string& message) {
  std::cerr << "gopla: warning: " << message << '\n';
}

Mesh load_mesh(const std::filesystem::path& file, const WarningSink& warn) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(name + ": no such mesh file");
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(name + ": not a regular file");

  Assimp::Importer importer;
  const std::string extension = lower(file.extension().string());
  if (extension.empty() || !importer.IsExtensionSupported(extension)) {
    throw InputError(name + ": unsupported mesh format '" + extension +
                     "' (use OBJ, PLY or STL; any format assimp reads works)");
  }
  detail::check_mesh_file(file);
  if (extension == ".obj") warn_missing_material_libraries(file, warn);

  // Normals and texture coordinates are dropped before joining vertices so
  // that a file with per-corner normals (like the YCB OBJs) is welded by
  // position and keeps its connectivity; points and lines are discarded.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_CAMERAS | aiComponent_LIGHTS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Read and validated first, then checked, then post-processed: the
  // validation refuses a face index past the last vertex (a PLY face naming
  // vertex 12320772 of 8 made the later steps read out of bounds), and a face
  // of no vertex makes assimp 5.2's triangulation abort the process (both
  // found by tests/fuzz/fuzz_mesh.cpp).
  const aiScene* scene = importer.ReadFile(name, aiProcess_ValidateDataStructure);
  auto refusal = [&](const std::string& reason) {
    // assimp refuses a file whose meshes hold only points or lines (or, in
    // its validation, no faces at all).
    const bool no_triangles = lower(reason).find("no output meshes") != std::string::npos ||
                              lower(reason).find("contains no faces") != std::string::npos;
    return InputError(name + (no_triangles ? ": the mesh has no triangle (" : ": cannot read the mesh (") +
                      reason + ")");
  };
  if (scene == nullptr) throw refusal(importer.GetErrorString());
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      if (mesh->mFaces[f].mNumIndices == 0) {
        throw InputError(name + ": face " + std::to_string(f) + " of mesh " + std::to_string(m) +
                         " has no vertex");
      }
    }
  }
  scene = importer.ApplyPostProcessing(aiProcess_RemoveComponent | aiProcess_Triangulate |
                                       aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                       aiProcess_PreTransformVertices);
  if (scene == nullptr) throw refusal(importer.GetErrorString());

  Eigen::Index vertex_total = 0, face_total = 0;
  bool any_colour = false;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    vertex_total += mesh->mNumVertices;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) face_total += mesh->mFaces[f].mNumIndices == 3 ? 1 : 0;
    any_colour = any_colour || mesh->HasVertexColors(0);
  }
  if (face_total == 0) throw InputError(name + ": the mesh has no triangle");
  limits::check(limits::kMeshElements, static_cast<std::uint64_t>(std::max(vertex_total, face_total)),
                name + ": vertices or faces");

  Mesh out;
  out.vertices.resize(3, vertex_total);
  out.faces.resize(3, face_total);
  if (any_colour) out.vertex_rgb.resize(3, vertex_total);
  Eigen::Index v0 = 0, k = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& p = mesh->mVertices[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw InputError(name + ": vertex " + std::to_string(v0 + i) + " is not finite");
      }
      out.vertices.col(v0 + i) << p.x, p.y, p.z;
      if (any_colour) {
        if (mesh->HasVertexColors(0)) {
          const aiColor4D& c = mesh->mColors[0][i];
          auto to_byte = [](float x) {
            return static_cast<std::uint8_t>(std::clamp(x, 0.0f, 1.0f) * 255.0f + 0.5f);
          };
          out.vertex_rgb.col(v0 + i) << to_byte(c.r), to_byte(c.g), to_byte(c.b);
        } else {
          out.vertex_rgb.col(v0 + i) = out.rgb;
        }
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.faces.col(k++) << static_cast<int>(v0 + face.mIndices[0]), static_cast<int>(v0 + face.mIndices[1]),
          static_cast<int>(v0 + face.mIndices[2]);
    }
    v0 += mesh->mNumVertices;
  }
  return out;
}

void save_mesh_ply(const Mesh& mesh, const std::filesystem::path& file) {
  const bool colours = mesh.vertex_rgb.cols() == mesh.vertices.cols() && mesh.vertices.cols() > 0;
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment written by gopla\n"
         << "element vertex " << mesh.vertices.cols()
         << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (colours) header << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header << "element face " << mesh.faces.cols() << "\nproperty list uchar int vertex_indices\nend_header\n";

  std::vector<char> body;
  const std::size_t vertex_bytes = 12 + (colours ? 3 : 0);
  body.reserve(static_cast<std::size_t>(mesh.vertices.cols()) * vertex_bytes +
               static_cast<std::size_t>(mesh.faces.cols()) * 13);
  auto put = [&body](const void* data, std::size_t n) {
    const char* bytes = static_cast<const char*>(data);
    if constexpr (std::endian::native == std::endian::little) {
      body.insert(body.end(), bytes, bytes + n);
    } else {
      for (std::size_t i = n; i-- > 0;) body.push_back(bytes[i]);
    }
  };
  for (Eigen::Index i = 0; i < mesh.vertices.cols(); ++i) {
    for (int c = 0; c < 3; ++c) put(&mesh.vertices(c, i), 4);
    if (colours) body.insert(body.end(), mesh.vertex_rgb.col(i).data(), mesh.vertex_rgb.col(i).data() + 3);
  }
  for (Eigen::Index f = 0; f < mesh.faces.cols(); ++f) {
    body.push_back(3);
    for (int c = 0; c < 3; ++c) put(&mesh.faces(c, f), 4);
  }
  std::ofstream out(file, std::ios::binary);
  const std::string text = header.str();
  if (!out || !out.write(text.data(), static_cast<std::streamsize>(text.size())) ||
      !out.write(body.data(), static_cast<std::streamsize>(body.size()))) {
    throw Error(file.string() + ": cannot write");
  }
}

}  // namespace gopla::geometry
