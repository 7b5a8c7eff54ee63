// Handedness: "I am left-handed, help me place the pen" puts the object on the
// person's hand side of the main work object, the thing the person works at.
#pragma once

#include <string>
#include <vector>

#include "gopla/types/detections.hpp"
#include "resolve.hpp"

namespace gopla::plugins::rule_based {

// The default priority: what a person sits in front of, then what they read or eat from.
[[nodiscard]] const std::vector<std::string>& default_work_objects();

// The first category of `priority` that the scene holds (several: the one
// nearest the support's centre), else the detection nearest the centre; null
// for an empty scene. `why` says which rule chose it.
[[nodiscard]] const Detection* main_work_object(const Detections& detections, const Resolver& resolver,
                                                const std::vector<std::string>& priority, std::string* why);

}  // namespace gopla::plugins::rule_based
