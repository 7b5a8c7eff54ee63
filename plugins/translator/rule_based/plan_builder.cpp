#include "plan_builder.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "free_side.hpp"
#include "gopla/kernel/error.hpp"
#include "handedness.hpp"

namespace gopla::plugins::rule_based {

namespace {

const char* kExamples =
    "e.g. 'put the pen to the left of the mug', 'next to the blue bottle', 'between the laptop and the "
    "lamp', "
    "'behind and to the right of the keyboard', 'with the other mugs' or 'I am left-handed'";

Plan make_plan(const Detection& d, Relation r) {
  return Plan{d.id, d.class_name, r};
}

std::string relation_text(Relation r) {
  if (r == Relation::On) return "on";
  if (r == Relation::Behind) return "behind";
  if (r == Relation::Front) return "in front of";
  return std::string(to_string(r)) + " of";
}

std::string metres(double m) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << m << " m";
  return s.str();
}

class Builder {
 public:
  Builder(const ParsedInstruction& parsed, const Resolver& resolver, const Detections& detections,
          const BuildOptions& options)
      : parsed_(parsed), resolver_(resolver), detections_(detections), options_(options) {}

  void clause(const Clause& c) {
    switch (c.kind) {
      case PhraseKind::Direction:
      case PhraseKind::On:
        directional(c);
        break;
      case PhraseKind::Near:
      case PhraseKind::With:
        near(c);
        break;
      case PhraseKind::Between:
        between(c);
        break;
      case PhraseKind::Hand:
      case PhraseKind::Unsupported:
        break;
    }
  }

  void handedness() {
    std::string why;
    const Detection* work = main_work_object(detections_, resolver_, options_.work_objects, &why);
    if (work == nullptr)
      throw InfeasibleError("anchor_not_found", "the scene has no objects to place the object by");
    const Relation side = *parsed_.hand == Hand::Left ? Relation::Left : Relation::Right;
    add(make_plan(*work, side),
        "'" + parsed_.hand_phrase + "': " + relation_text(side) + " " + describe(*work) + " (" + why + ")");
  }

  void note(std::string n) { notes_.push_back(std::move(n)); }
  [[nodiscard]] bool empty() const { return plans_.items.empty(); }

  // Two relations to one anchor that no place satisfies at once ("left of and
  // right of the bowl", "on and behind the box"): the product of their maps
  // is empty, and dropping one would place somewhere the user did not ask.
  void check_contradictions() const {
    for (std::size_t a = 0; a < plans_.items.size(); ++a) {
      for (std::size_t b = a + 1; b < plans_.items.size(); ++b) {
        const Plan& p = plans_.items[a];
        const Plan& q = plans_.items[b];
        if (p.anchor_id != q.anchor_id) continue;
        const bool one_on = (p.relation == Relation::On) != (q.relation == Relation::On);
        const bool opposed = p.relation != Relation::On && q.relation != Relation::On &&
                             relation_vector(p.relation).dot(relation_vector(q.relation)) < -0.5;
        if (!one_on && !opposed) continue;
        const Detection* anchor = nullptr;
        for (const auto& d : detections_.items) {
          if (d.id == p.anchor_id) anchor = &d;
        }
        // A stream, not operator+: GCC 12 warns falsely (-Wrestrict, PR 105651) on the chain.
        std::ostringstream message;
        message << "'" << relation_text(p.relation) << "' and '" << relation_text(q.relation) << "' "
                << (anchor != nullptr ? describe(*anchor) : std::string("the same object"))
                << " contradict each other: no place is both; name one of them, or two different objects";
        throw InputError(message.str());
      }
    }
  }

  Plans finish() {
    check_contradictions();
    plans_.translator = "rule_based";
    std::string r;
    for (const auto& part : parts_) r += (r.empty() ? "" : "; ") + part;
    for (const auto& n : notes_) r += (r.empty() ? "" : "; ") + n;
    plans_.rationale = r;
    return std::move(plans_);
  }

 private:
  void add(const Plan& p, std::string why) {
    for (const auto& have : plans_.items) {
      if (have.anchor_id == p.anchor_id && have.relation == p.relation) return;
    }
    plans_.items.push_back(p);
    parts_.push_back(std::move(why));
  }

  Resolved resolve(const Reference& ref) {
    Resolved r = resolver_.resolve(ref);
    notes_.insert(notes_.end(), r.notes.begin(), r.notes.end());
    return r;
  }

  void directional(const Clause& c) {
    Relation rel = *c.relation;
    if (c.refine && rel != Relation::On) {
      if (auto both = combine(rel, *c.refine)) rel = *both;
    }
    for (const auto& ref : c.anchors) {
      const Resolved r = resolve(ref);
      const Detection* anchor = extreme_member(r.members, rel, resolver_.centre());
      std::string why =
          "'" + c.phrase + " " + ref.text + "': " + relation_text(rel) + " " + describe(*anchor);
      if (r.members.size() > 1) {
        why += rel == Relation::On
                   ? " (of " + std::to_string(r.members.size()) + ", the one nearest the middle)"
                   : " (the outermost of " + std::to_string(r.members.size()) + ")";
      }
      add(make_plan(*anchor, rel), why);
    }
    if (parsed_.hand) note("'" + parsed_.hand_phrase + "' ignored: the instruction names the side");
  }

  void near(const Clause& c) {
    for (const auto& ref : c.anchors) {
      const Resolved r = resolve(ref);
      std::optional<Relation> side;
      std::string reason;
      if (c.refine && *c.refine != Relation::On) {
        side = c.refine;
        reason = "the side said";
      } else if (ref.position && !r.refined_by_position && r.members.size() == 1) {
        side = ref.position;
        reason = "the side said";
      } else if (parsed_.hand) {
        side = *parsed_.hand == Hand::Left ? Relation::Left : Relation::Right;
        reason = "the hand side, '" + parsed_.hand_phrase + "'";
      }
      const std::string said = "'" + c.phrase + " " + ref.text + "': ";
      if (side) {
        const Detection* anchor = extreme_member(r.members, *side, resolver_.centre());
        add(make_plan(*anchor, *side),
            said + relation_text(*side) + " " + describe(*anchor) + " (" + reason + ")");
        continue;
      }
      // The best free side of the member with the most room: next to a group means by any of its members.
      const Detection* best_anchor = nullptr;
      SideRoom best{};
      for (const auto* member : r.members) {
        const SideRoom s =
            best_side(side_rooms(detections_, *member, options_.object_size), options_.near_preference);
        if (best_anchor == nullptr || s.room > best.room + kRoomTolerance) {
          best_anchor = member;
          best = s;
        }
      }
      std::string why = said + relation_text(best.side) + " " + describe(*best_anchor) +
                        " (the side with the most room, " + metres(best.room) +
                        (best.room >= kRoomCap ? " or more" : "");
      if (r.members.size() > 1) why += ", among " + std::to_string(r.members.size()) + " " + r.category + "s";
      add(make_plan(*best_anchor, best.side), why + ")");
    }
  }

  void between(const Clause& c) {
    const Detection* a = nullptr;
    const Detection* b = nullptr;
    if (c.anchors.size() == 2) {
      a = resolve(c.anchors[0]).members.front();
      const Resolved rb = resolve(c.anchors[1]);
      b = rb.members.front();
      if (a == b && rb.members.size() > 1) b = rb.members[1];
      // The same words twice is the instruction's fault; two different
      // references ("the leftmost and the rightmost glasses case") that find
      // one object are the scene's: it has only one.
      if (a == b && c.anchors[0].text != c.anchors[1].text) {
        throw InfeasibleError("anchor_not_found",
                              "'" + c.phrase + " " + c.anchors[0].text + " and " + c.anchors[1].text +
                                  "' needs two objects, but both name " + describe(*a) + " in this scene");
      }
      if (a == b) {
        throw InputError("'" + c.phrase + " " + c.anchors[0].text + " and " + c.anchors[1].text +
                         "' names the same object twice; name two different objects");
      }
    } else {
      const Resolved r = resolve(c.anchors.front());
      if (r.members.size() < 2) {
        throw InfeasibleError("anchor_not_found", "'" + c.phrase + " " + c.anchors.front().text +
                                                      "' needs two objects but the scene has one " +
                                                      r.category + "; " + resolver_.scene_listing());
      }
      // Of several, the two closest to each other: the gap between them is the one meant.
      double best = 0;
      for (std::size_t i = 0; i < r.members.size(); ++i) {
        for (std::size_t j = i + 1; j < r.members.size(); ++j) {
          const double d = (r.members[i]->center - r.members[j]->center).head<2>().norm();
          if (a == nullptr || d < best - 1e-9) {
            a = r.members[i];
            b = r.members[j];
            best = d;
          }
        }
      }
      if (r.members.size() > 2)
        note("of " + std::to_string(r.members.size()) + " " + r.category + "s, took the closest pair");
    }
    const auto [pa, pb] = between_plans(*a, *b);
    const std::string said = "'" + c.phrase + "': ";
    add(pa, said + relation_text(pa.relation) + " " + describe(*a));
    add(pb, said + relation_text(pb.relation) + " " + describe(*b));
  }

  const ParsedInstruction& parsed_;
  const Resolver& resolver_;
  const Detections& detections_;
  const BuildOptions& options_;
  Plans plans_;
  std::vector<std::string> parts_, notes_;
};

}  // namespace

std::pair<Plan, Plan> between_plans(const Detection& a, const Detection& b) {
  const Eigen::Vector2d ab = (b.center - a.center).head<2>();
  const Relation towards_b = relation_for_angle(std::atan2(ab.y(), ab.x()));
  const Relation towards_a = relation_for_angle(std::atan2(-ab.y(), -ab.x()));
  return {make_plan(a, towards_b), make_plan(b, towards_a)};
}

const Detection* extreme_member(const std::vector<const Detection*>& members, Relation r,
                                const Eigen::Vector2d& centre) {
  const Detection* best = nullptr;
  double best_key = 0;
  const Eigen::Vector2d dir = relation_vector(r);
  for (const auto* d : members) {
    const double key =
        r == Relation::On ? -(d->center.head<2>() - centre).norm() : d->center.head<2>().dot(dir);
    if (best == nullptr || key > best_key + 1e-9 || (std::abs(key - best_key) <= 1e-9 && d->id < best->id)) {
      best = d;
      best_key = key;
    }
  }
  return best;
}

Plans build_plans(const ParsedInstruction& parsed, const Resolver& resolver, const Detections& detections,
                  const BuildOptions& options, const std::string& instruction) {
  Builder builder(parsed, resolver, detections, options);
  // The support is not an anchor: "on the desk, next to the laptop" keeps only the laptop.
  std::vector<Clause> clauses;
  std::vector<std::string> unsupported;
  for (Clause c : parsed.clauses) {
    std::vector<Reference> kept;
    for (const auto& a : c.anchors) {
      if (a.support) {
        builder.note("'" + c.phrase + " " + a.text + "' ignored: the " + a.head +
                     " is the support, not an object on it");
      } else {
        kept.push_back(a);
      }
    }
    if (c.kind == PhraseKind::Unsupported) {
      unsupported.push_back(c.phrase);
      continue;
    }
    if (kept.empty() || (c.kind == PhraseKind::Between && kept.size() < c.anchors.size())) continue;
    c.anchors = std::move(kept);
    clauses.push_back(std::move(c));
  }
  // "help me with the pen" is not a group: weak "with" clauses of one object
  // count only when nothing else is said.
  const bool strong =
      std::any_of(clauses.begin(), clauses.end(), [](const Clause& c) { return c.kind != PhraseKind::With; });
  for (const auto& c : clauses) {
    const bool group = std::any_of(c.anchors.begin(), c.anchors.end(),
                                   [](const Reference& a) { return a.plural || a.others; });
    if (c.kind == PhraseKind::With && strong && !group) continue;
    builder.clause(c);
  }
  if (builder.empty() && parsed.hand) builder.handedness();
  for (const auto& u : unsupported) {
    if (builder.empty()) {
      throw InputError("'" + u +
                       "' is not a relation the rule-based translator can place by (it knows left, right, "
                       "in front of, behind, the four diagonals, on, next to and between), " +
                       kExamples);
    }
    builder.note("'" + u +
                 "' ignored: not one of the relations left, right, front, behind, the diagonals, on");
  }
  if (builder.empty()) {
    std::string what =
        instruction.empty() ? std::string("an empty instruction") : "instruction '" + instruction + "'";
    std::string why = " names no object of the scene to place the object by";
    if (!parsed.dangling.empty())
      why = ": '" + parsed.dangling.front() + "' is not followed by an object of the scene";
    throw InputError(what + why + "; expected a placement relative to an object, " + kExamples);
  }
  return builder.finish();
}

}  // namespace gopla::plugins::rule_based
