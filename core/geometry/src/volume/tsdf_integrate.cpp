// Projective integration of a depth frame into a TsdfVolume.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "gopla/geometry/tsdf.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

namespace {

std::string size_text(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// Depth in metres per pixel; 0 where the pixel is invalid, out of range or excluded.
std::vector<float> usable_depth(const Frame& frame, const IntegrateOptions& options) {
  const CameraIntrinsics& cam = frame.camera;
  std::vector<std::uint8_t> excluded_id;
  if (!options.exclude_instances.empty()) {
    excluded_id.assign(65536, 0);
    for (int id : options.exclude_instances) {
      if (id >= 0 && id < 65536) excluded_id[static_cast<std::size_t>(id)] = 1;
    }
  }
  const auto n = static_cast<std::size_t>(cam.width) * cam.height;
  std::vector<float> depth(n, 0.0f);
  const auto scale = static_cast<float>(cam.depth_scale);
  const auto min_z = static_cast<float>(options.min_depth), max_z = static_cast<float>(options.max_depth);
  for (std::size_t i = 0; i < n; ++i) {
    const float z = static_cast<float>(frame.depth.data[i]) * scale;
    if (frame.depth.data[i] == 0 || z < min_z || z > max_z) continue;
    if (!excluded_id.empty() && excluded_id[frame.instances.data[i]] != 0) continue;
    if (options.exclude_mask != nullptr && options.exclude_mask->data[i] != 0) continue;
    depth[i] = z;
  }
  return depth;
}

void check_frame(const Frame& frame, const Eigen::Isometry3d& T_volume_camera,
                 const IntegrateOptions& options) {
  const CameraIntrinsics& cam = frame.camera;
  if (!cam.valid()) throw InputError("TSDF integrate: the frame has no valid camera intrinsics");
  if (!(cam.depth_scale > 0)) throw InputError("TSDF integrate: the camera's depth scale is not positive");
  if (frame.depth.width != cam.width || frame.depth.height != cam.height || frame.depth.channels != 1 ||
      frame.depth.data.size() != static_cast<std::size_t>(cam.width) * cam.height) {
    throw InputError("TSDF integrate: depth is " + size_text(frame.depth.width, frame.depth.height) +
                     ", the camera " + size_text(cam.width, cam.height));
  }
  if (!options.exclude_instances.empty() &&
      (frame.instances.width != cam.width || frame.instances.height != cam.height ||
       frame.instances.data.size() != frame.depth.data.size())) {
    throw InputError("TSDF integrate: instances to exclude, but the instance image is " +
                     size_text(frame.instances.width, frame.instances.height) + ", the camera " +
                     size_text(cam.width, cam.height));
  }
  if (options.exclude_mask != nullptr &&
      (options.exclude_mask->width != cam.width || options.exclude_mask->height != cam.height ||
       options.exclude_mask->data.size() != frame.depth.data.size())) {
    throw InputError("TSDF integrate: the exclusion mask is " +
                     size_text(options.exclude_mask->width, options.exclude_mask->height) + ", the camera " +
                     size_text(cam.width, cam.height));
  }
  if (!T_volume_camera.matrix().allFinite()) {
    throw InputError("TSDF integrate: the camera pose is not finite");
  }
}

}  // namespace

void TsdfVolume::integrate(const Frame& frame, const Eigen::Isometry3d& T_volume_camera,
                           const IntegrateOptions& options) {
  check_frame(frame, T_volume_camera, options);
  const std::vector<float> depth = usable_depth(frame, options);

  const CameraIntrinsics& cam = frame.camera;
  const Eigen::Isometry3f T_camera_volume = T_volume_camera.inverse().cast<float>();
  const Eigen::Matrix3f R = T_camera_volume.linear();
  const Eigen::Vector3f step_x = R.col(0) * grid_.voxel_size;
  const Eigen::Vector3f step_y = R.col(1) * grid_.voxel_size;
  const Eigen::Vector3f step_z = R.col(2) * grid_.voxel_size;
  const Eigen::Vector3f first = T_camera_volume * grid_.origin;  // sample (0, 0, 0) in the camera frame
  const auto fx = static_cast<float>(cam.fx), fy = static_cast<float>(cam.fy);
  // +0.5 folds the rounding to the nearest pixel into the projection.
  const auto cx = static_cast<float>(cam.cx) + 0.5f, cy = static_cast<float>(cam.cy) + 0.5f;
  const auto width = static_cast<float>(cam.width), height = static_cast<float>(cam.height);
  const float min_z = std::max(1e-6f, static_cast<float>(options.min_depth));
  const float truncation = grid_.truncation, max_weight = options.max_weight;
  const float occluded_depth = options.occluded_depth;
  const int nx = grid_.dims.x(), ny = grid_.dims.y(), nz = grid_.dims.z();
  const int image_width = cam.width;
  float* values = values_.data();
  float* weights = weights_.data();

  const auto integrate_slab = [&](int k_begin, int k_end) {
    for (int k = k_begin; k < k_end; ++k) {
      for (int j = 0; j < ny; ++j) {
        const Eigen::Vector3f row = first + static_cast<float>(j) * step_y + static_cast<float>(k) * step_z;
        const std::size_t offset = index(0, j, k);
        for (int i = 0; i < nx; ++i) {
          const float fi = static_cast<float>(i);
          const float z = row.z() + fi * step_x.z();
          if (z < min_z) continue;
          const float inv_z = 1.0f / z;
          const float u = fx * (row.x() + fi * step_x.x()) * inv_z + cx;
          const float v = fy * (row.y() + fi * step_x.y()) * inv_z + cy;
          if (!(u >= 0 && v >= 0 && u < width && v < height)) continue;
          const float d = depth[static_cast<std::size_t>(v) * image_width + static_cast<std::size_t>(u)];
          if (d == 0) continue;
          const float sdf = d - z;
          if (sdf < -truncation && sdf < -occluded_depth) continue;  // occluded: unknown
          const float tsdf = std::clamp(sdf, -truncation, truncation);
          float& value = values[offset + i];
          float& weight = weights[offset + i];
          value = (value * weight + tsdf) / (weight + 1);
          weight = std::min(weight + 1, max_weight);
        }
      }
    }
  };

  const int threads = std::clamp(options.threads, 1, std::min(nz, 16));
  if (threads == 1) {
    integrate_slab(0, nz);
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t)
    workers.emplace_back(integrate_slab, nz * t / threads, nz * (t + 1) / threads);
  integrate_slab(0, nz / threads);
  for (std::thread& worker : workers) worker.join();
}

}  // namespace gopla::geometry
