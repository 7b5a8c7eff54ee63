// Collision refinement of generated scenes (GOPLA §III-C): after crossover
// and mutation, objects may overlap or hang over the table's edge. Each
// object in collision, in ascending id order, is optimised with the others
// fixed: its pose (x, y, yaw on the table) minimises
//
//   J = w_c / N * sum_i max(0, margin - sdf_others(T(pose) * O_i))      (eq. 4)
//     + w_t |t - t0|^2 + w_r (yaw - yaw0)^2                            (stay near)
//     + w_s sum_corners outside(T(pose) * corner)^2                     (on the table)
//
// over its N surface samples O_i, with sdf_others the TSDF of every other
// object at its current pose (geometry::TsdfVolume, each object's own field
// built once and placed with add_volume) and collision_cost's gradient, by a
// few NLopt gradient steps (LD_MMA, `steps` evaluations, the pose bounded to
// max_translation / max_yaw around where the pass started). After each move the
// footprint is shifted back inside the table when it left it. Passes repeat
// (up to `passes`) while the exact check still finds collisions.
//
// Stacks: an object resting `on` another moves with it. A base and the objects
// on it form one rigid unit, optimised together (its points are the union of
// theirs, expressed in the base's frame; the tops turn with the base about the
// base's origin). Contact between a top and its base is expected and never
// counted; tops of one base that overlap each other cannot be separated by
// moving the unit and are left to the drop step.
//
// The exact check: FCL meshes (geometry::CollisionWorld), two objects collide
// when their distance is below `clearance` (containment counts). After the
// passes, objects still in collision are dropped greedily -- the object in the
// most remaining collisions first (ties: the larger id), with the objects
// resting on it -- until none is left; likewise any unit whose footprint is
// still off the table. Meshes are those render_layout builds
// (make_procedural_mesh, scaled to `size` and rested on the ground).
//
// Deterministic: no random draws (surface samples are seeded by the object's
// seed); a layout with nothing to fix comes back as an exact copy.
#pragma once

#include <utility>
#include <vector>

#include "gopla/geometry/layout.hpp"

namespace gopla::datagen {

struct RefinementOptions {
  int steps = 10;    // NLopt evaluations per object and pass (paper: ~10 gradient steps)
  int passes = 3;    // passes over the colliding objects
  double collision_weight = 30.0;      // w_c, of the mean penetration (m)
  double translation_weight = 0.5;     // w_t (1/m)
  double yaw_weight = 0.005;           // w_r (m / rad^2)
  double support_weight = 100.0;       // w_s (1/m)
  double margin = 0.006;               // TSDF margin (m): points pushed at least this far out
  double clearance = 0.002;            // exact check (m): closer objects collide
  double support_tolerance = 0.001;    // footprint may pass the table's edge by this much (m)
  double max_translation = 0.15;       // per pass (m)
  double max_yaw = 0.5;                // per pass (rad); 0 keeps every yaw
  float voxel_size = 0.005f;           // TSDF (m)
  float truncation = 0.04f;            // TSDF (m)
  int surface_points = 384;            // samples per object
  // The push-out field, not the exact check: z is stretched by this factor
  // (points and fields alike: inside stays inside) so that the nearest surface
  // of a point inside a flat object is more often a side than its top; each
  // object's bottom is extended this far below the table (m) so that no point
  // near z = 0 is pushed towards the bottom face; fields stop at this height (m).
  double z_stretch = 3.0;
  double bottom_extension = 0.05;
  double field_height = 0.15;
};

struct RefinementReport {
  std::vector<int> colliding_before;   // ids in collision in the input (exact check), ascending
  std::vector<int> off_support_before; // ids whose footprint passes the table's edge in the input
  std::vector<int> colliding_after;    // ids still in collision after the passes, before dropping
  std::vector<int> moved;              // ids whose pose changed (kept objects only)
  std::vector<int> dropped;            // ids removed (with the objects resting on them)
  int optimisations = 0;               // unit optimisations run
  int iterations = 0;                  // NLopt objective evaluations, in all
  int passes = 0;                      // passes run
};

struct RefinementResult {
  geometry::Layout layout;  // the input with moved poses and without the dropped objects
  RefinementReport report;
};

// Throws InputError for an unknown category, an `on` id not in the layout, or
// an object resting on one that rests on another (as render_layout does).
[[nodiscard]] RefinementResult refine_collisions(const geometry::Layout& layout,
                                                 const RefinementOptions& options = {});

// The exact check alone: pairs (a < b, ids) closer than `clearance`, ignoring
// each top against its own base; sorted.
[[nodiscard]] std::vector<std::pair<int, int>> colliding_pairs(const geometry::Layout& layout,
                                                               double clearance = 0.002);

}  // namespace gopla::datagen
