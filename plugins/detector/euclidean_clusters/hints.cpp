#include "hints.hpp"

#include <cmath>
#include <limits>
#include <map>

#include <yaml-cpp/yaml.h>

#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/input_limits.hpp"

namespace gopla::plugins::euclidean_clusters {

namespace {

std::string where(const std::string& file, const YAML::Node& node) {
  return file + ":" + std::to_string(node.Mark().line + 1);
}

template <int N>
Eigen::Matrix<double, N, 1> numbers_of(const std::string& at, const YAML::Node& node, const char* what) {
  if (!node.IsSequence() || node.size() != N)
    throw InputError(at + ": " + what + " must be a list of " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    if (!YAML::convert<double>::decode(node[i], v(i)) || !std::isfinite(v(i)))
      throw InputError(at + ": " + what + " holds '" + node[i].Scalar() + "', not a number");
  }
  return v;
}

ClassHint hint_of(const std::string& file, const YAML::Node& node) {
  ClassHint h;
  h.where = where(file, node);
  if (!node.IsMap() || !node["class"] || !node["class"].IsScalar() || node["class"].Scalar().empty())
    throw InputError(h.where + ": a hint needs a 'class' (and a 'pixel', 'point' or 'near')");
  h.class_name = node["class"].Scalar();
  if (node["pixel"]) h.pixel = numbers_of<2>(h.where, node["pixel"], "pixel");
  if (node["point"]) h.point = numbers_of<3>(h.where, node["point"], "point");
  if (node["near"]) h.near = numbers_of<2>(h.where, node["near"], "near");
  if (int{h.pixel.has_value()} + int{h.point.has_value()} + int{h.near.has_value()} != 1)
    throw InputError(h.where +
                     ": a hint needs exactly one of 'pixel' [u, v], 'point' [x, y, z] and 'near' [x, y]");
  return h;
}

}  // namespace

std::vector<ClassHint> read_hints(const std::filesystem::path& path, const std::string& scene_name) {
  const std::string file = path.string();
  YAML::Node root;
  try {
    limits::check_file_size(limits::kYamlBytes, file);
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file + ": no such hints file");
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  YAML::Node list = root;
  if (root.IsMap()) {
    list = root[scene_name];
    if (!list) throw InputError(file + ": names no scene '" + scene_name + "'");
  }
  if (list.IsNull()) return {};
  if (!list.IsSequence())
    throw InputError(where(file, list) + ": hints must be a list of {class, pixel|near}");
  std::vector<ClassHint> out;
  for (const auto& node : list) out.push_back(hint_of(file, node));
  return out;
}

void apply_hints(const std::vector<ClassHint>& hints, Scene& scene, const HintMatching& matching) {
  if (hints.empty()) return;
  const PointCloud& cloud = scene.cloud;
  auto is_object = [&](int id) { return id != 0 && id != scene.support_instance; };

  // Centre of each instance on the plane: the mean of its points in the support frame.
  std::map<int, Eigen::Vector3d> sums;  // x, y, count
  if (cloud.has_instance()) {
    const Eigen::Matrix3Xd s = geometry::to_support_frame(scene.support, cloud.xyz);
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      if (!is_object(cloud.instance(i))) continue;
      // Eigen does not zero-initialise: start each sum explicitly.
      auto [it, added] = sums.try_emplace(cloud.instance(i), Eigen::Vector3d::Zero());
      it->second += Eigen::Vector3d(s(0, i), s(1, i), 1.0);
    }
  }

  std::map<int, std::string> picks;
  for (const ClassHint& hint : hints) {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    if (hint.near) {
      for (const auto& [id, sum] : sums) {
        const double d = (sum.head<2>() / sum.z() - *hint.near).norm();
        if (d < best_d) best = id, best_d = d;
      }
      if (best_d > matching.radius) continue;
    } else if (hint.point) {
      const Eigen::Vector3f p = hint.point->cast<float>();
      for (Eigen::Index i = 0; i < cloud.size() && cloud.has_instance(); ++i) {
        if (!is_object(cloud.instance(i))) continue;
        const double d = (cloud.xyz.col(i) - p).norm();
        if (d < best_d) best = cloud.instance(i), best_d = d;
      }
      if (best_d > matching.radius) continue;
    } else {
      const InstanceImage& image = scene.frame.instances;
      for (int v = 0; v < image.height; ++v) {
        for (int u = 0; u < image.width; ++u) {
          if (!is_object(image.at(u, v))) continue;
          const double d = (Eigen::Vector2d(u, v) - *hint.pixel).norm();
          if (d < best_d) best = image.at(u, v), best_d = d;
        }
      }
      if (best_d > matching.pixels) continue;
    }
    picks.try_emplace(best, hint.class_name);  // the first hint for an instance names it
  }
  for (const auto& [id, name] : picks) scene.frame.classes[id] = name;
}

}  // namespace gopla::plugins::euclidean_clusters
