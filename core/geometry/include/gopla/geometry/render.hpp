// Ray-cast rendering of a scene of meshes (Embree 3): RGB with simple
// shading, depth (uint16 depth units, 0 = no hit) and instance ids.
//
// Each asset (mesh) gets its own BVH, built once; a scene is made of
// instances of the assets (DESIGN §8: one BVH for a scene of 12 meshes took
// 73 ms to build, the instanced scene 0.1 ms).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "gopla/geometry/surface_print.hpp"
#include "gopla/types/camera.hpp"
#include "gopla/types/mesh.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::geometry {

using Rgb = Eigen::Matrix<std::uint8_t, 3, 1>;

struct RenderOptions {
  bool rgb = true;
  bool depth = true;
  bool instances = true;
  // Lambert shading: colour * (ambient + diffuse * cos), cos between the
  // surface normal and the light, with the light at the camera unless
  // `light_direction` is set; plus a Blinn-Phong highlight of strength
  // `specular` (0: none); all of it times the light's colour `illuminant`
  // (per-channel gains: 1, 1, 1 is white light; a warm lamp is > 1 in red).
  float ambient = 0.3f;
  float diffuse = 0.7f;
  std::optional<Eigen::Vector3f>
      light_direction;  // towards the light, camera frame (x right, y down, z forward)
  float specular = 0.0f;
  float shininess = 32.0f;
  Eigen::Vector3f illuminant{1.0f, 1.0f, 1.0f};
  Rgb background{0, 0, 0};
  double max_depth = 10.0;  // metres along the optical axis; farther hits are "no hit"
  int threads = 2;          // rows of ray packets interleaved over this many threads (1: the calling thread)
};

// How an asset's BVH is built. Quality (Embree's high-quality build, with
// spatial splits) suits assets built once and rendered many times; Fast
// (medium quality) builds about 7 times faster and traces about 15 % slower
// (BM_BuildAssets on 12 procedural meshes, BM_RenderScans on the YCB scans).
enum class BvhBuild : std::uint8_t { Fast, Quality };

// Rays are traced in packets of the widest width the CPU supports natively
// (16 with AVX-512, else 8, else 4; the environment variable
// GOPLA_RENDER_PACKET=4|8|16 forces one, for measurements).
// Not thread-safe: one renderer per thread (assets cannot be shared between renderers).
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Builds the asset's BVH; returns its handle. The mesh's colours (vertex
  // colours, else its uniform colour) are the default colour of its instances.
  // Throws InputError for an empty mesh.
  int add_asset(const Mesh& mesh, BvhBuild build = BvhBuild::Quality);

  // Places an asset (T_world_object); returns the instance handle. `id` is the
  // value in the instance image and must not be 0 (0 = none); `class_name` goes
  // to Frame::classes; `colour` overrides the mesh's colours; `print` prints a
  // pattern over them (surface_print.hpp).
  int add_instance(int asset, const Eigen::Isometry3d& T_world_object, std::uint16_t id,
                   const std::string& class_name = {}, const std::optional<Rgb>& colour = std::nullopt,
                   const std::optional<SurfacePrint>& print = std::nullopt);
  void set_pose(int instance, const Eigen::Isometry3d& T_world_object);
  // Removes every instance (the assets stay).
  void clear_instances();
  // Removes every instance and asset (the Embree device and its threads stay).
  void clear_assets();

  [[nodiscard]] int asset_count() const;
  [[nodiscard]] int instance_count() const;

  // Rebuilds the scene over the instances (cheap); render() does it when needed.
  void commit();

  // Renders the frame seen by `camera` at T_world_camera: rgb, depth (in the
  // camera's depth units: round(z / depth_scale), z along the optical axis),
  // instance ids, the instances' class names, the intrinsics and the pose.
  [[nodiscard]] Frame render(const CameraIntrinsics& camera, const Eigen::Isometry3d& T_world_camera,
                             const RenderOptions& options = {});
  // The same into `frame`, reusing its image buffers when the size matches
  // (saves allocating and faulting in 2 MB per frame in a data-generation loop).
  void render_into(Frame& frame, const CameraIntrinsics& camera, const Eigen::Isometry3d& T_world_camera,
                   const RenderOptions& options = {});

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace gopla::geometry
