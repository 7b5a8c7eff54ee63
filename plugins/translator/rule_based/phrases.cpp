#include "phrases.hpp"

#include <algorithm>
#include <sstream>

namespace gopla::plugins::rule_based {

namespace {

Tokens words_of(const std::string& phrase) {
  Tokens out;
  std::istringstream in(phrase);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

class TableBuilder {
 public:
  void direction(const std::string& phrase, Relation r, bool closed, bool bare = false) {
    PhraseEntry e{words_of(phrase), PhraseKind::Direction, r, std::nullopt, closed, false, bare};
    add(std::move(e));
  }
  void kind(const std::string& phrase, PhraseKind k, bool weak = false,
            std::optional<Relation> r = std::nullopt) {
    add(PhraseEntry{words_of(phrase), k, r, std::nullopt, true, weak, false});
  }
  void hand(const std::string& phrase, Hand h) {
    add(PhraseEntry{words_of(phrase), PhraseKind::Hand, std::nullopt, h, false, false, false});
  }
  std::vector<PhraseEntry> done() {
    // Longest first; stable so that the first spelling of a phrase wins.
    std::stable_sort(entries_.begin(), entries_.end(), [](const PhraseEntry& a, const PhraseEntry& b) {
      return a.words.size() > b.words.size();
    });
    return std::move(entries_);
  }

 private:
  void add(PhraseEntry e) {
    for (const auto& have : entries_) {
      if (have.words == e.words) return;  // generated twice: keep the first
    }
    entries_.push_back(std::move(e));
  }
  std::vector<PhraseEntry> entries_;
};

// Sides (left, right) and depths (front, behind) share templates: "to the X of",
// "on the X side of", "at the X of" ... closed with "of", open without.
void add_side(TableBuilder& t, const std::string& w, Relation r) {
  for (const std::string prep :
       {"to the ", "on the ", "at the ", "toward the ", "by the ", "on ", "to ", ""}) {
    for (const std::string tail : {"", " side", " hand side", " handside", " end", " edge"}) {
      if (prep.empty() && (tail == " end" || tail == " edge")) continue;
      t.direction(prep + w + tail + " of", r, true);
      if (!prep.empty() && prep != "by the " && prep != "on " && prep != "to ")
        t.direction(prep + w + tail, r, false);
    }
  }
  // "the mug on the far right"
  for (const std::string prep : {"on the far ", "to the far ", "at the far ", "far "})
    t.direction(prep + w, r, false);
  // "next to the lamp, on its right"
  for (const std::string prep : {"on its ", "to its ", "at its ", "on their ", "to their "}) {
    t.direction(prep + w, r, false);
    t.direction(prep + w + " side", r, false);
    t.direction(prep + w + " hand side", r, false);
  }
  t.direction(w + " side", r, false, true);
  t.direction(w + " hand side", r, false, true);
  t.direction(w, r, false, true);
}

void add_diagonals(TableBuilder& t) {
  struct Depth {
    std::string word;
    bool front;
  };
  for (const Depth& d :
       {Depth{"front", true}, Depth{"back", false}, Depth{"rear", false}, Depth{"behind", false}}) {
    for (const std::string side : {"left", "right"}) {
      const bool left = side == "left";
      const Relation r = d.front ? (left ? Relation::LeftFront : Relation::RightFront)
                                 : (left ? Relation::LeftBehind : Relation::RightBehind);
      for (const std::string& order : {d.word + " " + side, side + " " + d.word}) {
        for (const std::string prep : {"to the ", "at the ", "on the ", "in the ", "toward the ", ""}) {
          for (const std::string tail : {"", " side", " corner", " hand side"}) {
            t.direction(prep + order + tail + " of", r, true);
            if (!prep.empty()) t.direction(prep + order + tail, r, false);
          }
        }
        t.direction(order, r, false, true);
      }
    }
  }
  // "in front left of", "in front and left of" are built by combination; these read as one phrase.
  t.direction("in front left of", Relation::LeftFront, true);
  t.direction("in front right of", Relation::RightFront, true);
}

std::vector<PhraseEntry> build_table() {
  TableBuilder t;
  add_diagonals(t);
  add_side(t, "left", Relation::Left);
  add_side(t, "right", Relation::Right);
  // Front: towards the viewer (-y).
  for (const std::string p :
       {"in front of", "in the front of", "at the front of", "to the front of", "on the front side of",
        "on the front of", "at the front side of", "front side of", "front of", "ahead of",
        "on the near side of", "on this side of", "closer to me than", "nearer to me than",
        "closer to you than", "nearer to you than", "closer to the camera than", "in frnt of",
        "infront of"}) {
    t.direction(p, Relation::Front, true);
  }
  t.kind("before", PhraseKind::Direction, true, Relation::Front);
  for (const std::string p : {"in front", "at the front", "to the front", "in the front", "on the front side",
                              "closer to me", "nearer to me"}) {
    t.direction(p, Relation::Front, false);
  }
  t.direction("front", Relation::Front, false, true);
  // Behind: away from the viewer (+y).
  for (const std::string p : {"behind",
                              "in back of",
                              "at the back of",
                              "to the back of",
                              "in the back of",
                              "on the back side of",
                              "at the back side of",
                              "back side of",
                              "at the rear of",
                              "to the rear of",
                              "on the rear side of",
                              "back of",
                              "rear of",
                              "on the far side of",
                              "on the other side of",
                              "beyond",
                              "farther from me than",
                              "further from me than",
                              "farther away than",
                              "further away than",
                              "further back than",
                              "farther back than",
                              "behind of",
                              "in behind"}) {
    t.direction(p, Relation::Behind, true);
  }
  for (const std::string p :
       {"at the back", "to the back", "in the back", "at the rear", "to the rear", "on the far side",
        "further back", "farther back", "further away", "farther away"}) {
    t.direction(p, Relation::Behind, false);
  }
  t.direction("back", Relation::Behind, false, true);
  t.direction("rear", Relation::Behind, false, true);
  // On top of the anchor.
  for (const std::string p :
       {"on top of", "on the top of", "at the top of", "onto the top of", "on", "onto", "on to", "upon",
        "atop", "above", "resting on", "sitting on", "stacked on", "stack it on", "on the surface of"}) {
    t.kind(p, PhraseKind::On, false, Relation::On);
  }
  for (const std::string p : {"over", "into", "inside", "in"}) t.kind(p, PhraseKind::On, true, Relation::On);
  // Next to: the best free side.
  for (const std::string p : {"next to",        "beside",         "near",
                              "near to",        "nearby",         "close to",
                              "close by",       "closer to",      "near by",
                              "alongside",      "alongside of",   "adjacent to",
                              "at the side of", "to the side of", "on the side of",
                              "by the side of", "not far from",   "in the vicinity of",
                              "close beside",   "right by",       "next"}) {
    t.kind(p, PhraseKind::Near);
  }
  for (const std::string p : {"by", "around", "against"}) t.kind(p, PhraseKind::Near, true);
  // With a group (the near rule over every member).
  for (const std::string p :
       {"with", "together with", "along with", "in with", "among", "amid", "where", "in the same place as",
        "in the same spot as", "in the same area as", "join", "next to where", "near where", "by where"}) {
    t.kind(p, PhraseKind::With, true);
  }
  for (const std::string p :
       {"between", "in between", "betwixt", "halfway between", "midway between", "in the middle of",
        "in the gap between", "in the space between", "inbetween"}) {
    t.kind(p, PhraseKind::Between);
  }
  for (const std::string p : {"under", "underneath", "below", "beneath"}) t.kind(p, PhraseKind::Unsupported);
  for (const auto& [word, h] : {std::pair<std::string, Hand>{"left", Hand::Left}, {"right", Hand::Right}}) {
    for (const std::string p : {"W handed", "W hander", "W hand", "my W", "W handedness"}) {
      std::string phrase = p;
      phrase.replace(phrase.find('W'), 1, word);
      t.hand(phrase, h);
    }
  }
  t.hand("lefty", Hand::Left);
  t.hand("southpaw", Hand::Left);
  t.hand("righty", Hand::Right);
  return t.done();
}

}  // namespace

const std::vector<PhraseEntry>& phrase_table() {
  static const std::vector<PhraseEntry> table = build_table();
  return table;
}

std::vector<const PhraseEntry*> match_phrases(const Tokens& tokens, std::size_t at) {
  std::vector<const PhraseEntry*> out;
  for (const auto& e : phrase_table()) {
    if (at + e.words.size() > tokens.size()) continue;
    if (std::equal(e.words.begin(), e.words.end(), tokens.begin() + static_cast<std::ptrdiff_t>(at))) {
      out.push_back(&e);
    }
  }
  return out;
}

Axis2 relation_axes(Relation r) {
  switch (r) {
    case Relation::Left:
      return {-1, 0};
    case Relation::Right:
      return {1, 0};
    case Relation::Front:
      return {0, -1};
    case Relation::Behind:
      return {0, 1};
    case Relation::LeftFront:
      return {-1, -1};
    case Relation::LeftBehind:
      return {-1, 1};
    case Relation::RightFront:
      return {1, -1};
    case Relation::RightBehind:
      return {1, 1};
    case Relation::On:
      return {0, 0};
  }
  return {0, 0};
}

std::optional<Relation> combine(Relation a, Relation b) {
  const Axis2 u = relation_axes(a), v = relation_axes(b);
  // Exactly one side and one depth, from different phrases.
  if (u.x != 0 && u.y != 0) return std::nullopt;
  if (v.x != 0 && v.y != 0) return std::nullopt;
  const int x = u.x != 0 ? u.x : v.x, y = u.y != 0 ? u.y : v.y;
  if (x == 0 || y == 0 || (u.x != 0 && v.x != 0) || (u.y != 0 && v.y != 0)) return std::nullopt;
  if (x < 0) return y < 0 ? Relation::LeftFront : Relation::LeftBehind;
  return y < 0 ? Relation::RightFront : Relation::RightBehind;
}

}  // namespace gopla::plugins::rule_based
