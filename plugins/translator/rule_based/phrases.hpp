// The phrase table: multi-word English phrases that say where to put the
// object (relations, "next to", "between", "with", handedness), matched on
// whole tokens, longest first.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "gopla/types/relation.hpp"
#include "text.hpp"

namespace gopla::plugins::rule_based {

enum class PhraseKind {
  Direction,    // one of the eight planar relations ("to the left of", "behind and to the right of")
  On,           // on top of the anchor ("on", "onto", "above")
  Near,         // the best free side of the anchor ("next to", "beside", "by")
  With,         // with a group ("with the others", "where the spoons are", "among")
  Between,      // two anchors ("between A and B")
  Hand,         // handedness ("I am left-handed", "for my right hand")
  Unsupported,  // a relation outside the paper's set D ("under", "inside")
};

enum class Hand { Left, Right };

struct PhraseEntry {
  Tokens words;
  PhraseKind kind = PhraseKind::Direction;
  std::optional<Relation> relation;  // Direction, On
  std::optional<Hand> hand;          // Hand
  // Closed phrases take their anchor right after them ("left of the mug");
  // open ones do not ("on the left") and become a position ("the mug on the
  // left") or refine another clause ("next to the mug, on the left").
  bool closed = true;
  // Weak phrases are common words with other meanings ("by", "with", "in",
  // "over"): they count only when an object the scene may hold follows.
  bool weak = false;
  // Bare direction words ("left", "front") only combine: "front left of", "the mug's left".
  bool bare = false;
};

// Every entry that matches the tokens at `at`, longest first.
[[nodiscard]] std::vector<const PhraseEntry*> match_phrases(const Tokens& tokens, std::size_t at);

// The whole table (for documentation tests and the unit tests).
[[nodiscard]] const std::vector<PhraseEntry>& phrase_table();

// Two planar relations on crossing axes combined ("behind" + "right" ->
// right-behind); empty when they do not combine.
[[nodiscard]] std::optional<Relation> combine(Relation a, Relation b);

// The direction sign of a planar relation in the support frame: x right, y away.
struct Axis2 {
  int x = 0, y = 0;
};
[[nodiscard]] Axis2 relation_axes(Relation r);

}  // namespace gopla::plugins::rule_based
