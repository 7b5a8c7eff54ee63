// Reading and writing scenes: the scene directory of DESIGN §5 and organized
// PCD files (the mOSD frames among them).
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "gopla/types/scene.hpp"

namespace gopla {
struct Request;
}

namespace gopla::geometry {

struct SceneReadOptions {
  // Class names (id -> class) instead of the scene's own: a flat map, or a map
  // keyed by scene name (a PCD file's stem, e.g. `test50: {2: book, ...}`).
  std::filesystem::path objects_file;
  // PCD labels: true = the mOSD scheme (0 none, 1-9 the support -> instance 1,
  // >= 10 -> instance label / 10); false = the label is the instance id.
  bool mosd_labels = true;
  bool fit_support = true;  // fit the support plane (throws InputError when none)
};

// Reads a scene from
//  (a) a scene directory: rgb.png (8-bit, optional), depth.png (16-bit, depth
//      units, 0 = invalid), camera.yaml (fx fy cx cy width height; optional
//      depth_scale in metres per unit, default 0.001; optional T_world_camera,
//      16 numbers row-major), optional instances.png (8/16-bit ids, 0 = none) with
//      objects.yaml (id: class, optional `support: id`);
//  (b) an organized PCD file (x y z, optional rgb/rgba and label): NaN or
//      non-positive z = invalid; depth in mm from z; intrinsics fitted from the
//      xyz values (fallback: fx = fy = 525·width/640, principal point at the
//      centre); class names from `objects.yaml` beside it, keyed by the file's stem.
// The cloud is back-projected from the depth (camera frame) with instance ids,
// and the support plane is fitted on the support instance's points where known,
// else on the whole cloud. Throws InputError naming the file and the problem.
[[nodiscard]] Scene read_scene(const std::filesystem::path& path, const SceneReadOptions& options = {});

// The scene of a frame held in memory, checked as read_scene checks files:
// valid intrinsics, depth (and colour, instances where given) of the camera's
// size, some valid depth, classes and `support_instance` naming instances
// with pixels, a rigid T_world_camera. `options.objects_file`, when given,
// replaces the frame's class names (keyed by `source`'s stem if it is keyed
// by scene). `source` names the frame in messages and in Scene::source.
// Throws InputError.
[[nodiscard]] Scene scene_from_frame(Frame frame, const std::string& source, int support_instance = 0,
                                     const SceneReadOptions& options = {});

// The scene of a request: its in-memory frame when it carries one
// (scene_from_frame), else read_scene(request.scene). Every detector reads
// its scene through this.
[[nodiscard]] Scene read_request_scene(const Request& request, const SceneReadOptions& options = {});

// Writes `scene.frame` as a scene directory (created if needed); objects.yaml
// carries scene.support_instance as `support: id`. Throws Error on failure.
void write_scene(const Scene& scene, const std::filesystem::path& directory);

// Class names of objects.yaml-style file: a flat `id: class` map or, when
// `scene_name` is a top-level key, the map under it. Throws InputError.
[[nodiscard]] std::map<int, std::string> read_class_names(const std::filesystem::path& file,
                                                          const std::string& scene_name = {});

// The `support: id` of such a file (0 when it names none). Throws InputError.
[[nodiscard]] int read_support_instance(const std::filesystem::path& file,
                                        const std::string& scene_name = {});

}  // namespace gopla::geometry
