// Example mapper: affordance on a grid over the support surface.
//
//   - { id: map, kind: mapper, plugin: grid_field, params: { spacing: 0.02 } }
#include <algorithm>
#include <cmath>

#include "example_plugins.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/types/affordance_label.hpp"
#include "tabletop.hpp"

namespace gopla::plugins::examples {

namespace {
// Each parameter declared once: describe() shows it, the constructor reads it.
const ParamBindings<GridFieldMapper::Options>& grid_field_params() {
  using O = GridFieldMapper::Options;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::spacing,
                ParamSpec::real("spacing").def(0.02).range(0.005, 0.5).describe("grid spacing (m)"))
          .bind(&O::gap, ParamSpec::real("gap").def(0.08).range(0.0, 1.0).describe(
                             "free distance kept from the anchor (m)"))
          .bind(&O::radius, ParamSpec::real("radius").def(0.2).range(0.01, 2.0).describe(
                                "R of the label 1 - min(d^0.95, R)/R (m)"));
  return bindings;
}
}  // namespace

GridFieldMapper::GridFieldMapper(const StageConfig& config)
    : options_(grid_field_params().read(config.params)) {}

PluginDescriptor GridFieldMapper::describe() {
  return grid_field_params().declare(
      describe_kind("grid_field", "1.0.0", "affordance on a grid, peaked beside the anchor (example)"));
}

AffordanceField GridFieldMapper::map(const MapperInputs& in, RunContext& ctx) {
  const double spacing = options_.spacing;
  const Detections& det = in.detections;
  const Eigen::Vector2d lo = det.support_min;
  const Eigen::Vector2d hi = det.support_max;
  if (!((hi - lo).array() > spacing).all()) throw InputError("the scene has no support surface to map");
  const int nx = static_cast<int>(std::floor((hi.x() - lo.x()) / spacing)) + 1;
  const int ny = static_cast<int>(std::floor((hi.y() - lo.y()) / spacing)) + 1;
  AffordanceField field;
  field.points.resize(3, static_cast<Eigen::Index>(nx) * ny);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      field.points.col(static_cast<Eigen::Index>(j) * nx + i) << lo.x() + i * spacing, lo.y() + j * spacing,
          0.0;
    }
  }
  const Eigen::Vector3d object = object_size(in.request);
  for (const Plan& plan : in.plans->items) {
    ctx.check();
    const Detection* anchor = det.find(plan.anchor_id);
    if (anchor == nullptr)
      throw InputError("plan anchor " + std::to_string(plan.anchor_id) + " is not detected");
    Eigen::Vector2d target = anchor->center.head<2>();
    if (auto angle = relation_angle(plan.relation)) {
      const Eigen::Vector2d dir(std::cos(*angle), std::sin(*angle));
      // Distance from the anchor's centre to its boundary along dir, plus the object's half size.
      const Eigen::Vector2d half = anchor->size.head<2>() / 2;
      const double reach = std::min(std::abs(dir.x()) > 1e-9 ? half.x() / std::abs(dir.x()) : 1e9,
                                    std::abs(dir.y()) > 1e-9 ? half.y() / std::abs(dir.y()) : 1e9);
      const double object_reach = (object.head<2>() / 2).norm();
      target += dir * (reach + options_.gap + object_reach);
    }
    Eigen::VectorXd values(field.size());
    for (Eigen::Index k = 0; k < field.size(); ++k) {
      values(k) = affordance_label((field.points.col(k).head<2>() - target).norm(), options_.radius);
    }
    field.per_plan.push_back(std::move(values));
  }
  field.composed = Eigen::VectorXd::Zero(field.size());
  for (const auto& m : field.per_plan) field.composed += m;
  if (!field.per_plan.empty()) field.composed /= static_cast<double>(field.per_plan.size());
  return field;
}

}  // namespace gopla::plugins::examples
