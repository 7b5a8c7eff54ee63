// The arrangement of a reference scene, read off its layout: which object of
// the reference is the one to place, and its relations to the others
// (the data generator's consistent_plans), as a person behind the reference
// camera would say them.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/geometry/layout.hpp"
#include "gopla/types/plans.hpp"

namespace gopla::plugins::reference {

struct ReferenceScene {
  std::filesystem::path layout_file;
  geometry::Layout layout;  // positions turned into the reference viewer's frame (y = the camera's heading)
  std::optional<int> sample_object;  // a generated sample's object to place (sample.json), when there is one
};

// Reads a reference: a layout YAML, or a folder holding layout.yaml (a
// generated sample folder, whose sample.json names the object to place, or any
// scene folder with the layout it was rendered from). Throws InputError.
[[nodiscard]] ReferenceScene read_reference_scene(const std::filesystem::path& path);

// A reference relation: the object to place relative to one reference anchor.
struct ReferenceRelation {
  Plan plan;                                                  // anchor_id: the REFERENCE object's id
  Eigen::Vector2d anchor_position = Eigen::Vector2d::Zero();  // reference viewer frame
  double distance = 0;                                        // anchor to object, m
};

// The relations of reference object `object_id` to the objects near it
// (footprints at most `gap_limit` apart), nearest anchor first.
[[nodiscard]] std::vector<ReferenceRelation> reference_relations(const ReferenceScene& reference,
                                                                 int object_id, double gap_limit);

}  // namespace gopla::plugins::reference
