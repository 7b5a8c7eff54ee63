#include "scene/camera_file.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>
#include <tuple>

#include <yaml-cpp/yaml.h>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/input_limits.hpp"
#include "scene/scene_yaml.hpp"

namespace gopla::geometry::detail {
namespace {

namespace fs = std::filesystem;

// A field of view outside these is a typo, not a camera
// (docs/data-formats.md, "Scene directory").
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
  std::string where = file.string();
  if (!m.is_null()) ((where += ':') += std::to_string(m.line + 1) + ":") += std::to_string(m.column + 1);
  return where;
}

double number(const fs::path& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) throw InputError(where(file, node) + ": '" + key + "' must be a number");
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) throw YAML::Exception(node.Mark(), "not finite");
    return v;
  } catch (const YAML::Exception&) {
    throw InputError(where(file, node) + ": '" + key + "' must be a number, got '" +
                     limits::excerpt(node.Scalar()) + "'");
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
      if (v.size() > 16) break;
    }
  }
  if (v.size() != 16) {
    throw InputError(where(file, node) + ": 'T_world_camera' must be 16 numbers (4x4, row-major), got " +
                     (v.size() > 16 ? std::string("more") : std::to_string(v.size())));
  }
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = v[static_cast<std::size_t>(4 * r + c)];
  }
  if (!is_rigid(m)) {
    throw InputError(
        where(file, node) +
        ": 'T_world_camera' is not a rigid transform (rotation not orthonormal or last row not 0 0 0 1)");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = m.topLeftCorner<3, 3>();
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

using Origin = IntrinsicOrigin;

}  // namespace

bool is_rigid(const Eigen::Matrix4d& m) {
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  return m.allFinite() && (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() <= 1e-9 &&
         (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-4 &&
         R.determinant() >= 0;
}

CameraIntrinsics checked_intrinsics(double fx, double fy, double cx, double cy, double width, double height,
                                    const std::function<Origin(const std::string&)>& origin) {
  for (const auto& [key, value] :
       {std::pair{"fx", fx}, std::pair{"fy", fy}, std::pair{"cx", cx}, std::pair{"cy", cy},
        std::pair{"width", width}, std::pair{"height", height}}) {
    if (!std::isfinite(value)) {
      const Origin o = origin(key);
      throw InputError(o.at + ": '" + o.name + "' must be a finite number");
    }
  }
  for (const auto& [key, value] : {std::pair{"width", width}, std::pair{"height", height}}) {
    if (value < 1 || value > 65535 || value != std::floor(value)) {
      const Origin o = origin(key);
      throw InputError(o.at + ": '" + o.name + "' must be a positive whole number of pixels");
    }
  }
  limits::check(limits::kImagePixels, static_cast<std::uint64_t>(width * height),
                origin("width").at + ": " + std::to_string(static_cast<long>(width)) + "x" +
                    std::to_string(static_cast<long>(height)) + " pixels");
  for (const auto& [key, value] : {std::pair{"fx", fx}, std::pair{"fy", fy}}) {
    if (value <= 0) {
      const Origin o = origin(key);
      throw InputError(o.at + ": '" + o.name + "' must be positive");
    }
  }
  // A camera sees between a few degrees and nearly a half-space: fx = 1e12
  // made every object 0 high, fx = 1e-300 a cloud of infinities.
  for (const auto& [key, value, pixels] : {std::tuple{"fx", fx, width}, std::tuple{"fy", fy, height}}) {
    const double fov = 2 * std::atan(pixels / (2 * value)) * 180 / std::numbers::pi;
    if (fov < kMinFovDeg || fov > kMaxFovDeg) {
      const Origin o = origin(key);
      throw InputError(o.at + ": '" + o.name + "' " + fmt_number(value) + " gives a field of view of " +
                       fmt_number(fov) + " degrees over " + std::to_string(static_cast<long>(pixels)) +
                       " pixels; expected " + fmt_number(kMinFovDeg) + " to " + fmt_number(kMaxFovDeg) +
                       " (" + o.name + " from " +
                       fmt_number(pixels / (2 * std::tan(kMaxFovDeg * std::numbers::pi / 360))) + " to " +
                       fmt_number(pixels / (2 * std::tan(kMinFovDeg * std::numbers::pi / 360))) + ")");
    }
  }
  for (const auto& [key, value, pixels] : {std::tuple{"cx", cx, width}, std::tuple{"cy", cy, height}}) {
    if (!(value >= -0.5 && value <= pixels - 0.5)) {
      const Origin o = origin(key);
      throw InputError(o.at + ": '" + o.name + "' " + fmt_number(value) +
                       " is outside the image: the principal point lies within -0.5 to " +
                       fmt_number(pixels - 0.5) + " pixels");
    }
  }
  CameraIntrinsics cam;
  cam.fx = fx, cam.fy = fy, cam.cx = cx, cam.cy = cy;
  cam.width = static_cast<int>(width);
  cam.height = static_cast<int>(height);
  return cam;
}

namespace {

void refuse_unknown(const fs::path& file, const YAML::Node& root, const std::set<std::string>& known) {
  for (const auto& entry : root) {
    if (known.count(entry.first.Scalar()) == 0) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : " ") + k;
      throw InputError(where(file, entry.first) + ": unknown field '" +
                       limits::excerpt(entry.first.Scalar()) + "' (known: " + list + ")");
    }
  }
}

// depth_scale and T_world_camera: gopla's own fields, in either form.
void read_extras(const fs::path& file, const YAML::Node& root, CameraFile& out) {
  if (root["depth_scale"]) {
    const double scale = number(file, root["depth_scale"], "depth_scale");
    if (scale <= 0) throw InputError(where(file, root["depth_scale"]) + ": 'depth_scale' must be positive");
    // Metres per depth unit: from a micrometre to a metre.
    if (!(scale >= 1e-6 && scale <= 1))
      throw InputError(where(file, root["depth_scale"]) + ": 'depth_scale' " + fmt_number(scale) +
                       " is not metres per depth unit (expected 1e-06 to 1; 0.001 for millimetres)");
    out.camera.depth_scale = scale;
  }
  if (root["T_world_camera"]) out.T_world_camera = read_pose(file, root["T_world_camera"]);
}

CameraFile read_gopla_form(const fs::path& file, const YAML::Node& root) {
  refuse_unknown(file, root, {"fx", "fy", "cx", "cy", "width", "height", "depth_scale", "T_world_camera"});
  auto required = [&](const std::string& key) {
    if (!root[key]) throw InputError(file.string() + ": missing field '" + key + "'");
    return number(file, root[key], key);
  };
  const double fx = required("fx"), fy = required("fy"), cx = required("cx"), cy = required("cy");
  const double width = required("width"), height = required("height");
  CameraFile out;
  out.camera = checked_intrinsics(fx, fy, cx, cy, width, height, [&](const std::string& key) {
    return Origin{where(file, root[key]), key};
  });
  read_extras(file, root, out);
  return out;
}

// A ROS matrix: {rows: R, cols: C, data: [R*C numbers]}.
std::vector<double> ros_matrix(const fs::path& file, const YAML::Node& node, const std::string& key, int rows,
                               int cols) {
  if (!node.IsMap() || !node["data"] || !node["data"].IsSequence()) {
    throw InputError(where(file, node) + ": '" + key + "' must be {rows, cols, data: [...]}");
  }
  if (node["rows"] && number(file, node["rows"], key + ".rows") != rows) {
    throw InputError(where(file, node["rows"]) + ": '" + key + "' must have " + std::to_string(rows) +
                     " rows");
  }
  if (node["cols"] && cols > 0 && number(file, node["cols"], key + ".cols") != cols) {
    throw InputError(where(file, node["cols"]) + ": '" + key + "' must have " + std::to_string(cols) +
                     " columns");
  }
  std::vector<double> data;
  for (const auto& x : node["data"]) {
    if (data.size() > 64) break;
    data.push_back(number(file, x, key));
  }
  if (cols > 0 && data.size() != static_cast<std::size_t>(rows * cols)) {
    throw InputError(where(file, node["data"]) + ": '" + key + "' must hold " + std::to_string(rows * cols) +
                     " numbers, got " + std::to_string(data.size()));
  }
  return data;
}

CameraFile read_ros_form(const fs::path& file, const YAML::Node& root) {
  refuse_unknown(file, root,
                 {"image_width", "image_height", "camera_name", "camera_matrix", "distortion_model",
                  "distortion_coefficients", "rectification_matrix", "projection_matrix", "depth_scale",
                  "T_world_camera"});
  for (const char* key : {"image_width", "image_height", "camera_matrix"}) {
    if (!root[key]) throw InputError(file.string() + ": missing field '" + std::string(key) + "'");
  }
  const std::vector<double> K = ros_matrix(file, root["camera_matrix"], "camera_matrix", 3, 3);
  const YAML::Node data = root["camera_matrix"]["data"];
  if (K[1] != 0 || K[3] != 0 || K[6] != 0 || K[7] != 0 || K[8] != 1) {
    throw InputError(where(file, data) +
                     ": 'camera_matrix' must be [fx 0 cx  0 fy cy  0 0 1] (a pinhole camera without skew)");
  }
  CameraFile out;
  const int index_of[] = {0, 4, 2, 5};  // fx fy cx cy in K
  const char* names[] = {"fx", "fy", "cx", "cy"};
  out.camera = checked_intrinsics(
      K[0], K[4], K[2], K[5], number(file, root["image_width"], "image_width"),
      number(file, root["image_height"], "image_height"), [&](const std::string& key) {
        if (key == "width") return Origin{where(file, root["image_width"]), "image_width"};
        if (key == "height") return Origin{where(file, root["image_height"]), "image_height"};
        for (int k = 0; k < 4; ++k) {
          if (key == names[k]) {
            return Origin{where(file, data[static_cast<std::size_t>(index_of[k])]),
                          "camera_matrix[" + std::to_string(index_of[k]) + "] (" + key + ")"};
          }
        }
        return Origin{file.string(), key};
      });
  if (root["rectification_matrix"]) {
    const std::vector<double> R =
        ros_matrix(file, root["rectification_matrix"], "rectification_matrix", 3, 3);
    for (int i = 0; i < 9; ++i) {
      if (std::abs(R[static_cast<std::size_t>(i)] - (i % 4 == 0 ? 1.0 : 0.0)) > 1e-9) {
        throw InputError(where(file, root["rectification_matrix"]) +
                         ": 'rectification_matrix' is not the identity (a stereo camera's rectified view): "
                         "give the camera_info of the image as it is");
      }
    }
  }
  if (root["distortion_coefficients"]) {
    const YAML::Node d = root["distortion_coefficients"];
    out.distortion = ros_matrix(file, d, "distortion_coefficients", 1, 0);
    const std::string model = root["distortion_model"] ? root["distortion_model"].Scalar() : "plumb_bob";
    out.distortion_model = model;
    const std::size_t n = out.distortion.size();
    if (out.distorted()) {
      const bool known = (model == "plumb_bob" && (n == 4 || n == 5 || n == 8)) ||
                         (model == "rational_polynomial" && (n == 8 || n == 12 || n == 14));
      if (!known) {
        throw InputError(where(file, root["distortion_model"] ? root["distortion_model"] : d) +
                         ": distortion model '" + limits::excerpt(model) + "' with " + std::to_string(n) +
                         " coefficients: gopla undistorts plumb_bob (4, 5 or 8 coefficients) and "
                         "rational_polynomial (8, 12 or 14) images; undistort this one first "
                         "(equidistant: cv::fisheye)");
      }
    }
  }
  read_extras(file, root, out);
  return out;
}

}  // namespace

bool CameraFile::distorted() const {
  return std::any_of(distortion.begin(), distortion.end(), [](double k) { return k != 0; });
}

CameraFile read_camera_file(const fs::path& file) {
  const YAML::Node root = load_scene_yaml(file);
  if (!root.IsMap()) {
    throw InputError(file.string() +
                     ": expected a map with fx fy cx cy width height, or a ROS camera_info YAML");
  }
  // A ROS file names its size image_width and its matrix camera_matrix.
  const bool ros = root["image_width"] || root["camera_matrix"];
  return ros ? read_ros_form(file, root) : read_gopla_form(file, root);
}

}  // namespace gopla::geometry::detail
