// A plan in the words the command's pictures print it with (the bench
// gallery, the data-set sheets): "left-front mug #3".
#pragma once

#include <string>

#include "gopla/types/plans.hpp"

namespace gopla::app {

// The relation, the anchor's class (`anchor_class`, else the plan's own, else
// none) and its instance id.
[[nodiscard]] std::string plan_text(const Plan& plan, const std::string& anchor_class = {});

}  // namespace gopla::app
