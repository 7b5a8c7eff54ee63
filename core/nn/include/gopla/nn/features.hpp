// What the learned stages see of a scene and a plan, computed the same way at
// training time (from a generated sample) and at inference (from detections),
// so the two cannot drift apart. Plain Eigen: no libtorch in this header.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/types/plans.hpp"

namespace gopla::nn {

inline constexpr int kRelationCount = 9;  // DESIGN §6, in the order of gopla::Relation

// One plan as the mapper sees it: the anchor's footprint box (support frame:
// centre with z = height of its middle above the plane, size x, y, z, yaw),
// its category and the relation asked for.
struct AnchorQuery {
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  Eigen::Vector3f size = Eigen::Vector3f::Zero();
  float yaw = 0;
  std::string category;
  Relation relation = Relation::Left;
};

// Whether `p` lies in the footprint box of `box` grown by 1 cm (in the box's
// own axes) and above the plane (z > 5 mm): the anchor flag of point_features
// and the owner test of object_of_points.
[[nodiscard]] bool in_footprint_box(const Eigen::Vector3f& p, const AnchorQuery& box);

// Per-point input of the mapper for one plan, one column per point:
// x, y, z relative to the anchor's centre (z from the plane), the height above
// the plane, and 1 inside the anchor's footprint box (grown by 1 cm), else 0.
inline constexpr int kPointFeatureCount = 5;
[[nodiscard]] Eigen::MatrixXf point_features(const Eigen::Matrix3Xf& points, const AnchorQuery& anchor);

// The plan's geometric token: anchor centre (3), anchor size (3), cos and sin
// of its yaw, and the size of the object being placed (3).
inline constexpr int kPlanGeometryCount = 11;
[[nodiscard]] Eigen::VectorXf plan_geometry(const AnchorQuery& anchor, const Eigen::Vector3f& object_size);

// The square a scene's poses are normalised in: the centre and half side of
// the points' x-y extent between the 2nd and 98th percentiles (robust to a few
// far points), half side at least 0.1 m.
struct SceneFrame {
  Eigen::Vector2f center = Eigen::Vector2f::Zero();
  float scale = 1;
};
[[nodiscard]] SceneFrame scene_frame(const Eigen::Matrix3Xf& points);

// The anchor's footprint box from its points (support frame), made as the
// detectors make theirs (the minimum-area rectangle, z over the points' height
// range). Used at training time, where the instance labels stand in for a detector.
[[nodiscard]] AnchorQuery anchor_from_points(const Eigen::Matrix3Xf& points);

}  // namespace gopla::nn
