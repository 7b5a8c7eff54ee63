// One benchmark case: a scene, the object to place, the instruction and the
// ground-truth plans (anchor instance ids of the scene), plus what the
// metrics need to judge a pose: the exact layout of a synthetic scene, or the
// real frame the cloud judge reads again.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gopla/evaluation/colour_naming.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/types/mesh.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"

namespace gopla::evaluation {

struct BenchCase {
  std::string id;               // "syn-hard/000012", "real/test44-01"
  std::string split;            // syn-easy, syn-hard, real
  std::filesystem::path scene;  // what the pipeline reads: a scene directory or a PCD file
  std::filesystem::path
      objects;         // class names for the request (real: mosd/objects.yaml); empty = the scene's
  std::string object;  // as given: "procedural:mug:7", "ycb/mug", "mug"
  std::shared_ptr<const ObjectModel> model;  // the object, in its own frame (resting on z = 0)
  std::string instruction;
  std::vector<Plan> plans;  // ground truth
  // Real cases: a person's colour names of the frame's objects (the cases
  // file's `colours:`), to score the detector's colours; empty otherwise.
  ColourAnnotation colours;
  // Synthetic cases: the scene shown (without the object), table frame, with
  // its camera. Real cases judge against `scene` itself.
  std::optional<geometry::Layout> layout;

  // The request the pipelines get: scene, class names, instruction, the
  // object's category with its model attached.
  [[nodiscard]] Request request() const;
};

}  // namespace gopla::evaluation
