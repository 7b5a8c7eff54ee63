// Cost `affordance` (paper eq. 4, J_afford): the squared distance of each
// transformed object point to the nearest high-affordance scene point, summed
// (or averaged) over the object's points; with its exact gradient in x, y, yaw.
//
//   costs:
//     - { plugin: affordance, weight: 500, params: { high_fraction: 0.8, object_points: 128 } }
#include <cmath>
#include <memory>
#include <vector>

#include <nanoflann.hpp>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/cost_params.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/stages/cost_term.hpp"

namespace gopla::plugins::affordance {

// The cost's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct AffordanceOptions {
  double high_fraction = 0;
  int object_points = 0;
  bool mean = false;  // `reduction`: mean, else sum
};

const ParamBindings<AffordanceOptions>& affordance_params() {
  using O = AffordanceOptions;
  static const auto bindings = placement::with_point_reduction(
      ParamBindings<O>()
          .bind(&O::high_fraction,
                ParamSpec::real("high_fraction")
                    .def(0.8)
                    .range(0.0, 1.0)
                    .describe("scene points at this fraction of the fine map's peak or more are 'high'"))
          .bind(&O::object_points,
                ParamSpec::integer("object_points")
                    .def(128)
                    .range(1, 100000)
                    .describe("object surface points transformed (farthest-point sampled)")));
  return bindings;
}

class AffordanceCost final : public CostTerm {
 public:
  explicit AffordanceCost(const StageConfig& config) : options_(affordance_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return affordance_params().declare(describe_kind(
        "affordance", "1.0.0",
        "squared point-set distance of the placed object to the high-affordance points (eq. 4)"));
  }

  void prepare(const PlannerInputs& in, RunContext& /*ctx*/) override {
    if (in.affordance == nullptr || in.affordance->composed.size() == 0) {
      throw InputError("the affordance cost needs an affordance map (connect a mapper)");
    }
    const AffordanceField& field = *in.affordance;
    const double peak = field.composed.maxCoeff();
    std::vector<Eigen::Index> high;
    for (Eigen::Index i = 0; i < field.size(); ++i) {
      if (field.composed(i) >= options_.high_fraction * peak) high.push_back(i);
    }
    high_.resize(3, static_cast<Eigen::Index>(high.size()));
    for (std::size_t k = 0; k < high.size(); ++k)
      high_.col(static_cast<Eigen::Index>(k)) = field.points.col(high[k]);
    tree_ = std::make_unique<Tree>(3, std::cref(high_), 10);
    object_ = placement::object_points(*placement::object_model_for(in.request), options_.object_points)
                  .cast<double>();
  }

  void evaluate(const CostBatch& batch, CostOutput& out) override {
    const PoseBatch& poses = batch.poses;
    const Eigen::VectorXd& z = batch.resting_height;
    const double scale = options_.mean ? 1.0 / static_cast<double>(object_.cols()) : 1.0;
    for (Eigen::Index i = 0; i < poses.size(); ++i) {
      const double x = poses.poses(i, 0), y = poses.poses(i, 1), yaw = poses.poses(i, 2);
      const double c = std::cos(yaw), s = std::sin(yaw);
      double cost = 0, gx = 0, gy = 0, gyaw = 0;
      for (Eigen::Index k = 0; k < object_.cols(); ++k) {
        const double ox = object_(0, k), oy = object_(1, k);
        const double p[3] = {c * ox - s * oy + x, s * ox + c * oy + y, object_(2, k) + z(i)};
        Eigen::Index nearest = 0;
        double d2 = 0;
        tree_->query(p, 1, &nearest, &d2);
        cost += d2;
        const double ex = p[0] - high_(0, nearest), ey = p[1] - high_(1, nearest);
        gx += 2 * ex;
        gy += 2 * ey;
        // d p / d yaw = (-(p_y - y), p_x - x, 0)
        gyaw += 2 * (ex * -(p[1] - y) + ey * (p[0] - x));
      }
      out.cost(i) = scale * cost;
      if (out.gradient != nullptr) {
        (*out.gradient)(i, 0) = scale * gx;
        (*out.gradient)(i, 1) = scale * gy;
        (*out.gradient)(i, 2) = scale * gyaw;
      }
    }
  }

 private:
  using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::Matrix3Xd, 3, nanoflann::metric_L2_Simple, false>;
  AffordanceOptions options_;
  Eigen::Matrix3Xd high_;
  std::unique_ptr<Tree> tree_;
  Eigen::Matrix3Xd object_;
};

}  // namespace gopla::plugins::affordance

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::affordance::AffordanceCost>();
}
