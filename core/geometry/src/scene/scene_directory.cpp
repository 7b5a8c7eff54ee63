// The scene directory of DESIGN §5: depth.png (or float metres in
// depth.tiff / depth.npy), camera.yaml (gopla's or a ROS camera_info),
// optional rgb.png, instances.png + objects.yaml.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "scene/camera_file.hpp"
#include "gopla/kernel/error.hpp"
#include "scene/image_headers.hpp"
#include "scene/image_undistortion.hpp"
#include "scene/npy_file.hpp"
#include "scene/scene_readers.hpp"

namespace gopla::geometry::detail {
namespace {

namespace fs = std::filesystem;

std::string depth_name(int depth) {
  switch (depth) {
    case CV_8U:
    case CV_8S:
      return "8-bit";
    case CV_16U:
    case CV_16S:
      return "16-bit";
    case CV_32S:
    case CV_32F:
      return "32-bit";
    case CV_64F:
      return "64-bit";
    default:
      return "unknown-depth";
  }
}

// An image decoded after its header says the expected size.
cv::Mat read_image(const fs::path& file, int width, int height, const std::string& against) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": no such file");
  const bool tiff = file.extension() == ".tiff" || file.extension() == ".tif";
  if (tiff) {
    check_tiff_size(file, width, height, against);
  } else {
    check_png_size(file, width, height, against);
  }
  cv::Mat image;
  try {
    image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(file.string() + ": cannot decode the image: " + e.what());
  }
  if (image.empty()) throw InputError(file.string() + ": cannot decode the image");
  return image;
}

std::string describe(const cv::Mat& m) {
  return depth_name(m.depth()) + " with " + std::to_string(m.channels()) + " channel" +
         (m.channels() == 1 ? "" : "s") + ", " + std::to_string(m.cols) + "x" + std::to_string(m.rows);
}

// The depth image: exactly one of depth.png (uint16 depth units), depth.tiff
// (float32 metres, ROS 32FC1) or depth.npy (float32 metres), in depth units.
DepthImage read_depth(const fs::path& dir, const CameraIntrinsics& cam,
                      const std::optional<Undistortion>& undistortion) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const char* name : {"depth.png", "depth.tiff", "depth.tif", "depth.npy"}) {
    if (fs::exists(dir / name, ec)) found.push_back(dir / name);
  }
  if (found.empty())
    throw InputError((dir / "depth.png").string() + ": no such file (nor depth.tiff, depth.npy)");
  if (found.size() > 1) {
    throw InputError(found[0].string() + " and " + found[1].filename().string() +
                     ": two depth images; keep one");
  }
  const fs::path& file = found.front();
  cv::Mat depth;
  if (file.extension() == ".npy") {
    std::vector<float> metres = read_npy_depth(file, cam.width, cam.height, "camera.yaml");
    depth = cv::Mat(cam.height, cam.width, CV_32FC1, metres.data()).clone();
  } else {
    depth = read_image(file, cam.width, cam.height, "camera.yaml");
  }
  const bool metres = depth.depth() == CV_32F;
  if ((depth.depth() != CV_16U && !metres) || depth.channels() != 1) {
    throw InputError(file.string() +
                     ": expected a 16-bit single-channel image (depth units, 0 = invalid) or float32 metres "
                     "(depth.tiff, depth.npy), got " +
                     describe(depth));
  }
  if (metres) {
    // Metres to depth units; NaN, non-positive and out-of-range depth is invalid (0).
    cv::Mat units(depth.size(), CV_16UC1);
    for (int v = 0; v < depth.rows; ++v) {
      const float* in = depth.ptr<float>(v);
      auto* out = units.ptr<std::uint16_t>(v);
      for (int u = 0; u < depth.cols; ++u) out[u] = depth_units(in[u], cam.depth_scale);
    }
    depth = units;
  }
  if (undistortion) depth = undistortion->apply(depth, Interpolation::Nearest);
  DepthImage out(cam.width, cam.height);
  for (int v = 0; v < cam.height; ++v) {
    const auto* row = depth.ptr<std::uint16_t>(v);
    std::copy(row, row + cam.width, &out.data[static_cast<std::size_t>(v) * cam.width]);
  }
  if (std::all_of(out.data.begin(), out.data.end(), [](std::uint16_t d) { return d == 0; })) {
    throw InputError(file.string() + ": no valid depth (every pixel is 0)");
  }
  return out;
}

}  // namespace

SceneFrame read_scene_directory(const fs::path& dir, const SceneReadOptions& options) {
  SceneFrame out;
  Frame& frame = out.frame;
  const CameraFile camera_file = read_camera_file(dir / "camera.yaml");
  frame.camera = camera_file.camera;
  frame.T_world_camera = camera_file.T_world_camera;
  const CameraIntrinsics& cam = frame.camera;
  std::optional<Undistortion> undistortion;
  if (camera_file.distorted()) undistortion.emplace(camera_file);
  frame.depth = read_depth(dir, cam, undistortion);

  const fs::path rgb_file = dir / "rgb.png";
  std::error_code ec;
  if (fs::exists(rgb_file, ec)) {
    cv::Mat rgb = read_image(rgb_file, cam.width, cam.height, "camera.yaml");
    if (rgb.depth() != CV_8U || (rgb.channels() != 1 && rgb.channels() != 3 && rgb.channels() != 4)) {
      throw InputError(rgb_file.string() + ": expected an 8-bit grey, colour or colour+alpha image, got " +
                       describe(rgb));
    }
    if (undistortion) rgb = undistortion->apply(rgb, Interpolation::Linear);
    frame.rgb = RgbImage(cam.width, cam.height, 3);
    for (int v = 0; v < cam.height; ++v) {
      const std::uint8_t* row = rgb.ptr<std::uint8_t>(v);
      for (int u = 0; u < cam.width; ++u) {
        const std::uint8_t* px = row + static_cast<std::ptrdiff_t>(u) * rgb.channels();
        for (int c = 0; c < 3; ++c)
          frame.rgb.at(u, v, c) = rgb.channels() == 1 ? px[0] : px[2 - c];  // BGR -> RGB
      }
    }
  }

  const fs::path instances_file = dir / "instances.png";
  const fs::path objects_file = options.objects_file.empty() ? dir / "objects.yaml" : options.objects_file;
  if (fs::exists(instances_file, ec)) {
    cv::Mat ids = read_image(instances_file, cam.width, cam.height, "camera.yaml");
    if ((ids.depth() != CV_16U && ids.depth() != CV_8U) || ids.channels() != 1) {
      throw InputError(instances_file.string() +
                       ": expected a 16-bit (or 8-bit) single-channel image of instance ids, got " +
                       describe(ids));
    }
    cv::Mat ids16;
    ids.convertTo(ids16, CV_16U);
    if (undistortion) ids16 = undistortion->apply(ids16, Interpolation::Nearest);
    frame.instances = InstanceImage(cam.width, cam.height);
    for (int v = 0; v < cam.height; ++v) {
      const auto* row = ids16.ptr<std::uint16_t>(v);
      std::copy(row, row + cam.width, &frame.instances.data[static_cast<std::size_t>(v) * cam.width]);
    }
  }
  if (fs::exists(objects_file, ec)) {
    const std::string name = (dir / "").parent_path().filename().string();  // "a/scene/" -> "scene"
    const ClassNames names = read_objects_yaml(objects_file, name);
    if (!names.found) {
      throw InputError(objects_file.string() + ": names no scene '" + name + "'");
    }
    if (frame.instances.empty() && (!names.classes.empty() || names.support != 0)) {
      throw InputError(objects_file.string() + ": names instances, but the scene has no instances.png");
    }
    check_classes_present(names, frame.instances, objects_file, instances_file.string());
    frame.classes = names.classes;
    out.support_instance = names.support;
  } else if (!options.objects_file.empty()) {
    throw InputError(objects_file.string() + ": no such file");
  }
  return out;
}

}  // namespace gopla::geometry::detail
