// Placement geometry shared by planners and cost terms: the observed scene
// behind the detections, poses as transforms, the points a mapper works on.
// The height an object rests at is gopla/types/resting_height.hpp.
#pragma once

#include <cstdint>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gopla/types/detections.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::placement {

// The RGB-D scene of the detections; throws InputError telling `who` needs a
// detector that reads one (gt_instances, euclidean_clusters) when there is none.
[[nodiscard]] const Scene& scene_of(const Detections& detections, std::string_view who);

// T_support_object of a pose resting at height z (the model frame's; gopla/types/placement.hpp).
using gopla::support_T_object;

}  // namespace gopla::placement

namespace gopla::placement {

// The scene points a mapper works on (paper: 2048, farthest-point sampled),
// support frame: finite points over the support's extent grown by `margin`,
// from `below` under the plane to `above` over it; the sampling runs over
// every `stride`-th of them (a VGA frame holds ~100x more points than are
// sampled: stride 4 makes it 4x cheaper and changes the spacing by under a mm).
// Deterministic from `seed`. Throws InputError when no point is left.
[[nodiscard]] Eigen::Matrix3Xd workspace_points(const Scene& scene, const Detections& detections,
                                                Eigen::Index count = 2048, double margin = 0.05,
                                                double below = 0.02, double above = 0.6,
                                                std::uint64_t seed = 0, int stride = 4);

// How a mapper samples its scene points: the parameters `crop_margin`,
// `stride` and `seed` (with_scene_sampling, gopla/placement/affordance_maps.hpp).
struct SceneSampling {
  double crop_margin = 0.05;
  int stride = 4;
  std::uint64_t seed = 0;
};

// workspace_points with a mapper's sampling, 2 cm below to 60 cm above the plane.
[[nodiscard]] Eigen::Matrix3Xd workspace_points(const Scene& scene, const Detections& detections,
                                                Eigen::Index count, const SceneSampling& sampling);

}  // namespace gopla::placement
