// Private: trilinear sampling of a TsdfVolume with the analytic gradient of
// the interpolant, shared by the batched query and the pose costs.
#pragma once

#include <algorithm>
#include <cstddef>

#include "gopla/geometry/tsdf.hpp"

namespace gopla::geometry::detail {

class TrilinearSampler {
 public:
  explicit TrilinearSampler(const TsdfVolume& volume)
      : data_(volume.values().data()),
        origin_(volume.grid().origin),
        inv_voxel_(1.0f / volume.grid().voxel_size),
        truncation_(volume.grid().truncation),
        nx_(volume.grid().dims.x()),
        ny_(volume.grid().dims.y()),
        nz_(volume.grid().dims.z()),
        stride_y_(static_cast<std::size_t>(nx_)),
        stride_z_(static_cast<std::size_t>(nx_) * ny_) {}

  // Value at p (volume frame); with `gradient`, d value / d p. Outside the
  // sampled box (or at NaN): +truncation and a zero gradient.
  float sample(const float* p, float* gradient) const {
    return sample_grid((p[0] - origin_.x()) * inv_voxel_, (p[1] - origin_.y()) * inv_voxel_,
                       (p[2] - origin_.z()) * inv_voxel_, gradient);
  }

  // The same at grid coordinates g = (p - origin) / voxel_size; the gradient is still per metre.
  float sample_grid(float gx, float gy, float gz, float* gradient) const {
    if (!(gx >= 0 && gy >= 0 && gz >= 0 && gx <= static_cast<float>(nx_ - 1) &&
          gy <= static_cast<float>(ny_ - 1) && gz <= static_cast<float>(nz_ - 1))) {
      if (gradient != nullptr) gradient[0] = gradient[1] = gradient[2] = 0;
      return truncation_;
    }
    // The last sample belongs to the last cell (fraction 1).
    const int ix = std::min(static_cast<int>(gx), nx_ - 2);
    const int iy = std::min(static_cast<int>(gy), ny_ - 2);
    const int iz = std::min(static_cast<int>(gz), nz_ - 2);
    const float fx = gx - static_cast<float>(ix), fy = gy - static_cast<float>(iy),
                fz = gz - static_cast<float>(iz);
    const float* c =
        data_ + static_cast<std::size_t>(iz) * stride_z_ + static_cast<std::size_t>(iy) * stride_y_ + ix;
    const float c000 = c[0], c100 = c[1];
    const float c010 = c[stride_y_], c110 = c[stride_y_ + 1];
    const float c001 = c[stride_z_], c101 = c[stride_z_ + 1];
    const float c011 = c[stride_z_ + stride_y_], c111 = c[stride_z_ + stride_y_ + 1];
    const float d00 = c100 - c000, d10 = c110 - c010, d01 = c101 - c001, d11 = c111 - c011;  // along x
    const float c00 = c000 + fx * d00, c10 = c010 + fx * d10, c01 = c001 + fx * d01, c11 = c011 + fx * d11;
    const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
    if (gradient != nullptr) {
      const float dx0 = d00 + fy * (d10 - d00), dx1 = d01 + fy * (d11 - d01);
      gradient[0] = (dx0 + fz * (dx1 - dx0)) * inv_voxel_;
      gradient[1] = ((c10 - c00) + fz * ((c11 - c01) - (c10 - c00))) * inv_voxel_;
      gradient[2] = (c1 - c0) * inv_voxel_;
    }
    return c0 + fz * (c1 - c0);
  }

  [[nodiscard]] const Eigen::Vector3f& origin() const { return origin_; }
  [[nodiscard]] float inverse_voxel() const { return inv_voxel_; }

 private:
  const float* data_;
  Eigen::Vector3f origin_;
  float inv_voxel_, truncation_;
  int nx_, ny_, nz_;
  std::size_t stride_y_, stride_z_;
};

}  // namespace gopla::geometry::detail
