#include "gopla/types/mesh.hpp"

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

namespace gopla {

Eigen::AlignedBox3f Mesh::bounds() const {
  Eigen::AlignedBox3f box;
  for (Eigen::Index i = 0; i < vertices.cols(); ++i) box.extend(vertices.col(i));
  return box;
}

double Mesh::surface_area() const {
  double area = 0;
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    const Eigen::Vector3f a = vertices.col(faces(0, f));
    const Eigen::Vector3f b = vertices.col(faces(1, f));
    const Eigen::Vector3f c = vertices.col(faces(2, f));
    area += 0.5 * static_cast<double>((b - a).cross(c - a).norm());
  }
  return area;
}

bool Mesh::is_closed() const {
  if (faces.cols() == 0) return false;
  // Each undirected edge must appear exactly twice, once in each direction.
  std::vector<std::pair<long long, int>> edges;  // key, +1/-1 direction
  edges.reserve(static_cast<std::size_t>(faces.cols()) * 3);
  const long long n = vertices.cols();
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const long long a = faces(k, f);
      const long long b = faces((k + 1) % 3, f);
      edges.emplace_back(std::min(a, b) * n + std::max(a, b), a < b ? 1 : -1);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    int balance = 0;
    while (j < edges.size() && edges[j].first == edges[i].first) balance += edges[j++].second;
    if (j - i != 2 || balance != 0) return false;
    i = j;
  }
  return true;
}

Mesh Mesh::transformed(const Eigen::Isometry3f& T) const {
  Mesh out = *this;
  for (Eigen::Index i = 0; i < vertices.cols(); ++i) out.vertices.col(i) = T * vertices.col(i);
  return out;
}

void Mesh::append(const Mesh& other) {
  const Eigen::Index offset = vertices.cols();
  const bool colours =
      vertex_rgb.cols() == vertices.cols() || other.vertex_rgb.cols() == other.vertices.cols();
  Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> merged_rgb;
  if (colours) {
    merged_rgb.resize(3, offset + other.vertices.cols());
    for (Eigen::Index i = 0; i < offset; ++i)
      merged_rgb.col(i) = vertex_rgb.cols() == offset ? vertex_rgb.col(i) : rgb;
    for (Eigen::Index i = 0; i < other.vertices.cols(); ++i) {
      merged_rgb.col(offset + i) =
          other.vertex_rgb.cols() == other.vertices.cols() ? other.vertex_rgb.col(i) : other.rgb;
    }
  }
  Eigen::Matrix3Xf v(3, offset + other.vertices.cols());
  v << vertices, other.vertices;
  Eigen::Matrix3Xi f(3, faces.cols() + other.faces.cols());
  f << faces, (other.faces.array() + static_cast<int>(offset)).matrix();
  vertices = std::move(v);
  faces = std::move(f);
  if (colours) vertex_rgb = std::move(merged_rgb);
}

}  // namespace gopla
