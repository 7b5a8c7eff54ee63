#include "prompt.hpp"

#include <cstdio>

namespace gopla::plugins::openai {

namespace {

std::string fixed(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

}  // namespace

nlohmann::json plans_schema(const Detections& detections, int max_plans, bool strict) {
  nlohmann::json ids = nlohmann::json::array();
  for (const auto& d : detections.items) ids.push_back(d.id);
  nlohmann::json relations = nlohmann::json::array();
  for (Relation r : kAllRelations) relations.push_back(std::string(to_string(r)));
  nlohmann::json plan = {{"type", "object"},
                         {"properties",
                          {{"anchor", {{"type", "integer"}, {"enum", ids}}},
                           {"relation", {{"type", "string"}, {"enum", relations}}}}},
                         {"required", {"anchor", "relation"}},
                         {"additionalProperties", false}};
  nlohmann::json plans = {{"type", "array"}, {"items", plan}};
  if (!strict) {
    plans["minItems"] = 1;
    plans["maxItems"] = max_plans;
  }
  return {{"type", "object"},
          {"properties", {{"plans", plans}, {"rationale", {{"type", "string"}}}}},
          {"required", {"plans", "rationale"}},
          {"additionalProperties", false}};
}

std::string system_prompt(const Detections& detections, int max_plans, bool schema_in_prompt) {
  std::string s =
      "You help a robot place an object on a table, desk or counter. You get a person's instruction and the "
      "objects already on the support, each marked in the image with a box and its numeric id. Answer with "
      "plans: each plan is an anchor (the id of one marked object) and a relation saying where the new "
      "object "
      "goes relative to that anchor. All plans must hold at once, so give several only when the instruction "
      "asks for several constraints (\"between the mug and the bowl\" is two plans: right of one, left of "
      "the "
      "other).\n\n"
      "Relations, seen by the person looking at the scene from the camera:\n"
      "- left: to the anchor's left\n"
      "- right: to the anchor's right\n"
      "- front: in front of the anchor, nearer the viewer\n"
      "- behind: behind the anchor, further from the viewer\n"
      "- left-front, left-behind, right-front, right-behind: the diagonals\n"
      "- on: on top of the anchor\n"
      "\"next to\" means the side with the most free room; a left-handed person wants things on the left of "
      "their work object (keyboard, laptop, plate), a right-handed person on the right.\n\n"
      "Reply with one JSON object and nothing else: {\"plans\": [{\"anchor\": ID, \"relation\": RELATION}], "
      "\"rationale\": \"one short sentence\"}, with 1 to " +
      std::to_string(max_plans) + " plans; anchors must be ids of marked objects.";
  if (schema_in_prompt)
    s += "\n\nThe reply must match this JSON Schema:\n" + plans_schema(detections, max_plans, false).dump();
  return s;
}

std::string user_text(const Request& request, const Detections& detections, bool with_image) {
  std::string s = "Instruction: " +
                  (request.instruction.empty() ? std::string("(none: copy the reference arrangement below)")
                                               : request.instruction) +
                  "\n";
  if (!request.object.empty() && request.object.find('/') == std::string::npos)
    s += "Object to place: " + request.object + "\n";
  s += with_image
           ? "Marked objects (ids as in the image; positions in metres on the support: x to the right, "
             "y away from the viewer):\n"
           : "Objects on the support (positions in metres: x to the right, y away from the viewer):\n";
  for (const auto& d : detections.items) {
    s += "- id " + std::to_string(d.id) + ": " + d.class_name;
    if (!d.colour.empty()) s += " (" + d.colour + ")";
    s += " at x=" + fixed(d.center.x()) + " y=" + fixed(d.center.y()) + ", size " + fixed(d.size.x()) +
         " x " + fixed(d.size.y()) + " x " + fixed(d.size.z()) + "\n";
  }
  return s;
}

std::string reference_text() {
  return "Reference arrangement: the next picture shows how the objects should stand. Give the plans that "
         "put the object to place where it stands in the reference, relative to the marked objects of the "
         "scene that also appear there.";
}

std::string repair_text(const std::string& error) {
  return "Your reply was not valid: " + error +
         ". Reply again with only the corrected JSON object, using the ids of the marked objects and the "
         "relations left, right, front, behind, left-front, left-behind, right-front, right-behind, on.";
}

}  // namespace gopla::plugins::openai
