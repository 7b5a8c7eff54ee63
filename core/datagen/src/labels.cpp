// Ground-truth labels of a generated sample: the object dropped from the
// layout, the plans its pose satisfies, the affordance labels, the clouds and
// the instructions.
#include "gopla/datagen/labels.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "gopla/datagen/rng.hpp"
#include "gopla/geometry/colour_names.hpp"
#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/sampling.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/types/affordance_label.hpp"
#include "gopla/types/relation.hpp"

namespace gopla::datagen {
namespace {

int index_of(const geometry::Layout& layout, int id) {
  for (std::size_t i = 0; i < layout.objects.size(); ++i)
    if (layout.objects[i].id == id) return static_cast<int>(i);
  return -1;
}

bool supports_others(const geometry::Layout& layout, int id) {
  return std::any_of(layout.objects.begin(), layout.objects.end(),
                     [&](const geometry::LayoutObject& o) { return o.on == id; });
}

void check_placeable(const geometry::Layout& layout, int id) {
  if (index_of(layout, id) < 0)
    throw InputError(layout.source + ": object " + std::to_string(id) + " to place is not in the layout");
  if (supports_others(layout, id))
    throw InputError(layout.source + ": object " + std::to_string(id) +
                     " cannot be placed: other objects rest on it");
}

geometry::Footprint footprint_of_model(const ObjectModel& model, const Eigen::Isometry3d& T) {
  const Eigen::Matrix3Xd v = T * model.mesh.vertices.cast<double>();
  return geometry::footprint_of(v);
}

LayoutPoses in_frame(LayoutPoses poses, const Eigen::Isometry3d& T) {
  for (Eigen::Isometry3d& pose : poses.T_world_object) pose = T * pose;
  poses.T_world_camera = T * poses.T_world_camera;
  return poses;
}

geometry::Layout in_frame(geometry::Layout layout, const Eigen::Isometry3d& T) {
  const double turn = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
  for (geometry::LayoutObject& o : layout.objects) {
    o.position = (T.linear() * Eigen::Vector3d(o.position.x(), o.position.y(), 0)).head<2>();
    o.yaw += turn;
  }
  return layout;
}

// Placeable objects in the order the seed tries them: those with plans first
// (shuffled), then the others (shuffled).
std::vector<int> placement_order(const geometry::Layout& layout, const LayoutPoses& poses, std::uint64_t seed,
                                 const LabelOptions& options) {
  if (options.object_id) {
    check_placeable(layout, *options.object_id);
    return {*options.object_id};
  }
  std::vector<int> with, without;
  for (int id : placeable_objects(layout))
    (consistent_plans(layout, poses, id, options.gap_limit).empty() ? without : with).push_back(id);
  if (with.empty() && without.empty())
    throw InputError(layout.source + ": no object can be placed (the layout is empty)");
  Rng rng(Rng::derive(seed, 1));
  auto shuffle = [&](std::vector<int>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
  };
  shuffle(with);
  shuffle(without);
  with.insert(with.end(), without.begin(), without.end());
  return with;
}

Removal removal_from(const geometry::Layout& layout, const LayoutPoses& poses, int id) {
  check_placeable(layout, id);
  const auto i = static_cast<std::size_t>(index_of(layout, id));
  Removal r;
  r.layout = layout;
  r.layout.objects.erase(r.layout.objects.begin() + static_cast<std::ptrdiff_t>(i));
  r.object = layout.objects[i];
  r.model = poses.models[i];
  r.T_world_object = poses.T_world_object[i];
  r.T_world_camera = poses.T_world_camera;
  r.T_CO = r.T_world_camera.inverse() * r.T_world_object;
  return r;
}

double yaw_of(const Eigen::Isometry3d& T) {
  return std::atan2(T.linear()(1, 0), T.linear()(0, 0));
}

std::vector<PlanSubset> sample_subsets(const std::vector<Plan>& plans, const LabelOptions& options,
                                       std::uint64_t seed) {
  std::vector<PlanSubset> out;
  const std::size_t n = plans.size();
  if (n == 0 || options.subset_count <= 0) return out;
  const std::size_t max_size =
      std::min<std::size_t>(n, static_cast<std::size_t>(std::clamp(options.max_subset_size, 1, 3)));
  Rng rng(seed);
  std::vector<std::pair<std::size_t, std::size_t>> opposite_pairs;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      if (opposite(plans[a].relation, plans[b].relation)) opposite_pairs.emplace_back(a, b);
  std::set<std::vector<std::size_t>> taken;
  for (int k = 0; k < options.subset_count; ++k) {
    std::vector<std::size_t> chosen;
    // The last subset of several is a "between" pair when the plans hold one.
    if (k + 1 == options.subset_count && k > 0 && !opposite_pairs.empty() && max_size >= 2) {
      const auto& p = opposite_pairs[rng.below(opposite_pairs.size())];
      chosen = {p.first, p.second};
    }
    for (int attempt = 0; chosen.empty() || (taken.count(chosen) != 0 && attempt < 8); ++attempt) {
      const std::size_t size = 1 + rng.below(max_size);
      std::vector<std::size_t> all(n);
      for (std::size_t i = 0; i < n; ++i) all[i] = i;
      for (std::size_t i = 0; i < size; ++i) std::swap(all[i], all[i + rng.below(n - i)]);
      chosen.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(size));
      std::sort(chosen.begin(), chosen.end());
    }
    taken.insert(chosen);
    PlanSubset s;
    s.indices = chosen;
    for (std::size_t i : chosen) s.plans.push_back(plans[i]);
    out.push_back(std::move(s));
  }
  return out;
}

nlohmann::json plan_json(const Plan& p) {
  return {{"anchor_id", p.anchor_id},
          {"anchor_class", p.anchor_class},
          {"relation", std::string(to_string(p.relation))}};
}

nlohmann::json matrix_json(const Eigen::Isometry3d& T) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 4; ++c) row.push_back(T.matrix()(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json xyyaw_json(const Eigen::Vector3d& p) {
  return {{"x", p.x()}, {"y", p.y()}, {"yaw", p.z()}};
}

// The readers of the three above (nlohmann's exceptions name the key; the
// caller adds the file and the field).
Plan plan_from_json(const nlohmann::json& j) {
  Plan p;
  p.anchor_id = j.at("anchor_id").get<int>();
  p.anchor_class = j.value("anchor_class", "");
  const std::string relation = j.at("relation").get<std::string>();
  const auto parsed = parse_relation(relation);
  if (!parsed) throw InputError("unknown relation '" + relation + "'");
  p.relation = *parsed;
  return p;
}

Eigen::Isometry3d matrix_from_json(const nlohmann::json& rows) {
  if (!rows.is_array() || rows.size() != 4) throw InputError("not a 4x4 matrix (rows of 4 numbers)");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    const nlohmann::json& row = rows.at(static_cast<std::size_t>(r));
    if (!row.is_array() || row.size() != 4) throw InputError("not a 4x4 matrix (rows of 4 numbers)");
    for (int c = 0; c < 4; ++c) m(r, c) = row.at(static_cast<std::size_t>(c)).get<double>();
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = m;
  return T;
}

Eigen::Vector3d xyyaw_from_json(const nlohmann::json& j) {
  return {j.at("x").get<double>(), j.at("y").get<double>(), j.at("yaw").get<double>()};
}

Eigen::Vector3d vector3_from_json(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 3) throw InputError("not a list of 3 numbers");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// The colour name of each instance as a detector sees it: the majority
// colour of its pixels, relative to the frame's white level and light (the
// scene-reading detectors' rule, geometry/colour_names.hpp).
Appearance rendered_colours(const Scene& scene) {
  Appearance out;
  const RgbImage& rgb = scene.frame.rgb;
  const InstanceImage& ids = scene.frame.instances;
  if (rgb.channels != 3 || ids.data.size() * 3 != rgb.data.size()) return out;
  const double white = geometry::white_level(rgb.data);
  const geometry::LightBalance light = geometry::light_balance(rgb.data);
  std::map<int, std::vector<std::size_t>> pixels;
  for (std::size_t p = 0; p < ids.data.size(); ++p)
    if (ids.data[p] != 0 && ids.data[p] != scene.support_instance) pixels[ids.data[p]].push_back(p);
  for (const auto& [id, list] : pixels) {
    Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> colours(3, static_cast<Eigen::Index>(list.size()));
    for (std::size_t k = 0; k < list.size(); ++k)
      for (int c = 0; c < 3; ++c)
        colours(c, static_cast<Eigen::Index>(k)) = rgb.data[list[k] * 3 + std::size_t(c)];
    out[id] = geometry::dominant_colour(colours, white, light);
  }
  return out;
}

}  // namespace

Eigen::Isometry3d viewer_from_table(const geometry::LayoutCamera& camera) {
  const Eigen::Vector3d d = camera.target - camera.eye;
  if (d.head<2>().norm() < 1e-9) return Eigen::Isometry3d::Identity();
  const double heading = std::atan2(d.y(), d.x()) - std::acos(0.0);
  return Eigen::Isometry3d(Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()));
}

LayoutPoses layout_poses(const geometry::Layout& layout, Eigen::Index sample_count) {
  LayoutPoses out;
  out.models.resize(layout.objects.size());
  out.T_world_object.resize(layout.objects.size());
  std::map<int, double> top;  // object id -> height of its top
  std::vector<std::size_t> pending(layout.objects.size());
  for (std::size_t i = 0; i < pending.size(); ++i) pending[i] = i;
  std::stable_sort(pending.begin(), pending.end(), [&](std::size_t a, std::size_t b) {
    return (layout.objects[a].on != 0) < (layout.objects[b].on != 0);
  });
  for (std::size_t i : pending) {
    const geometry::LayoutObject& o = layout.objects[i];
    Mesh mesh = geometry::layout_object_mesh(o);
    double z = 0;
    if (o.on != 0) {
      auto it = top.find(o.on);
      if (it == top.end())
        throw InputError(layout.source + ": object " + std::to_string(o.id) + " rests on " +
                         std::to_string(o.on) + ", which rests on another object or is not in the layout");
      z = it->second;
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() << o.position.x(), o.position.y(), z;
    top[o.id] = z + mesh.bounds().max().z();
    out.models[i] = geometry::make_object_model(std::move(mesh), o.category,
                                                geometry::layout_object_source(o), sample_count, o.seed);
    if (o.colour) out.models[i].mesh.rgb = *o.colour;
    out.T_world_object[i] = T;
  }
  out.T_world_camera = geometry::layout_camera_pose(layout.camera);
  return out;
}

std::vector<int> placeable_objects(const geometry::Layout& layout) {
  std::vector<int> out;
  for (const auto& o : layout.objects)
    if (!supports_others(layout, o.id)) out.push_back(o.id);
  return out;
}

int choose_object(const geometry::Layout& layout, std::uint64_t seed, const LabelOptions& options) {
  if (options.object_id) {
    check_placeable(layout, *options.object_id);
    return *options.object_id;
  }
  return placement_order(layout, layout_poses(layout, 16), seed, options).front();
}

Removal remove_object(const geometry::Layout& layout, int object_id, Eigen::Index object_points) {
  check_placeable(layout, object_id);
  return removal_from(layout, layout_poses(layout, object_points), object_id);
}

std::vector<Plan> consistent_plans(const geometry::Layout& layout, const LayoutPoses& poses, int object_id,
                                   double gap_limit) {
  const int self = index_of(layout, object_id);
  if (self < 0)
    throw InputError(layout.source + ": object " + std::to_string(object_id) + " is not in the layout");
  const geometry::LayoutObject& object = layout.objects[static_cast<std::size_t>(self)];
  const geometry::Footprint fp = footprint_of_model(poses.models[static_cast<std::size_t>(self)],
                                                    poses.T_world_object[static_cast<std::size_t>(self)]);
  std::vector<Plan> plans;
  for (std::size_t j = 0; j < layout.objects.size(); ++j) {
    const geometry::LayoutObject& anchor = layout.objects[j];
    if (static_cast<int>(j) == self || anchor.on == object_id) continue;
    const geometry::Footprint afp = footprint_of_model(poses.models[j], poses.T_world_object[j]);
    const geometry::RelationMeasure m = geometry::relation_between(afp, fp);
    if (m.gap > gap_limit) continue;
    Relation relation = m.relation;
    if (object.on == anchor.id) {
      relation = Relation::On;
    } else if (m.overlapping) {
      continue;  // overlapping footprints without stacking: no clear relation
    }
    plans.push_back({anchor.id, anchor.category, relation});
  }
  std::sort(plans.begin(), plans.end(),
            [](const Plan& a, const Plan& b) { return a.anchor_id < b.anchor_id; });
  return plans;
}

std::vector<Plan> consistent_plans(const geometry::Layout& layout, int object_id, double gap_limit) {
  return consistent_plans(layout, layout_poses(layout, 16), object_id, gap_limit);
}

Sample make_sample(const geometry::Layout& layout, std::uint64_t seed, const LabelOptions& options) {
  const LayoutPoses poses = layout_poses(layout, options.object_points);
  const Eigen::Isometry3d viewer =
      options.viewer_frame ? viewer_from_table(layout.camera) : Eigen::Isometry3d::Identity();
  const LayoutPoses viewer_poses = in_frame(poses, viewer);  // relations are the viewer's
  const std::vector<int> order = placement_order(layout, viewer_poses, seed, options);
  Sample s;
  s.seed = seed;
  s.source = layout.source;
  geometry::RenderedLayout rendered;
  Removal removal;
  Appearance appearance;  // colour names of the rendering, as a detector sees them
  for (int id : order) {
    removal = removal_from(layout, poses, id);
    s.plans = consistent_plans(layout, viewer_poses, id, options.gap_limit);
    if (s.plans.empty()) continue;
    geometry::LayoutRenderOptions render = options.render;
    render.noise_seed = Rng::derive(seed, 4);
    rendered = geometry::render_layout(removal.layout, render);
    if (options.min_anchor_points > 0) {
      std::map<int, long> count;
      if (rendered.scene.cloud.has_instance())
        for (Eigen::Index i = 0; i < rendered.scene.cloud.size(); ++i)
          ++count[rendered.scene.cloud.instance[i]];
      std::erase_if(s.plans, [&](const Plan& p) { return count[p.anchor_id] < options.min_anchor_points; });
    }
    appearance = rendered_colours(rendered.scene);
    if (options.distinct_anchors && !s.plans.empty()) {
      const geometry::Layout shown = in_frame(removal.layout, viewer);
      std::erase_if(s.plans,
                    [&](const Plan& p) { return !anchor_is_distinct(shown, p.anchor_id, appearance); });
    }
    if (!s.plans.empty()) break;
  }
  if (s.plans.empty())
    throw InputError(layout.source + ": no placeable object has a visible anchor within " +
                     std::to_string(options.gap_limit) + " m");

  s.object_id = removal.object.id;
  s.object_category = removal.object.category;
  s.object_model = removal.model.source;
  s.object_size = removal.model.size().cast<double>();
  s.layout = removal.layout;
  s.T_world_object = removal.T_world_object;
  s.T_world_camera = rendered.T_world_camera;
  s.T_CO = s.T_world_camera.inverse() * s.T_world_object;
  s.pose_table = {s.T_world_object.translation().x(), s.T_world_object.translation().y(),
                  yaw_of(s.T_world_object)};

  const Scene& scene = rendered.scene;
  if (!scene.support.valid()) throw InputError(layout.source + ": no support plane in the rendering");
  s.T_support_object = scene.support.T_camera_support.inverse() * s.T_CO;
  s.pose_support = {s.T_support_object.translation().x(), s.T_support_object.translation().y(),
                    yaw_of(s.T_support_object)};
  s.target_support = s.T_support_object.translation();

  // Scene cloud: finite points, farthest-point sampled, in the support frame.
  std::vector<Eigen::Index> finite;
  finite.reserve(static_cast<std::size_t>(scene.cloud.size()));
  for (Eigen::Index i = 0; i < scene.cloud.size(); ++i)
    if (scene.cloud.xyz.col(i).allFinite()) finite.push_back(i);
  Eigen::Matrix3Xf xyz(3, static_cast<Eigen::Index>(finite.size()));
  for (std::size_t k = 0; k < finite.size(); ++k)
    xyz.col(static_cast<Eigen::Index>(k)) = scene.cloud.xyz.col(finite[k]);
  const std::vector<Eigen::Index> picked = geometry::farthest_point_sample(xyz, options.scene_points, seed);
  Eigen::Matrix3Xf chosen(3, static_cast<Eigen::Index>(picked.size()));
  s.scene_instances.resize(static_cast<Eigen::Index>(picked.size()));
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    chosen.col(c) = xyz.col(picked[k]);
    s.scene_instances[c] =
        scene.cloud.has_instance() ? scene.cloud.instance[finite[static_cast<std::size_t>(picked[k])]] : 0;
  }
  s.scene_points = geometry::to_support_frame(scene.support, chosen).cast<float>();
  const Eigen::VectorXd label = affordance_labels(s.scene_points, s.target_support);
  s.affordance.assign(s.plans.size(), label);
  s.object_points = removal.model.surface;

  s.subsets = sample_subsets(s.plans, options, Rng::derive(seed, 2));
  s.instructions = make_instructions(in_frame(s.layout, viewer), s.object_category, s.subsets,
                                     options.instructions_per_subset, Rng::derive(seed, 3), appearance);
  s.scene = scene;
  return s;
}

nlohmann::json sample_to_json(const Sample& s) {
  nlohmann::json j;
  j["seed"] = s.seed;
  j["source"] = s.source;
  j["object"] = {{"id", s.object_id},
                 {"category", s.object_category},
                 {"model", s.object_model},
                 {"size", {s.object_size.x(), s.object_size.y(), s.object_size.z()}}};
  j["pose"] = {{"table", xyyaw_json(s.pose_table)},
               {"support", xyyaw_json(s.pose_support)},
               {"T_world_object", matrix_json(s.T_world_object)},
               {"T_world_camera", matrix_json(s.T_world_camera)},
               {"T_CO", matrix_json(s.T_CO)},
               {"T_support_object", matrix_json(s.T_support_object)},
               {"target_support", {s.target_support.x(), s.target_support.y(), s.target_support.z()}}};
  nlohmann::json plans = nlohmann::json::array();
  for (const Plan& p : s.plans) plans.push_back(plan_json(p));
  j["plans"] = plans;
  nlohmann::json subsets = nlohmann::json::array();
  for (const PlanSubset& sub : s.subsets) {
    nlohmann::json items = nlohmann::json::array();
    for (const Plan& p : sub.plans) items.push_back(plan_json(p));
    subsets.push_back({{"indices", sub.indices}, {"plans", items}});
  }
  j["subsets"] = subsets;
  nlohmann::json instructions = nlohmann::json::array();
  for (const Instruction& in : s.instructions)
    instructions.push_back({{"text", in.text}, {"subset", in.subset}, {"form", in.form}});
  j["instructions"] = instructions;
  j["arrays"] = {{"scene_points", s.scene_points.cols()},
                 {"object_points", s.object_points.cols()},
                 {"affordance", s.affordance.size()}};
  j["label"] = {{"formula", "1 - min(d_mm^0.95, R)/R"},
                {"R_mm", static_cast<int>(std::lround(kAffordanceRadius * 1000))},
                {"centre", "ground-truth object origin"}};
  return j;
}

Sample sample_from_json(const nlohmann::json& j, const std::string& where) {
  Sample s;
  std::string field;  // what is being read, for the error
  try {
    field = "seed";
    s.seed = j.at("seed").get<std::uint64_t>();
    field = "source";
    s.source = j.at("source").get<std::string>();
    field = "object";
    const nlohmann::json& object = j.at("object");
    s.object_id = object.at("id").get<int>();
    s.object_category = object.at("category").get<std::string>();
    s.object_model = object.value("model", "");
    if (object.contains("size")) s.object_size = vector3_from_json(object.at("size"));
    field = "pose";
    const nlohmann::json& pose = j.at("pose");
    field = "pose.table";
    s.pose_table = xyyaw_from_json(pose.at("table"));
    field = "pose.support";
    s.pose_support = xyyaw_from_json(pose.at("support"));
    for (auto [key, T] :
         {std::pair{"T_world_object", &s.T_world_object}, std::pair{"T_world_camera", &s.T_world_camera},
          std::pair{"T_CO", &s.T_CO}, std::pair{"T_support_object", &s.T_support_object}}) {
      field = std::string("pose.") + key;
      *T = matrix_from_json(pose.at(key));
    }
    field = "pose.target_support";
    s.target_support = vector3_from_json(pose.at("target_support"));
    field = "plans";
    for (const nlohmann::json& p : j.at("plans")) s.plans.push_back(plan_from_json(p));
    field = "subsets";
    for (const nlohmann::json& sub : j.at("subsets")) {
      PlanSubset subset;
      subset.indices = sub.at("indices").get<std::vector<std::size_t>>();
      for (const nlohmann::json& p : sub.at("plans")) subset.plans.push_back(plan_from_json(p));
      s.subsets.push_back(std::move(subset));
    }
    field = "instructions";
    for (const nlohmann::json& in : j.at("instructions")) {
      Instruction instruction{in.at("text").get<std::string>(), in.at("subset").get<std::size_t>(),
                              in.value("form", "")};
      if (instruction.subset >= s.subsets.size())
        throw InputError("subset " + std::to_string(instruction.subset) + " of " +
                         std::to_string(s.subsets.size()));
      s.instructions.push_back(std::move(instruction));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": " + field + ": " + e.what() + " (not a gopla sample?)");
  } catch (const InputError& e) {
    throw InputError(where + ": " + field + ": " + e.what());
  }
  return s;
}

}  // namespace gopla::datagen
