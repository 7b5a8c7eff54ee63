// Finds the detections a noun phrase names: category (with plural, alias and
// similar-category fallback), colour, pick ("the leftmost", "second from the
// right", "the far one"), nesting ("the mug closest to the laptop"), and the
// deterministic choice among several ("the mug" with two mugs).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/types/detections.hpp"
#include "lexicon.hpp"
#include "reference.hpp"

namespace gopla::plugins::rule_based {

struct Resolved {
  std::vector<const Detection*> members;  // one, or all of a plural / group
  std::string category;
  // What the resolver decided that the instruction did not say (a synonym,
  // an ambiguous choice), for the rationale; empty when nothing.
  std::vector<std::string> notes;
  bool refined_by_position = false;  // the reference's position picked among several
  // The members stand for the category by a recogniser's guesses only,
  // likeliest first: without a qualifier that chooses, the likeliest is taken.
  bool by_guess = false;
};

// What to do when a singular reference ("the white bowl") matches several
// detections equally well.
enum class Ambiguity {
  NearestMiddle,  // take the one nearest the middle of the support, and say so in the notes
  Report,         // InfeasibleError("ambiguous_anchor") listing the candidates: a robot can ask back
};

class Resolver {
 public:
  // `object_category`: the category of the object being placed ("the others"); may be empty.
  Resolver(const Lexicon& lexicon, const Detections& detections, SimilarityOptions similarity,
           std::string object_category, Ambiguity ambiguity = Ambiguity::NearestMiddle);

  // Throws InfeasibleError("anchor_not_found", ...) when the scene has no such object,
  // InfeasibleError("ambiguous_anchor", ...) for several equal matches under Ambiguity::Report,
  // InputError for "the others" when the object's category is unknown.
  [[nodiscard]] Resolved resolve(const Reference& ref) const;

  // Where salience is measured from: the support's centre when its extent is
  // known, else the centroid of the detections.
  [[nodiscard]] Eigen::Vector2d centre() const { return centre_; }
  [[nodiscard]] const Detection* nearest_centre(const std::vector<const Detection*>& among) const;
  [[nodiscard]] std::string category_of(const Detection& d) const { return lexicon_.canonical(d.class_name); }
  [[nodiscard]] std::size_t count(const std::string& category) const;
  [[nodiscard]] const std::string& object_category() const { return object_category_; }

  // "no 'teapot' in the scene; it has: 2 bottle (red), 3 mug (blue)"
  [[nodiscard]] std::string scene_listing() const;

 private:
  std::vector<const Detection*> of_category(const std::string& category) const;
  // With a recogniser's guesses: keeps the likeliest members of `category`, or,
  // when no detection is named so, takes the one whose guesses score it highest.
  void recognised_first(const std::string& category, std::vector<const Detection*>& members,
                        Resolved& out) const;

  const Lexicon& lexicon_;
  const Detections& detections_;
  SimilarityOptions similarity_;
  std::string object_category_;
  Ambiguity ambiguity_;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
};

// The member most extreme along a pick, or the `ordinal`-th (1-based; -1 = the last).
[[nodiscard]] std::vector<const Detection*> order_by(const std::vector<const Detection*>& members,
                                                     const Pick& pick);

// "mug #3 (blue)"
[[nodiscard]] std::string describe(const Detection& d);

}  // namespace gopla::plugins::rule_based
