// Anchor proposals of a detector.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/payload.hpp"

namespace gopla {

struct Scene;

struct Box2D {
  int x = 0, y = 0, width = 0, height = 0;  // pixels
};

// One guess of a recogniser: a category and its probability.
struct CategoryScore {
  std::string category;
  double score = 0;
};

struct Detection {
  int id = 0;              // instance id, unique in the scene
  std::string class_name;  // category ("mug"), "object" when unknown
  std::string colour;      // dominant colour name, if known
  double score = 1.0;
  Box2D box;  // image box (empty if the scene has no image)
  // Footprint in the support frame: centre (z = height of the centre above the
  // plane), extent along x, y, z, and yaw of the footprint's x axis.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double yaw = 0;
  long points = 0;  // scene points of the instance (its mask in `Detections::scene`)
  // A recogniser's best guesses, most likely first (empty when the class came
  // from labels or hints). class_name is the first when its score clears the
  // recogniser's threshold, else "object".
  std::vector<CategoryScore> guesses;
};

struct Detections {
  std::vector<Detection> items;
  // Extent of the support surface in its own frame (x, y), when known.
  Eigen::Vector2d support_min = Eigen::Vector2d::Zero();
  Eigen::Vector2d support_max = Eigen::Vector2d::Zero();
  // The scene the detections were made in, with its support frame fitted and
  // its instance ids (image and cloud) equal to the detections' ids: the masks.
  // Null for detectors that see no RGB-D frame (the YAML example).
  std::shared_ptr<const Scene> scene;

  [[nodiscard]] const Detection* find(int id) const;
};

void gopla_payload_to_json(const Detections& detections, nlohmann::json& out);

GOPLA_PAYLOAD_TYPE(Detections, "gopla.Detections");

}  // namespace gopla
