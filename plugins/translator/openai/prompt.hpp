// What the model is told: the system prompt (the nine relations, the reply's
// schema), the user's message (instruction and the marked objects) and the
// repair request after an invalid reply.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "gopla/types/detections.hpp"
#include "gopla/types/relation.hpp"
#include "gopla/types/request.hpp"

namespace gopla::plugins::openai {

// JSON Schema of the reply for `detections`: anchors limited to their ids,
// relations to the set. `strict` leaves out what OpenAI's strict structured
// outputs reject (minItems / maxItems); the reply is checked for those anyway.
[[nodiscard]] nlohmann::json plans_schema(const Detections& detections, int max_plans, bool strict);

// The system prompt. With `schema_in_prompt` it quotes the schema (for servers
// without response_format json_schema).
[[nodiscard]] std::string system_prompt(const Detections& detections, int max_plans, bool schema_in_prompt);

// The instruction, the object to place and the list of marked objects.
[[nodiscard]] std::string user_text(const Request& request, const Detections& detections, bool with_image);

// The follow-up after an invalid reply, quoting what was wrong.
[[nodiscard]] std::string repair_text(const std::string& error);

// The words that go with a reference picture: copy its arrangement.
[[nodiscard]] std::string reference_text();

}  // namespace gopla::plugins::openai
