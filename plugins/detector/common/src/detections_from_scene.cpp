#include "gopla/detectors/detections_from_scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gopla/geometry/colour_names.hpp"
#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/oriented_box.hpp"
#include "gopla/geometry/quantile.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::detectors {

using geometry::colour_name;
using geometry::dominant_colour;
using geometry::min_area_rect;
using geometry::OrientedRect;
using geometry::quantile;
using geometry::white_level;

namespace {

// Robust extent of the support surface in its own frame: the points of the
// support instance, else those within `band` of the plane that belong to no
// instance; quantiles rather than bounds, since a few stray inliers (a far
// wall's foot, mixed pixels) would otherwise stretch it.
void support_extent(const Scene& scene, const DetectionOptions& options, Detections& out) {
  const PointCloud& cloud = scene.cloud;
  std::vector<Eigen::Index> members;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const int id = cloud.has_instance() ? cloud.instance(i) : 0;
    if (scene.support_instance != 0) {
      if (id == scene.support_instance) members.push_back(i);
    } else if (id == 0 && std::abs(geometry::height_above(scene.support, cloud.xyz.col(i).cast<double>())) <=
                              options.support_band) {
      members.push_back(i);
    }
  }
  if (members.empty()) return;
  Eigen::Matrix3Xf p(3, static_cast<Eigen::Index>(members.size()));
  for (std::size_t k = 0; k < members.size(); ++k)
    p.col(static_cast<Eigen::Index>(k)) = cloud.xyz.col(members[k]);
  const Eigen::Matrix3Xd s = geometry::to_support_frame(scene.support, p);
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<double> v(static_cast<std::size_t>(s.cols()));
    for (Eigen::Index k = 0; k < s.cols(); ++k) v[static_cast<std::size_t>(k)] = s(axis, k);
    out.support_min(axis) = quantile(v, options.support_quantile);
    out.support_max(axis) = quantile(std::move(v), 1.0 - options.support_quantile);
  }
}

// Image boxes of the instances' pixels, by id.
std::map<int, Box2D> image_boxes(const InstanceImage& image, const std::set<int>& ids) {
  struct Bounds {
    int u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1;
  };
  std::map<int, Bounds> bounds;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const int id = image.at(u, v);
      if (id == 0 || ids.count(id) == 0) continue;
      Bounds& b = bounds[id];
      b.u0 = std::min(b.u0, u), b.v0 = std::min(b.v0, v);
      b.u1 = std::max(b.u1, u), b.v1 = std::max(b.v1, v);
    }
  }
  std::map<int, Box2D> out;
  for (const auto& [id, b] : bounds) out[id] = Box2D{b.u0, b.v0, b.u1 - b.u0 + 1, b.v1 - b.v0 + 1};
  return out;
}

}  // namespace

Detections detections_from_scene(Scene scene, const DetectionOptions& options) {
  if (!scene.support.valid()) throw InputError(scene.source + ": the scene has no support plane");
  if (!scene.cloud.has_instance()) throw InputError(scene.source + ": the scene has no instance ids");
  PointCloud& cloud = scene.cloud;

  std::vector<geometry::InstanceFootprint> footprints = geometry::instance_footprints(scene, options.below);
  std::erase_if(footprints, [&](const auto& f) { return f.points < options.min_points; });
  std::set<int> kept;
  for (const auto& f : footprints) kept.insert(f.id);

  // The masks are the detections: ids that did not make one are cleared.
  auto keep = [&](int id) { return id == 0 || id == scene.support_instance || kept.count(id) != 0; };
  std::map<int, std::vector<Eigen::Index>> members;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    int& id = cloud.instance(i);
    if (!keep(id)) id = 0;
    if (id != 0 && id != scene.support_instance) members[id].push_back(i);
  }
  for (auto& id : scene.frame.instances.data) {
    if (!keep(id)) id = 0;
  }
  const std::map<int, Box2D> boxes = image_boxes(scene.frame.instances, kept);

  // Under-exposed frames (the mOSD ones) are named relative to their brightest surfaces.
  // Tinted light (a warm lamp, a camera's cool cast) is half corrected from
  // the frame's brightest pixels when they look like a light.
  const std::vector<std::uint8_t> no_image;
  const std::vector<std::uint8_t>& image = scene.frame.rgb.channels == 3 ? scene.frame.rgb.data : no_image;
  const double white = white_level(image);
  const geometry::LightBalance light = geometry::light_balance(image);
  Detections out;
  for (const auto& f : footprints) {
    Detection d;
    d.id = f.id;
    const auto cls = scene.frame.classes.find(f.id);
    d.class_name = cls != scene.frame.classes.end() && !cls->second.empty() ? cls->second : "object";
    if (cloud.has_rgb()) {
      const std::vector<Eigen::Index>& idx = members[f.id];
      Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> rgb(3, static_cast<Eigen::Index>(idx.size()));
      for (std::size_t k = 0; k < idx.size(); ++k)
        rgb.col(static_cast<Eigen::Index>(k)) = cloud.rgb.col(idx[k]);
      d.colour = dominant_colour(rgb, white, light);
    }
    d.score = 1.0;
    if (const auto box = boxes.find(f.id); box != boxes.end()) d.box = box->second;
    const OrientedRect rect = min_area_rect(f.footprint.hull);
    d.center = Eigen::Vector3d(rect.center.x(), rect.center.y(), (f.footprint.min_z + f.footprint.max_z) / 2);
    d.size = Eigen::Vector3d(rect.size.x(), rect.size.y(), f.footprint.max_z - f.footprint.min_z);
    d.yaw = rect.yaw;
    d.points = f.points;
    out.items.push_back(std::move(d));
  }
  support_extent(scene, options, out);
  out.scene = std::make_shared<const Scene>(std::move(scene));
  return out;
}

}  // namespace gopla::detectors
