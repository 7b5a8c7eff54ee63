#include "gopla/evaluation/ground_truth.hpp"

#include <filesystem>

#include <cmath>
#include <optional>

#include "gopla/datagen/labels.hpp"
#include "gopla/evaluation/segmentation.hpp"
#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::evaluation {

struct GroundTruth::Impl {
  JudgeOptions options;
  Eigen::Isometry3d T_frame_camera = Eigen::Isometry3d::Identity();
  std::map<int, geometry::Footprint> footprints;
  std::vector<Eigen::Vector2d> support_hull;
  std::optional<MeshJudge> meshes;
  std::optional<CloudJudge> cloud;
  std::vector<int> object_labels;             // per point, the object's instance id (0 = none)
  std::map<int, std::string> object_classes;  // id -> class, the support left out
};

namespace {

// The scene's objects as the labels segmentation and names are scored on.
void take_labels(const Scene& scene, std::vector<int>& labels, std::map<int, std::string>& classes) {
  labels = object_ids(scene);
  classes = scene.frame.classes;
  classes.erase(scene.support_instance);
}

}  // namespace

GroundTruth::GroundTruth() : impl_(std::make_unique<Impl>()) {}
GroundTruth::~GroundTruth() = default;
GroundTruth::GroundTruth(GroundTruth&&) noexcept = default;
GroundTruth& GroundTruth::operator=(GroundTruth&&) noexcept = default;

GroundTruth GroundTruth::from_layout(const geometry::Layout& layout, const JudgeOptions& options) {
  GroundTruth truth;
  Impl& impl = *truth.impl_;
  impl.options = options;
  const Eigen::Isometry3d viewer = datagen::viewer_from_table(layout.camera);
  impl.T_frame_camera = viewer * geometry::layout_camera_pose(layout.camera);
  const datagen::LayoutPoses poses = datagen::layout_poses(layout, 16);
  std::vector<SceneMesh> meshes;
  for (std::size_t i = 0; i < layout.objects.size(); ++i) {
    const Eigen::Isometry3d T = viewer * poses.T_world_object[i];
    const Mesh& mesh = poses.models[i].mesh;
    impl.footprints[layout.objects[i].id] = geometry::footprint_of(T * mesh.vertices.cast<double>());
    meshes.push_back({layout.objects[i].id, mesh, T});
  }
  const Eigen::Vector2d h = layout.support_size / 2;
  std::vector<Eigen::Vector2d> corners;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(-h.x(), -h.y()), Eigen::Vector2d(h.x(), -h.y()),
                                   Eigen::Vector2d(h.x(), h.y()), Eigen::Vector2d(-h.x(), h.y())})
    corners.emplace_back((viewer * Eigen::Vector3d(c.x(), c.y(), 0)).head<2>());
  impl.support_hull = geometry::convex_hull(corners);
  impl.meshes.emplace(meshes, impl.support_hull, options.plausibility);
  return truth;
}

GroundTruth GroundTruth::from_scene(const Scene& scene, const JudgeOptions& options) {
  if (!scene.support.valid()) throw InputError(scene.source + ": no support plane fitted");
  if (scene.support_instance == 0)
    throw InputError(scene.source +
                     ": the support's instance is unknown (the cloud judge needs labelled table points)");
  GroundTruth truth;
  Impl& impl = *truth.impl_;
  impl.options = options;
  impl.T_frame_camera = scene.support.T_camera_support.inverse();
  for (const geometry::InstanceFootprint& f : geometry::instance_footprints(scene))
    impl.footprints[f.id] = f.footprint;
  PointCloud cloud = scene.cloud;
  cloud.xyz = (impl.T_frame_camera.cast<float>() * cloud.xyz.colwise().homogeneous()).eval();
  std::vector<Eigen::Vector2d> table;
  for (Eigen::Index i = 0; i < cloud.size(); ++i)
    if (cloud.has_instance() && cloud.instance(i) == scene.support_instance && cloud.xyz.col(i).allFinite())
      table.emplace_back(cloud.xyz(0, i), cloud.xyz(1, i));
  if (table.empty()) throw InputError(scene.source + ": the support instance has no points");
  impl.support_hull = geometry::convex_hull(table);
  impl.cloud.emplace(cloud, scene.support_instance, impl.support_hull, options.plausibility);
  take_labels(scene, impl.object_labels, impl.object_classes);
  return truth;
}

GroundTruth GroundTruth::for_case(const BenchCase& bench_case, const JudgeOptions& options) {
  if (bench_case.layout) {
    GroundTruth truth = from_layout(*bench_case.layout, options);
    // A generated scene's instance masks are its labels: the detectors'
    // segmentation and names are scored on them as on the real frames.
    if (std::filesystem::is_regular_file(bench_case.scene / "instances.png")) {
      const Scene scene = geometry::read_scene(bench_case.scene);
      if (scene.cloud.has_instance())
        take_labels(scene, truth.impl_->object_labels, truth.impl_->object_classes);
    }
    return truth;
  }
  geometry::SceneReadOptions read;
  read.objects_file = bench_case.objects;
  return from_scene(geometry::read_scene(bench_case.scene, read), options);
}

const Eigen::Isometry3d& GroundTruth::T_frame_camera() const {
  return impl_->T_frame_camera;
}

const geometry::Footprint* GroundTruth::footprint(int id) const {
  const auto it = impl_->footprints.find(id);
  return it == impl_->footprints.end() ? nullptr : &it->second;
}

const std::vector<Eigen::Vector2d>& GroundTruth::support_hull() const {
  return impl_->support_hull;
}

const std::vector<int>& GroundTruth::object_labels() const {
  return impl_->object_labels;
}

const std::map<int, std::string>& GroundTruth::object_classes() const {
  return impl_->object_classes;
}

Verdict GroundTruth::judge(const Mesh& object, const Eigen::Matrix4d& T_camera_object,
                           const std::vector<Plan>& plans) const {
  Verdict verdict;
  const Eigen::Isometry3d T(impl_->T_frame_camera.matrix() * T_camera_object);
  const geometry::Footprint placed = geometry::footprint_of(T * object.vertices.cast<double>());
  const Eigen::Vector3d x_axis = T.linear().col(0);
  verdict.pose = {T.translation().x(), T.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
  std::vector<int> receptacles;
  verdict.accurate = true;
  for (const Plan& plan : plans) {
    const geometry::Footprint* anchor = footprint(plan.anchor_id);
    PlanCheck check;
    if (anchor == nullptr) {
      check.plan = plan;
      check.why = "anchor_missing";
    } else {
      check = check_plan(*anchor, placed, plan, impl_->options.accuracy);
    }
    verdict.accurate = verdict.accurate && check.holds;
    verdict.plans.push_back(check);
    if (plan.relation == Relation::On) receptacles.push_back(plan.anchor_id);
  }
  verdict.plausibility = impl_->meshes ? impl_->meshes->check(object, T, receptacles)
                                       : impl_->cloud->check(object, T, receptacles);
  return verdict;
}

}  // namespace gopla::evaluation
