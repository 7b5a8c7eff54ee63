// Chosen poses: the planner's placement of the model frame turned into the
// pose of the mesh file's frame.
#include "gopla/types/placement.hpp"

namespace gopla {

Eigen::Isometry3d support_T_object(const Pose2& pose, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.x, pose.y, z);
  return T;
}

ChosenPose make_chosen_pose(const Pose2& pose, double z, int candidate,
                            const Eigen::Matrix4d& T_camera_support, const Eigen::Isometry3d& T_model_file) {
  const Eigen::Isometry3d T_support_model = support_T_object(pose, z);
  ChosenPose chosen;
  chosen.pose = pose;
  chosen.z = z;
  chosen.candidate = candidate;
  chosen.T_support_object = (T_support_model * T_model_file).matrix();
  chosen.T_camera_object = T_camera_support * chosen.T_support_object;
  chosen.resting_offset = T_model_file.translation().z();
  return chosen;
}

}  // namespace gopla
