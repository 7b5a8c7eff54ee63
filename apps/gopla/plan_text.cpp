#include "plan_text.hpp"

#include <fmt/format.h>

#include "gopla/types/relation.hpp"

namespace gopla::app {

std::string plan_text(const Plan& plan, const std::string& anchor_class) {
  const std::string& name = !anchor_class.empty() ? anchor_class : plan.anchor_class;
  return name.empty() ? fmt::format("{} #{}", to_string(plan.relation), plan.anchor_id)
                      : fmt::format("{} {} #{}", to_string(plan.relation), name, plan.anchor_id);
}

}  // namespace gopla::app
