// The scene directory of DESIGN §5: rgb.png, depth.png, camera.yaml,
// instances.png + objects.yaml.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include <yaml-cpp/yaml.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/input_limits.hpp"
#include "scene_readers.hpp"

namespace gopla::geometry::detail {
namespace {

namespace fs = std::filesystem;

// Limits of camera.yaml (docs/data-formats.md, "Scene directory"): a field
// of view outside these is a typo, not a camera (the frame's size is bounded
// by limits::kImagePixels).
constexpr double kMinFovDeg = 2;
constexpr double kMaxFovDeg = 175;

// A number as a person reads it in a message (6 significant digits).
std::string fmt_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string where(const fs::path& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return file.string() + (m.is_null()
                              ? std::string()
                              : ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1));
}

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

// The size a PNG declares in its IHDR chunk, read before decoding: a 3 MB
// file may declare 20000x20000 pixels and decode into gigabytes.
void check_png_header(const fs::path& file, int width, int height, const std::string& against) {
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 24> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  static constexpr std::array<unsigned char, 8> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (in.gcount() < static_cast<std::streamsize>(head.size()) ||
      !std::equal(signature.begin(), signature.end(), head.begin()) ||
      std::string(head.begin() + 12, head.begin() + 16) != "IHDR") {
    throw InputError(file.string() + ": not a PNG file (a scene directory's images are PNG)");
  }
  auto big_endian = [&](std::size_t at) {
    return (std::uint64_t{head[at]} << 24) | (std::uint64_t{head[at + 1]} << 16) |
           (std::uint64_t{head[at + 2]} << 8) | std::uint64_t{head[at + 3]};
  };
  const std::uint64_t w = big_endian(16), h = big_endian(20);
  if (w != static_cast<std::uint64_t>(width) || h != static_cast<std::uint64_t>(height)) {
    throw InputError(file.string() + ": the image is " + std::to_string(w) + "x" + std::to_string(h) + ", " +
                     against + " is " + std::to_string(width) + "x" + std::to_string(height));
  }
}

cv::Mat read_image(const fs::path& file, int width, int height, const std::string& against) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": no such file");
  check_png_header(file, width, height, against);
  cv::Mat image;
  try {
    image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(file.string() + ": cannot decode the image: " + e.what());
  }
  if (image.empty()) throw InputError(file.string() + ": cannot decode the image (not a PNG/JPEG/... file?)");
  return image;
}

std::string describe(const cv::Mat& m) {
  return depth_name(m.depth()) + " with " + std::to_string(m.channels()) + " channel" +
         (m.channels() == 1 ? "" : "s") + ", " + std::to_string(m.cols) + "x" + std::to_string(m.rows);
}

double number(const fs::path& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) throw InputError(where(file, node) + ": '" + key + "' must be a number");
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) throw YAML::Exception(node.Mark(), "not finite");
    return v;
  } catch (const YAML::Exception&) {
    throw InputError(where(file, node) + ": '" + key + "' must be a number, got '" + node.Scalar() + "'");
  }
}

Eigen::Isometry3d read_pose(const fs::path& file, const YAML::Node& node) {
  std::vector<double> v;
  const std::string key = "T_world_camera";
  if (node.IsSequence()) {
    for (const auto& item : node) {
      if (item.IsSequence()) {  // 4 rows of 4
        for (const auto& x : item) v.push_back(number(file, x, key));
      } else {
        v.push_back(number(file, item, key));
      }
    }
  }
  if (v.size() != 16) {
    throw InputError(where(file, node) + ": 'T_world_camera' must be 16 numbers (4x4, row-major), got " +
                     std::to_string(v.size()));
  }
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = v[static_cast<std::size_t>(4 * r + c)];
  }
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9 ||
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4 || R.determinant() < 0) {
    throw InputError(
        where(file, node) +
        ": 'T_world_camera' is not a rigid transform (rotation not orthonormal or last row not 0 0 0 1)");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

CameraIntrinsics read_camera(const fs::path& file, std::optional<Eigen::Isometry3d>& T_world_camera) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": no such file");
  YAML::Node root;
  try {
    limits::check_file_size(limits::kYamlBytes, file.string());
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(file.string() + ": expected a map with fx fy cx cy width height");
  static const std::set<std::string> known{"fx",    "fy",     "cx",          "cy",
                                           "width", "height", "depth_scale", "T_world_camera"};
  for (const auto& entry : root) {
    if (known.count(entry.first.Scalar()) == 0) {
      throw InputError(where(file, entry.first) + ": unknown field '" + entry.first.Scalar() +
                       "' (known: fx fy cx cy width height depth_scale T_world_camera)");
    }
  }
  auto required = [&](const std::string& key) {
    if (!root[key]) throw InputError(file.string() + ": missing field '" + key + "'");
    return number(file, root[key], key);
  };
  CameraIntrinsics cam;
  cam.fx = required("fx");
  cam.fy = required("fy");
  cam.cx = required("cx");
  cam.cy = required("cy");
  const double width = required("width"), height = required("height");
  for (const auto& [key, value] : {std::pair{"fx", cam.fx}, std::pair{"fy", cam.fy}}) {
    if (value <= 0) throw InputError(where(file, root[key]) + ": '" + key + "' must be positive");
  }
  for (const auto& [key, value] : {std::pair{"width", width}, std::pair{"height", height}}) {
    if (value < 1 || value > 65535 || value != std::floor(value)) {
      throw InputError(where(file, root[key]) + ": '" + key + "' must be a positive whole number of pixels");
    }
  }
  limits::check(limits::kImagePixels, static_cast<std::uint64_t>(width * height),
                where(file, root["width"]) + ": " + std::to_string(static_cast<long>(width)) + "x" +
                    std::to_string(static_cast<long>(height)) + " pixels");
  // A camera sees between a few degrees and nearly a half-space: fx = 1e12
  // made every object 0 high, fx = 1e-300 a cloud of infinities.
  for (const auto& [key, value, pixels] :
       {std::tuple{"fx", cam.fx, width}, std::tuple{"fy", cam.fy, height}}) {
    const double fov = 2 * std::atan(pixels / (2 * value)) * 180 / std::numbers::pi;
    if (fov < kMinFovDeg || fov > kMaxFovDeg) {
      throw InputError(where(file, root[key]) + ": '" + key + "' " + fmt_number(value) +
                       " gives a field of view of " + fmt_number(fov) + " degrees over " +
                       std::to_string(static_cast<long>(pixels)) + " pixels; expected " +
                       fmt_number(kMinFovDeg) + " to " + fmt_number(kMaxFovDeg) + " (" + key + " from " +
                       fmt_number(pixels / (2 * std::tan(kMaxFovDeg * std::numbers::pi / 360))) + " to " +
                       fmt_number(pixels / (2 * std::tan(kMinFovDeg * std::numbers::pi / 360))) + ")");
    }
  }
  for (const auto& [key, value, pixels] :
       {std::tuple{"cx", cam.cx, width}, std::tuple{"cy", cam.cy, height}}) {
    if (!(value >= -0.5 && value <= pixels - 0.5)) {
      throw InputError(where(file, root[key]) + ": '" + key + "' " + fmt_number(value) +
                       " is outside the image: the principal point lies within -0.5 to " +
                       fmt_number(pixels - 0.5) + " pixels");
    }
  }
  cam.width = static_cast<int>(width);
  cam.height = static_cast<int>(height);
  if (root["depth_scale"]) {
    cam.depth_scale = number(file, root["depth_scale"], "depth_scale");
    if (cam.depth_scale <= 0)
      throw InputError(where(file, root["depth_scale"]) + ": 'depth_scale' must be positive");
    // Metres per depth unit: from a micrometre to a metre.
    if (!(cam.depth_scale >= 1e-6 && cam.depth_scale <= 1))
      throw InputError(where(file, root["depth_scale"]) + ": 'depth_scale' " + fmt_number(cam.depth_scale) +
                       " is not metres per depth unit (expected 1e-06 to 1; 0.001 for millimetres)");
  }
  if (root["T_world_camera"]) T_world_camera = read_pose(file, root["T_world_camera"]);
  return cam;
}

}  // namespace

SceneFrame read_scene_directory(const fs::path& dir, const SceneReadOptions& options) {
  SceneFrame out;
  Frame& frame = out.frame;
  frame.camera = read_camera(dir / "camera.yaml", frame.T_world_camera);
  const CameraIntrinsics& cam = frame.camera;

  const fs::path depth_file = dir / "depth.png";
  const cv::Mat depth = read_image(depth_file, cam.width, cam.height, "camera.yaml");
  if (depth.depth() != CV_16U || depth.channels() != 1) {
    throw InputError(depth_file.string() +
                     ": expected a 16-bit single-channel image (depth units, 0 = invalid), got " +
                     describe(depth));
  }
  frame.depth = DepthImage(cam.width, cam.height);
  for (int v = 0; v < cam.height; ++v) {
    const auto* row = depth.ptr<std::uint16_t>(v);
    std::copy(row, row + cam.width, &frame.depth.data[static_cast<std::size_t>(v) * cam.width]);
  }
  if (std::all_of(frame.depth.data.begin(), frame.depth.data.end(), [](std::uint16_t d) { return d == 0; })) {
    throw InputError(depth_file.string() + ": no valid depth (every pixel is 0)");
  }

  const fs::path rgb_file = dir / "rgb.png";
  std::error_code ec;
  if (fs::exists(rgb_file, ec)) {
    const cv::Mat rgb = read_image(rgb_file, cam.width, cam.height, "depth.png");
    if (rgb.depth() != CV_8U || (rgb.channels() != 1 && rgb.channels() != 3 && rgb.channels() != 4)) {
      throw InputError(rgb_file.string() + ": expected an 8-bit grey, colour or colour+alpha image, got " +
                       describe(rgb));
    }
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
    const cv::Mat ids = read_image(instances_file, cam.width, cam.height, "depth.png");
    if ((ids.depth() != CV_16U && ids.depth() != CV_8U) || ids.channels() != 1) {
      throw InputError(instances_file.string() +
                       ": expected a 16-bit (or 8-bit) single-channel image of instance ids, got " +
                       describe(ids));
    }
    cv::Mat ids16;
    ids.convertTo(ids16, CV_16U);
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
