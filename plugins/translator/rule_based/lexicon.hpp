// Object words: the category table's names and aliases and the scene's own
// class names, with their plurals, matched on tokens (longest first); and the
// fallback from a word to a similar category present in the scene.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gopla/geometry/categories.hpp"
#include "gopla/types/detections.hpp"
#include "text.hpp"

namespace gopla::plugins::rule_based {

struct CategoryMatch {
  std::size_t end = 0;   // one past the last token
  std::string category;  // canonical: the table's name, else the scene's class name
  bool plural = false;
};

// A stand-in category found for a word the scene has no instance of.
struct Substitute {
  std::string category;
  double similarity = 0;
};

struct SimilarityOptions {
  double synonym_threshold = 0.55;      // WordNet x size affinity, for words of the table
  double unknown_word_threshold = 0.9;  // WordNet alone, for words outside the table
  // A recogniser's guess that lets a detection named otherwise (or "object")
  // stand for the category asked for, when no detection is named so.
  double least_guess = 0.05;
  // Where no detection is named so, a detection's guesses of similar
  // categories count too, each weighed by how well it stands for the one
  // asked for (Lexicon::stands_for): "the can" finds the segment guessed
  // "canister 0.5", which is how the recogniser confuses the two.
  bool similar_guesses = false;
};

class Lexicon {
 public:
  Lexicon(const geometry::CategoryTable& table, const Detections& detections);

  // The object word at `at`, longest match ("wine glasses" before "glasses").
  [[nodiscard]] std::optional<CategoryMatch> match(const Tokens& tokens, std::size_t at) const;

  // Canonical category of a class name or word ("coffee_mug" -> mug), or the
  // name itself (lower case, '_' as space) when the table does not know it.
  [[nodiscard]] std::string canonical(const std::string& name) const;
  [[nodiscard]] bool known(const std::string& category) const;  // in the table
  [[nodiscard]] const geometry::Category* category(const std::string& name) const;

  // The scene category most similar to `word`, if any reaches its threshold:
  // a table category is compared by WordNet similarity times the affinity of
  // the size ranges (a cup is like a mug, not a spoon); an unknown word by its
  // first two WordNet noun senses alone, with the stricter threshold.
  [[nodiscard]] std::optional<Substitute> substitute(const std::string& word,
                                                     const std::vector<std::string>& scene_categories,
                                                     const SimilarityOptions& options) const;

  // How well `category` stands for the table category `word`: 1 when they
  // are the same, the similarity substitute() compares (WordNet times size
  // affinity) when it reaches synonym_threshold, else 0. 0 for a word outside
  // the table (only the same name matches it).
  [[nodiscard]] double stands_for(const std::string& word, const std::string& category,
                                  const SimilarityOptions& options) const;

 private:
  const geometry::CategoryTable& table_;
  // First word -> entries (words, category, plural), longest first.
  struct Entry {
    Tokens words;
    std::string category;
    bool plural = false;
  };
  std::map<std::string, std::vector<Entry>> entries_;
  void add(const std::string& phrase, const std::string& category);
};

// Affinity in (0, 1] of two size ranges: the geometric mean over the sorted
// extents of min/max of their mid sizes (1 = the same size and shape).
[[nodiscard]] double size_affinity(const geometry::Category& a, const geometry::Category& b);

}  // namespace gopla::plugins::rule_based
