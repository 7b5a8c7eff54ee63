// The model's reply: the JSON object in it, checked against the scene.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"

namespace gopla::plugins::openai {

// The first JSON object of `text` (from its first '{' to the matching '}',
// braces inside strings ignored), so that prose or a ```json fence around the
// object does not matter; empty when there is none.
[[nodiscard]] std::optional<std::string> first_json_object(std::string_view text);

struct ReplyCheck {
  Plans plans;        // valid plans (duplicates dropped), when error is empty
  std::string error;  // every problem found, "; "-separated: what a repair request quotes
  [[nodiscard]] bool ok() const { return error.empty(); }
};

// Reads {"plans": [{"anchor": ID, "relation": NAME}, ...], "rationale": "..."}:
// anchors must be ids of `detections`, relations of the paper's set, and
// there must be 1..max_plans plans.
[[nodiscard]] ReplyCheck read_reply(std::string_view content, const Detections& detections, int max_plans);

}  // namespace gopla::plugins::openai
