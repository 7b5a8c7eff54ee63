// The affordance maps of the mid level: the label shape around a target
// position (DESIGN §7), the target of a plan, and the paper's composition of
// several maps into a fine map (guidance) and a coarse map (hypotheses).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/types/affordance_label.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"

namespace gopla::placement {

using gopla::affordance_label;  // the label shape, gopla/types/affordance_label.hpp

// Half the extent of a detection's footprint box along the unit direction `d`
// (support frame): the box's support function.
[[nodiscard]] double half_extent_along(const Detection& d, const Eigen::Vector2d& direction);

struct TargetOptions {
  double gap = 0.03;  // metres of free space between the anchor and the object
  double gap_scale =
      0.10;  // plus this fraction of the anchor's footprint diagonal (big anchors, wider berth)
};

// Where the object's origin should go for `relation` to `anchor` (support
// frame, z = 0 for the planar relations, the anchor's top for `on`): offset
// from the anchor's footprint in the relation's direction by the anchor's and
// the object's half extents plus the gap. `object_size` is the object's (x, y, z).
[[nodiscard]] Eigen::Vector3d relation_target(const Detection& anchor, Relation relation,
                                              const Eigen::Vector3d& object_size,
                                              const TargetOptions& options = {});

// Fine composition (paper §IV inference): the mean of the maps, combined (averaged)
// with each map, then the maximum over maps; a single map is returned as it is.
[[nodiscard]] Eigen::VectorXd compose_fine(const std::vector<Eigen::VectorXd>& maps);

struct CoarseOptions {
  int clusters = 2;            // k of k-means (paper: 2)
  int top_k = 2;               // cluster centres kept, by their mean fine affordance
  double high_fraction = 0.8;  // points with fine >= high_fraction * max are "high"
  double radius = 0.10;        // metres: R of the distance activation around the centres
  std::uint64_t seed = 0;
};

struct CoarseMap {
  Eigen::VectorXd values;    // one per point, in [0, 1]
  Eigen::Matrix3Xd centers;  // kept cluster centres (support frame)
};

// The parameters of the coarse map every mapper has (clusters, top_k,
// high_fraction, coarse_radius); the seed is the mapper's own.
[[nodiscard]] const ParamBindings<CoarseOptions>& coarse_params();

// The scene sampling every mapper declares after its coarse group
// (crop_margin, stride, seed), bound to the mapper options' `sampling`
// (SceneSampling, gopla/placement/placement_geometry.hpp), whose `coarse`
// group takes the same seed.
template <typename Options>
ParamBindings<Options>& with_scene_sampling(ParamBindings<Options>& bindings) {
  return bindings
      .template bind_with<double>(ParamSpec::real("crop_margin")
                                      .def(0.05)
                                      .range(0.0, 2.0)
                                      .describe("scene points kept this far beyond the support's extent (m)"),
                                  [](Options& o, double v) { o.sampling.crop_margin = v; })
      .template bind_with<int>(ParamSpec::integer("stride").def(4).range(1, 64).describe(
                                   "farthest-point sampling over every stride-th scene point (1 = all)"),
                               [](Options& o, int v) { o.sampling.stride = v; })
      .template bind_with<int>(
          ParamSpec::integer("seed").def(0).range(0, 1 << 30).describe("seed of the sampling and k-means"),
          [](Options& o, int v) { o.sampling.seed = o.coarse.seed = static_cast<std::uint64_t>(v); });
}

// Coarse map: k-means (OpenCV, k-means++ seeding, deterministic from `seed`)
// over the high points of `fine`, then the label shape of the distance to the
// nearest kept centre. Throws InputError when `points` and `fine` differ in size.
[[nodiscard]] CoarseMap compose_coarse(const Eigen::Matrix3Xd& points, const Eigen::VectorXd& fine,
                                       const CoarseOptions& options = {});

}  // namespace gopla::placement
