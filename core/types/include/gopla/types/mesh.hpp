// Triangle meshes and the object models built from them.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gopla {

struct Mesh {
  Eigen::Matrix3Xf vertices;                                  // metres
  Eigen::Matrix3Xi faces;                                     // counter-clockwise seen from outside
  Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> vertex_rgb;  // empty or one per vertex
  Eigen::Matrix<std::uint8_t, 3, 1> rgb{200, 200, 200};       // uniform colour otherwise

  [[nodiscard]] bool empty() const { return faces.cols() == 0; }
  [[nodiscard]] Eigen::AlignedBox3f bounds() const;
  [[nodiscard]] double surface_area() const;
  // True when every edge is shared by exactly two faces (a closed 2-manifold).
  [[nodiscard]] bool is_closed() const;
  [[nodiscard]] Mesh transformed(const Eigen::Isometry3f& T) const;
  // Appends another mesh (vertices re-indexed).
  void append(const Mesh& other);
};

// An object to place (or an asset of a synthetic scene): its mesh in the
// *model frame* the planners work in (resting on z = 0, bounding box centred
// in x and y) and surface samples. The mesh file the user gave has its own
// frame; T_model_file says where it is, so that every pose leaving the library
// can describe the file's frame (DESIGN §5), not this re-centred copy.
struct ObjectModel {
  std::string category;
  std::string source;  // mesh file, or "procedural:<category>:<seed>"
  Mesh mesh;
  Eigen::Matrix3Xf surface;  // area-weighted samples of the mesh surface
  Eigen::Matrix3Xf normals;  // outward normals at the samples
  // The file's frame in the model frame: model vertex = T_model_file * file vertex.
  // Identity for procedural models (they are built in the model frame).
  Eigen::Isometry3d T_model_file = Eigen::Isometry3d::Identity();

  [[nodiscard]] Eigen::Vector3f size() const { return mesh.bounds().sizes(); }
  // The mesh exactly as in the file (the frame T_CO refers to).
  [[nodiscard]] Mesh file_mesh() const { return mesh.transformed(T_model_file.inverse().cast<float>()); }
  // Height of the file frame's origin above the surface the object rests on.
  [[nodiscard]] double resting_offset() const { return T_model_file.translation().z(); }
};

}  // namespace gopla
