#include "gopla/evaluation/plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "gopla/evaluation/metrics.hpp"
#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::evaluation {

namespace {

bool centre_supported(const std::vector<Eigen::Vector2d>& support_hull, const Mesh& object,
                      const Eigen::Isometry3d& T) {
  const Eigen::Matrix3Xd v = T * object.vertices.cast<double>();
  const geometry::Footprint footprint = geometry::footprint_of(v);
  return inside_convex(support_hull, footprint.center, 1e-6);
}

PlausibilityCheck verdict(std::vector<int> colliding, bool supported) {
  PlausibilityCheck check;
  std::sort(colliding.begin(), colliding.end());
  check.colliding = std::move(colliding);
  check.supported = supported;
  if (!check.colliding.empty()) {
    check.why = "collision";
  } else if (!supported) {
    check.why = "off_support";
  }
  check.plausible = check.why.empty();
  return check;
}

bool is_receptacle(const std::vector<int>& receptacles, int id) {
  return std::find(receptacles.begin(), receptacles.end(), id) != receptacles.end();
}

}  // namespace

Mesh shrunk_mesh(const Mesh& mesh, double distance) {
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, mesh.vertices.cols());
  for (Eigen::Index f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)).cast<double>();
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f)).cast<double>();
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f)).cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);  // length = twice the area: area-weighted
    for (int k = 0; k < 3; ++k) normals.col(mesh.faces(k, f)) += n;
  }
  Mesh out = mesh;
  for (Eigen::Index v = 0; v < normals.cols(); ++v) {
    const double length = normals.col(v).norm();
    if (length > 0) out.vertices.col(v) -= (normals.col(v) * (distance / length)).cast<float>();
  }
  return out;
}

struct MeshJudge::Impl {
  PlausibilityOptions options;
  std::vector<Eigen::Vector2d> support_hull;
  std::map<int, geometry::CollisionWorld> worlds;  // one per instance id, to name what is hit
};

MeshJudge::MeshJudge(const std::vector<SceneMesh>& objects, std::vector<Eigen::Vector2d> support_hull,
                     const PlausibilityOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->support_hull = std::move(support_hull);
  for (const SceneMesh& object : objects)
    impl_->worlds[object.id].add_mesh(object.mesh, object.T_frame_object, object.id);
}

MeshJudge::~MeshJudge() = default;
MeshJudge::MeshJudge(MeshJudge&&) noexcept = default;
MeshJudge& MeshJudge::operator=(MeshJudge&&) noexcept = default;

PlausibilityCheck MeshJudge::check(const Mesh& object, const Eigen::Isometry3d& T_frame_object,
                                   const std::vector<int>& receptacles) const {
  const geometry::CollisionMesh shrunk(shrunk_mesh(object, impl_->options.contact_tolerance));
  std::vector<int> colliding;
  for (const auto& [id, world] : impl_->worlds) {
    if (is_receptacle(receptacles, id)) continue;
    if (world.collides(shrunk, {T_frame_object}).front()) colliding.push_back(id);
  }
  return verdict(std::move(colliding), centre_supported(impl_->support_hull, object, T_frame_object));
}

struct CloudJudge::Impl {
  PlausibilityOptions options;
  std::vector<Eigen::Vector2d> support_hull;
  std::map<int, geometry::CollisionWorld> worlds;  // one per instance id of the non-support points
};

CloudJudge::CloudJudge(const PointCloud& cloud, int support_instance,
                       std::vector<Eigen::Vector2d> support_hull, const PlausibilityOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->support_hull = std::move(support_hull);
  std::map<int, std::vector<Eigen::Index>> by_instance;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    if (!cloud.xyz.col(i).allFinite()) continue;
    const int id = cloud.has_instance() ? cloud.instance(i) : 0;
    if (id == support_instance && support_instance != 0) continue;
    by_instance[id].push_back(i);
  }
  for (const auto& [id, indices] : by_instance) impl_->worlds[id].set_cloud(cloud.select(indices));
}

CloudJudge::~CloudJudge() = default;
CloudJudge::CloudJudge(CloudJudge&&) noexcept = default;
CloudJudge& CloudJudge::operator=(CloudJudge&&) noexcept = default;

PlausibilityCheck CloudJudge::check(const Mesh& object, const Eigen::Isometry3d& T_frame_object,
                                    const std::vector<int>& receptacles) const {
  const double spacing = impl_->options.sample_spacing;
  const auto count =
      std::max<Eigen::Index>(2048, static_cast<Eigen::Index>(object.surface_area() / (spacing * spacing)));
  const geometry::SurfaceSamples samples = geometry::sample_surface(object, count, 0);
  geometry::CloudQuery query;
  query.tolerance = impl_->options.cloud_tolerance;
  std::vector<int> colliding;
  for (const auto& [id, world] : impl_->worlds) {
    if (is_receptacle(receptacles, id)) continue;
    if (world.cloud_collides(samples.points, {T_frame_object}, query).front()) colliding.push_back(id);
  }
  return verdict(std::move(colliding), centre_supported(impl_->support_hull, object, T_frame_object));
}

}  // namespace gopla::evaluation
