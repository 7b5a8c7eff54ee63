// Sequential arrangement (gopla/place/arrange.hpp): place, insert, repeat.
#include "gopla/place/arrange.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "gopla/geometry/object_loading.hpp"
#include "gopla/geometry/scene_insertion.hpp"
#include "gopla/geometry/scene_io.hpp"

namespace gopla {

namespace fs = std::filesystem;

namespace {

// "03-fork": the step's number and its id, safe as a folder name.
std::string step_folder(std::size_t number, const std::string& id) {
  std::string name = std::to_string(number);
  if (name.size() < 2) name.insert(0, 2 - name.size(), '0');
  name += '-';
  for (const char c : id) name += std::isalnum(static_cast<unsigned char>(c)) != 0 ? c : '-';
  return name;
}

nlohmann::json step_json(const ArrangeStep& s) {
  return {{"id", s.id}, {"object", s.object}, {"class", s.class_name}, {"instruction", s.instruction}};
}

}  // namespace

std::shared_ptr<const ObjectModel> arrange_object_model(const std::string& object) {
  return geometry::load_object_model(object);
}

std::size_t ArrangeResult::placed_count() const {
  std::size_t n = 0;
  for (const ArrangedStep& s : steps) n += s.placed() ? 1 : 0;
  return n;
}

nlohmann::json ArrangeResult::to_json() const {
  nlohmann::json j;
  j["plan"] = source;
  j["complete"] = complete();
  j["placed"] = placed_count();
  j["T_CS"] = matrix_json(T_camera_support);
  if (!final_scene.empty()) j["final_scene"] = final_scene.string();
  nlohmann::json list = nlohmann::json::array();
  for (const ArrangedStep& s : steps) {
    nlohmann::json e = step_json(s.step);
    e["status"] = s.result.status_text();
    e["placed"] = s.placed();
    if (!s.result.note.empty()) e["note"] = s.result.note;
    if (!s.scene.empty()) e["scene"] = s.scene.string();
    if (s.placed()) {
      e["instance_id"] = s.instance_id;
      e["visible_pixels"] = s.visible_pixels;
      e["pose"] = {{"frame", "camera"},
                   {"T_CO", matrix_json(s.T_camera_object)},
                   {"position", position_json(s.T_camera_object)},
                   {"quaternion", quaternion_json(s.T_camera_object)},
                   {"resting_offset", s.model->resting_offset()},
                   {"x", s.x},
                   {"y", s.y},
                   {"yaw", s.yaw},
                   {"z", s.z}};
    }
    if (s.result.plans != nullptr) {
      nlohmann::json plans;
      gopla_payload_to_json(*s.result.plans, plans);
      e["plans"] = plans;
    }
    e["total_ms"] = s.result.run.total_milliseconds;
    list.push_back(e);
  }
  j["steps"] = list;
  nlohmann::json skipped_steps = nlohmann::json::array();
  for (const ArrangeStep& s : skipped) skipped_steps.push_back(step_json(s));
  j["skipped"] = skipped_steps;
  return j;
}

ArrangeResult arrange(Pipeline& pipeline, const fs::path& scene_path, const ArrangePlan& plan,
                      const ArrangeOptions& options) {
  geometry::SceneReadOptions read;
  read.objects_file = options.objects;
  return arrange(pipeline, geometry::read_scene(scene_path, read), plan, options);
}

ArrangeResult arrange(Pipeline& pipeline, Scene scene, const ArrangePlan& plan,
                      const ArrangeOptions& options) {
  if (plan.steps.empty()) throw InputError(plan.source + ": the arrangement has no steps");
  // Every object first: a typo in step 4 should not cost three placements.
  std::vector<std::shared_ptr<const ObjectModel>> models;
  for (const ArrangeStep& step : plan.steps) {
    try {
      models.push_back(arrange_object_model(step.object));
    } catch (const InputError& e) {
      throw InputError(step.where.str() + ": error: step '" + step.id + "': " + e.what());
    }
  }
  const bool write = !options.work_dir.empty();

  ArrangeResult result;
  result.source = plan.source;
  result.T_camera_support = scene.support.T_camera_support.matrix();
  const Eigen::Isometry3d T_support_camera = scene.support.T_camera_support.inverse();
  // Each step places in the scene as the earlier steps left it, handed to the
  // pipeline in memory; `current` is where that scene also lies on disk, if anywhere.
  const std::string source = scene.source;
  fs::path current = source;
  bool stopped = false;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const ArrangeStep& step = plan.steps[k];
    if (stopped) {
      result.skipped.push_back(step);
      continue;
    }
    Request request;
    request.scene = current.empty() ? fs::path(source + " after step " + std::to_string(k)) : current;
    request.frame = std::make_shared<const Frame>(scene.frame);
    request.support_instance = scene.support_instance;
    request.object = step.object;
    request.instruction = step.instruction;
    request.object_model = models[k];
    ArrangedStep done;
    done.step = step;
    done.scene = current;
    done.model = models[k];
    if (write) done.folder = options.work_dir / "steps" / step_folder(k + 1, step.id);
    done.result = place(pipeline, request, options.run);
    if (done.placed()) {
      // T_CO is the pose of the mesh file's frame: the file's mesh goes in at it.
      const Eigen::Isometry3d T_CO(done.result.pose().T_camera_object);
      const geometry::InsertedObject inserted = geometry::insert_object(
          scene, models[k]->file_mesh(), T_CO, geometry::next_instance_id(scene), step.class_name);
      done.instance_id = inserted.instance_id;
      done.visible_pixels = inserted.pixels;
      done.T_camera_object = T_CO.matrix();
      // x, y, yaw, z: the footprint centre (model frame), as a placement reports them.
      const Eigen::Isometry3d T_SM = T_support_camera * T_CO * models[k]->T_model_file.inverse();
      done.x = T_SM.translation().x();
      done.y = T_SM.translation().y();
      done.z = T_SM.translation().z();
      done.yaw = std::atan2(T_SM.linear()(1, 0), T_SM.linear()(0, 0));
      current.clear();
      if (write) {
        current = done.folder / "scene";
        geometry::write_scene(scene, current);
      }
    } else if (plan.on_infeasible == OnInfeasible::Stop) {
      stopped = true;
    }
    result.steps.push_back(std::move(done));
  }
  if (write) {
    result.final_scene = options.work_dir / "final-scene";
    geometry::write_scene(scene, result.final_scene);
  }
  result.scene = std::move(scene);
  return result;
}

}  // namespace gopla
