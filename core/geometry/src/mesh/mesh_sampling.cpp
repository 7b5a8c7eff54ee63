#include "gopla/geometry/mesh_sampling.hpp"

#include <algorithm>
#include <string>

#include "gopla/kernel/error.hpp"
#include "mesh/procedural_random.hpp"

namespace gopla::geometry {

SurfaceSamples sample_surface(const Mesh& mesh, Eigen::Index count, std::uint64_t seed) {
  if (mesh.empty()) throw InputError("sample_surface: the mesh has no triangle");
  if (count < 0) throw InputError("sample_surface: negative sample count " + std::to_string(count));
  const Eigen::Index nf = mesh.faces.cols();
  const Eigen::Index nv = mesh.vertices.cols();
  // Cumulative areas in double: 16k float areas summed in float lose the small ones.
  std::vector<double> cumulative(static_cast<std::size_t>(nf));
  double total = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Vector3i idx = mesh.faces.col(f);
    if (idx.minCoeff() < 0 || idx.maxCoeff() >= nv) {
      throw InputError("sample_surface: face " + std::to_string(f) + " indexes a vertex out of range");
    }
    const Eigen::Vector3f a = mesh.vertices.col(idx[0]);
    const Eigen::Vector3f b = mesh.vertices.col(idx[1]);
    const Eigen::Vector3f c = mesh.vertices.col(idx[2]);
    total += 0.5 * static_cast<double>((b - a).cross(c - a).norm());
    cumulative[static_cast<std::size_t>(f)] = total;
  }
  if (!(total > 0)) throw InputError("sample_surface: the mesh has no surface area");

  SurfaceSamples out;
  out.points.resize(3, count);
  out.normals.resize(3, count);
  out.faces.resize(static_cast<std::size_t>(count));
  detail::RandomDraw draw(seed);
  for (Eigen::Index i = 0; i < count; ++i) {
    const double r = draw.unit() * total;
    auto it = std::upper_bound(cumulative.begin(), cumulative.end(), r);
    if (it == cumulative.end()) --it;  // r == total after rounding
    auto f = static_cast<Eigen::Index>(it - cumulative.begin());
    while (f > 0 && cumulative[f] == cumulative[f - 1]) --f;  // never a zero-area face
    const Eigen::Vector3f a = mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3f b = mesh.vertices.col(mesh.faces(1, f));
    const Eigen::Vector3f c = mesh.vertices.col(mesh.faces(2, f));
    // Uniform on the triangle: sqrt of the first draw (Osada et al. 2002).
    const auto s = static_cast<float>(std::sqrt(draw.unit()));
    const auto t = static_cast<float>(draw.unit());
    out.points.col(i) = (1 - s) * a + s * (1 - t) * b + s * t * c;
    out.normals.col(i) = (b - a).cross(c - a).normalized();
    out.faces[static_cast<std::size_t>(i)] = static_cast<int>(f);
  }
  return out;
}

}  // namespace gopla::geometry
