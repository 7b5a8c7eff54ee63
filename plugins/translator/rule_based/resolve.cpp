#include "resolve.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <utility>

#include "gopla/kernel/error.hpp"

namespace gopla::plugins::rule_based {

namespace {

bool colour_matches(const Detection& d, const std::string& colour) {
  // "dark blue", "light-grey" hold the word; spelling variants are normalised.
  std::string word;
  std::string name = d.colour + " ";
  for (char& c : name)
    c = std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : ' ';
  std::istringstream in(name);
  while (in >> word) {
    if (colour_word(word) == colour) return true;
  }
  return false;
}

// The score a recogniser gave `category` for d (canonical names), 0 when none.
double guess_score(const Detection& d, const std::string& category, const Lexicon& lexicon) {
  for (const CategoryScore& g : d.guesses)
    if (lexicon.canonical(g.category) == category) return g.score;
  return 0;
}

std::string two_decimals(double score) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << score;
  return s.str();
}

double volume(const Detection& d) {
  return d.size.x() * d.size.y() * d.size.z();
}

std::string plural_text(const std::string& category, std::size_t n) {
  return std::to_string(n) + " " + category + (n == 1 ? "" : "s");
}

}  // namespace

std::string describe(const Detection& d) {
  std::string s = d.class_name + " #" + std::to_string(d.id);
  if (!d.colour.empty()) s += " (" + d.colour + ")";
  return s;
}

std::vector<const Detection*> order_by(const std::vector<const Detection*>& members, const Pick& pick) {
  std::vector<const Detection*> out = members;
  double mid_x = 0, mid_y = 0;
  for (const auto* d : members) {
    mid_x += d->center.x() / static_cast<double>(members.size());
    mid_y += d->center.y() / static_cast<double>(members.size());
  }
  auto key = [&](const Detection* d) -> double {
    switch (pick.type) {
      case Pick::Type::Direction:
        return -d->center.head<2>().dot(pick.direction);
      case Pick::Type::Middle:
        return std::hypot(d->center.x() - mid_x, d->center.y() - mid_y);
      case Pick::Type::Largest:
        return -volume(*d);
      case Pick::Type::Smallest:
        return volume(*d);
      case Pick::Type::Tallest:
        return -d->size.z();
      case Pick::Type::Shortest:
        return d->size.z();
    }
    return 0;
  };
  // Stable with ids as the last key, so that equal keys order the same every run.
  std::stable_sort(out.begin(), out.end(), [&](const Detection* a, const Detection* b) {
    const double ka = key(a), kb = key(b);
    if (std::abs(ka - kb) > 1e-9) return ka < kb;
    return a->id < b->id;
  });
  return out;
}

Resolver::Resolver(const Lexicon& lexicon, const Detections& detections, SimilarityOptions similarity,
                   std::string object_category, Ambiguity ambiguity)
    : lexicon_(lexicon),
      detections_(detections),
      similarity_(similarity),
      object_category_(std::move(object_category)),
      ambiguity_(ambiguity) {
  if ((detections.support_max - detections.support_min).minCoeff() > 0) {
    centre_ = (detections.support_min + detections.support_max) / 2;
  } else if (!detections.items.empty()) {
    for (const auto& d : detections.items) centre_ += d.center.head<2>();
    centre_ /= static_cast<double>(detections.items.size());
  }
}

void Resolver::recognised_first(const std::string& category, std::vector<const Detection*>& members,
                                Resolved& out) const {
  // Named by a recogniser: the likeliest, and those nearly as likely (a
  // fragment named "bowl" at 0.5 beside a bowl at 0.95 is not a second bowl).
  double best = 0;
  for (const auto* d : members) best = std::max(best, guess_score(*d, category, lexicon_));
  if (best > 0) {
    std::erase_if(members, [&](const Detection* d) {
      return !d->guesses.empty() && guess_score(*d, category, lexicon_) < best / 2;
    });
    return;
  }
  if (!members.empty()) return;
  // None named so: the detections whose guesses rank the category highest,
  // if one gives it a real chance (least_guess), with those nearly as likely
  // (the same rule as above), so that "the left canister" can still choose.
  // With similar_guesses, a guess of a similar category counts, weighed by
  // its similarity: the expected match of the segment with the word.
  auto chance = [&](const Detection& d) {
    if (!similarity_.similar_guesses) return guess_score(d, category, lexicon_);
    double sum = 0;
    for (const CategoryScore& g : d.guesses)
      sum += g.score * lexicon_.stands_for(category, lexicon_.canonical(g.category), similarity_);
    return sum;
  };
  // Every detection with its chance, the likeliest first (in scene order between equals).
  std::vector<std::pair<double, const Detection*>> ranked;
  ranked.reserve(detections_.items.size());
  for (const auto& d : detections_.items) ranked.emplace_back(chance(d), &d);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  if (ranked.empty() || ranked.front().first < similarity_.least_guess) return;
  const double top = ranked.front().first;
  for (const auto& [score, d] : ranked)
    if (score >= top / 2) members.push_back(d);
  out.by_guess = true;
  std::string names;
  for (const auto* d : members) names += (names.empty() ? "" : ", ") + describe(*d);
  out.notes.push_back(
      "nothing was recognised as " + category + " outright; took " + names + ", whose guesses give " +
      category +
      (similarity_.similar_guesses ? " (or a similar category, weighed by its similarity) " : " ") +
      two_decimals(top) + (members.size() > 1 ? " at most" : ""));
}

std::vector<const Detection*> Resolver::of_category(const std::string& category) const {
  std::vector<const Detection*> out;
  for (const auto& d : detections_.items) {
    if (category_of(d) == category) out.push_back(&d);
  }
  return out;
}

std::size_t Resolver::count(const std::string& category) const {
  return of_category(category).size();
}

const Detection* Resolver::nearest_centre(const std::vector<const Detection*>& among) const {
  const Detection* best = nullptr;
  double best_d = 0;
  for (const auto* d : among) {
    const double dist = (d->center.head<2>() - centre_).norm();
    if (best == nullptr || dist < best_d - 1e-9 || (std::abs(dist - best_d) <= 1e-9 && d->id < best->id)) {
      best = d;
      best_d = dist;
    }
  }
  return best;
}

std::string Resolver::scene_listing() const {
  if (detections_.items.empty()) return "the scene has no objects";
  std::string s = "it has: ";
  for (std::size_t i = 0; i < detections_.items.size(); ++i) {
    const auto& d = detections_.items[i];
    s += (i == 0 ? "" : ", ") + std::to_string(d.id) + " " + d.class_name +
         (d.colour.empty() ? "" : " (" + d.colour + ")");
    if (d.class_name == "object" && !d.guesses.empty()) {
      s += " [maybe";
      for (std::size_t k = 0; k < d.guesses.size(); ++k)
        s +=
            std::string(k == 0 ? " " : ", ") + d.guesses[k].category + " " + two_decimals(d.guesses[k].score);
      s += "]";
    }
  }
  return s;
}

Resolved Resolver::resolve(const Reference& ref) const {
  Resolved out;
  std::string category = ref.category;
  if (category.empty() && ref.others) {
    if (object_category_.empty()) {
      throw InputError(
          "'" + ref.text +
          "' refers to objects like the one being placed, but the request's object names no known "
          "category; name them instead, e.g. 'put it with the mugs'");
    }
    category = object_category_;
  }
  std::vector<const Detection*> members;
  if (category.empty() && ref.one) {
    // "the black one" with no object word before it: any object of that colour or place.
    for (const auto& d : detections_.items) members.push_back(&d);
    out.category = "object";
  } else if (category.empty()) {
    throw InputError("'" + ref.text + "' names no object; say which, e.g. 'the blue mug'");
  } else {
    out.category = category;
    members = of_category(category);
    recognised_first(category, members, out);
  }
  if (members.empty() && !category.empty()) {
    std::vector<std::string> present;
    for (const auto& d : detections_.items) {
      const std::string c = category_of(d);
      if (std::find(present.begin(), present.end(), c) == present.end()) present.push_back(c);
    }
    if (auto sub = lexicon_.substitute(category, present, similarity_)) {
      members = of_category(sub->category);
      out.notes.push_back("no " + category + " in the scene, took the similar " + sub->category +
                          " (similarity " + two_decimals(sub->similarity) + ")");
      out.category = sub->category;
    }
  }
  if (members.empty()) {
    throw InfeasibleError("anchor_not_found", "no '" + ref.head + "' in the scene; " + scene_listing());
  }
  // Colours: a detection without a colour is neither kept nor dropped by one.
  for (const auto& colour : ref.colours) {
    std::vector<const Detection*> kept;
    bool any_coloured = false;
    for (const auto* d : members) {
      any_coloured = any_coloured || !d->colour.empty();
      if (colour_matches(*d, colour)) kept.push_back(d);
    }
    if (!any_coloured) {
      out.notes.push_back("the detections carry no colours, so '" + colour + "' was not checked");
      continue;
    }
    if (kept.empty()) {
      throw InfeasibleError("anchor_not_found",
                            "no " + colour + " " + out.category + " in the scene; " + scene_listing());
    }
    members = kept;
  }
  // "the mug closest to the laptop"
  if (ref.near) {
    const Resolved other = resolve(*ref.near);
    const Detection* to = other.members.front();
    std::stable_sort(members.begin(), members.end(), [&](const Detection* a, const Detection* b) {
      return (a->center - to->center).head<2>().norm() < (b->center - to->center).head<2>().norm();
    });
    members.resize(1);
    out.notes.insert(out.notes.end(), other.notes.begin(), other.notes.end());
  }
  std::optional<Pick> pick = ref.pick;
  if (!pick && ref.ordinal != 0) pick = Pick{Pick::Type::Direction, Eigen::Vector2d(-1, 0), "from the left"};
  if (!pick && ref.position && members.size() > 1) {
    pick = Pick{Pick::Type::Direction, relation_vector(*ref.position),
                "on the " + std::string(to_string(*ref.position))};
    out.refined_by_position = true;
  }
  if (pick && members.size() > 1) {
    const auto ordered = order_by(members, *pick);
    const int n = static_cast<int>(ordered.size());
    int index = 0;
    if (ref.ordinal > 0) index = ref.ordinal - 1;
    if (ref.ordinal < 0) index = n - 1;
    if (index >= n) {
      throw InfeasibleError("anchor_not_found", "'" + ref.text + "' asks for number " +
                                                    std::to_string(index + 1) + " but the scene has " +
                                                    plural_text(out.category, members.size()) + "; " +
                                                    scene_listing());
    }
    members = {ordered[static_cast<std::size_t>(index)]};
  } else if (pick && ref.ordinal > 1) {
    throw InfeasibleError("anchor_not_found", "'" + ref.text + "' asks for number " +
                                                  std::to_string(ref.ordinal) + " but the scene has one " +
                                                  out.category + "; " + scene_listing());
  }
  if (!ref.plural && members.size() > 1 && out.by_guess) {
    // Guessed, not named: the likeliest of those left (they are in that order).
    out.notes.push_back("took the likeliest " + out.category + ", " + describe(*members.front()));
    members.erase(members.begin() + 1, members.end());
  }
  if (!ref.plural && members.size() > 1 && ambiguity_ == Ambiguity::Report) {
    std::ostringstream list;
    list.precision(2);
    list << std::fixed;
    for (std::size_t i = 0; i < members.size(); ++i) {
      list << (i == 0 ? "" : "; ") << describe(*members[i]) << " at x=" << members[i]->center.x()
           << " y=" << members[i]->center.y();
    }
    throw InfeasibleError("ambiguous_anchor", "'" + ref.text + "' matches " +
                                                  plural_text(out.category, members.size()) + ": " +
                                                  list.str() + "; say which (e.g. 'the left one')");
  }
  if (!ref.plural && members.size() > 1) {
    // Named by a recogniser and nothing else to choose by: the likeliest,
    // since a second segment called the same is more often a look-alike or
    // a fragment than a second one; the middle only between equals.
    double best = 0;
    for (const auto* d : members) best = std::max(best, guess_score(*d, out.category, lexicon_));
    std::vector<const Detection*> likeliest = members;
    if (best > 0)
      std::erase_if(likeliest,
                    [&](const Detection* d) { return guess_score(*d, out.category, lexicon_) < best; });
    const Detection* chosen = nearest_centre(likeliest);
    out.notes.push_back(
        plural_text(out.category, members.size()) + " match '" + ref.text + "'; took " + describe(*chosen) +
        (likeliest.size() == 1 && best > 0 ? ", the likeliest (" + two_decimals(best) + ")"
                                           : std::string(", the one nearest the middle of the support")));
    members = {chosen};
  }
  out.members = std::move(members);
  return out;
}

}  // namespace gopla::plugins::rule_based
