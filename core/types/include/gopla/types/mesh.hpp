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

// An object to place (or an asset of a synthetic scene): its mesh in its own
// frame (resting on z = 0, centred in x and y) and surface samples.
struct ObjectModel {
  std::string category;
  std::string source;  // mesh file, or "procedural:<category>:<seed>"
  Mesh mesh;
  Eigen::Matrix3Xf surface;  // area-weighted samples of the mesh surface
  Eigen::Matrix3Xf normals;  // outward normals at the samples
  [[nodiscard]] Eigen::Vector3f size() const { return mesh.bounds().sizes(); }
};

}  // namespace gopla
