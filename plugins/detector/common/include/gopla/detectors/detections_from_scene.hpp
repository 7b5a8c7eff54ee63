// Scene with instance ids and a fitted support -> Detections: the part that
// gt_instances (labels from the data) and euclidean_clusters (labels from
// clustering) share.
#pragma once

#include "gopla/types/detections.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::detectors {

struct DetectionOptions {
  long min_points = 30;  // instances with fewer cloud points are not detections
  double below = 0.02;   // points more than this (m) under the plane are left out of footprints
  // Without a support instance the support extent is taken from the points
  // within this distance (m) of the plane.
  double support_band = 0.01;
  double support_quantile = 0.01;  // support extent: from this quantile of x, y to 1 - it
};

// One Detection per instance except the support with at least min_points
// points: class from scene.frame.classes (else "object"), dominant colour of
// its points, image box of its pixels, centre/size/yaw of the minimum-area
// rectangle of its footprint (size.x the longer side), z from its height range.
// Ids of instances that do not become detections are cleared (set to 0) in the
// cloud and the image, so that the scene's masks are exactly the detections'.
// Throws InputError when the scene has no support plane or no instance ids.
[[nodiscard]] Detections detections_from_scene(Scene scene, const DetectionOptions& options = {});

}  // namespace gopla::detectors
