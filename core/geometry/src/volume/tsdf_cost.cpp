// Collision guidance on a TsdfVolume: the penetration cost of the paper's
// eq. 4 (J_collide = sum_i -min(TSDF(T O_i), 0)), with an optional margin,
// and its exact gradient with respect to the pose.
#include <cmath>
#include <string>

#include "gopla/geometry/tsdf.hpp"
#include "gopla/kernel/error.hpp"
#include "volume/tsdf_sample.hpp"

namespace gopla::geometry {

CollisionCost collision_cost(const TsdfVolume& volume, const PoseBatch& poses,
                             const Eigen::Matrix3Xf& object_points, const Eigen::VectorXd* heights,
                             const CollisionCostOptions& options) {
  const Eigen::Index count = poses.size();
  if (heights != nullptr && heights->size() != count) {
    throw InputError("collision cost: " + std::to_string(count) + " poses but " +
                     std::to_string(heights->size()) + " heights");
  }
  if (!options.T_volume_support.matrix().allFinite()) {
    throw InputError("collision cost: the support pose is not finite");
  }
  const detail::TrilinearSampler sampler(volume);
  const Eigen::Matrix3d R_vs = options.T_volume_support.linear();
  const Eigen::Vector3d t_vs = options.T_volume_support.translation();
  const auto margin = static_cast<float>(options.margin);
  const double inv_voxel = 1.0 / volume.grid().voxel_size;
  const Eigen::Vector3d origin = volume.grid().origin.cast<double>();

  CollisionCost out;
  out.cost.setZero(count);
  out.gradient.setZero(count, 3);
  out.penetrating.setZero(count);
  for (Eigen::Index p = 0; p < count; ++p) {
    const double yaw = poses.poses(p, 2);
    const double c = std::cos(yaw), s = std::sin(yaw);
    Eigen::Matrix3d Rz;
    Rz << c, -s, 0, s, c, 0, 0, 0, 1;
    // d Rz / d yaw = [z]x Rz: in the volume frame, d p / d yaw = (R_vs [z]x Rz) O.
    Eigen::Matrix3d dRz;
    dRz << -s, -c, 0, c, -s, 0, 0, 0, 0;
    // Straight to grid coordinates: g = (R_vs (Rz O + t_support) + t_vs - origin) / voxel.
    const Eigen::Matrix3f M = (inv_voxel * (R_vs * Rz)).cast<float>();
    const Eigen::Matrix3f dM = (R_vs * dRz).cast<float>();
    const Eigen::Vector3d t_support(poses.poses(p, 0), poses.poses(p, 1),
                                    heights != nullptr ? (*heights)[p] : 0.0);
    const Eigen::Vector3f t = (inv_voxel * (R_vs * t_support + t_vs - origin)).cast<float>();

    double cost = 0;
    Eigen::Vector3d grad_volume = Eigen::Vector3d::Zero();  // sum of -d sdf / d p over penetrating points
    double grad_yaw = 0;
    int penetrating = 0;
    for (Eigen::Index i = 0; i < object_points.cols(); ++i) {
      const Eigen::Vector3f o = object_points.col(i);
      const Eigen::Vector3f q = M * o + t;
      Eigen::Vector3f g;
      const float sdf = sampler.sample_grid(q.x(), q.y(), q.z(), g.data());
      if (!(sdf < margin)) continue;
      ++penetrating;
      cost += margin - sdf;
      grad_volume -= g.cast<double>();
      grad_yaw -= g.dot(dM * o);
    }
    out.cost[p] = cost;
    out.penetrating[p] = penetrating;
    // x and y move the object along the support's axes, seen in the volume frame.
    out.gradient(p, 0) = grad_volume.dot(R_vs.col(0));
    out.gradient(p, 1) = grad_volume.dot(R_vs.col(1));
    out.gradient(p, 2) = grad_yaw;
  }
  return out;
}

CollisionCostSE3 collision_cost(const TsdfVolume& volume,
                                const std::vector<Eigen::Isometry3f>& T_volume_object,
                                const Eigen::Matrix3Xf& object_points, float margin) {
  const detail::TrilinearSampler sampler(volume);
  const auto count = static_cast<Eigen::Index>(T_volume_object.size());
  CollisionCostSE3 out;
  out.cost.setZero(count);
  out.gradient.setZero(count, 6);
  for (Eigen::Index p = 0; p < count; ++p) {
    const Eigen::Isometry3f& T = T_volume_object[static_cast<std::size_t>(p)];
    if (!T.matrix().allFinite()) {
      throw InputError("collision cost: pose " + std::to_string(p) + " is not finite");
    }
    const Eigen::Matrix3f R = T.linear();
    const Eigen::Vector3f t = T.translation();
    double cost = 0;
    Eigen::Vector3d grad_t = Eigen::Vector3d::Zero(), grad_w = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < object_points.cols(); ++i) {
      const Eigen::Vector3f r = R * object_points.col(i);
      const Eigen::Vector3f q = r + t;
      Eigen::Vector3f g;
      const float sdf = sampler.sample(q.data(), g.data());
      if (!(sdf < margin)) continue;
      cost += margin - sdf;
      grad_t -= g.cast<double>();
      grad_w -= r.cross(g).cast<double>();  // d (w x r) / d w applied to g: r x g
    }
    out.cost[p] = cost;
    out.gradient.row(p) << grad_t.transpose(), grad_w.transpose();
  }
  return out;
}

}  // namespace gopla::geometry
