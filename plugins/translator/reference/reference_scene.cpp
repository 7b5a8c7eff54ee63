#include "reference_scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "gopla/datagen/labels.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::plugins::reference {

namespace fs = std::filesystem;

namespace {

// The layout turned about z so that the reference camera's heading is +y (as
// the data generator measures the relations of its samples): left and front
// are then what the reference picture shows.
void turn_to_viewer(geometry::Layout& layout) {
  const Eigen::Vector3d d = layout.camera.target - layout.camera.eye;
  if (d.head<2>().norm() < 1e-9) return;
  const double turn = -(std::atan2(d.y(), d.x()) - std::acos(0.0));
  const Eigen::Rotation2Dd R(turn);
  for (geometry::LayoutObject& o : layout.objects) {
    o.position = R * o.position;
    o.yaw += turn;
  }
  const Eigen::Matrix3d R3 = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  layout.camera.eye = R3 * layout.camera.eye;
  layout.camera.target = R3 * layout.camera.target;
}

std::optional<int> sample_object(const fs::path& sample_json) {
  std::ifstream in(sample_json);
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.contains("object") || !j["object"].contains("id")) {
    throw InputError(sample_json.string() + ": not a sample file (no object.id)");
  }
  return j["object"]["id"].get<int>();
}

}  // namespace

ReferenceScene read_reference_scene(const fs::path& path) {
  ReferenceScene r;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    r.layout_file = path / "layout.yaml";
    if (!fs::is_regular_file(r.layout_file, ec)) {
      throw InputError(path.string() +
                       ": the reference folder has no layout.yaml (a generated sample, or a scene rendered "
                       "from a layout)");
    }
    if (fs::is_regular_file(path / "sample.json", ec)) r.sample_object = sample_object(path / "sample.json");
  } else if (fs::is_regular_file(path, ec)) {
    r.layout_file = path;
  } else {
    throw InputError(path.string() + ": no such reference scene");
  }
  r.layout = geometry::read_layout(r.layout_file);
  turn_to_viewer(r.layout);
  return r;
}

std::vector<ReferenceRelation> reference_relations(const ReferenceScene& reference, int object_id,
                                                   double gap_limit) {
  const geometry::Layout& layout = reference.layout;
  const auto object = std::find_if(layout.objects.begin(), layout.objects.end(),
                                   [&](const geometry::LayoutObject& o) { return o.id == object_id; });
  if (object == layout.objects.end()) throw InputError("reference: no object " + std::to_string(object_id));
  std::vector<ReferenceRelation> out;
  for (const Plan& plan : datagen::consistent_plans(layout, object_id, gap_limit)) {
    for (const geometry::LayoutObject& o : layout.objects) {
      if (o.id != plan.anchor_id) continue;
      out.push_back({plan, o.position, (o.position - object->position).norm()});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const ReferenceRelation& a, const ReferenceRelation& b) {
    return a.distance < b.distance;
  });
  return out;
}

}  // namespace gopla::plugins::reference
