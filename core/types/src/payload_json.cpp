// JSON renderings of the payload types, used for results and reports.
#include <nlohmann/json.hpp>

#include "gopla/types/affordance.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/scene.hpp"

namespace gopla {

namespace {
nlohmann::json vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
}  // namespace

const Detection* Detections::find(int id) const {
  for (const auto& d : items) {
    if (d.id == id) return &d;
  }
  return nullptr;
}

void gopla_payload_to_json(const Detections& detections, nlohmann::json& out) {
  out = nlohmann::json::object();
  auto items = nlohmann::json::array();
  for (const auto& d : detections.items) {
    items.push_back({{"id", d.id},
                     {"class", d.class_name},
                     {"colour", d.colour},
                     {"score", d.score},
                     {"box", {d.box.x, d.box.y, d.box.width, d.box.height}},
                     {"center", vec(d.center)},
                     {"size", vec(d.size)},
                     {"yaw", d.yaw},
                     {"points", d.points}});
    if (!d.guesses.empty()) {
      auto guesses = nlohmann::json::array();
      for (const CategoryScore& g : d.guesses) guesses.push_back({{"class", g.category}, {"score", g.score}});
      items.back()["guesses"] = guesses;
    }
  }
  out["objects"] = items;
  out["support_min"] = {detections.support_min.x(), detections.support_min.y()};
  out["support_max"] = {detections.support_max.x(), detections.support_max.y()};
}

void gopla_payload_to_json(const Plans& plans, nlohmann::json& out) {
  out = nlohmann::json::object();
  auto items = nlohmann::json::array();
  for (const auto& p : plans.items) {
    items.push_back(
        {{"anchor", p.anchor_id}, {"anchor_class", p.anchor_class}, {"relation", to_string(p.relation)}});
  }
  out["plans"] = items;
  out["translator"] = plans.translator;
  if (!plans.rationale.empty()) out["rationale"] = plans.rationale;
  if (!plans.notes.empty()) out["notes"] = plans.notes;
}

void gopla_payload_to_json(const AffordanceField& field, nlohmann::json& out) {
  // Summary only: the full map goes to PCD/PLY files, not into the result JSON.
  out = {{"points", field.size()}, {"maps", field.per_plan.size()}};
  if (field.composed.size() > 0) {
    Eigen::Index best = 0;
    out["max"] = field.composed.maxCoeff(&best);
    out["argmax"] = {field.points(0, best), field.points(1, best), field.points(2, best)};
    out["mean"] = field.composed.mean();
  }
  auto centers = nlohmann::json::array();
  for (Eigen::Index k = 0; k < field.centers.cols(); ++k) {
    centers.push_back({field.centers(0, k), field.centers(1, k), field.centers(2, k)});
  }
  out["centers"] = centers;
}

void gopla_payload_to_json(const Scene& scene, nlohmann::json& out) {
  out = {{"source", scene.source},
         {"width", scene.frame.camera.width},
         {"height", scene.frame.camera.height},
         {"points", scene.cloud.size()},
         {"support_instance", scene.support_instance}};
  if (scene.support.valid()) {
    const auto& n = scene.support.normal;
    out["support_plane"] = {n.x(), n.y(), n.z(), scene.support.offset};
  }
}

nlohmann::json matrix_json(const Eigen::Matrix4d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

nlohmann::json position_json(const Eigen::Matrix4d& T) {
  return vec(Eigen::Isometry3d(T).translation());
}

nlohmann::json quaternion_json(const Eigen::Matrix4d& T) {
  const Eigen::Quaterniond q(Eigen::Isometry3d(T).rotation());
  return {q.x(), q.y(), q.z(), q.w()};
}

nlohmann::json chosen_pose_json(const ChosenPose& c) {
  nlohmann::json out = {{"frame", "camera"},
                        {"T_CO", matrix_json(c.T_camera_object)},
                        {"position", position_json(c.T_camera_object)},
                        {"quaternion", quaternion_json(c.T_camera_object)},
                        {"support_frame", "support"},
                        {"T_SO", matrix_json(c.T_support_object)},
                        {"position_support", position_json(c.T_support_object)},
                        {"quaternion_support", quaternion_json(c.T_support_object)},
                        {"resting_offset", c.resting_offset},
                        {"x", c.pose.x},
                        {"y", c.pose.y},
                        {"yaw", c.pose.yaw},
                        {"z", c.z},
                        {"candidate", c.candidate}};
  if (c.seen_support >= 0) out["seen_support"] = c.seen_support;
  return out;
}

void gopla_payload_to_json(const Placement& placement, nlohmann::json& out) {
  out = nlohmann::json::object();
  out["feasible"] = placement.feasible;
  if (!placement.reason.empty()) out["reason"] = placement.reason;
  if (!placement.note.empty()) out["note"] = placement.note;
  auto candidates = nlohmann::json::array();
  for (const auto& c : placement.candidates) {
    nlohmann::json breakdown = nlohmann::json::object();
    for (const auto& [id, value] : c.breakdown) breakdown[id] = value;
    candidates.push_back(
        {{"x", c.pose.x}, {"y", c.pose.y}, {"yaw", c.pose.yaw}, {"cost", c.cost}, {"costs", breakdown}});
  }
  out["candidates"] = candidates;
  if (!placement.unsatisfied.empty()) out["unsatisfied"] = placement.unsatisfied;
  if (placement.chosen) {
    out["pose"] = chosen_pose_json(*placement.chosen);
  } else if (const auto* best = placement.best()) {
    out["best_rejected"] = {{"x", best->pose.x}, {"y", best->pose.y}, {"yaw", best->pose.yaw}};
  }
  out["T_CS"] = matrix_json(placement.T_camera_support);
  auto stats = nlohmann::json::array();
  for (const auto& s : placement.cost_stats) {
    stats.push_back({{"id", s.id},
                     {"plugin", s.plugin},
                     {"weight", s.weight},
                     {"enabled", s.enabled},
                     {"evaluations", s.evaluations},
                     {"poses", s.poses},
                     {"ms", s.milliseconds},
                     {"min", s.min},
                     {"max", s.max},
                     {"mean", s.mean}});
  }
  out["cost_terms"] = stats;
}

}  // namespace gopla
