// Cost `support`: the object's footprint must rest on its support, with no
// overhang: on the support surface's extent, or for an `on` plan on the
// anchor's top. The mean distance (m) by which footprint samples lie outside
// that region, with its gradient in x, y, yaw.
//
//   costs:
//     - { plugin: support, weight: 1000, params: { samples: 5 } }
#include <algorithm>
#include <cmath>
#include <optional>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/stages/cost_term.hpp"

namespace gopla::plugins::support {

namespace {

// An oriented rectangle on the support plane.
struct Region {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d half = Eigen::Vector2d::Zero();
  double yaw = 0;
};

}  // namespace

// The cost's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct SupportOptions {
  int samples = 0;
  double inset = 0;
};

const ParamBindings<SupportOptions>& support_params() {
  using O = SupportOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::samples,
                ParamSpec::integer("samples").def(5).range(2, 50).describe("footprint samples per side"))
          .bind(&O::inset, ParamSpec::real("inset").def(0.0).range(0.0, 0.5).describe(
                               "the support region shrunk by this much on every side (m)"));
  return bindings;
}

class SupportCost final : public CostTerm {
 public:
  explicit SupportCost(const StageConfig& config) : options_(support_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return support_params().declare(describe_kind(
        "support", "1.0.0",
        "footprint outside its support (the surface's extent, or the top of an 'on' anchor), in m"));
  }

  void prepare(const PlannerInputs& in, RunContext& /*ctx*/) override {
    region_.reset();
    const Detections& det = in.detections;
    if (in.plans != nullptr) {
      for (const Plan& p : in.plans->items) {
        const Detection* a = p.relation == Relation::On ? det.find(p.anchor_id) : nullptr;
        if (a != nullptr) {
          region_ = Region{a->center.head<2>(), a->size.head<2>() / 2, a->yaw};
          break;
        }
      }
    }
    if (!region_ && ((det.support_max - det.support_min).array() > 0).all()) {
      region_ = Region{(det.support_min + det.support_max) / 2, (det.support_max - det.support_min) / 2, 0.0};
    }
    if (region_) region_->half = (region_->half.array() - options_.inset).max(0.0);
    const Eigen::Vector3f size = placement::object_model_for(in.request)->size();
    const int side = options_.samples;
    footprint_.resize(2, static_cast<Eigen::Index>(side) * side);
    for (int a = 0; a < side; ++a) {
      for (int b = 0; b < side; ++b) {
        footprint_.col(static_cast<Eigen::Index>(a) * side + b)
            << (static_cast<double>(a) / (side - 1) - 0.5) * size.x(),
            (static_cast<double>(b) / (side - 1) - 0.5) * size.y();
      }
    }
  }

  void evaluate(const CostBatch& batch, CostOutput& out) override {
    if (!region_) return;  // no known support extent: nothing to keep to
    const PoseBatch& poses = batch.poses;
    const Region& r = *region_;
    const double rc = std::cos(r.yaw), rs = std::sin(r.yaw);
    const double n = static_cast<double>(footprint_.cols());
    for (Eigen::Index i = 0; i < poses.size(); ++i) {
      const double x = poses.poses(i, 0), y = poses.poses(i, 1), yaw = poses.poses(i, 2);
      const double c = std::cos(yaw), s = std::sin(yaw);
      double cost = 0, gx = 0, gy = 0, gyaw = 0;
      for (Eigen::Index k = 0; k < footprint_.cols(); ++k) {
        const double qx = c * footprint_(0, k) - s * footprint_(1, k) + x;
        const double qy = s * footprint_(0, k) + c * footprint_(1, k) + y;
        const double du = rc * (qx - r.center.x()) + rs * (qy - r.center.y());
        const double dv = -rs * (qx - r.center.x()) + rc * (qy - r.center.y());
        const double eu = std::copysign(std::max(std::abs(du) - r.half.x(), 0.0), du);
        const double ev = std::copysign(std::max(std::abs(dv) - r.half.y(), 0.0), dv);
        const double d = std::hypot(eu, ev);
        if (d <= 0) continue;
        cost += d;
        // d d / d q, back from the region's axes to the support frame.
        const double g_qx = (rc * eu - rs * ev) / d, g_qy = (rs * eu + rc * ev) / d;
        gx += g_qx;
        gy += g_qy;
        gyaw += g_qx * -(qy - y) + g_qy * (qx - x);
      }
      out.cost(i) = cost / n;
      if (out.gradient != nullptr) (*out.gradient).row(i) << gx / n, gy / n, gyaw / n;
    }
  }

 private:
  SupportOptions options_;
  std::optional<Region> region_;
  Eigen::Matrix2Xd footprint_;
};

}  // namespace gopla::plugins::support

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::support::SupportCost>();
}
