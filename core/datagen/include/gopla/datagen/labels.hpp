// Ground-truth labels of one generated training sample (GOPLA §III-C, "for
// each scene, we randomly drop an object as the one to be placed, render ...
// and randomly sample anchor objects to obtain the structured plans"): the
// object to place is chosen and removed from the layout, the scene is rendered
// without it, and its pose becomes the ground truth of the plans, of the
// per-point affordance maps and of the instructions.
//
// Frames (DESIGN §6):
//   table frame  -- the layout's world frame: origin at the centre of the top,
//                   z up, y away from the viewer, x to the viewer's right;
//   camera frame -- OpenCV, T_world_camera of the rendered layout;
//   support frame -- the plane FITTED to the rendered cloud
//                   (Scene::support.T_camera_support): the frame the model sees.
//                   Its axes match the table's up to the fit and the camera's
//                   heading, its origin is the inliers' centroid, not the
//                   table's centre.
// Relations (plans, and the "leftmost"/"front" of instructions) are measured
// in the VIEWER frame: the table frame turned about z so that the camera's
// heading is +y (LabelOptions::viewer_frame; the table frame itself when the
// camera looks along +y, as in the demonstrations) -- what a person behind the
// camera means by left and front, and what the fitted support frame shows the
// model. The scene points, the affordance labels and Sample::pose_support are
// in the support frame.
//
// Affordance label (DESIGN §7): for a scene point at 3D distance d (mm) from
// the ground-truth position, 1 − min(d^0.95, R)/R with R = 200 mm. The
// ground-truth position is the placed object's origin: the centre of its base,
// on the table, or on the anchor's top for `on`. Every plan of a sample is
// satisfied by that one position, so every plan's map -- alone or within a
// multi-plan subset -- is the same GT-centred label: the multi-plan
// composition of the mapper (mean + max of the maps) reproduces it exactly.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "gopla/datagen/instructions.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/types/mesh.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::datagen {

// Meshes and poses of every object of a layout as render_layout builds them
// (same meshes, same stacking heights), without rendering.
struct LayoutPoses {
  std::vector<ObjectModel> models;                // one per layout object, object frame, 512 surface samples
  std::vector<Eigen::Isometry3d> T_world_object;  // table frame
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
};
[[nodiscard]] LayoutPoses layout_poses(const geometry::Layout& layout, Eigen::Index sample_count = 512);

// The viewer frame of a layout's camera, from the table frame: the table frame
// turned about z so that the camera's heading is +y -- where a person behind
// the camera says left, right, front and behind (relations are measured in it).
[[nodiscard]] Eigen::Isometry3d viewer_from_table(const geometry::LayoutCamera& camera);

// Ids of the objects that may be placed: those no other object rests on, in layout order.
[[nodiscard]] std::vector<int> placeable_objects(const geometry::Layout& layout);

struct LabelOptions {
  std::optional<int> object_id;  // the object to place; else chosen from the seed
  double gap_limit = 0.25;       // m: anchors whose footprint is at most this far from the object's
  // Anchors with fewer points than this in the rendered scene (hidden behind
  // others, out of view) give no plan; 0 keeps them all.
  long min_anchor_points = 30;
  // Only anchors an instruction can single out (anchor_is_distinct): no plan
  // on "the glass" when three glasses look alike (the benchmark's splits).
  bool distinct_anchors = false;
  int subset_count = 3;              // sampled plan subsets per sample
  int max_subset_size = 3;           // 1..3 plans each
  int instructions_per_subset = 2;   // natural-language instructions per subset
  Eigen::Index scene_points = 2048;  // farthest-point sampled
  Eigen::Index object_points = 512;  // surface samples of the object's mesh
  bool viewer_frame = true;          // relations in the camera's heading frame (else the table frame)
  // Print each object with its category's `printed` share before the
  // rendering (surface_prints.hpp): the labelling stage does it on the
  // layout it then writes; make_sample renders the prints a layout has.
  bool printed_surfaces = false;
  // How the scene is rendered: depth noise (its seed is derived from the
  // sample's seed, not taken from here) and render threads.
  geometry::LayoutRenderOptions render;
};

// The object to place: options.object_id when set (InputError when it is not
// in the layout or another object rests on it); else, from the seed, one of
// the placeable objects that has at least one anchor within the gap limit
// (any placeable object when none has). InputError when nothing is placeable.
[[nodiscard]] int choose_object(const geometry::Layout& layout, std::uint64_t seed,
                                const LabelOptions& options = {});

// The layout without the object to place, and the object's ground truth.
struct Removal {
  geometry::Layout layout;  // without the object (support id and the other ids unchanged)
  geometry::LayoutObject object;
  ObjectModel model;  // object frame, with options' object_points surface samples
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();  // table frame
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_CO = Eigen::Isometry3d::Identity();  // inverse(T_world_camera) * T_world_object
};
// InputError when `object_id` is not in the layout or another object rests on it.
[[nodiscard]] Removal remove_object(const geometry::Layout& layout, int object_id,
                                    Eigen::Index object_points = 512);

// Every plan the ground-truth pose of `object_id` satisfies: for each other
// object whose footprint (convex hull of its mesh in the table frame) is at
// most `gap_limit` from the object's, the relation of the object to it --
// `on` for the object it rests on, otherwise the 45° sector of the direction
// between the footprints' centres (geometry::relation_between). Anchors whose
// footprint overlaps the object's without carrying it are ambiguous and left
// out. Sorted by anchor id.
[[nodiscard]] std::vector<Plan> consistent_plans(const geometry::Layout& layout, int object_id,
                                                 double gap_limit = 0.25);
// The same from precomputed poses (layout_poses(layout)).
[[nodiscard]] std::vector<Plan> consistent_plans(const geometry::Layout& layout, const LayoutPoses& poses,
                                                 int object_id, double gap_limit = 0.25);

struct Sample {
  std::uint64_t seed = 0;
  std::string source;       // the layout's source
  geometry::Layout layout;  // the scene shown: the layout without the object
  Scene scene;              // its rendering (support fitted)
  int object_id = 0;
  std::string object_category;
  std::string object_model;  // ObjectModel::source, "procedural:<category>:<seed>"
  Eigen::Vector3d object_size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();  // table frame
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_CO = Eigen::Isometry3d::Identity();              // camera frame
  Eigen::Isometry3d T_support_object = Eigen::Isometry3d::Identity();  // fitted support frame
  Eigen::Vector3d pose_table = Eigen::Vector3d::Zero();                // x, y (m), yaw (rad), table frame
  Eigen::Vector3d pose_support = Eigen::Vector3d::Zero();              // x, y, yaw in the support frame
  Eigen::Vector3d target_support = Eigen::Vector3d::Zero();            // the label's centre (support frame)
  std::vector<Plan> plans;          // all consistent plans (consistent_plans, visible anchors)
  std::vector<PlanSubset> subsets;  // the structured-plan inputs
  // Scene cloud: scene_points FPS points of the rendering, support frame,
  // with their instance ids (the support's id for the table).
  Eigen::Matrix3Xf scene_points;
  Eigen::VectorXi scene_instances;
  std::vector<Eigen::VectorXd> affordance;  // one per plan of `plans`: the GT-centred label
  Eigen::Matrix3Xf object_points;           // object frame
  std::vector<Instruction> instructions;
};

// The whole sample of `layout` for `seed` (object, removal, render, plans,
// subsets, labels, clouds, instructions). Throws InputError when nothing is
// placeable or the view is empty, and when the chosen object has no plan.
[[nodiscard]] Sample make_sample(const geometry::Layout& layout, std::uint64_t seed,
                                 const LabelOptions& options = {});

// The sample without its arrays (scene and object clouds, labels, the scene
// itself): seed, source, object, poses (4x4 row-major and x/y/yaw), plans,
// subsets, instructions and the array sizes.
[[nodiscard]] nlohmann::json sample_to_json(const Sample& sample);

// The inverse of sample_to_json: the fields it writes, typed (layout, scene
// and arrays stay empty: they live in the sample folder's other files).
// Throws InputError naming `where` and the field that is missing or malformed.
[[nodiscard]] Sample sample_from_json(const nlohmann::json& json, const std::string& where);

}  // namespace gopla::datagen
