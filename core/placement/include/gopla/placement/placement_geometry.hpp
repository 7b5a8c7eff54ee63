// Placement geometry shared by planners and cost terms: the observed scene
// behind the detections, the height an object rests at, poses as transforms.
#pragma once

#include <cstdint>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gopla/types/detections.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/pose.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::placement {

// The RGB-D scene of the detections; throws InputError telling `who` needs a
// detector that reads one (gt_instances, euclidean_clusters) when there is none.
[[nodiscard]] const Scene& scene_of(const Detections& detections, std::string_view who);

// The anchor whose top the pose (x, y) rests on: the anchor of an `on` plan
// whose footprint (oriented box, grown by `margin`) holds the point; null if none.
[[nodiscard]] const Detection* on_anchor_at(const Detections& detections, const Plans* plans, double x,
                                            double y, double margin = 0.0);

// Height of the object frame above the support plane for every pose: the top of
// the `on` anchor under it, else 0 (the plane).
[[nodiscard]] Eigen::VectorXd resting_heights(const PoseBatch& poses, const Detections& detections,
                                              const Plans* plans);

// T_support_object of a pose resting at height z (the model frame's; gopla/types/placement.hpp).
using gopla::support_T_object;

// True when (x, y) lies inside the detection's footprint box grown by `margin`.
[[nodiscard]] bool footprint_contains(const Detection& d, double x, double y, double margin = 0.0);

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

}  // namespace gopla::placement
