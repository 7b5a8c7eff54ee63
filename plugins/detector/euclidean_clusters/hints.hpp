// Class hints for unlabelled scenes: which cluster is the mug, the bowl, ...
//
// A YAML file, either a list of hints for the scene, or a map from scene name
// (a PCD file's stem, a scene folder's name) to such a list, like objects.yaml:
//
//   - { class: mug, pixel: [412, 233] }            # image pixel on (or near) the object
//   - { class: bottle, point: [0.12, 0.15, 0.71] } # camera-frame point (m) on (or near) it
//   - { class: bowl, near: [0.24, 0.05] }          # support frame x, y (m) near its centre
//
// `pixel` and `point` (the coordinates of the PCD file, or of a viewer's point
// picking) do not depend on the plane fit; `near` does: the support frame's
// origin is where this detector's fitted plane puts it, so take its values
// from a previous run of the detector on the same scene.
//
//   test62:
//     - { class: bowl, near: [0.24, 0.05] }
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/types/scene.hpp"

namespace gopla::plugins::euclidean_clusters {

struct ClassHint {
  std::string class_name;
  std::optional<Eigen::Vector2d> pixel;  // u, v
  std::optional<Eigen::Vector3d> point;  // camera frame x, y, z
  std::optional<Eigen::Vector2d> near;   // support frame x, y
  std::string where;                     // "file:line" for messages
};

// Throws InputError naming file and line for a missing file, bad YAML, an entry
// with no class or not exactly one of pixel/point/near, or, for a map, a file
// that names no `scene_name`.
[[nodiscard]] std::vector<ClassHint> read_hints(const std::filesystem::path& file,
                                                const std::string& scene_name);

struct HintMatching {
  // m: a `near` hint picks the nearest cluster centre within this, a `point`
  // hint the cluster with the nearest point within this
  double radius = 0.1;
  double pixels = 10;  // px: a `pixel` hint picks the cluster with the nearest mask pixel within this
};

// Names the instances (ids other than 0 and the support) that the hints pick,
// in scene.frame.classes. A hint that picks nothing is ignored; where two
// hints pick one instance, the first in the file names it.
void apply_hints(const std::vector<ClassHint>& hints, Scene& scene, const HintMatching& matching = {});

}  // namespace gopla::plugins::euclidean_clusters
