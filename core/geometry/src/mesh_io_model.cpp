// Object models: a mesh in its own frame (resting on z = 0) and its surface samples.
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

Mesh rest_on_ground(Mesh mesh) {
  if (mesh.vertices.cols() == 0) return mesh;
  const Eigen::AlignedBox3f box = mesh.bounds();
  const Eigen::Vector3f shift(-0.5f * (box.min().x() + box.max().x()),
                              -0.5f * (box.min().y() + box.max().y()), -box.min().z());
  mesh.vertices.colwise() += shift;
  return mesh;
}

ObjectModel make_object_model(Mesh mesh, std::string category, std::string source, Eigen::Index sample_count,
                              std::uint64_t seed) {
  if (mesh.empty())
    throw InputError((source.empty() ? std::string("object model") : source) + ": empty mesh");
  ObjectModel model;
  model.category = std::move(category);
  model.source = std::move(source);
  model.mesh = rest_on_ground(std::move(mesh));
  SurfaceSamples samples = sample_surface(model.mesh, sample_count, seed);
  model.surface = std::move(samples.points);
  model.normals = std::move(samples.normals);
  return model;
}

}  // namespace gopla::geometry
