#include "volume/tsdf_triangle.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <utility>

namespace gopla::geometry::detail {

namespace {

struct PositionHash {
  std::size_t operator()(const std::array<std::uint32_t, 3>& key) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t k : key) h = (h ^ k) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

std::array<std::uint32_t, 3> position_key(const Eigen::Vector3f& p) {
  std::array<std::uint32_t, 3> key{};
  for (int c = 0; c < 3; ++c) {
    const float value = p[c] == 0.0f ? 0.0f : p[c];  // -0 and +0 are one position
    std::memcpy(&key[c], &value, sizeof(float));
  }
  return key;
}

// A closed surface in the sense that matters for winding numbers: every
// undirected edge is used as often in one direction as in the other (two
// faces, or four where a scan pinches, as in some YCB meshes).
bool edges_closed(const std::vector<Eigen::Vector3i>& faces, long long vertex_count) {
  if (faces.empty()) return false;
  std::vector<std::pair<long long, int>> edges;  // undirected key, direction
  edges.reserve(faces.size() * 3);
  for (const Eigen::Vector3i& f : faces) {
    for (int k = 0; k < 3; ++k) {
      const long long a = f[k], b = f[(k + 1) % 3];
      edges.emplace_back(std::min(a, b) * vertex_count + std::max(a, b), a < b ? 1 : -1);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    int balance = 0;
    while (j < edges.size() && edges[j].first == edges[i].first) balance += edges[j++].second;
    if (balance != 0) return false;
    i = j;
  }
  return true;
}

// Sign of the edge function of directed edge (i0 -> i1) at (px, py), positive
// on its left. Evaluated with the lower index first so that both triangles of
// an edge round identically; an exact zero is resolved as if the point sat at
// (px + e, py + e^2) for an infinitesimal e, which no line passes through.
int edge_sign(const std::vector<Eigen::Vector3d>& v, int i0, int i1, double px, double py) {
  const bool flip = i0 > i1;
  const Eigen::Vector3d& p0 = v[flip ? i1 : i0];
  const Eigen::Vector3d& p1 = v[flip ? i0 : i1];
  const double dx = p1.x() - p0.x(), dy = p1.y() - p0.y();
  const double e = dx * (py - p0.y()) - dy * (px - p0.x());
  int sign = 0;
  if (e != 0) {
    sign = e > 0 ? 1 : -1;
  } else if (dy != 0) {
    sign = dy > 0 ? -1 : 1;
  } else if (dx != 0) {
    sign = dx > 0 ? 1 : -1;
  }
  return flip ? -sign : sign;
}

}  // namespace

WeldedMesh weld(const Mesh& mesh, const Eigen::Isometry3d& T) {
  WeldedMesh out;
  std::unordered_map<std::array<std::uint32_t, 3>, int, PositionHash> index_of;
  index_of.reserve(static_cast<std::size_t>(mesh.vertices.cols()));
  std::vector<int> remap(static_cast<std::size_t>(mesh.vertices.cols()));
  for (Eigen::Index i = 0; i < mesh.vertices.cols(); ++i) {
    const Eigen::Vector3f p = mesh.vertices.col(i);
    const auto [it, inserted] = index_of.emplace(position_key(p), static_cast<int>(out.vertices.size()));
    if (inserted) out.vertices.push_back(T * p.cast<double>());
    remap[static_cast<std::size_t>(i)] = it->second;
  }
  out.faces.reserve(static_cast<std::size_t>(mesh.faces.cols()));
  for (Eigen::Index f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3i face(remap[mesh.faces(0, f)], remap[mesh.faces(1, f)], remap[mesh.faces(2, f)]);
    if (face[0] == face[1] || face[1] == face[2] || face[2] == face[0]) continue;
    out.faces.push_back(face);
  }
  out.closed = edges_closed(out.faces, static_cast<long long>(out.vertices.size()));
  return out;
}

bool vertical_crossing(const std::vector<Eigen::Vector3d>& v, const Eigen::Vector3i& face, double px,
                       double py, double& z, int& winding) {
  const Eigen::Vector3d& a = v[face[0]];
  const Eigen::Vector3d& b = v[face[1]];
  const Eigen::Vector3d& c = v[face[2]];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.z() == 0) return false;  // seen edge-on: a line in general position misses it
  const int s = n.z() > 0 ? 1 : -1;
  if (edge_sign(v, face[0], face[1], px, py) != s || edge_sign(v, face[1], face[2], px, py) != s ||
      edge_sign(v, face[2], face[0], px, py) != s) {
    return false;
  }
  z = a.z() - (n.x() * (px - a.x()) + n.y() * (py - a.y())) / n.z();
  winding = -s;  // counter-clockwise from outside: a face seen clockwise from below faces down
  return true;
}

int winding_number(const WeldedMesh& mesh, const Eigen::Vector3d& p) {
  int sum = 0;
  for (const Eigen::Vector3i& face : mesh.faces) {
    double z = 0;
    int w = 0;
    if (vertical_crossing(mesh.vertices, face, p.x(), p.y(), z, w) && z > p.z()) sum -= w;
  }
  return sum;
}

}  // namespace gopla::geometry::detail
