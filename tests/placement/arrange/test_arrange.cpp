// Sequential arrangement through the library (gopla::arrange): a table set on
// a rendered scene, each object clear of the scene and of the objects placed
// before it, each plan's relation kept; steps that cannot be placed; plan files.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "arrange_support.hpp"
#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/place/arrange.hpp"
#include "input_error.hpp"

namespace gopla_testing {
namespace {

using gopla::geometry::CollisionMesh;
using gopla::geometry::CollisionWorld;

const fs::path kSource(GOPLA_SOURCE_DIR);

gopla::Placer& placer() {
  static gopla::Placer p = offline_placer();
  return p;
}

// data/demo/dinner-table.yaml rendered once per process.
const RenderedScene& dinner_table() {
  static const RenderedScene scene = render_to(
      gopla::geometry::read_layout(kSource / "data/demo/dinner-table.yaml"), test_dir("dinner") / "scene");
  return scene;
}

fs::path write_plan(const std::string& name, const std::string& text) {
  const fs::path file = test_dir("plans-" + name) / "plan.yaml";
  std::ofstream(file) << text;
  return file;
}

TEST(Arrange, SetsTheDinnerTableEachObjectClearOfTheSceneAndTheEarlierOnes) {
  const RenderedScene& scene = dinner_table();
  const gopla::ArrangePlan plan = gopla::read_arrange_plan(kSource / "data/demo/arrange-dinner.yaml");
  gopla::ArrangeOptions options;
  options.work_dir = test_dir("dinner-set");
  const gopla::ArrangeResult result = gopla::arrange(placer().pipeline(), scene.dir, plan, options);
  ASSERT_EQ(result.steps.size(), 4u);
  ASSERT_TRUE(result.complete());

  CollisionWorld layout_world;  // the scene's own objects, the table left out
  for (std::size_t i = 0; i < scene.rendered.models.size(); ++i)
    layout_world.add_mesh(scene.rendered.models[i].mesh, scene.rendered.T_world_object[i],
                          static_cast<int>(i) + 2);
  struct Placed {
    gopla::Mesh mesh;  // as in the object's file
    Eigen::Isometry3d T_world_object;
  };
  std::vector<Placed> earlier;
  for (const gopla::ArrangedStep& s : result.steps) {
    SCOPED_TRACE(s.step.id);
    ASSERT_TRUE(s.placed()) << s.result.status_text() << ": " << s.result.note;
    ASSERT_NE(s.result.plans, nullptr);
    ASSERT_FALSE(s.result.plans->items.empty());
    for (const gopla::Plan& p : s.result.plans->items) {
      const gopla::Detection* anchor = s.result.detections->find(p.anchor_id);
      ASSERT_NE(anchor, nullptr);
      const gopla::Pose2& pose = s.result.pose().pose;
      EXPECT_LE(direction_error_degrees(anchor->center.head<2>(), {pose.x, pose.y}, p.relation), 45.0)
          << to_string(p.relation) << " of " << p.anchor_class;
    }
    const Eigen::Isometry3d T_world_object =
        scene.rendered.T_world_camera * Eigen::Isometry3d(s.T_camera_object);
    const gopla::Mesh file_mesh = s.model->file_mesh();  // T_CO moves the file's frame
    const CollisionMesh mesh(file_mesh);
    EXPECT_GT(layout_world.distances(mesh, {T_world_object}).front(), 0.0) << "touches the scene";
    const Eigen::Matrix3Xf local_surface = gopla::geometry::sample_surface(file_mesh, 4096, 3).points;
    for (const Placed& e : earlier) {
      CollisionWorld meshes;
      meshes.add_mesh(e.mesh, e.T_world_object, 1);
      EXPECT_GT(meshes.distances(mesh, {T_world_object}).front(), 0.0) << "overlaps an earlier object";
      CollisionWorld points;  // no point of the earlier object within 1 cm of this one's surface
      gopla::PointCloud cloud;
      cloud.xyz = world_surface(e.mesh, e.T_world_object);
      points.set_cloud(cloud);
      gopla::geometry::CloudQuery query;
      query.tolerance = 0.01;
      EXPECT_FALSE(points.cloud_collides(local_surface, {T_world_object}, query).front())
          << "within 1 cm of an earlier object";
    }
    earlier.push_back({file_mesh, T_world_object});
  }
  // The fork, knife and glass anchor to the plate placed in step 1: the inserted object.
  const int plate = result.steps[0].instance_id;
  for (std::size_t k = 1; k < 4; ++k)
    EXPECT_EQ(result.steps[k].result.plans->items.front().anchor_id, plate) << result.steps[k].step.id;
  EXPECT_EQ(result.steps[1].result.plans->items.front().relation, gopla::Relation::Left);
  EXPECT_EQ(result.steps[3].result.plans->items.front().relation, gopla::Relation::RightBehind);

  // The final scene on disk holds every placed object, visible, under its class.
  const gopla::Scene final_scene = gopla::geometry::read_scene(result.final_scene);
  for (const gopla::ArrangedStep& s : result.steps) {
    EXPECT_EQ(final_scene.frame.classes.at(s.instance_id), s.step.class_name);
    EXPECT_GT(s.visible_pixels, 100) << s.step.id;
    EXPECT_GT(std::count(final_scene.frame.instances.data.begin(), final_scene.frame.instances.data.end(),
                         static_cast<std::uint16_t>(s.instance_id)),
              100);
  }
  const nlohmann::json j = result.to_json();
  EXPECT_EQ(j["steps"].size(), 4u);
  EXPECT_EQ(j["steps"][2]["pose"]["T_CO"].size(), 4u);
}

TEST(Arrange, AnInfeasibleStepIsReportedAndTheArrangementGoesOnOrStops) {
  const std::string steps = R"(
steps:
  - { object: plate, instruction: "put the plate in front of the vase" }
  - { object: spoon, instruction: "put the spoon left of the piano" }
  - { object: knife, instruction: "put the knife right of the plate" }
)";
  gopla::ArrangeOptions options;
  options.work_dir = test_dir("infeasible-continue");
  const gopla::ArrangeResult go_on =
      gopla::arrange(placer().pipeline(), dinner_table().dir,
                     gopla::read_arrange_plan(write_plan("continue", steps)), options);
  ASSERT_EQ(go_on.steps.size(), 3u);
  EXPECT_TRUE(go_on.steps[0].placed());
  EXPECT_EQ(go_on.steps[1].result.reason, "anchor_not_found");
  EXPECT_EQ(go_on.steps[1].instance_id, 0);
  EXPECT_TRUE(go_on.steps[2].placed());
  EXPECT_EQ(go_on.placed_count(), 2u);
  EXPECT_FALSE(go_on.complete());
  EXPECT_EQ(go_on.to_json()["steps"][1]["status"], "anchor_not_found");

  options.work_dir = test_dir("infeasible-stop");
  const gopla::ArrangeResult stop =
      gopla::arrange(placer().pipeline(), dinner_table().dir,
                     gopla::read_arrange_plan(write_plan("stop", "on_infeasible: stop" + steps)), options);
  ASSERT_EQ(stop.steps.size(), 2u);
  ASSERT_EQ(stop.skipped.size(), 1u);
  EXPECT_EQ(stop.skipped[0].id, "knife");
  EXPECT_FALSE(stop.complete());
}

TEST(Arrange, WithoutAWorkFolderTheStepsPassTheSceneInMemoryAndWriteNothing) {
  const fs::path plan = write_plan("in-memory", R"(steps:
  - { object: plate, instruction: "put the plate in front of the vase" }
  - { object: knife, instruction: "put the knife right of the plate" }
)");
  gopla::ArrangeOptions on_disk;
  on_disk.work_dir = test_dir("in-memory-written");
  const gopla::ArrangeResult written =
      gopla::arrange(placer().pipeline(), dinner_table().dir, gopla::read_arrange_plan(plan), on_disk);
  const fs::path scene_dir = dinner_table().dir;
  const auto files_before = std::distance(fs::recursive_directory_iterator(scene_dir.parent_path()),
                                          fs::recursive_directory_iterator());
  const gopla::ArrangeResult in_memory = gopla::arrange(
      placer().pipeline(), gopla::geometry::read_scene(scene_dir), gopla::read_arrange_plan(plan), {});
  EXPECT_EQ(std::distance(fs::recursive_directory_iterator(scene_dir.parent_path()),
                          fs::recursive_directory_iterator()),
            files_before);
  ASSERT_TRUE(written.complete());
  ASSERT_TRUE(in_memory.complete());
  EXPECT_TRUE(in_memory.final_scene.empty());
  EXPECT_TRUE(in_memory.steps[1].scene.empty());
  EXPECT_FALSE(in_memory.to_json().contains("final_scene"));
  // The knife is placed beside the plate of step 1 in both: the scene in
  // memory is the scene the files hold.
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_TRUE(in_memory.steps[k].T_camera_object.isApprox(written.steps[k].T_camera_object, 1e-9))
        << "step " << k + 1;
  }
  EXPECT_EQ(in_memory.steps[1].result.plans->items.at(0).anchor_class, "plate");
}

TEST(Arrange, AnUnknownObjectFailsBeforeAnythingIsPlaced) {
  const fs::path plan = write_plan("unknown", R"(steps:
  - { object: plate, instruction: "put the plate in front of the vase" }
  - { object: piano stool, instruction: "put it left of the plate", id: stool }
)");
  gopla::ArrangeOptions options;
  options.work_dir = test_dir("unknown-object");
  const std::string message = input_error([&] {
    (void)gopla::arrange(placer().pipeline(), dinner_table().dir, gopla::read_arrange_plan(plan), options);
  });
  EXPECT_NE(message.find(plan.string() + ":3:5: error: step 'stool'"), std::string::npos) << message;
  EXPECT_NE(message.find("piano stool"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(options.work_dir / "steps"));
}

TEST(ArrangePlan, ReadsStepsWithDefaultIdsAndResolvesMeshPaths) {
  const fs::path file = write_plan("ids", R"(
- { object: fork, instruction: "a" }
- { object: fork, instruction: "b" }
- { object: meshes/cup.obj, instruction: "c", class: cup, id: my-cup }
- { object: meshes/bowl.ply, instruction: "d" }
)");
  const gopla::ArrangePlan plan = gopla::read_arrange_plan(file);
  ASSERT_EQ(plan.steps.size(), 4u);
  EXPECT_EQ(plan.steps[0].id, "fork");
  EXPECT_EQ(plan.steps[1].id, "fork-2");
  EXPECT_EQ(plan.steps[2].id, "my-cup");
  EXPECT_EQ(plan.steps[2].class_name, "cup");
  EXPECT_EQ(plan.steps[2].object, (file.parent_path() / "meshes/cup.obj").string());
  EXPECT_EQ(plan.steps[3].class_name, "bowl");
  EXPECT_EQ(plan.steps[1].where.line, 3);
  EXPECT_EQ(plan.on_infeasible, gopla::OnInfeasible::Continue);
}

TEST(ArrangePlan, MistakesAreLocatedAsFileLineColumn) {
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"steps:\n  - { object: plate, instruction: \"x\" }\n  - { object: fork }\n",
       ":3:5: error: step 2 has no 'instruction'"},
      {"steps:\n  - { instruction: \"x\" }\n", ":2:5: error: step 1 has no 'object'"},
      {"steps:\n  - { object: fork, instruction: x, colour: red }\n",
       ":2:37: error: step 1: unknown field 'colour'"},
      {"steps:\n  - { object: fork, instruction: x, id: a }\n  - { object: knife, instruction: y, id: a }\n",
       ":3:5: error: id 'a' is used by an earlier step"},
      {"steps: []\n", ":1:8: error: the plan has no steps"},
      {"stepz:\n  - { object: fork, instruction: x }\n", ":1:1: error: unknown field 'stepz'"},
      {"on_infeasible: maybe\nsteps:\n  - { object: fork, instruction: x }\n",
       ":1:16: error: 'on_infeasible' must be 'continue' or 'stop'"},
      {"steps:\n  - { object: fork, instruction: [x] }\n", ":2:34: error: step 1: 'instruction' must be"},
      {"steps:\n  - { object: fork\n", "error: invalid YAML"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const fs::path file = write_plan("bad-" + std::to_string(k), cases[k].text);
    const std::string message = input_error([&] { (void)gopla::read_arrange_plan(file); });
    const std::string want =
        cases[k].expected.front() == ':' ? file.string() + cases[k].expected : cases[k].expected;
    EXPECT_NE(message.find(want), std::string::npos) << "case " << k << ": " << message;
  }
  EXPECT_NE(input_error([] { (void)gopla::read_arrange_plan("no/such/plan.yaml"); }).find("not found"),
            std::string::npos);
}

}  // namespace
}  // namespace gopla_testing
