#include "parser.hpp"

#include <algorithm>
#include <set>

namespace gopla::plugins::rule_based {

namespace {

bool starts_noun_phrase(const Tokens& t, std::size_t k, const ReferenceContext& context) {
  return k < t.size() && parse_reference(t, k, context).has_value();
}

// A phrase with its crossing direction appended: "behind" + "and to the right of".
struct DirectionPhrase {
  Relation relation;
  bool closed = true;
  std::size_t end = 0;
};

DirectionPhrase with_compound(const Tokens& t, const PhraseEntry& e, std::size_t end) {
  DirectionPhrase d{*e.relation, e.closed, end};
  if (end + 1 < t.size() && (t[end] == "and" || t[end] == ",")) {
    for (const auto* second : match_phrases(t, end + 1)) {
      if (second->kind != PhraseKind::Direction) continue;
      if (auto r = combine(*e.relation, *second->relation)) {
        return {*r, second->closed, end + 1 + second->words.size()};
      }
    }
  }
  return d;
}

// Anchors of a closed phrase: one noun phrase, more joined by "and" ("left of
// the mug and the bottle"), or two for "between A and B".
std::vector<Reference> parse_anchors(const Tokens& t, std::size_t at, PhraseKind kind,
                                     const ReferenceContext& context, std::size_t* end) {
  std::vector<Reference> out;
  auto first = parse_reference(t, at, context);
  if (!first) return out;
  out.push_back(*first);
  std::size_t k = first->end;
  while (k + 1 < t.size() && (t[k] == "and" || (kind == PhraseKind::Between && t[k] == ","))) {
    auto next = parse_reference(t, k + 1, context);
    if (!next) break;
    out.push_back(*next);
    k = next->end;
    if (kind == PhraseKind::Between && out.size() == 2) break;
  }
  *end = k;
  return out;
}

}  // namespace

ParsedInstruction parse_instruction(const Tokens& t, const ReferenceContext& context) {
  ParsedInstruction out;
  std::vector<OpenPhrase> open;
  // "left of and in front of the bowl": phrases that share the anchor of the
  // next complete clause.
  std::vector<Clause> sharing;
  std::size_t i = 0;
  while (i < t.size()) {
    if (is_boundary(t[i])) {
      ++i;
      continue;
    }
    bool consumed = false;
    for (const auto* e : match_phrases(t, i)) {
      if (e->bare) continue;  // bare words only combine
      const std::size_t phrase_end = i + e->words.size();
      if (e->kind == PhraseKind::Hand) {
        out.hand = e->hand;
        out.hand_phrase = join(t, i, phrase_end);
        i = phrase_end;
        consumed = true;
        break;
      }
      Clause c;
      c.kind = e->kind;
      c.relation = e->relation;
      c.weak = e->weak;
      std::size_t j = phrase_end;
      bool closed = e->closed;
      if (e->kind == PhraseKind::Direction) {
        const DirectionPhrase d = with_compound(t, *e, phrase_end);
        c.relation = d.relation;
        closed = d.closed;
        j = d.end;
      }
      c.phrase = join(t, i, j);
      if (!closed) {
        if (starts_noun_phrase(t, j, context)) continue;  // "on the left mug": a shorter phrase reads it
        open.push_back({*c.relation, c.phrase, i});
        i = j;
        consumed = true;
        break;
      }
      std::size_t end = j;
      c.anchors = parse_anchors(t, j, e->kind, context, &end);
      const bool usable = !c.anchors.empty() && (e->kind != PhraseKind::Between || c.anchors.size() == 2 ||
                                                 c.anchors.front().plural);
      bool recognised = false;
      for (const auto& a : c.anchors) recognised = recognised || a.known || a.one || a.others || a.support;
      if (!usable || (c.weak && !recognised)) {
        if (c.weak) continue;
        if (c.anchors.empty() && j + 1 < t.size() && t[j] == "and" &&
            (e->kind == PhraseKind::Direction || e->kind == PhraseKind::On)) {
          sharing.push_back(c);
          i = j + 1;
          consumed = true;
          break;
        }
        out.dangling.push_back(c.phrase);
        i = i + 1;
        consumed = true;
        break;
      }
      // "on the laptop's right-hand side" says right of the laptop.
      if (c.anchors.size() == 1 && c.anchors.front().possessive) {
        c.kind = PhraseKind::Direction;
        c.relation = c.anchors.front().possessive;
        c.anchors.front().possessive.reset();
        c.weak = false;
      }
      for (Clause& shared : sharing) {
        shared.anchors = c.anchors;
        out.clauses.push_back(std::move(shared));
      }
      sharing.clear();
      out.clauses.push_back(std::move(c));
      i = end;
      consumed = true;
      break;
    }
    if (consumed) continue;
    if (auto ref = parse_reference(t, i, context, false); ref && ref->end > i) {
      if (ref->possessive) {
        // "to the mug's left"
        Clause c;
        c.kind = PhraseKind::Direction;
        c.relation = ref->possessive;
        c.phrase = ref->text;
        ref->possessive.reset();
        c.anchors.push_back(*ref);
        out.clauses.push_back(std::move(c));
      } else {
        if (ref->position) open.push_back({*ref->position, ref->text, i});
        out.mentions.push_back(*ref);
      }
      i = ref->end;
      continue;
    }
    ++i;
  }
  for (const Clause& c : sharing) out.dangling.push_back(c.phrase);
  // "the blue one" takes its category from the last object word before it
  // ("two books; put it on the green one"); with none, the resolver uses the object's.
  std::vector<Reference*> in_order;
  for (auto& c : out.clauses) {
    for (auto& a : c.anchors) in_order.push_back(&a);
  }
  for (auto& m : out.mentions) in_order.push_back(&m);
  std::sort(in_order.begin(), in_order.end(),
            [](const Reference* a, const Reference* b) { return a->begin < b->begin; });
  // "between the blue and the red mug"
  for (auto& c : out.clauses) {
    if (c.anchors.size() == 2 && c.anchors[0].one && c.anchors[0].category.empty() && c.anchors[1].known) {
      c.anchors[0].category = c.anchors[1].category;
      c.anchors[0].known = true;
    }
  }
  // The object of a placing verb ("put the pen") is the object being placed, not an antecedent.
  static const std::set<std::string> verbs{"put",   "place", "set",  "move",  "leave",
                                           "pop",   "stick", "hold", "keep",  "get",
                                           "bring", "drop",  "lay",  "stand", "position"};
  std::string last;
  for (Reference* r : in_order) {
    if (r->one && r->category.empty() && !last.empty()) r->category = last;
    const bool placed = r->begin > 0 && verbs.count(t[r->begin - 1]) != 0;
    if (r->known && !r->category.empty() && !placed) last = r->category;
  }
  // Open directions refine the clause before them, else the one after them.
  for (const auto& o : open) {
    Clause* target = nullptr;
    std::size_t best = 0;
    for (auto& c : out.clauses) {
      const std::size_t at = c.anchors.empty() ? 0 : c.anchors.front().begin;
      if (at <= o.at && (target == nullptr || at >= best)) {
        target = &c;
        best = at;
      }
    }
    if (target == nullptr && !out.clauses.empty()) target = &out.clauses.front();
    if (target != nullptr && !target->refine) {
      target->refine = o.relation;
    } else if (target == nullptr) {
      out.dangling.push_back(o.phrase);
    }
  }
  return out;
}

}  // namespace gopla::plugins::rule_based
