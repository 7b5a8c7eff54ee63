#include "gopla/placement/placement_geometry.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "gopla/geometry/sampling.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::placement {

const Scene& scene_of(const Detections& detections, std::string_view who) {
  if (detections.scene == nullptr) {
    throw InputError(std::string(who) +
                     " needs the observed RGB-D scene: use a detector that reads one (gt_instances, "
                     "euclidean_clusters)");
  }
  if (!detections.scene->support.valid())
    throw InputError(std::string(who) + ": the scene has no support plane");
  return *detections.scene;
}

}  // namespace gopla::placement

namespace gopla::placement {

Eigen::Matrix3Xd workspace_points(const Scene& scene, const Detections& detections, Eigen::Index count,
                                  double margin, double below, double above, std::uint64_t seed, int stride) {
  const Eigen::Matrix3Xd p = geometry::to_support_frame(scene.support, scene.cloud.xyz);
  const bool bounded = (detections.support_max - detections.support_min).minCoeff() > 0;
  const Eigen::Vector2d lo = detections.support_min.array() - margin;
  const Eigen::Vector2d hi = detections.support_max.array() + margin;
  std::vector<Eigen::Index> keep;
  keep.reserve(static_cast<std::size_t>(p.cols()));
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    if (!p.col(i).allFinite() || p(2, i) < -below || p(2, i) > above) continue;
    if (bounded && ((p.col(i).head<2>().array() < lo.array()).any() ||
                    (p.col(i).head<2>().array() > hi.array()).any())) {
      continue;
    }
    keep.push_back(i);
  }
  if (keep.empty()) throw InputError(scene.source + ": no scene point over the support surface");
  const auto step = static_cast<std::size_t>(std::max(1, stride));
  if (step > 1 && keep.size() / step >= static_cast<std::size_t>(count)) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < keep.size(); k += step) keep[n++] = keep[k];
    keep.resize(n);
  }
  Eigen::Matrix3Xf kept(3, static_cast<Eigen::Index>(keep.size()));
  for (std::size_t k = 0; k < keep.size(); ++k)
    kept.col(static_cast<Eigen::Index>(k)) = p.col(keep[k]).cast<float>();
  const std::vector<Eigen::Index> chosen = geometry::farthest_point_sample(kept, count, seed);
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(chosen.size()));
  for (std::size_t k = 0; k < chosen.size(); ++k)
    out.col(static_cast<Eigen::Index>(k)) = kept.col(chosen[k]).cast<double>();
  return out;
}

Eigen::Matrix3Xd workspace_points(const Scene& scene, const Detections& detections, Eigen::Index count,
                                  const SceneSampling& sampling) {
  return workspace_points(scene, detections, count, sampling.crop_margin, 0.02, 0.6, sampling.seed,
                          sampling.stride);
}

}  // namespace gopla::placement
