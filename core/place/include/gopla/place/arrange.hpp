// Sequential arrangement: several objects placed one after another in one
// scene (setting a table: the plate, then the fork left of the plate, ...).
// After each placement the object's mesh is inserted into the scene at its
// chosen pose (geometry::insert_object: depth, colour, instance image, cloud;
// class = the object's category), so the next step's detector sees it, its
// translator can anchor to it ("left of the plate I just put down"), and its
// collision costs avoid it.
//
//   gopla::Placer placer("pipelines/gopla-offline.yaml");
//   gopla::ArrangePlan plan = gopla::read_arrange_plan("data/demo/arrange-dinner.yaml");
//   gopla::ArrangeOptions options;
//   options.work_dir = "out";                       // each step's scene is written below it
//   gopla::ArrangeResult result = gopla::arrange(placer.pipeline(), "scene_dir", plan, options);
//   for (const gopla::ArrangedStep& s : result.steps) if (s.placed()) use(s.T_camera_object);
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/pipeline.hpp"
#include "gopla/place/placer.hpp"
#include "gopla/types/mesh.hpp"
#include "gopla/types/scene.hpp"

namespace gopla {

struct ArrangeStep {
  std::string object;       // category of the procedural library, or a mesh file
  std::string instruction;  // where it goes, in English
  std::string id;           // its name in the result (unique; default: its class, numbered when repeated)
  std::string class_name;   // what the scene calls it once placed; default the category (a mesh file's stem)
  SourceLocation where;     // the step in the plan file
};

// What happens after a step that cannot be placed (no anchor, no free space).
enum class OnInfeasible : std::uint8_t {
  Continue,  // report it, leave the object out, go on with the next step (default)
  Stop,      // report it and attempt no further step
};

struct ArrangePlan {
  std::string source;  // file it was read from
  std::vector<ArrangeStep> steps;
  OnInfeasible on_infeasible = OnInfeasible::Continue;
};

// Reads an arrangement plan:
//   on_infeasible: continue            # or stop; optional
//   steps:
//     - { object: plate, instruction: "put the plate in front of the vase" }
//     - { object: fork, instruction: "the fork goes left of the plate I just put down", id: fork }
//     - { object: meshes/cup.obj, class: cup, instruction: "..." }
// (a bare list of steps is accepted too). A relative mesh path is taken from the
// file's folder. Throws InputError as FILE:LINE:COL: error: MESSAGE for a
// missing or unknown field, a duplicate id or an empty plan.
[[nodiscard]] ArrangePlan read_arrange_plan(const std::filesystem::path& file);

struct ArrangeOptions {
  // When given, each step's scene is also written to work_dir/steps/NN-ID/scene
  // and the final one to work_dir/final-scene (created when missing), for
  // inspection; the steps themselves pass the scene in memory. Empty: no file
  // is written.
  std::filesystem::path work_dir;
  std::filesystem::path objects;  // class names of the first scene's instances (like --objects)
  RunOptions run;                 // per step (timeout, cancellation)
};

struct ArrangedStep {
  ArrangeStep step;
  PlaceResult result;            // the placement, in the scene as it was at that step
  std::filesystem::path scene;   // where that scene lies on disk (empty when it was not written)
  std::filesystem::path folder;  // work_dir/steps/NN-ID: the scene with the object goes to folder/scene
  std::shared_ptr<const ObjectModel> model;  // the object placed (the planner used the same)
  int instance_id = 0;                       // its id in the later scenes; 0 when not placed
  long visible_pixels = 0;                   // pixels of it the camera sees once inserted
  // The pose of the object's mesh file frame (camera frame of every step's scene).
  Eigen::Matrix4d T_camera_object = Eigen::Matrix4d::Identity();
  // Where the footprint centre went (the model frame: x, y, yaw, and z the height
  // of the object's base), in the support frame of the FIRST scene (one frame for every step).
  double x = 0, y = 0, yaw = 0, z = 0;
  [[nodiscard]] bool placed() const { return result.placed(); }
};

struct ArrangeResult {
  std::string source;                 // the plan file
  std::vector<ArrangedStep> steps;    // the steps attempted, in order
  std::vector<ArrangeStep> skipped;   // not attempted (after a stop)
  Scene scene;                        // the final scene, every placed object inserted
  std::filesystem::path final_scene;  // work_dir/final-scene; empty when nothing was written
  Eigen::Matrix4d T_camera_support = Eigen::Matrix4d::Identity();  // of the first scene

  [[nodiscard]] std::size_t placed_count() const;
  [[nodiscard]] bool complete() const { return skipped.empty() && placed_count() == steps.size(); }
  // {complete, placed, steps: [{id, object, class, instruction, status, placed, note, instance_id,
  //  pose {frame, T_CO, position, quaternion, resting_offset, x, y, yaw, z}, plans, scene}],
  //  skipped, final_scene, T_CS}.
  [[nodiscard]] nlohmann::json to_json() const;
};

// The object model of a step, as the placement plugins load it (mesh file or
// procedural category, 512 surface samples, seed 0). Throws InputError.
[[nodiscard]] std::shared_ptr<const ObjectModel> arrange_object_model(const std::string& object);

// Places the plan's steps one after another in `scene` (a scene directory or
// organized PCD). Every step's object is loaded before the first placement, so
// an unknown object fails at once (InputError naming the step). A step that
// cannot be placed is reported in its ArrangedStep (status, note) and handled
// as plan.on_infeasible says. Bad input and failures of a stage throw.
[[nodiscard]] ArrangeResult arrange(Pipeline& pipeline, const std::filesystem::path& scene,
                                    const ArrangePlan& plan, const ArrangeOptions& options);

// The same on a scene held in memory (geometry::scene_from_frame, or one read
// earlier); options.objects is not used: the scene carries its class names.
[[nodiscard]] ArrangeResult arrange(Pipeline& pipeline, Scene scene, const ArrangePlan& plan,
                                    const ArrangeOptions& options);

}  // namespace gopla
