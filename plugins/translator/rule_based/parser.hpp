// The instruction as clauses: each a placement phrase with the noun phrases
// it governs ("to the left of" + "the blue mug", "between" + "the laptop" and
// "the lamp"), plus handedness and the free noun phrases (the object itself).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "phrases.hpp"
#include "reference.hpp"

namespace gopla::plugins::rule_based {

struct Clause {
  PhraseKind kind = PhraseKind::Direction;  // never Hand
  std::optional<Relation> relation;         // Direction, On
  std::vector<Reference> anchors;           // Between: two, or one plural
  std::string phrase;                       // as written
  bool weak = false;
  std::optional<Relation> refine;  // an open direction attached to it ("next to the mug, on the left")
};

struct OpenPhrase {
  Relation relation;
  std::string phrase;
  std::size_t at = 0;
};

struct ParsedInstruction {
  std::vector<Clause> clauses;
  std::optional<Hand> hand;
  std::string hand_phrase;
  std::vector<Reference> mentions;    // noun phrases outside clauses, in order
  std::vector<std::string> dangling;  // placement phrases with no object after them
};

[[nodiscard]] ParsedInstruction parse_instruction(const Tokens& tokens, const ReferenceContext& context);

}  // namespace gopla::plugins::rule_based
