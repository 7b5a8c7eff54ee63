#include "lexicon.hpp"

#include <algorithm>
#include <cmath>

#include "gopla/kernel/error.hpp"

namespace gopla::plugins::rule_based {

namespace {

std::string normal_name(std::string s) {
  for (char& c : s) c = c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

Lexicon::Lexicon(const geometry::CategoryTable& table, const Detections& detections) : table_(table) {
  for (const auto& name : table.names()) {
    const auto* c = table.find(name);
    add(name, name);
    for (const auto& alias : c->aliases) add(alias, name);
  }
  for (const auto& d : detections.items) add(normal_name(d.class_name), canonical(d.class_name));
  for (auto& [first, list] : entries_) {
    std::stable_sort(list.begin(), list.end(),
                     [](const Entry& a, const Entry& b) { return a.words.size() > b.words.size(); });
  }
}

void Lexicon::add(const std::string& phrase, const std::string& category) {
  Tokens words = tokenize(phrase);
  if (words.empty()) return;
  auto put = [&](Tokens w, bool plural) {
    auto& list = entries_[w.front()];
    for (const auto& e : list) {
      if (e.words == w) return;  // the table's own name wins over a scene spelling
    }
    list.push_back({std::move(w), category, plural});
  };
  put(words, false);
  for (const auto& p : plural_forms(words.back())) {
    Tokens plural = words;
    plural.back() = p;
    put(plural, true);
  }
}

std::optional<CategoryMatch> Lexicon::match(const Tokens& tokens, std::size_t at) const {
  if (at >= tokens.size()) return std::nullopt;
  auto it = entries_.find(tokens[at]);
  if (it == entries_.end()) return std::nullopt;
  for (const auto& e : it->second) {
    if (at + e.words.size() > tokens.size()) continue;
    if (std::equal(e.words.begin(), e.words.end(), tokens.begin() + static_cast<std::ptrdiff_t>(at))) {
      return CategoryMatch{at + e.words.size(), e.category, e.plural};
    }
  }
  return std::nullopt;
}

std::string Lexicon::canonical(const std::string& name) const {
  const std::string n = normal_name(name);
  if (const auto* c = table_.resolve(n)) return c->name;
  for (const auto& s : singular_forms(n)) {
    if (const auto* c = table_.resolve(s)) return c->name;
  }
  return n;
}

bool Lexicon::known(const std::string& category) const {
  return table_.find(category) != nullptr;
}

const geometry::Category* Lexicon::category(const std::string& name) const {
  return table_.find(name);
}

double Lexicon::stands_for(const std::string& word, const std::string& category,
                           const SimilarityOptions& options) const {
  const geometry::Category* self = table_.find(word);
  const geometry::Category* other = table_.find(category);
  if (self != nullptr && self == other) return 1;
  if (self == nullptr || other == nullptr) return canonical(word) == canonical(category) ? 1 : 0;
  const double s =
      geometry::functional_similarity(table_, self->name, other->name) * size_affinity(*self, *other);
  return s >= options.synonym_threshold ? s : 0;
}

double size_affinity(const geometry::Category& a, const geometry::Category& b) {
  Eigen::Vector3f sa = (a.size_min + a.size_max) / 2, sb = (b.size_min + b.size_max) / 2;
  std::sort(sa.data(), sa.data() + 3);
  std::sort(sb.data(), sb.data() + 3);
  double product = 1;
  for (int i = 0; i < 3; ++i) {
    const double lo = std::min(sa[i], sb[i]), hi = std::max(sa[i], sb[i]);
    product *= hi > 0 ? lo / hi : 1.0;
  }
  return std::cbrt(product);
}

std::optional<Substitute> Lexicon::substitute(const std::string& word,
                                              const std::vector<std::string>& scene_categories,
                                              const SimilarityOptions& options) const {
  std::optional<Substitute> best;
  auto consider = [&](const std::string& category, double s, double threshold) {
    if (s >= threshold && (!best || s > best->similarity)) best = Substitute{category, s};
  };
  if (const auto* self = table_.find(word)) {
    for (const auto& other : scene_categories) {
      const auto* c = table_.find(other);
      if (c == nullptr || c == self) continue;
      const double s =
          geometry::functional_similarity(table_, self->name, c->name) * size_affinity(*self, *c);
      consider(other, s, options.synonym_threshold);
    }
    return best;
  }
  // A word outside the table: its own WordNet senses (multi-word lemmas use '_').
  std::string lemma = word;
  std::replace(lemma.begin(), lemma.end(), ' ', '_');
  for (const auto& other : scene_categories) {
    const auto* c = table_.find(other);
    if (c == nullptr) continue;
    for (int sense = 1; sense <= 2; ++sense) {
      try {
        consider(other, geometry::wordnet_similarity(lemma + ".n.0" + std::to_string(sense), c->wordnet),
                 options.unknown_word_threshold);
      } catch (const InputError&) {
        break;  // WordNet has no such (further) noun sense
      }
    }
  }
  return best;
}

}  // namespace gopla::plugins::rule_based
