// Cost `workspace`: the placed object must stay where the robot's camera sees
// it (its bounding box projects inside the image, less a border) and, when
// `max_distance` is set, within reach of the camera. Metres outside, summed
// over the box's corners; gradient by central differences (8 points a pose).
//
//   costs:
//     - { plugin: workspace, weight: 100, params: { border: 10 } }
#include <algorithm>
#include <array>
#include <cmath>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/placement/placement_geometry.hpp"
#include "gopla/stages/cost_term.hpp"

namespace gopla::plugins::workspace {

// The cost's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct WorkspaceOptions {
  double border = 0;
  double max_distance = 0;
};

const ParamBindings<WorkspaceOptions>& workspace_params() {
  using O = WorkspaceOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::border, ParamSpec::real("border")
                                .def(10.0)
                                .range(0.0, 1000.0)
                                .describe("image border kept free (pixels)"))
          .bind(&O::max_distance, ParamSpec::real("max_distance")
                                      .def(0.0)
                                      .range(0.0, 100.0)
                                      .describe("farthest object corner from the camera (m); 0 = no limit"));
  return bindings;
}

class WorkspaceCost final : public CostTerm {
 public:
  explicit WorkspaceCost(const StageConfig& config) : options_(workspace_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return workspace_params().declare(
        describe_kind("workspace", "1.0.0", "object outside the camera's view or reach, in m"));
  }

  void prepare(const PlannerInputs& in, RunContext& /*ctx*/) override {
    const Scene& scene = placement::scene_of(in.detections, "workspace");
    camera_ = scene.frame.camera;
    T_cs_ = scene.support.T_camera_support;
    const Eigen::Vector3f size = placement::object_model_for(in.request)->size();
    for (int k = 0; k < 8; ++k) {
      corners_[static_cast<std::size_t>(k)] = {((k & 1) ? 0.5 : -0.5) * size.x(),
                                               ((k & 2) ? 0.5 : -0.5) * size.y(),
                                               (k & 4) ? static_cast<double>(size.z()) : 0.0};
    }
  }

  void evaluate(const CostBatch& batch, CostOutput& out) override {
    const PoseBatch& poses = batch.poses;
    const Eigen::VectorXd& z = batch.resting_height;
    constexpr double h = 1e-4;
    for (Eigen::Index i = 0; i < poses.size(); ++i) {
      const Pose2 p = poses.at(i);
      out.cost(i) = cost_at(p, z(i));
      if (out.gradient != nullptr) {
        (*out.gradient)(i, 0) =
            (cost_at({p.x + h, p.y, p.yaw}, z(i)) - cost_at({p.x - h, p.y, p.yaw}, z(i))) / (2 * h);
        (*out.gradient)(i, 1) =
            (cost_at({p.x, p.y + h, p.yaw}, z(i)) - cost_at({p.x, p.y - h, p.yaw}, z(i))) / (2 * h);
        (*out.gradient)(i, 2) =
            (cost_at({p.x, p.y, p.yaw + h}, z(i)) - cost_at({p.x, p.y, p.yaw - h}, z(i))) / (2 * h);
      }
    }
  }

 private:
  [[nodiscard]] double cost_at(const Pose2& pose, double z) const {
    const Eigen::Isometry3d T = T_cs_ * support_T_object(pose, z);
    double cost = 0;
    for (const Eigen::Vector3d& corner : corners_) {
      const Eigen::Vector3d q = T * corner;
      if (options_.max_distance > 0) cost += std::max(0.0, q.norm() - options_.max_distance);
      if (q.z() <= 1e-3) {  // behind the camera: as far outside as it is behind
        cost += 1.0 - q.z();
        continue;
      }
      const Eigen::Vector2d px = camera_.project(q);
      const double border = options_.border;
      const double over_u = std::max({0.0, border - px.x(), px.x() - (camera_.width - 1 - border)});
      const double over_v = std::max({0.0, border - px.y(), px.y() - (camera_.height - 1 - border)});
      cost +=
          over_u * q.z() / camera_.fx + over_v * q.z() / camera_.fy;  // pixels back to metres at that depth
    }
    return cost;
  }

  WorkspaceOptions options_;
  CameraIntrinsics camera_;
  Eigen::Isometry3d T_cs_ = Eigen::Isometry3d::Identity();
  std::array<Eigen::Vector3d, 8> corners_;
};

}  // namespace gopla::plugins::workspace

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::workspace::WorkspaceCost>();
}
