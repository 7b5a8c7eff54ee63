// Natural-language placement instructions of a generated sample, from
// templates over its structured plans (GOPLA §III-C: the language input the
// high level turns back into plans). Deterministic from a seed.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/geometry/layout.hpp"
#include "gopla/types/plans.hpp"

namespace gopla::datagen {

// A structured-plan input: 1..3 of a sample's plans.
struct PlanSubset {
  std::vector<std::size_t> indices;  // into Sample::plans, increasing, distinct
  std::vector<Plan> plans;           // those plans
};

struct Instruction {
  std::string text;
  std::size_t subset = 0;  // the subset of Sample::subsets it states
  std::string form;        // the template: "put", "could-you", "goes", "want", "between", ...
};

// The named colour (geometry::colour_by_name's names) nearest to `rgb` in RGB.
[[nodiscard]] std::string colour_name(const Eigen::Matrix<std::uint8_t, 3, 1>& rgb);

// The colour name each object appears in (id -> name of geometry::colour_palette):
// what a detector sees in the rendered frame (geometry::dominant_colour of
// the instance's pixels), so that an instruction's "the red mug" names the
// mug a detector calls red. Objects without an entry fall back to their
// layout colour (colour_name).
using Appearance = std::map<int, std::string>;

// How an instruction names object `id` of `shown` (the scene the sample
// shows): "the keyboard"; when other objects of its class are in `shown`, its
// colour name if that tells it from them ("the red mug": the colour in
// `appearance`, else the layout colour), else its place among them where it is extreme
// ("the leftmost bottle", "the rightmost", "the front", "the back"), else the
// bare class. "the other mug" when it is alone of its class in `shown` but of
// the class of the object to place (`object_class`). InputError when `id` is
// not in `shown`.
[[nodiscard]] std::string anchor_phrase(const geometry::Layout& shown, int id,
                                        const Appearance& appearance = {},
                                        const std::string& object_class = {});

// Whether anchor_phrase singles `id` out: it is alone of its class in
// `shown`, or told apart by colour or place (not a bare "the glass" among glasses).
[[nodiscard]] bool anchor_is_distinct(const geometry::Layout& shown, int id,
                                      const Appearance& appearance = {});

// "to the left of", "in front of", "behind", "on top of", ... (`variant` picks among synonyms).
[[nodiscard]] std::string relation_phrase(Relation relation, unsigned variant = 0);

// Two plans whose relations are opposite directions (left/right,
// front/behind, left-front/right-behind, left-behind/right-front).
[[nodiscard]] bool opposite(Relation a, Relation b);

// `per_subset` instructions for each subset, placing an object of class
// `object_class` in `shown`: varied templates ("put the mug to the left of the
// keyboard.", "could you place the mug behind the laptop?", "the mug goes
// between the plate and the glass.", ...); a subset of two plans with opposite
// relations is also said with "between". Each mentions every anchor of its
// subset. Deterministic from `seed`.
[[nodiscard]] std::vector<Instruction> make_instructions(const geometry::Layout& shown,
                                                         const std::string& object_class,
                                                         const std::vector<PlanSubset>& subsets,
                                                         int per_subset, std::uint64_t seed,
                                                         const Appearance& appearance = {});

}  // namespace gopla::datagen
