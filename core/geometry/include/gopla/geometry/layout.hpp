// Table-top layouts: a support surface and objects at given places, written as
// YAML by people (data/demo/desk.yaml) or by tests, rendered into an RGB-D
// scene with ground-truth instances by the Embree renderer. The world frame
// is the table's: origin at the centre of its top, z up, y away from the
// viewer, x to the viewer's right (the support frame of DESIGN §6).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gopla/geometry/depth_noise.hpp"
#include "gopla/types/camera.hpp"
#include "gopla/types/mesh.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::geometry {

struct LayoutObject {
  int id = 0;                                          // instance id, 1..65534
  std::string category;                                // procedural category ("mug"), see procedural.hpp
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // centre on the table (m)
  double yaw = 0;                                      // radians about z
  std::optional<Eigen::Vector3d> size;  // scale the mesh to this box (m); else the category's own
  std::optional<Eigen::Matrix<std::uint8_t, 3, 1>> colour;  // else the mesh's
  int on = 0;              // resting on top of this object id (0: on the table)
  std::uint64_t seed = 0;  // procedural instance
  // A mesh file (OBJ/PLY/STL, z up) instead of the procedural mesh of `category`.
  std::filesystem::path mesh;
  // A printed pattern over the colours (packaging graphics), by its seed
  // (surface_print.hpp); none: plain.
  std::optional<std::uint64_t> print;
};

struct LayoutCamera {
  CameraIntrinsics intrinsics{525.0, 525.0, 319.5, 239.5, 640, 480, 0.001};
  Eigen::Vector3d eye{0.0, -0.75, 0.65};   // world frame (m)
  Eigen::Vector3d target{0.0, 0.05, 0.0};  // looked at
};

struct Layout {
  std::string source;                      // file it was read from
  Eigen::Vector2d support_size{1.2, 0.8};  // table top (m), centred at the origin
  Eigen::Matrix<std::uint8_t, 3, 1> support_colour{176, 140, 100};
  std::vector<LayoutObject> objects;
  LayoutCamera camera;
  int support_id = 1;  // instance id of the table: 1, or one past the largest object id when 1 is taken
};

// Reads a layout YAML:
//   support: { size: [1.2, 0.7], colour: [176, 140, 100] }
//   camera: { eye: [0, -0.75, 0.65], target: [0, 0.05, 0], width: 640, height: 480, fx: 525 }   # optional
//   objects:
//     - { id: 2, class: keyboard, position: [0.0, -0.05], yaw: 0.0, size: [0.40, 0.14, 0.03], colour: blue,
//         seed: 0, on: 0, mesh: meshes/keyboard.obj, print: 7 }
// A relative `mesh` path is taken from the layout file's folder.
// `colour` is a name (red, green, blue, yellow, orange, purple, pink, brown, black, white, grey) or [r, g,
// b]; `print` prints a pattern of that seed over it. Throws InputError naming file, line and field.
[[nodiscard]] Layout read_layout(const std::filesystem::path& file);

// The named colours of layouts and detections.
[[nodiscard]] std::optional<Eigen::Matrix<std::uint8_t, 3, 1>> colour_by_name(const std::string& name);

// Writes a layout as YAML that read_layout reads back to the same values
// (numbers with 17 significant digits, fields in a fixed order): the same
// layout always gives the same bytes. A relative `mesh` is written as it is.
[[nodiscard]] std::string layout_to_yaml(const Layout& layout);
void write_layout(const Layout& layout, const std::filesystem::path& file);

// The mesh of a layout object as render_layout places it, in its object frame
// (z up, resting on z = 0, centred in x and y): the procedural mesh of its
// category and seed, or its mesh file (loaded once per process and path), scaled
// to `size` when given. Throws InputError for an unknown category or a bad file.
[[nodiscard]] Mesh layout_object_mesh(const LayoutObject& object);
// "procedural:<category>:<seed>", or "file:<path>" for a mesh file.
[[nodiscard]] std::string layout_object_source(const LayoutObject& object);
// The camera pose of a layout camera in the table frame: at `eye`, looking at
// `target`, the image x axis level (OpenCV camera axes).
[[nodiscard]] Eigen::Isometry3d layout_camera_pose(const LayoutCamera& camera);

struct LayoutRenderOptions {
  // Kinect-class depth noise on the rendered depth (before back-projection); none when empty.
  std::optional<DepthNoiseOptions> depth_noise;
  std::uint64_t noise_seed = 0;
  int threads = 2;  // render threads
};

struct RenderedLayout {
  Scene scene;  // frame, cloud (instance ids), support fitted; support_instance = the table's
  std::vector<ObjectModel> models;                // one per layout object, object frame
  std::vector<Eigen::Isometry3d> T_world_object;  // their poses (world = table frame)
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
};

// Builds the meshes (the table a 3 cm slab), renders RGB, depth and
// instances, back-projects the cloud and fits the support plane. The frame's
// classes name the instances with pixels only (a hidden object has its model
// and pose, no class). Throws InputError for an unknown category, a bad `on`
// id, or an empty view.
[[nodiscard]] RenderedLayout render_layout(const Layout& layout, const LayoutRenderOptions& options = {});

}  // namespace gopla::geometry
