#include "reply.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

namespace gopla::plugins::openai {

namespace {

std::string relation_list() {
  std::string s;
  for (Relation r : kAllRelations) s += (s.empty() ? "" : ", ") + std::string(to_string(r));
  return s;
}

std::string id_list(const Detections& detections) {
  std::string s;
  for (const auto& d : detections.items) s += (s.empty() ? "" : ", ") + std::to_string(d.id);
  return s.empty() ? "none" : s;
}

// An anchor id as a number, or a string of digits (some models quote numbers).
std::optional<int> anchor_id(const nlohmann::json& v) {
  // Within int only: a model may answer 9e128 (found by fuzz_llm_reply).
  constexpr double kLowest = std::numeric_limits<int>::min(), kHighest = std::numeric_limits<int>::max();
  if (v.is_number_unsigned()) {
    const auto n = v.get<std::uint64_t>();
    return n <= static_cast<std::uint64_t>(kHighest) ? std::optional<int>(static_cast<int>(n)) : std::nullopt;
  }
  if (v.is_number_integer()) {
    const auto n = v.get<std::int64_t>();
    return n >= kLowest && n <= kHighest ? std::optional<int>(static_cast<int>(n)) : std::nullopt;
  }
  if (v.is_number_float()) {
    const double x = v.get<double>();
    if (x >= kLowest && x <= kHighest && x == std::floor(x)) return static_cast<int>(x);
    return std::nullopt;
  }
  if (v.is_string()) {
    const auto& s = v.get_ref<const std::string&>();
    if (!s.empty() && s.size() < 9 &&
        std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }))
      return std::stoi(s);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> first_json_object(std::string_view text) {
  const auto start = text.find('{');
  if (start == std::string_view::npos) return std::nullopt;
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = start; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{') {
      ++depth;
    } else if (c == '}' && --depth == 0) {
      return std::string(text.substr(start, i - start + 1));
    }
  }
  return std::nullopt;
}

ReplyCheck read_reply(std::string_view content, const Detections& detections, int max_plans) {
  ReplyCheck check;
  const std::optional<std::string> object = first_json_object(content);
  if (!object) {
    check.error = "the reply holds no JSON object";
    return check;
  }
  const nlohmann::json reply = nlohmann::json::parse(*object, nullptr, /*allow_exceptions=*/false);
  if (reply.is_discarded()) {
    check.error = "the reply's JSON object does not parse";
    return check;
  }
  const auto plans = reply.find("plans");
  if (plans == reply.end() || !plans->is_array()) {
    check.error = "the reply has no \"plans\" array";
    return check;
  }
  std::vector<std::string> errors;
  if (plans->empty()) errors.emplace_back("\"plans\" is empty: give at least one plan");
  if (static_cast<int>(plans->size()) > max_plans)
    errors.push_back(std::to_string(plans->size()) + " plans given, at most " + std::to_string(max_plans) +
                     " allowed");
  std::set<std::pair<int, Relation>> seen;
  for (std::size_t k = 0; k < plans->size(); ++k) {
    const nlohmann::json& p = (*plans)[k];
    const std::string where = "plan " + std::to_string(k + 1);
    if (!p.is_object()) {
      errors.push_back(where + " is not an object");
      continue;
    }
    const auto a = p.find("anchor");
    const auto r = p.find("relation");
    std::optional<int> id = a == p.end() ? std::nullopt : anchor_id(*a);
    const Detection* anchor = id ? detections.find(*id) : nullptr;
    if (a == p.end())
      errors.push_back(where + " has no \"anchor\"");
    else if (!id)
      errors.push_back(where + ": \"anchor\" must be an object id (an integer)");
    else if (anchor == nullptr)
      errors.push_back(where + ": anchor " + std::to_string(*id) +
                       " is not a marked object (ids: " + id_list(detections) + ")");
    std::optional<Relation> relation;
    if (r == p.end() || !r->is_string())
      errors.push_back(where + " has no \"relation\" string");
    else if (!(relation = parse_relation(r->get<std::string>())))
      errors.push_back(where + ": relation '" + r->get<std::string>().substr(0, 40) + "' is not one of " +
                       relation_list());
    if (anchor != nullptr && relation && seen.insert({anchor->id, *relation}).second)
      check.plans.items.push_back(Plan{anchor->id, anchor->class_name, *relation});
  }
  if (const auto why = reply.find("rationale"); why != reply.end() && why->is_string())
    check.plans.rationale = why->get<std::string>();
  if (!errors.empty()) {
    check.plans = {};
    for (const auto& e : errors) check.error += (check.error.empty() ? "" : "; ") + e;
  }
  return check;
}

}  // namespace gopla::plugins::openai
