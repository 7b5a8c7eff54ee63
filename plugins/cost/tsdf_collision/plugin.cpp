// Cost `tsdf_collision` (paper eq. 4, J_collide): penetration of the placed
// object's points into the TSDF of the detected objects, with its gradient in
// x, y, yaw. The TSDF is integrated once per run from the depth frame, masked
// to the detections (paper §IV: the support and undetected clutter are left
// out), in the support frame.
//
//   costs:
//     - { plugin: tsdf_collision, weight: 1000, params: { voxel_size: 0.01, truncation: 0.03 } }
#include <algorithm>
#include <optional>
#include <set>

#include "gopla/geometry/tsdf.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/cost_params.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/placement/placement_geometry.hpp"
#include "gopla/stages/cost_term.hpp"

namespace gopla::plugins::tsdf_collision {

// The cost's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct TsdfCollisionOptions {
  double voxel_size = 0;
  double truncation = 0;
  double occluded_depth = 0;
  double margin = 0;
  int object_points = 0;
  bool mean = false;  // `reduction`: mean, else sum
};

const ParamBindings<TsdfCollisionOptions>& tsdf_collision_params() {
  using O = TsdfCollisionOptions;
  static const auto bindings = placement::with_point_reduction(
      ParamBindings<O>()
          .bind(&O::voxel_size,
                ParamSpec::real("voxel_size").def(0.01).range(0.002, 0.1).describe("TSDF voxel edge (m)"))
          .bind(&O::truncation,
                ParamSpec::real("truncation").def(0.03).range(0.005, 0.5).describe("TSDF truncation (m)"))
          .bind(&O::occluded_depth,
                ParamSpec::real("occluded_depth")
                    .def(0.08)
                    .range(0.0, 1.0)
                    .describe(
                        "depth behind an observed surface counted as occupied (m); 0 = unobserved is free"))
          .bind(&O::margin,
                ParamSpec::real("margin").def(0.012).range(0.0, 0.1).describe(
                    "clearance wanted from surfaces (m); 0 = eq. 4 exactly. A little over the exact "
                    "check's 1 cm tolerance, so that refined poses pass it"))
          .bind(&O::object_points,
                ParamSpec::integer("object_points")
                    .def(512)
                    .range(1, 100000)
                    .describe("object surface points tested (farthest-point sampled; paper: 512)")));
  return bindings;
}

class TsdfCollisionCost final : public CostTerm {
 public:
  explicit TsdfCollisionCost(const StageConfig& config)
      : options_(tsdf_collision_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return tsdf_collision_params().declare(
        describe_kind("tsdf_collision", "1.0.0",
                      "penetration of the placed object into the TSDF of the detected objects (eq. 4)"));
  }

  void prepare(const PlannerInputs& in, RunContext& ctx) override {
    const Scene& scene = placement::scene_of(in.detections, "tsdf_collision");
    const Frame& frame = scene.frame;
    // Only the detected objects' pixels enter the field.
    std::set<int> detected;
    for (const Detection& d : in.detections.items) detected.insert(d.id);
    InstanceImage exclude(frame.depth.width, frame.depth.height, 1, 0);
    const bool labelled =
        frame.instances.width == frame.depth.width && frame.instances.height == frame.depth.height;
    if (!labelled) throw InputError("tsdf_collision: the scene has no instance masks for its detections");
    for (int v = 0; v < frame.depth.height; ++v) {
      for (int u = 0; u < frame.depth.width; ++u) {
        exclude.at(u, v) = detected.count(frame.instances.at(u, v)) != 0 ? 0 : 1;
      }
    }
    double top = 0.3;
    for (const Detection& d : in.detections.items) top = std::max(top, d.center.z() + d.size.z() / 2 + 0.1);
    Eigen::Vector2d lo = in.detections.support_min, hi = in.detections.support_max;
    if (!((hi - lo).array() > 0).all()) {  // extent unknown: the detections' neighbourhood
      lo = Eigen::Vector2d::Constant(-0.5);
      hi = Eigen::Vector2d::Constant(0.5);
    }
    const Eigen::AlignedBox3f box(
        Eigen::Vector3f(static_cast<float>(lo.x() - 0.1), static_cast<float>(lo.y() - 0.1), -0.03f),
        Eigen::Vector3f(static_cast<float>(hi.x() + 0.1), static_cast<float>(hi.y() + 0.1),
                        static_cast<float>(top)));
    const auto grid = geometry::TsdfGrid::covering(box, static_cast<float>(options_.voxel_size),
                                                   static_cast<float>(options_.truncation), 0.0f);
    volume_.emplace(grid);
    geometry::IntegrateOptions options;
    options.exclude_mask = &exclude;
    options.occluded_depth = static_cast<float>(options_.occluded_depth);
    ctx.check();
    volume_->integrate(frame, scene.support.T_camera_support.inverse(), options);
    object_ = placement::object_points(*placement::object_model_for(in.request), options_.object_points);
  }

  void evaluate(const CostBatch& batch, CostOutput& out) override {
    geometry::CollisionCostOptions options;
    options.margin = static_cast<float>(options_.margin);
    const geometry::CollisionCost c =
        geometry::collision_cost(*volume_, batch.poses, object_, &batch.resting_height, options);
    const double scale = options_.mean ? 1.0 / static_cast<double>(object_.cols()) : 1.0;
    out.cost = scale * c.cost.array();
    if (out.gradient != nullptr) *out.gradient = scale * c.gradient.array();
  }

 private:
  TsdfCollisionOptions options_;
  std::optional<geometry::TsdfVolume> volume_;
  Eigen::Matrix3Xf object_;
};

}  // namespace gopla::plugins::tsdf_collision

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::tsdf_collision::TsdfCollisionCost>();
}
