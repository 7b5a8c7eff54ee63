#include "reference.hpp"

#include <cmath>
#include <map>
#include <set>

#include "phrases.hpp"

namespace gopla::plugins::rule_based {

namespace {

bool is_determiner(const std::string& w) {
  static const std::set<std::string> words{"the",   "a",     "an",  "my",    "your", "our",   "this", "that",
                                           "these", "those", "its", "their", "his",  "her",   "some", "any",
                                           "both",  "all",   "two", "three", "each", "every", "yon"};
  return words.count(w) != 0;
}

int ordinal_of(const std::string& w) {
  static const std::map<std::string, int> words{{"first", 1}, {"second", 2}, {"third", 3},   {"fourth", 4},
                                                {"fifth", 5}, {"sixth", 6},  {"seventh", 7}, {"eighth", 8},
                                                {"ninth", 9}, {"tenth", 10}};
  auto it = words.find(w);
  return it == words.end() ? 0 : it->second;
}

Pick direction_pick(double x, double y, std::string words) {
  return Pick{Pick::Type::Direction, Eigen::Vector2d(x, y).normalized(), std::move(words)};
}

// Adjectives that pick one member: "the leftmost mug", "the far one", "the big bowl".
std::optional<Pick> pick_adjective(const std::string& w) {
  static const std::map<std::string, std::pair<double, double>> directions{
      {"leftmost", {-1, 0}}, {"left", {-1, 0}},      {"rightmost", {1, 0}}, {"right", {1, 0}},
      {"front", {0, -1}},    {"frontmost", {0, -1}}, {"nearest", {0, -1}},  {"closest", {0, -1}},
      {"near", {0, -1}},     {"nearer", {0, -1}},    {"closer", {0, -1}},   {"back", {0, 1}},
      {"backmost", {0, 1}},  {"rear", {0, 1}},       {"rearmost", {0, 1}},  {"far", {0, 1}},
      {"farthest", {0, 1}},  {"furthest", {0, 1}},   {"farther", {0, 1}},   {"further", {0, 1}},
      {"distant", {0, 1}}};
  if (auto it = directions.find(w); it != directions.end()) {
    return direction_pick(it->second.first, it->second.second, w);
  }
  static const std::map<std::string, Pick::Type> others{
      {"middle", Pick::Type::Middle},    {"central", Pick::Type::Middle},    {"center", Pick::Type::Middle},
      {"biggest", Pick::Type::Largest},  {"largest", Pick::Type::Largest},   {"big", Pick::Type::Largest},
      {"large", Pick::Type::Largest},    {"bigger", Pick::Type::Largest},    {"larger", Pick::Type::Largest},
      {"huge", Pick::Type::Largest},     {"smallest", Pick::Type::Smallest}, {"small", Pick::Type::Smallest},
      {"smaller", Pick::Type::Smallest}, {"little", Pick::Type::Smallest},   {"tiny", Pick::Type::Smallest},
      {"tallest", Pick::Type::Tallest},  {"tall", Pick::Type::Tallest},      {"taller", Pick::Type::Tallest},
      {"highest", Pick::Type::Tallest},  {"shortest", Pick::Type::Shortest}, {"short", Pick::Type::Shortest},
      {"lowest", Pick::Type::Shortest},  {"flat", Pick::Type::Shortest}};
  if (auto it = others.find(w); it != others.end()) return Pick{it->second, Eigen::Vector2d::Zero(), w};
  return std::nullopt;
}

// Words that end a noun phrase and can never be an unknown head noun.
bool is_stop(const std::string& w) {
  static const std::set<std::string> words{
      "and",   "or",     "of",    "from", "please", "it",     "them", "me",     "you",   "i",     "we",
      "he",    "she",    "they",  "is",   "are",    "am",     "be",   "was",    "put",   "place", "set",
      "move",  "leave",  "to",    "that", "which",  "where",  "who",  "there",  "here",  "so",    "then",
      "now",   "thanks", "thank", "if",   "but",    "at",     "as",   "for",    "than",  "one",   "ones",
      "other", "others", "rest",  "can",  "could",  "would",  "will", "should", "do",    "not",   "no",
      "yes",   "help",   "want",  "like", "need",   "'s",     "up",   "down",   "away",  "too",   "also",
      "very",  "really", "side",  "end",  "edge",   "corner", "hand", "spot",   "place", "area",  "part",
      "space", "room",   "way",   "bit",  "top",    "middle"};
  return words.count(w) != 0 || is_boundary(w);
}

bool starts_hand(const Tokens& t, std::size_t k) {
  for (const auto* e : match_phrases(t, k)) {
    if (e->kind == PhraseKind::Hand) return true;
  }
  return false;
}

bool starts_phrase(const Tokens& t, std::size_t k) {
  for (const auto* e : match_phrases(t, k)) {
    if (!e->bare) return true;
  }
  return false;
}

bool is_viewer(const Tokens& t, std::size_t k, std::size_t* end) {
  // "me", "you", "us", "the camera", "the viewer", "the front", "the edge"
  if (k < t.size() && (t[k] == "me" || t[k] == "you" || t[k] == "us")) {
    *end = k + 1;
    return true;
  }
  if (k + 1 < t.size() && t[k] == "the" &&
      (t[k + 1] == "camera" || t[k + 1] == "viewer" || t[k + 1] == "front" || t[k + 1] == "user")) {
    *end = k + 2;
    return true;
  }
  return false;
}

// The best open direction phrase at k that stands alone (not "of", no noun after it).
std::optional<std::pair<Relation, std::size_t>> open_direction(const Tokens& t, std::size_t k,
                                                               bool allow_bare, const Lexicon& lexicon) {
  const auto matches = match_phrases(t, k);
  if (matches.empty()) return std::nullopt;
  const PhraseEntry* best = matches.front();
  if (best->kind != PhraseKind::Direction || best->closed) return std::nullopt;
  if (best->bare && !allow_bare) return std::nullopt;
  const std::size_t end = k + best->words.size();
  if (end < t.size()) {
    // "on the left mug" is "on" + "the left mug"; "to the left and behind the mug" is a compound.
    if (t[end] == "of" || is_determiner(t[end]) || lexicon.match(t, end) || t[end] == "and")
      return std::nullopt;
  }
  return std::make_pair(*best->relation, end);
}

}  // namespace

bool is_support_word(const std::string& w) {
  static const std::set<std::string> words{
      "desk",    "table", "counter", "countertop",   "worktop",        "workspace",
      "surface", "floor", "shelf",   "bench",        "workbench",      "tabletop",
      "ground",  "desks", "tables",  "work surface", "kitchen counter"};
  return words.count(w) != 0;
}

Eigen::Vector2d relation_vector(Relation r) {
  const Axis2 a = relation_axes(r);
  const Eigen::Vector2d v(a.x, a.y);
  return v.norm() > 0 ? v.normalized() : v;
}

std::optional<Reference> parse_reference(const Tokens& t, std::size_t at, const ReferenceContext& context,
                                         bool anchor) {
  const Lexicon& lexicon = context.lexicon;
  Reference ref;
  ref.begin = at;
  std::size_t k = at;
  bool determiner = false;
  bool one_of = false;
  // Determiners: "the", "one of the", "all of the", "both".
  while (k < t.size()) {
    if (t[k] == "one" && k + 1 < t.size() && t[k + 1] == "of") {
      k += 2;
      determiner = true;
      one_of = true;
      continue;
    }
    if (!is_determiner(t[k]) || starts_hand(t, k)) break;  // "my left hand" is handedness
    if (t[k] == "both" || t[k] == "all" || t[k] == "two" || t[k] == "three" || t[k] == "these" ||
        t[k] == "those") {
      ref.plural = true;
    }
    ++k;
    determiner = true;
    if (k < t.size() && t[k] == "of") ++k;  // "all of the", "both of the"
  }
  std::vector<std::size_t> unknown;  // candidate head words outside the lexicon
  bool head = false;
  for (; k < t.size() && !head; ++k) {
    const std::string& w = t[k];
    if (starts_hand(t, k)) break;  // "a right-handed person"
    // A colour before an object word is an adjective ("the orange mug"), otherwise maybe the object.
    const std::string colour = colour_word(w);
    if (!colour.empty() && k + 1 < t.size() &&
        (lexicon.match(t, k + 1) || t[k + 1] == "one" || t[k + 1] == "ones" ||
         !colour_word(t[k + 1]).empty() || pick_adjective(t[k + 1]) || t[k + 1] == "coloured" ||
         t[k + 1] == "colored")) {
      ref.colours.push_back(colour);
      if (t[k + 1] == "coloured" || t[k + 1] == "colored") ++k;
      continue;
    }
    if (auto m = lexicon.match(t, k)) {
      ref.head = join(t, k, m->end);
      ref.category = m->category;
      ref.known = true;
      ref.plural = ref.plural || m->plural;
      k = m->end - 1;
      head = true;
      break;
    }
    if (!colour.empty()) {
      ref.colours.push_back(colour);  // "the blue one" handled next round; "the red" alone fails below
      continue;
    }
    if (int n = ordinal_of(w)) {
      ref.ordinal = n;
      continue;
    }
    if (w == "last") {
      ref.ordinal = -1;
      continue;
    }
    if (w == "other" || w == "another" || w == "remaining") {
      ref.others = true;
      continue;
    }
    if (auto p = pick_adjective(w); p && k + 1 < t.size() && !is_boundary(t[k + 1]) && t[k + 1] != "of") {
      ref.pick = *p;
      continue;
    }
    if (w == "one" || w == "ones") {
      ref.one = true;
      ref.plural = ref.plural || w == "ones";
      ref.head = w;
      head = true;
      break;
    }
    if (w == "others" || w == "rest") {
      ref.others = true;
      ref.plural = true;
      ref.head = w;
      head = true;
      // "the rest of the mugs"
      if (k + 2 < t.size() && t[k + 1] == "of") {
        std::size_t j = k + 2;
        while (j < t.size() && is_determiner(t[j])) ++j;
        if (auto m = lexicon.match(t, j)) {
          ref.category = m->category;
          ref.known = true;
          ref.head = join(t, j, m->end);
          k = m->end - 1;
        }
      }
      break;
    }
    if (is_support_word(w) || (k + 1 < t.size() && is_support_word(w + " " + t[k + 1]))) {
      ref.support = true;
      ref.head = w;
      if (k + 1 < t.size() && is_support_word(w + " " + t[k + 1])) ++k;
      head = true;
      break;
    }
    if (determiner && !is_stop(w) && !starts_phrase(t, k) && unknown.size() < 3 && !pick_adjective(w)) {
      unknown.push_back(k);
      continue;
    }
    break;
  }
  if (!head && unknown.empty() && (!ref.colours.empty() || ref.pick) && k < t.size() && t[k] == "and") {
    // "between the blue and the red mug": the head comes after the "and".
    ref.one = true;
    ref.head = "one";
    head = true;
    --k;
  }
  if (!head) {
    if (unknown.empty()) return std::nullopt;
    // The last unknown word of a determiner phrase is its head ("the old teapot").
    k = unknown.back() + 1;
    ref.head = t[unknown.back()];
    const auto forms = singular_forms(ref.head);
    ref.category = forms.front();
    ref.plural = ref.plural || forms.front() != ref.head;
    ref.known = false;
  } else {
    k = k + 1;
  }
  // Postmodifiers: "from the left", "on the right", "closest to me", "'s left", "next to the laptop".
  for (bool more = true; more && k < t.size();) {
    more = false;
    std::size_t j = k;
    if ((t[j] == "that" || t[j] == "which") && j + 1 < t.size() && (t[j + 1] == "is" || t[j + 1] == "are"))
      j += 2;
    if (j < t.size() && (t[j] == "counting" || t[j] == "starting" || t[j] == "going")) ++j;
    if (j < t.size() && t[j] == "'s") {
      if (auto d = open_direction(t, j + 1, true, lexicon)) {
        ref.possessive = d->first;
        k = d->second;
      } else {
        // "the mug's left side of"? not a thing; "the mug's handle" is ignored
        k = j + 1;
      }
      break;
    }
    if (j + 1 < t.size() && t[j] == "from") {
      std::size_t e = 0;
      std::size_t q = j + 1;
      if (q < t.size() && t[q] == "the") ++q;
      if (is_viewer(t, j + 1, &e) && t[j + 1] != "the") {
        ref.pick = direction_pick(0, -1, "from " + t[j + 1]);
      } else if (q < t.size() && (t[q] == "left" || t[q] == "right" || t[q] == "front" || t[q] == "back" ||
                                  t[q] == "rear" || t[q] == "camera" || t[q] == "viewer")) {
        const std::string& side = t[q];
        ref.pick = side == "left"                       ? direction_pick(-1, 0, "from the left")
                   : side == "right"                    ? direction_pick(1, 0, "from the right")
                   : (side == "back" || side == "rear") ? direction_pick(0, 1, "from the back")
                                                        : direction_pick(0, -1, "from the front");
        e = q + 1;
        while (e < t.size() && (t[e] == "side" || t[e] == "hand" || t[e] == "end" || t[e] == "edge")) ++e;
      } else {
        break;
      }
      k = e;
      more = true;
      continue;
    }
    const std::string& w = t[j];
    if (w == "closest" || w == "nearest" || w == "near" || w == "nearer" || w == "closer") {
      std::size_t q = j + 1;
      if (q < t.size() && t[q] == "to") ++q;
      std::size_t e = 0;
      if (is_viewer(t, q, &e) && (e >= t.size() || t[e] != "than")) {  // not "closer to me than the mug"
        ref.pick = direction_pick(0, -1, "closest to the viewer");
        k = e;
        more = true;
        continue;
      }
      if (w == "closest" || w == "nearest") {
        if (auto sub = parse_reference(t, q, context); sub && sub->known) {
          ref.near = std::make_shared<Reference>(*sub);
          k = sub->end;
          continue;
        }
      }
      break;
    }
    if (w == "farthest" || w == "furthest" || w == "far") {
      std::size_t q = j + 1;
      if (q < t.size() && (t[q] == "away" || t[q] == "from")) ++q;
      std::size_t e = q;
      if (!is_viewer(t, q, &e)) e = q;
      ref.pick = direction_pick(0, 1, "farthest from the viewer");
      k = e;
      more = true;
      continue;
    }
    if ((w == "in" || w == "at") && j + 2 < t.size() && t[j + 1] == "the" &&
        (t[j + 2] == "middle" || t[j + 2] == "center") && (j + 3 >= t.size() || t[j + 3] != "of")) {
      ref.pick = Pick{Pick::Type::Middle, Eigen::Vector2d::Zero(), "in the middle"};
      k = j + 3;
      more = true;
      continue;
    }
    // "the mug next to the laptop", only when "the mug" alone is ambiguous.
    if (anchor && (w == "next" || w == "beside" || w == "by" || w == "near") && ref.known && context.count &&
        context.count(ref.category) > 1) {
      std::size_t q = j + 1;
      if (w == "next" && q < t.size() && t[q] == "to") ++q;
      if (auto sub = parse_reference(t, q, context); sub && sub->known && sub->category != ref.category) {
        ref.near = std::make_shared<Reference>(*sub);
        k = sub->end;
        continue;
      }
      break;
    }
    if (auto d = open_direction(t, j, false, lexicon)) {
      ref.position = d->first;
      k = d->second;
      more = true;
      continue;
    }
  }
  if (one_of) ref.plural = false;  // "one of the books" is one book
  ref.end = k;
  ref.text = join(t, at, k);
  return ref;
}

}  // namespace gopla::plugins::rule_based
