// Organized PCD files as scenes (the mOSD frames: x y z rgba label).
#include <cmath>
#include <string>

#include "scene/cloud_pcl2.hpp"
#include "gopla/kernel/error.hpp"
#include "scene/scene_readers.hpp"

namespace gopla::geometry::detail {
namespace {

namespace fs = std::filesystem;

// Pinhole intrinsics from the points themselves: u = fx·x/z + cx is linear in
// x/z, so fx, cx (and fy, cy) are a least-squares line fit over valid pixels.
// Falls back to a Kinect-like camera (525 px at 640 wide, centred) when the
// points are too few or do not follow a pinhole (RMS residual over 0.5 px).
CameraIntrinsics fit_intrinsics(const PointCloud& grid, int width, int height, bool& fitted) {
  double n = 0, sa = 0, su = 0, saa = 0, sau = 0, suu = 0, sb = 0, sv = 0, sbb = 0, sbv = 0, svv = 0;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3f p = grid.xyz.col(static_cast<Eigen::Index>(v) * width + u);
      if (!p.allFinite() || p.z() <= 0) continue;
      const double a = p.x() / p.z(), b = p.y() / p.z();
      n += 1;
      sa += a, su += u, saa += a * a, sau += a * u, suu += static_cast<double>(u) * u;
      sb += b, sv += v, sbb += b * b, sbv += b * v, svv += static_cast<double>(v) * v;
    }
  }
  CameraIntrinsics cam;
  cam.width = width;
  cam.height = height;
  cam.fx = cam.fy = 525.0 * width / 640.0;
  cam.cx = (width - 1) / 2.0;
  cam.cy = (height - 1) / 2.0;
  fitted = false;
  if (n < 100) return cam;
  const double var_a = saa - sa * sa / n, var_b = sbb - sb * sb / n;
  if (var_a <= 0 || var_b <= 0) return cam;
  const double fx = (sau - sa * su / n) / var_a, cx = (su - fx * sa) / n;
  const double fy = (sbv - sb * sv / n) / var_b, cy = (sv - fy * sb) / n;
  // Residual sum of squares of each line, from the same sums.
  const double rss_u = suu - 2 * fx * sau - 2 * cx * su + fx * fx * saa + 2 * fx * cx * sa + n * cx * cx;
  const double rss_v = svv - 2 * fy * sbv - 2 * cy * sv + fy * fy * sbb + 2 * fy * cy * sb + n * cy * cy;
  const double rms = std::sqrt(std::max(0.0, (rss_u + rss_v) / (2 * n)));
  if (!(fx > 0) || !(fy > 0) || !std::isfinite(rms) || rms > 0.5) return cam;
  cam.fx = fx, cam.fy = fy, cam.cx = cx, cam.cy = cy;
  fitted = true;
  return cam;
}

}  // namespace

SceneFrame read_scene_pcd(const fs::path& file, const SceneReadOptions& options) {
  pcl::PCLPointCloud2 data;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  read_pcl2(file.string(), data, origin, orientation);
  if (data.height <= 1) {
    throw InputError(file.string() + ": the cloud is not organized (height " + std::to_string(data.height) +
                     "): a scene needs the image grid");
  }
  if (data.width > 65535 || data.height > 65535)
    throw InputError(file.string() + ": the image grid is too large");
  PointCloud grid = from_pcl2(data, file.string(), true);
  const int width = static_cast<int>(data.width), height = static_cast<int>(data.height);

  SceneFrame out;
  Frame& frame = out.frame;
  // A sensor pose in the header: points are in that "world" frame; bring them to the camera's.
  const Eigen::Isometry3d T_world_camera =
      Eigen::Translation3d(origin.head<3>().cast<double>()) * orientation.cast<double>();
  if (!T_world_camera.isApprox(Eigen::Isometry3d::Identity(), 1e-9)) {
    frame.T_world_camera = T_world_camera;
    const Eigen::Isometry3f T_camera_world = T_world_camera.inverse().cast<float>();
    grid.xyz = T_camera_world * grid.xyz;  // NaN stays NaN
  }

  bool fitted = false;
  frame.camera = fit_intrinsics(grid, width, height, fitted);
  frame.depth = DepthImage(width, height);
  long valid = 0;
  for (Eigen::Index i = 0; i < grid.size(); ++i) {
    const float z = grid.xyz(2, i);
    const std::uint16_t units = depth_units(z, frame.camera.depth_scale);
    if (grid.xyz.col(i).allFinite() && units != 0) {
      frame.depth.data[static_cast<std::size_t>(i)] = units;
      ++valid;
    }
  }
  if (valid == 0) throw InputError(file.string() + ": no valid point (every point is NaN or has z <= 0)");

  if (grid.has_rgb()) {
    frame.rgb = RgbImage(width, height, 3);
    for (Eigen::Index i = 0; i < grid.size(); ++i) {
      for (int c = 0; c < 3; ++c) frame.rgb.data[static_cast<std::size_t>(i) * 3 + c] = grid.rgb(c, i);
    }
  }
  bool any_support = false;
  if (grid.has_instance()) {
    frame.instances = InstanceImage(width, height);
    for (Eigen::Index i = 0; i < grid.size(); ++i) {
      const int label = grid.instance(i);
      int id = label;
      if (options.mosd_labels) {
        id = label <= 0 ? 0 : label < 10 ? 1 : label / 10;
        any_support = any_support || id == 1;
      }
      if (id < 0 || id > 65535) {
        throw InputError(file.string() + ": label " + std::to_string(label) +
                         " is out of range for an instance id");
      }
      frame.instances.data[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(id);
    }
  }

  // Class names: the explicit file, or objects.yaml beside the scene (keyed by its stem).
  const std::string stem = file.stem().string();
  const fs::path beside = file.parent_path() / "objects.yaml";
  const fs::path objects_file = options.objects_file.empty() ? beside : options.objects_file;
  std::error_code ec;
  if (!options.objects_file.empty() || fs::exists(beside, ec)) {
    ClassNames names = read_objects_yaml(objects_file, stem);
    if (!names.found && !options.objects_file.empty()) {
      throw InputError(objects_file.string() + ": names no scene '" + stem +
                       "' and is not a flat id -> class map");
    }
    if (names.found) {
      if (frame.instances.empty() && (!names.classes.empty() || names.support != 0)) {
        throw InputError(objects_file.string() + ": names instances, but " + file.string() +
                         " has no label field");
      }
      check_classes_present(names, frame.instances, objects_file, file.string() + " (labels)");
      frame.classes = names.classes;
      out.support_instance = names.support;
    }
  }
  if (out.support_instance == 0 && any_support) {
    out.support_instance = 1;
    if (frame.classes.count(1) == 0) frame.classes[1] = "table";
  }
  return out;
}

}  // namespace gopla::geometry::detail
