// read_scene / write_scene: dispatch on the kind of path, then the common
// finish (back-projection, support plane).
#include "gopla/geometry/scene_io.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <fstream>

#include <yaml-cpp/yaml.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gopla/kernel/error.hpp"
#include "scene/png_writer.hpp"
#include "scene/scene_readers.hpp"

namespace gopla::geometry {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  if (!out || !(out << text) || !(out.flush())) throw Error(file.string() + ": cannot write");
}

// The files of one write_scene call: each written to a temporary beside its
// place, all renamed at the end, so that a reader never sees half a file and
// a failed write leaves the previous scene as it was.
class SceneFiles {
 public:
  explicit SceneFiles(fs::path directory) : directory_(std::move(directory)) {}
  SceneFiles(const SceneFiles&) = delete;
  SceneFiles& operator=(const SceneFiles&) = delete;
  ~SceneFiles() {
    std::error_code ec;
    for (const auto& [temporary, name] : pending_) fs::remove(temporary, ec);
  }
  // Where to write `name` now.
  fs::path add(const std::string& name) {
    const fs::path temporary = directory_ / ("." + name + ".tmp-" + std::to_string(::getpid()));
    pending_.emplace_back(temporary, name);
    return temporary;
  }
  void commit() {
    for (const auto& [temporary, name] : pending_) {
      std::error_code ec;
      fs::rename(temporary, directory_ / name, ec);
      if (ec) throw Error((directory_ / name).string() + ": cannot write (" + ec.message() + ")");
    }
    pending_.clear();
  }

 private:
  fs::path directory_;
  std::vector<std::pair<fs::path, std::string>> pending_;
};

}  // namespace

Scene read_scene(const fs::path& path, const SceneReadOptions& options) {
  std::error_code ec;
  detail::SceneFrame read;
  if (fs::is_directory(path, ec)) {
    read = detail::read_scene_directory(path, options);
  } else if (fs::is_regular_file(path, ec)) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".pcd") {
      throw InputError(path.string() +
                       ": not a scene (expected a scene directory or an organized .pcd file)");
    }
    read = detail::read_scene_pcd(path, options);
  } else {
    throw InputError(path.string() + ": no such scene (neither a directory nor a file)");
  }
  return detail::finish_scene(std::move(read.frame), read.support_instance, path.string(),
                              options.fit_support);
}

std::map<int, std::string> read_class_names(const fs::path& file, const std::string& scene_name) {
  detail::ClassNames names = detail::read_objects_yaml(file, scene_name);
  if (!names.found) throw InputError(file.string() + ": names no scene '" + scene_name + "'");
  return names.classes;
}

int read_support_instance(const fs::path& file, const std::string& scene_name) {
  const detail::ClassNames names = detail::read_objects_yaml(file, scene_name);
  if (!names.found) throw InputError(file.string() + ": names no scene '" + scene_name + "'");
  return names.support;
}

void write_scene(const Scene& scene, const fs::path& directory) {
  const Frame& frame = scene.frame;
  const CameraIntrinsics& cam = frame.camera;
  if (!cam.valid()) throw InputError("write_scene: the frame has no valid camera intrinsics");
  auto check = [&](int w, int h, const char* what) {
    if (w != cam.width || h != cam.height) {
      throw InputError(std::string("write_scene: the ") + what + " image is " + std::to_string(w) + "x" +
                       std::to_string(h) + ", the camera " + std::to_string(cam.width) + "x" +
                       std::to_string(cam.height));
    }
  };
  check(frame.depth.width, frame.depth.height, "depth");
  if (!frame.rgb.empty()) {
    check(frame.rgb.width, frame.rgb.height, "colour");
    if (frame.rgb.channels != 3) throw InputError("write_scene: the colour image must have 3 channels");
  }
  if (!frame.instances.empty()) check(frame.instances.width, frame.instances.height, "instance");
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw Error(directory.string() + ": cannot create the directory: " + ec.message());

  SceneFiles files(directory);
  detail::write_png_16(files.add("depth.png"), frame.depth.data.data(), cam.width, cam.height);
  if (!frame.rgb.empty()) {
    detail::write_png_8(files.add("rgb.png"), frame.rgb.data.data(), cam.width, cam.height, 3);
  }

  YAML::Emitter camera;
  camera.SetDoublePrecision(17);
  camera << YAML::BeginMap << YAML::Key << "fx" << YAML::Value << cam.fx << YAML::Key << "fy" << YAML::Value
         << cam.fy << YAML::Key << "cx" << YAML::Value << cam.cx << YAML::Key << "cy" << YAML::Value << cam.cy
         << YAML::Key << "width" << YAML::Value << cam.width << YAML::Key << "height" << YAML::Value
         << cam.height << YAML::Key << "depth_scale" << YAML::Value << cam.depth_scale;
  if (frame.T_world_camera) {
    const Eigen::Matrix4d m = frame.T_world_camera->matrix();
    camera << YAML::Key << "T_world_camera" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) camera << m(r, c);
    }
    camera << YAML::EndSeq;
  }
  camera << YAML::EndMap;
  write_text(files.add("camera.yaml"), std::string(camera.c_str()) + "\n");

  if (!frame.instances.empty()) {
    detail::write_png_16(files.add("instances.png"), frame.instances.data.data(), cam.width, cam.height);
    std::vector<char> seen(65536, 0);
    for (const std::uint16_t id : frame.instances.data) seen[id] = 1;
    YAML::Emitter objects;
    objects << YAML::BeginMap;
    for (const auto& [id, name] : frame.classes) {
      if (id <= 0 || id > 65535 || !seen[static_cast<std::size_t>(id)]) {
        throw InputError("write_scene: class '" + name + "' names instance " + std::to_string(id) +
                         ", which has no pixel in the instance image");
      }
      objects << YAML::Key << id << YAML::Value << name;
    }
    if (scene.support_instance > 0 && scene.support_instance <= 65535 &&
        seen[static_cast<std::size_t>(scene.support_instance)]) {
      objects << YAML::Key << "support" << YAML::Value << scene.support_instance;
    }
    objects << YAML::EndMap;
    write_text(files.add("objects.yaml"), std::string(objects.c_str()) + "\n");
  } else if (!frame.classes.empty()) {
    throw InputError("write_scene: the frame names classes but has no instance image");
  }
  files.commit();
  // No stale colour or instances from an earlier write.
  if (frame.rgb.empty()) fs::remove(directory / "rgb.png", ec);
  if (frame.instances.empty()) {
    fs::remove(directory / "instances.png", ec);
    fs::remove(directory / "objects.yaml", ec);
  }
}

}  // namespace gopla::geometry
