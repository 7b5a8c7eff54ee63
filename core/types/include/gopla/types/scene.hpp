// An observed scene: the RGB-D frame, its back-projected cloud, the fitted
// support plane and the known instances (ground truth where the data has it).
#pragma once

#include <map>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/payload.hpp"
#include "gopla/types/camera.hpp"
#include "gopla/types/image.hpp"
#include "gopla/types/point_cloud.hpp"

namespace gopla {

struct Frame {
  CameraIntrinsics camera;
  RgbImage rgb;  // may be empty (depth-only sensors)
  DepthImage depth;
  InstanceImage instances;             // may be empty
  std::map<int, std::string> classes;  // instance id -> class name
  std::optional<Eigen::Isometry3d> T_world_camera;
};

// The support frame of DESIGN §6: origin on the plane, z up (towards the
// camera side), y along the viewing direction projected on the plane, x to the right.
struct SupportFrame {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // camera frame, unit, towards the camera
  double offset = 0;                                  // plane: normal · p + offset = 0 (camera frame)
  Eigen::Isometry3d T_camera_support = Eigen::Isometry3d::Identity();
  long inliers = 0;
  [[nodiscard]] bool valid() const { return inliers > 0; }
};

struct Scene {
  std::string source;  // what it was read from
  Frame frame;
  PointCloud cloud;          // camera frame; instance ids where known
  int support_instance = 0;  // instance id of the support surface in `cloud`, 0 = unknown
  SupportFrame support;      // filled by fit_support_plane (geometry layer)
};

void gopla_payload_to_json(const Scene& scene, nlohmann::json& out);

GOPLA_PAYLOAD_TYPE(Scene, "gopla.Scene");

}  // namespace gopla
