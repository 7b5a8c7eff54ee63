// Chosen poses: the planner's placement of the model frame turned into the
// pose of the mesh file's frame.
#include "gopla/types/placement.hpp"

namespace gopla {

ChosenPose make_chosen_pose(const Pose2& pose, double z, int candidate,
                            const Eigen::Matrix4d& T_camera_support, const Eigen::Isometry3d& T_model_file) {
  Eigen::Isometry3d T_support_model = Eigen::Isometry3d::Identity();
  T_support_model.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_support_model.translation() << pose.x, pose.y, z;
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
