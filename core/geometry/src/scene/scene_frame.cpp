// Scenes from frames held in memory (a robot's camera, Python arrays), and the
// finish every scene gets, from files or not: back-projection, support plane.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "scene/camera_file.hpp"
#include "gopla/geometry/backproject.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/types/request.hpp"
#include "scene/scene_readers.hpp"

namespace gopla::geometry {
namespace {

// The support plane on the support instance's points where they are known
// (and enough), else on the whole cloud.
SupportFrame fit_scene_support(const Scene& scene) {
  const PointCloud& cloud = scene.cloud;
  if (scene.support_instance != 0 && cloud.has_instance()) {
    std::vector<Eigen::Index> on_support;
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      if (cloud.instance(i) == scene.support_instance) on_support.push_back(i);
    }
    if (static_cast<long>(on_support.size()) >= PlaneFitOptions{}.min_inliers) {
      try {
        return fit_support_plane(cloud.select(on_support));
      } catch (const InputError&) {
        // fall through to the whole cloud
      }
    }
  }
  try {
    return fit_support_plane(cloud);
  } catch (const InputError& e) {
    throw InputError(scene.source + ": " + e.what());
  }
}

std::string size_text(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

template <typename T>
void check_image(const Image<T>& image, const CameraIntrinsics& cam, int channels, const std::string& source,
                 const char* what) {
  if (image.width != cam.width || image.height != cam.height) {
    throw InputError(source + ": " + what + " is " + size_text(image.width, image.height) + ", the camera " +
                     size_text(cam.width, cam.height));
  }
  if (image.channels != channels) {
    throw InputError(source + ": " + what + " has " + std::to_string(image.channels) +
                     " channels, expected " + std::to_string(channels));
  }
  if (image.data.size() != static_cast<std::size_t>(image.width) * image.height * image.channels) {
    throw InputError(source + ": " + what + " holds " + std::to_string(image.data.size()) + " values for " +
                     size_text(image.width, image.height) + "x" + std::to_string(image.channels));
  }
}

// What read_scene checks of files, checked of a frame somebody built.
void check_frame(const Frame& frame, int support_instance, const std::string& source) {
  const CameraIntrinsics& cam = frame.camera;
  (void)detail::checked_intrinsics(cam.fx, cam.fy, cam.cx, cam.cy, cam.width, cam.height,
                                   [&](const std::string& key) {
                                     return detail::IntrinsicOrigin{source, "camera." + key};
                                   });
  if (!(std::isfinite(cam.depth_scale) && cam.depth_scale > 0 && cam.depth_scale <= 1)) {
    throw InputError(source + ": 'camera.depth_scale' must be metres per depth unit, in (0, 1]");
  }
  check_image(frame.depth, cam, 1, source, "the depth image");
  if (!frame.rgb.empty()) check_image(frame.rgb, cam, 3, source, "the colour image");
  if (std::all_of(frame.depth.data.begin(), frame.depth.data.end(), [](std::uint16_t d) { return d == 0; })) {
    throw InputError(source + ": no valid depth (every pixel is 0)");
  }
  if (frame.T_world_camera && !detail::is_rigid(frame.T_world_camera->matrix())) {
    throw InputError(source + ": 'T_world_camera' is not a rigid transform");
  }
  if (frame.instances.empty()) {
    if (!frame.classes.empty()) {
      throw InputError(source + ": the frame names " + std::to_string(frame.classes.size()) +
                       " classes but has no instance image");
    }
    if (support_instance != 0) {
      throw InputError(source + ": the support is instance " + std::to_string(support_instance) +
                       " but the frame has no instance image");
    }
    return;
  }
  check_image(frame.instances, cam, 1, source, "the instance image");
  std::vector<char> seen(65536, 0);
  for (const std::uint16_t id : frame.instances.data) seen[id] = 1;
  auto present = [&](int id) { return id > 0 && id <= 65535 && seen[static_cast<std::size_t>(id)] != 0; };
  for (const auto& [id, name] : frame.classes) {
    if (!present(id)) {
      std::string message = source;
      message += ": class '" + name + "' names instance " + std::to_string(id) +
                 ", which has no pixel in the instance image";
      throw InputError(message);
    }
  }
  if (support_instance != 0 && !present(support_instance)) {
    throw InputError(source + ": the support is instance " + std::to_string(support_instance) +
                     ", which has no pixel in the instance image");
  }
}

}  // namespace

namespace detail {

Scene finish_scene(Frame frame, int support_instance, std::string source, bool fit_support) {
  Scene scene;
  scene.source = std::move(source);
  scene.frame = std::move(frame);
  scene.support_instance = support_instance;
  scene.cloud = backproject(scene.frame);
  if (scene.cloud.empty()) {
    throw InputError(scene.source + ": no depth within the usable range (0.05 .. 10 m) to make a cloud from");
  }
  if (fit_support) scene.support = fit_scene_support(scene);
  return scene;
}

}  // namespace detail

Scene scene_from_frame(Frame frame, const std::string& source, int support_instance,
                       const SceneReadOptions& options) {
  check_frame(frame, support_instance, source);
  if (!options.objects_file.empty()) {
    // Names from a file replace the frame's own, as they do for scene files.
    const std::string scene_name = std::filesystem::path(source).stem().string();
    const detail::ClassNames names = detail::read_objects_yaml(options.objects_file, scene_name);
    if (!names.found) {
      throw InputError(options.objects_file.string() + ": names no scene '" + scene_name + "'");
    }
    if (frame.instances.empty() && !names.classes.empty()) {
      throw InputError(options.objects_file.string() + ": names classes, but " + source +
                       " has no instance image");
    }
    if (!frame.instances.empty()) {
      detail::check_classes_present(names, frame.instances, options.objects_file, source);
    }
    frame.classes = names.classes;
    if (names.support != 0) support_instance = names.support;
  }
  return detail::finish_scene(std::move(frame), support_instance, source, options.fit_support);
}

Scene read_request_scene(const Request& request, const SceneReadOptions& options) {
  if (request.frame) {
    const std::string source =
        request.scene.empty() ? std::string("the in-memory frame") : request.scene.string();
    return scene_from_frame(*request.frame, source, request.support_instance, options);
  }
  if (request.scene.empty()) throw InputError("the request names no scene and carries no frame");
  return read_scene(request.scene, options);
}

}  // namespace gopla::geometry
