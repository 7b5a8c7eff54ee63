// Object models: a mesh in the model frame (resting on z = 0), where the file's
// frame is in it, and its surface samples.
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

Eigen::Vector3f ground_shift(const Mesh& mesh) {
  if (mesh.vertices.cols() == 0) return Eigen::Vector3f::Zero();
  const Eigen::AlignedBox3f box = mesh.bounds();
  return {-0.5f * (box.min().x() + box.max().x()), -0.5f * (box.min().y() + box.max().y()), -box.min().z()};
}

Mesh rest_on_ground(Mesh mesh) {
  mesh.vertices.colwise() += ground_shift(mesh);
  return mesh;
}

ObjectModel make_object_model(Mesh mesh, std::string category, std::string source, Eigen::Index sample_count,
                              std::uint64_t seed) {
  if (mesh.empty())
    throw InputError((source.empty() ? std::string("object model") : source) + ": empty mesh");
  ObjectModel model;
  model.category = std::move(category);
  model.source = std::move(source);
  const Eigen::Vector3f shift = ground_shift(mesh);
  model.T_model_file = Eigen::Translation3d(shift.cast<double>());
  model.mesh = std::move(mesh);
  model.mesh.vertices.colwise() += shift;
  SurfaceSamples samples = sample_surface(model.mesh, sample_count, seed);
  model.surface = std::move(samples.points);
  model.normals = std::move(samples.normals);
  return model;
}

}  // namespace gopla::geometry
