#include "box_masks.hpp"

#include <algorithm>
#include <cmath>

#include "gopla/geometry/support.hpp"

namespace gopla::plugins::http_open_vocab {

namespace {
constexpr int kSupportId = 1;

double median(std::vector<float> values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}
}  // namespace

void label_boxes(Scene& scene, const std::vector<BoxDetection>& boxes, const MaskOptions& options) {
  PointCloud& cloud = scene.cloud;
  const CameraIntrinsics& cam = scene.frame.camera;
  const Eigen::Matrix3Xd s = geometry::to_support_frame(scene.support, cloud.xyz);
  cloud.instance = Eigen::VectorXi::Zero(cloud.size());
  std::vector<Eigen::Vector2i> pixel(static_cast<std::size_t>(cloud.size()), Eigen::Vector2i(-1, -1));
  // Object points (above the plane) with the boxes their pixel lies in.
  std::vector<std::pair<Eigen::Index, std::vector<int>>> inside;
  std::vector<std::vector<float>> own_depth(boxes.size()), any_depth(boxes.size());
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const double h = s(2, i);
    if (!std::isfinite(h)) continue;
    const Eigen::Vector2d uv = cam.project(cloud.xyz.col(i).cast<double>());
    const long u = std::lround(uv.x()), v = std::lround(uv.y());
    if (u >= 0 && v >= 0 && u < cam.width && v < cam.height) pixel[i] = Eigen::Vector2i(u, v);
    if (std::abs(h) <= options.band.distance_threshold) {
      cloud.instance(i) = kSupportId;
      continue;
    }
    if (h < options.band.min_height || h > options.band.max_height) continue;
    std::vector<int> in;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      if (boxes[k].contains(uv.x(), uv.y())) in.push_back(static_cast<int>(k));
    }
    if (in.empty()) continue;
    for (int k : in) any_depth[k].push_back(cloud.xyz(2, i));
    if (in.size() == 1) own_depth[in.front()].push_back(cloud.xyz(2, i));
    inside.emplace_back(i, std::move(in));
  }
  // Each box's object depth: the median over the pixels no other box claims
  // (its own object there, not a neighbour's overlap), else over all of them.
  std::vector<double> depth(boxes.size(), 0.0);
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const auto& d = own_depth[k].size() >= 10 ? own_depth[k] : any_depth[k];
    if (!d.empty()) depth[k] = median(d);
  }
  // A point in several boxes goes to the box whose object depth is nearest its
  // own (the mug seen through the can's box stays the mug's); points further
  // than depth_range from that depth are background, left unlabelled.
  for (const auto& [i, in] : inside) {
    const double z = cloud.xyz(2, i);
    int best = in.front();
    for (int k : in) {
      if (std::abs(z - depth[k]) < std::abs(z - depth[best])) best = k;
    }
    if (std::abs(z - depth[best]) <= options.depth_range) cloud.instance(i) = best + kSupportId + 1;
  }
  for (std::size_t k = 0; k < boxes.size(); ++k)
    scene.frame.classes[static_cast<int>(k) + kSupportId + 1] = boxes[k].label;
  InstanceImage mask(cam.width, cam.height, 1, 0);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    if (cloud.instance(i) != 0 && pixel[i].x() >= 0)
      mask.at(pixel[i].x(), pixel[i].y()) = static_cast<std::uint16_t>(cloud.instance(i));
  }
  scene.frame.instances = std::move(mask);
  scene.support_instance = kSupportId;
}

}  // namespace gopla::plugins::http_open_vocab
