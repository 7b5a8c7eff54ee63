// Shared by the mapper, cost and planner tests (tests/placement/{mapper,cost,planner}):
// every bundled plugin loaded from the build's plugin folder, table-top layouts
// rendered to a scene directory and detected by gt_instances, one mapper or
// planner run alone through the single-stage runner, cost terms made directly
// from the registry's factory. Each ctest case is its own process: the scenes
// are built lazily, once per process, and only those a test asks for.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gopla/geometry/layout.hpp"
#include "gopla/kernel/param.hpp"
#include "gopla/kernel/registry.hpp"
#include "gopla/stages/cost_term.hpp"
#include "gopla/types/affordance.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"

namespace gopla::test {

namespace fs = std::filesystem;

// Every plugin of GOPLA_PLUGIN_DIR, loaded once per process.
const Registry& placement_registry();

// A layout rendered, written as a scene directory (removed at exit) and
// detected by gt_instances; `request` names that directory and `object`.
struct TableScene {
  fs::path dir;
  geometry::RenderedLayout layout;
  Detections detections;
  Request request;

  [[nodiscard]] const Detection& detection(int id) const;  // throws when absent
  // A point of the layout's table frame (x, y on the table top) in the fitted
  // support frame the detections and poses are in: their origins differ.
  [[nodiscard]] Eigen::Vector2d support_xy(double table_x, double table_y) const;
  [[nodiscard]] Eigen::Vector3d camera_in_support() const;
};

// `layout_yaml` is the text of a layout file (geometry/layout.hpp).
std::shared_ptr<const TableScene> render_table_scene(const std::string& name, const std::string& layout_yaml,
                                                     const std::string& object = "mug");

// data/demo/crowded-desk.yaml, placing a mug.
const TableScene& crowded_desk();
// One book (id 2, 0.15 x 0.25 x 0.05 m) at (0, 0.05) of an empty 1.2 x 0.8 m table, placing a mug:
// room around it in every direction.
const TableScene& single_book();

// Plans with the anchors' classes filled in from the scene's detections.
Plans make_plans(const TableScene& scene, const std::vector<std::pair<int, Relation>>& items);

// relation_field run alone; `params` a YAML flow map.
AffordanceField run_mapper(const TableScene& scene, const Plans& plans, const std::string& params = "{}");
AffordanceField run_mapper(const Request& request, const Detections& detections, const Plans& plans,
                           const std::string& params = "{}");

// A planner run alone; `costs` is the YAML flow sequence of its cost terms ("[]" for none).
Placement run_planner(const TableScene& scene, const Plans& plans, const AffordanceField& field,
                      const std::string& plugin, const std::string& params = "{}", const std::string& costs = "[]");
Placement run_planner(const Request& request, const Detections& detections, const Plans& plans,
                      const AffordanceField& field, const std::string& plugin, const std::string& params,
                      const std::string& costs);

// The plugin's declared defaults with `overrides` on top (what the kernel hands its constructor).
Params params_with_defaults(const std::string& kind, const std::string& name,
                            const std::map<std::string, Value>& overrides = {});

// A cost term made by its plugin's factory and prepared on the scene. The
// inputs it was prepared with live in the object (terms keep pointers to them).
class PreparedCost {
 public:
  PreparedCost(const std::string& name, const TableScene& scene, const Plans& plans,
               const AffordanceField* field, const std::map<std::string, Value>& overrides = {});

  // Unweighted cost per pose; the gradient too when asked for.
  Eigen::ArrayXd evaluate(const PoseBatch& poses, Eigen::Array<double, Eigen::Dynamic, 3>* gradient = nullptr);
  double at(double x, double y, double yaw);

 private:
  std::shared_ptr<PluginObject> object_;
  CostTerm* term_ = nullptr;
  Request request_;
  Detections detections_;
  Plans plans_;
  std::shared_ptr<const AffordanceField> field_;
};

PoseBatch one_pose(double x, double y, double yaw);

}  // namespace gopla::test
