#include "stage_fixture.hpp"

#include <unistd.h>

#include <fstream>
#include <mutex>
#include <stdexcept>

#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/kernel/stage_runner.hpp"
#include "gopla/stages/kinds.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::test {

namespace {

// Scene directories written by this process, removed when it ends.
struct TempDirs {
  std::vector<fs::path> dirs;
  ~TempDirs() {
    std::error_code ec;
    for (const auto& d : dirs) fs::remove_all(d, ec);
  }
};
TempDirs& temp_dirs() {
  static TempDirs dirs;
  return dirs;
}

Detections detect(const Request& request) {
  const RunInputs inputs{{"request", Payload::make(request)}};
  const RunResult result = run_single_stage(
      placement_registry(), "kind: detector\nplugin: gt_instances\nparams: {min_points: 30}", inputs);
  const Payload* out = result.find_type("gopla.Detections");
  if (out == nullptr) throw std::runtime_error("gt_instances gave no detections");
  return out->get<Detections>();
}

}  // namespace

const Registry& placement_registry() {
  static Registry registry;
  static std::once_flag once;
  std::call_once(once, [] { PluginLoader(registry).load_directory(GOPLA_PLUGIN_DIR); });
  return registry;
}

const Detection& TableScene::detection(int id) const {
  const Detection* d = detections.find(id);
  if (d == nullptr) throw std::runtime_error("no detection " + std::to_string(id) + " in " + dir.string());
  return *d;
}

Eigen::Vector2d TableScene::support_xy(double table_x, double table_y) const {
  const Eigen::Isometry3d T_world_support =
      layout.T_world_camera * detections.scene->support.T_camera_support;
  return (T_world_support.inverse() * Eigen::Vector3d(table_x, table_y, 0.0)).head<2>();
}

Eigen::Vector3d TableScene::camera_in_support() const {
  return detections.scene->support.T_camera_support.inverse().translation();
}

std::shared_ptr<const TableScene> render_table_scene(const std::string& name, const std::string& layout_yaml,
                                                     const std::string& object) {
  auto scene = std::make_shared<TableScene>();
  scene->dir = fs::temp_directory_path() / ("gopla-stages-" + name + "-" + std::to_string(::getpid()));
  fs::create_directories(scene->dir);
  temp_dirs().dirs.push_back(scene->dir);
  const fs::path layout_file = scene->dir.string() + ".layout.yaml";
  temp_dirs().dirs.push_back(layout_file);
  {
    std::ofstream out(layout_file);
    out << layout_yaml;
  }
  scene->layout = geometry::render_layout(geometry::read_layout(layout_file));
  geometry::write_scene(scene->layout.scene, scene->dir);
  scene->request.scene = scene->dir;
  scene->request.object = object;
  scene->detections = detect(scene->request);
  return scene;
}

const TableScene& crowded_desk() {
  static const std::shared_ptr<const TableScene> scene = [] {
    std::ifstream in(fs::path(GOPLA_SOURCE_DIR) / "data/demo/crowded-desk.yaml");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return render_table_scene("crowded-desk", text);
  }();
  return *scene;
}

const TableScene& single_book() {
  static const std::shared_ptr<const TableScene> scene =
      render_table_scene("single-book",
                         "support: { size: [1.2, 0.8] }\n"
                         "objects:\n"
                         "  - { id: 2, class: book, position: [0.0, 0.05], yaw: 0.0, size: [0.15, 0.25, "
                         "0.05], colour: blue }\n");
  return *scene;
}

Plans make_plans(const TableScene& scene, const std::vector<std::pair<int, Relation>>& items) {
  Plans plans;
  plans.translator = "test";
  for (const auto& [id, relation] : items) {
    const Detection* d = scene.detections.find(id);
    plans.items.push_back({id, d != nullptr ? d->class_name : std::string("object"), relation});
  }
  return plans;
}

AffordanceField run_mapper(const Request& request, const Detections& detections, const Plans& plans,
                           const std::string& params) {
  const RunInputs inputs{{"request", Payload::make(request)},
                         {"detections", Payload::make(detections)},
                         {"plans", Payload::make(plans)}};
  const RunResult result = run_single_stage(
      placement_registry(), "kind: mapper\nplugin: relation_field\nparams: " + params, inputs);
  const Payload* out = result.find_type("gopla.AffordanceField");
  if (out == nullptr) throw std::runtime_error("relation_field gave no affordance field");
  return out->get<AffordanceField>();
}

AffordanceField run_mapper(const TableScene& scene, const Plans& plans, const std::string& params) {
  return run_mapper(scene.request, scene.detections, plans, params);
}

Placement run_planner(const Request& request, const Detections& detections, const Plans& plans,
                      const AffordanceField& field, const std::string& plugin, const std::string& params,
                      const std::string& costs) {
  const RunInputs inputs{{"request", Payload::make(request)},
                         {"detections", Payload::make(detections)},
                         {"plans", Payload::make(plans)},
                         {"affordance", Payload::make(field)}};
  const RunResult result = run_single_stage(
      placement_registry(), "kind: planner\nplugin: " + plugin + "\nparams: " + params + "\ncosts: " + costs,
      inputs);
  const Payload* out = result.find_type("gopla.Placement");
  if (out == nullptr) throw std::runtime_error(plugin + " gave no placement");
  return out->get<Placement>();
}

Placement run_planner(const TableScene& scene, const Plans& plans, const AffordanceField& field,
                      const std::string& plugin, const std::string& params, const std::string& costs) {
  return run_planner(scene.request, scene.detections, plans, field, plugin, params, costs);
}

Params params_with_defaults(const std::string& kind, const std::string& name,
                            const std::map<std::string, Value>& overrides) {
  const RegisteredPlugin* plugin = placement_registry().find(kind, name);
  if (plugin == nullptr) throw std::runtime_error("no plugin " + kind + "/" + name + " in " GOPLA_PLUGIN_DIR);
  Params params;
  for (const ParamSpec& spec : plugin->descriptor.params) {
    if (spec.default_value) params.set(spec.name, *spec.default_value);
  }
  for (const auto& [key, value] : overrides) {
    bool declared = false;
    for (const ParamSpec& spec : plugin->descriptor.params) declared = declared || spec.name == key;
    if (!declared) throw std::runtime_error(name + " declares no parameter '" + key + "'");
    params.set(key, value);
  }
  return params;
}

PreparedCost::PreparedCost(const std::string& name, const TableScene& scene, const Plans& plans,
                           const AffordanceField* field, const std::map<std::string, Value>& overrides)
    : request_(scene.request), detections_(scene.detections), plans_(plans) {
  const RegisteredPlugin* plugin = placement_registry().find(kinds::kCost, name);
  if (plugin == nullptr) throw std::runtime_error("no cost plugin " + name);
  object_ = placement_registry().create(
      *plugin, StageConfig{"plan." + name, name, params_with_defaults(kinds::kCost, name, overrides), {}});
  term_ = dynamic_cast<CostTerm*>(object_.get());
  if (term_ == nullptr) throw std::runtime_error(name + " is not a CostTerm");
  if (field != nullptr) field_ = std::make_shared<const AffordanceField>(*field);
  const PlannerInputs in{request_, detections_, &plans_, field_.get()};
  RunContext ctx("plan", CancellationToken{}, std::nullopt, nullptr);
  term_->prepare(in, ctx);
}

Eigen::ArrayXd PreparedCost::evaluate(const PoseBatch& poses,
                                      Eigen::Array<double, Eigen::Dynamic, 3>* gradient) {
  Eigen::ArrayXd cost = Eigen::ArrayXd::Zero(poses.size());
  if (gradient != nullptr) gradient->setZero(poses.size(), 3);
  CostOutput out{cost, gradient};
  term_->evaluate(make_cost_batch(poses, PlannerInputs{request_, detections_, &plans_, field_.get()}), out);
  return cost;
}

double PreparedCost::at(double x, double y, double yaw) {
  return evaluate(one_pose(x, y, yaw))(0);
}

PoseBatch one_pose(double x, double y, double yaw) {
  PoseBatch batch;
  batch.poses.resize(1, 3);
  batch.poses << x, y, yaw;
  return batch;
}

}  // namespace gopla::test
