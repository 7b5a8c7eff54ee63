#include "handedness.hpp"

namespace gopla::plugins::rule_based {

const std::vector<std::string>& default_work_objects() {
  static const std::vector<std::string> list{"keyboard", "laptop", "monitor", "notebook",
                                             "book",     "tablet", "plate",   "bowl"};
  return list;
}

const Detection* main_work_object(const Detections& detections, const Resolver& resolver,
                                  const std::vector<std::string>& priority, std::string* why) {
  for (const auto& category : priority) {
    std::vector<const Detection*> members;
    for (const auto& d : detections.items) {
      if (resolver.category_of(d) == category) members.push_back(&d);
    }
    if (members.empty()) continue;
    if (why != nullptr) {
      *why = "the " + category + " is the main work object" +
             (members.size() > 1 ? std::string(" (of several, the one nearest the middle)") : "");
    }
    return resolver.nearest_centre(members);
  }
  std::vector<const Detection*> all;
  for (const auto& d : detections.items) all.push_back(&d);
  const Detection* chosen = resolver.nearest_centre(all);
  if (chosen != nullptr && why != nullptr) {
    *why = "no work object (" + std::to_string(priority.size()) +
           " known kinds) in the scene, so the object " + "nearest the middle, " + describe(*chosen);
  }
  return chosen;
}

}  // namespace gopla::plugins::rule_based
