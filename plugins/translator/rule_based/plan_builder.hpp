// Clauses to plans: one plan per (anchor, relation), with the rules for
// "next to" (best free side), "between", groups, handedness and the
// rationale that says what was decided.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"
#include "parser.hpp"
#include "resolve.hpp"

namespace gopla::plugins::rule_based {

struct BuildOptions {
  std::vector<Relation> near_preference;  // tie order of "next to" sides
  std::vector<std::string> work_objects;  // handedness anchors by priority
  Eigen::Vector2d object_size{0.1, 0.1};  // planar extent of the object being placed
};

// Throws InputError when the instruction says nothing this translator can place
// by (with an example of what it understands), InfeasibleError from the resolver.
[[nodiscard]] Plans build_plans(const ParsedInstruction& parsed, const Resolver& resolver,
                                const Detections& detections, const BuildOptions& options,
                                const std::string& instruction);

// "between A and B": A with the relation pointing towards B, B with the one towards A.
[[nodiscard]] std::pair<Plan, Plan> between_plans(const Detection& a, const Detection& b);

// The member that stands out furthest along a planar relation (the leftmost for
// "left of the mugs"); for `on`, the one nearest `centre`.
[[nodiscard]] const Detection* extreme_member(const std::vector<const Detection*>& members, Relation r,
                                              const Eigen::Vector2d& centre);

}  // namespace gopla::plugins::rule_based
