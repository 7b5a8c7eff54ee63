// Structured plans of the high level: (anchor object, relation) pairs.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/payload.hpp"
#include "gopla/types/relation.hpp"

namespace gopla {

struct Plan {
  int anchor_id = 0;         // Detection::id
  std::string anchor_class;  // for reports
  Relation relation = Relation::Left;
};

struct Plans {
  std::vector<Plan> items;
  std::string translator;  // which plugin made them
  std::string rationale;   // short human-readable reason, if any
  // What happened on the way, for the result: retries, a repaired reply, a
  // fallback and why (translators that call a model).
  std::vector<std::string> notes;
};

void gopla_payload_to_json(const Plans& plans, nlohmann::json& out);

GOPLA_PAYLOAD_TYPE(Plans, "gopla.Plans");

}  // namespace gopla
