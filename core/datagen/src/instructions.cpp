// Template instructions of generated samples.
#include "gopla/datagen/instructions.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "gopla/datagen/rng.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::datagen {
namespace {

constexpr std::array<const char*, 11> kColourNames{"red",  "green", "blue",  "yellow", "orange", "purple",
                                                   "pink", "brown", "black", "white",  "grey"};

const geometry::LayoutObject* find_object(const geometry::Layout& layout, int id) {
  for (const auto& o : layout.objects)
    if (o.id == id) return &o;
  return nullptr;
}

std::string capitalised(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

// "to the left of the keyboard and behind the mug" (", " between earlier items).
std::string relation_list(const geometry::Layout& shown, const std::vector<Plan>& plans, Rng& rng,
                          const Appearance& appearance, const std::string& object_class) {
  std::string out;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    if (i > 0) out += (i + 1 == plans.size()) ? " and " : ", ";
    out += relation_phrase(plans[i].relation, static_cast<unsigned>(rng.below(3))) + " " +
           anchor_phrase(shown, plans[i].anchor_id, appearance, object_class);
  }
  return out;
}

}  // namespace

std::string colour_name(const Eigen::Matrix<std::uint8_t, 3, 1>& rgb) {
  std::string best = kColourNames[0];
  double best_d = std::numeric_limits<double>::infinity();
  for (const char* name : kColourNames) {
    const auto c = geometry::colour_by_name(name);
    if (!c) continue;
    const double d = (c->cast<double>() - rgb.cast<double>()).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = name;
    }
  }
  return best;
}

std::string anchor_phrase(const geometry::Layout& shown, int id, const Appearance& appearance,
                          const std::string& object_class) {
  const geometry::LayoutObject* o = find_object(shown, id);
  if (o == nullptr) throw InputError("instructions: anchor " + std::to_string(id) + " is not in the layout");
  auto colour_of = [&](const geometry::LayoutObject& x) -> std::optional<std::string> {
    if (auto it = appearance.find(x.id); it != appearance.end() && !it->second.empty()) return it->second;
    if (x.colour) return colour_name(*x.colour);
    return std::nullopt;
  };
  std::vector<const geometry::LayoutObject*> same;
  for (const auto& other : shown.objects)
    if (other.id != id && other.category == o->category) same.push_back(&other);
  if (same.empty()) return (o->category == object_class ? "the other " : "the ") + o->category;
  if (const auto mine = colour_of(*o)) {
    const bool unique =
        std::none_of(same.begin(), same.end(), [&](const auto* x) { return colour_of(*x) == mine; });
    if (unique) return "the " + *mine + " " + o->category;
  }
  auto extreme = [&](int axis, double sign) {
    return std::all_of(same.begin(), same.end(),
                       [&](const auto* x) { return sign * (o->position[axis] - x->position[axis]) > 0.03; });
  };
  if (extreme(0, -1)) return "the leftmost " + o->category;
  if (extreme(0, 1)) return "the rightmost " + o->category;
  if (extreme(1, -1)) return "the front " + o->category;
  if (extreme(1, 1)) return "the back " + o->category;
  return "the " + o->category;
}

bool anchor_is_distinct(const geometry::Layout& shown, int id, const Appearance& appearance) {
  const geometry::LayoutObject* o = find_object(shown, id);
  if (o == nullptr) return false;
  const bool alone =
      std::none_of(shown.objects.begin(), shown.objects.end(),
                   [&](const geometry::LayoutObject& x) { return x.id != id && x.category == o->category; });
  return alone || anchor_phrase(shown, id, appearance) != "the " + o->category;
}

std::string relation_phrase(Relation relation, unsigned variant) {
  static const std::array<std::array<const char*, 3>, 9> phrases{{
      {"to the left of", "left of", "on the left side of"},
      {"to the right of", "right of", "on the right side of"},
      {"in front of", "in front of", "just in front of"},
      {"behind", "behind", "at the back of"},
      {"in front of and to the left of", "to the front left of", "diagonally in front and left of"},
      {"behind and to the left of", "to the back left of", "diagonally behind and left of"},
      {"in front of and to the right of", "to the front right of", "diagonally in front and right of"},
      {"behind and to the right of", "to the back right of", "diagonally behind and right of"},
      {"on", "on top of", "on top of"},
  }};
  return phrases[static_cast<std::size_t>(relation)][variant % 3];
}

bool opposite(Relation a, Relation b) {
  auto pair = [&](Relation x, Relation y) { return (a == x && b == y) || (a == y && b == x); };
  return pair(Relation::Left, Relation::Right) || pair(Relation::Front, Relation::Behind) ||
         pair(Relation::LeftFront, Relation::RightBehind) || pair(Relation::LeftBehind, Relation::RightFront);
}

std::vector<Instruction> make_instructions(const geometry::Layout& shown, const std::string& object_class,
                                           const std::vector<PlanSubset>& subsets, int per_subset,
                                           std::uint64_t seed, const Appearance& appearance) {
  Rng rng(seed);
  const std::string obj = "the " + object_class;
  std::vector<Instruction> out;
  for (std::size_t s = 0; s < subsets.size(); ++s) {
    const std::vector<Plan>& plans = subsets[s].plans;
    if (plans.empty()) continue;
    int made = 0;
    if (plans.size() == 2 && opposite(plans[0].relation, plans[1].relation) && per_subset > 0) {
      const std::string a = anchor_phrase(shown, plans[0].anchor_id, appearance, object_class);
      const std::string b = anchor_phrase(shown, plans[1].anchor_id, appearance, object_class);
      static const std::array<const char*, 3> forms{"put {o} between {a} and {b}.",
                                                    "{O} goes between {a} and {b}.",
                                                    "could you set {o} down between {a} and {b}?"};
      std::string t = forms[static_cast<std::size_t>(rng.below(forms.size()))];
      auto replace = [&](const std::string& key, const std::string& value) {
        for (std::size_t p; (p = t.find(key)) != std::string::npos;) t.replace(p, key.size(), value);
      };
      replace("{o}", obj);
      replace("{O}", capitalised(obj));
      replace("{a}", a);
      replace("{b}", b);
      out.push_back({capitalised(t), s, "between"});
      ++made;
    }
    static const std::array<std::pair<const char*, const char*>, 7> forms{{
        {"put", "Put {o} {r}."},
        {"could-you", "Could you place {o} {r}?"},
        {"goes", "{O} goes {r}."},
        {"want", "I'd like {o} {r}, please."},
        {"place", "Place {o} {r}."},
        {"can-you", "Can you move {o} so it is {r}?"},
        {"where", "Set {o} down {r}."},
    }};
    // Distinct templates within a subset while there are enough.
    std::vector<std::size_t> order(forms.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
    for (std::size_t k = 0; made < per_subset; ++k, ++made) {
      const auto& [form, pattern] = forms[order[k % order.size()]];
      std::string t = pattern;
      const std::string r = relation_list(shown, plans, rng, appearance, object_class);
      auto replace = [&](const std::string& key, const std::string& value) {
        for (std::size_t p; (p = t.find(key)) != std::string::npos;) t.replace(p, key.size(), value);
      };
      replace("{o}", obj);
      replace("{O}", capitalised(obj));
      replace("{r}", r);
      out.push_back({t, s, form});
    }
  }
  return out;
}

}  // namespace gopla::datagen
