// What the translator needs to know of the object being placed: its category
// (for "with the others") and its planar size (for the free room next to an anchor).
#pragma once

#include <string>

#include <Eigen/Core>

#include "gopla/types/request.hpp"
#include "lexicon.hpp"

namespace gopla::plugins::rule_based {

// The category of request.object: a category name or alias, else the mesh
// file's parent folder ("meshes/mug/03.obj") or stem ("models/red_mug.obj" is
// not resolved, "models/mug.obj" is); empty when none names a category.
[[nodiscard]] std::string object_category(const Request& request, const Lexicon& lexicon);

// Width and depth (m): the loaded object's, the mid size of its category, or
// a 10 cm square when neither is known.
[[nodiscard]] Eigen::Vector2d object_planar_size(const Request& request, const std::string& category,
                                                 const Lexicon& lexicon);

}  // namespace gopla::plugins::rule_based
