// Inserting an object into an observed scene: its mesh at a pose, rendered
// with the scene's own camera and z-composited into the frame (nearer wins),
// so that whatever reads the scene next (detectors, translators, mappers,
// collision costs) sees the object as if it had been there when the frame was
// taken. Sequential arrangement (gopla/place/arrange.hpp) is built on it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "gopla/types/mesh.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::geometry {

struct InsertedObject {
  int instance_id = 0;  // the id it got in the instance image and the cloud
  long pixels = 0;      // pixels where it is now the nearest surface
};

// One past the largest instance id the scene knows (class names, support,
// instance image); 2 for a scene without instances (1 is kept for a support).
[[nodiscard]] int next_instance_id(const Scene& scene);

// Renders `mesh` at T_camera_object with scene.frame.camera and composites it
// into the frame: where it is nearer than the scene (or the scene has no
// depth), its depth, colour (the mesh's, or `colour`) and `instance_id`
// replace the scene's. The class name is recorded in frame.classes, an
// instance image is created when the scene has none, and the cloud is
// back-projected again; the fitted support frame and support instance are
// kept (the object stands on that plane, it does not move it). Throws
// InputError for an empty mesh, an invalid camera or an id outside 1..65535
// or already in use.
InsertedObject insert_object(Scene& scene, const Mesh& mesh, const Eigen::Isometry3d& T_camera_object,
                             int instance_id, const std::string& class_name,
                             const std::optional<Eigen::Matrix<std::uint8_t, 3, 1>>& colour = std::nullopt);

}  // namespace gopla::geometry
