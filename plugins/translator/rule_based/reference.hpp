// Noun phrases that name anchors: "the second book from the left", "the blue
// mug", "the mugs", "the far one", "the other spoons", "the mug closest to the
// laptop". Parsing only; resolve.hpp finds the detections they name.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/types/relation.hpp"
#include "lexicon.hpp"
#include "text.hpp"

namespace gopla::plugins::rule_based {

// How one member is picked among several.
struct Pick {
  enum class Type { Direction, Middle, Largest, Smallest, Tallest, Shortest };
  Type type = Type::Direction;
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // Direction: the most extreme along it
  std::string words;                                    // as written, for the rationale
};

struct Reference {
  std::size_t begin = 0, end = 0;  // tokens
  std::string text;                // as written (normalised tokens)
  std::string head;                // the head word(s)
  std::string category;            // canonical; empty for "one"/"others" until resolved
  bool known = false;              // the head is an object word of the lexicon
  bool plural = false;
  bool others = false;   // "the others", "the rest", "the other mugs"
  bool one = false;      // "the blue one": the category comes from the context, else any object
  bool support = false;  // "the desk", "the table": the support itself, never an anchor
  std::vector<std::string> colours;
  std::optional<Pick> pick;
  int ordinal = 0;  // 1-based with the pick ("second from the left"); 0 = the extreme one
  // An open direction after the noun ("the mug on the left"): a pick when
  // several match, else it refines a "next to" clause.
  std::optional<Relation> position;
  std::shared_ptr<Reference> near;     // "the mug closest to the laptop"
  std::optional<Relation> possessive;  // "the mug's left"
};

// Counts the scene's instances of a category, so that "the mug next to the
// laptop" nests only when "the mug" alone would be ambiguous.
struct ReferenceContext {
  const Lexicon& lexicon;
  std::function<std::size_t(const std::string& category)> count;
};

// The noun phrase starting at `at`, or empty. An unknown head word is accepted
// only after a determiner ("the teapot"), never bare ("by putting").
// `anchor`: the phrase follows a placement phrase, so "the mug next to the
// laptop" may nest; a free noun phrase ("put the pen next to ...") never does.
[[nodiscard]] std::optional<Reference> parse_reference(const Tokens& tokens, std::size_t at,
                                                       const ReferenceContext& context, bool anchor = true);

// Whether `word` names the support surface itself ("desk", "table").
[[nodiscard]] bool is_support_word(const std::string& word);

// Unit vector of a planar relation in the support frame (x right, y away).
[[nodiscard]] Eigen::Vector2d relation_vector(Relation r);

}  // namespace gopla::plugins::rule_based
