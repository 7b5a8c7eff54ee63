#include "gopla/geometry/tsdf.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gopla/kernel/error.hpp"
#include "volume/tsdf_sample.hpp"

namespace gopla::geometry {

namespace {
constexpr std::size_t kMaxVoxels = std::size_t{1} << 28;  // 2 GiB of values + weights
}  // namespace

void TsdfGrid::validate() const {
  if (!(voxel_size > 0) || !std::isfinite(voxel_size)) {
    throw InputError("TSDF grid: voxel size must be positive, got " + std::to_string(voxel_size));
  }
  if (!(truncation > 0) || !std::isfinite(truncation)) {
    throw InputError("TSDF grid: truncation must be positive, got " + std::to_string(truncation));
  }
  // A band narrower than a voxel has no interpolated zero crossing.
  if (truncation < voxel_size) {
    throw InputError("TSDF grid: truncation " + std::to_string(truncation) + " m is less than one voxel (" +
                     std::to_string(voxel_size) + " m)");
  }
  if (!origin.allFinite()) throw InputError("TSDF grid: origin is not finite");
  if ((dims.array() < 2).any()) {
    throw InputError("TSDF grid: needs at least 2 samples per axis, got " + std::to_string(dims.x()) + "x" +
                     std::to_string(dims.y()) + "x" + std::to_string(dims.z()));
  }
  const double count = static_cast<double>(dims.x()) * dims.y() * dims.z();
  if (count > static_cast<double>(kMaxVoxels)) {
    throw InputError("TSDF grid: " + std::to_string(dims.x()) + "x" + std::to_string(dims.y()) + "x" +
                     std::to_string(dims.z()) + " voxels is more than the limit of " +
                     std::to_string(kMaxVoxels));
  }
}

TsdfGrid TsdfGrid::covering(const Eigen::AlignedBox3f& box, float voxel_size, float truncation,
                            float margin) {
  if (box.isEmpty()) throw InputError("TSDF grid: the box to cover is empty");
  TsdfGrid grid;
  grid.voxel_size = voxel_size;
  grid.truncation = truncation;
  if (!(voxel_size > 0)) grid.validate();  // reports the bad voxel size
  grid.origin = box.min() - Eigen::Vector3f::Constant(margin);
  const Eigen::Vector3f extent = box.sizes() + Eigen::Vector3f::Constant(2 * margin);
  // The small slack keeps an extent of exactly n voxels at n + 1 samples despite rounding.
  for (int a = 0; a < 3; ++a) {
    grid.dims[a] = std::max(2, static_cast<int>(std::ceil(extent[a] / voxel_size - 1e-4f)) + 1);
  }
  grid.validate();
  return grid;
}

TsdfVolume::TsdfVolume(const TsdfGrid& grid) : grid_(grid) {
  grid_.validate();
  values_.assign(grid_.voxel_count(), grid_.truncation);
  weights_.assign(grid_.voxel_count(), 0.0f);
}

void TsdfVolume::query(const Eigen::Matrix3Xf& points, Eigen::VectorXf& values,
                       Eigen::Matrix3Xf* gradients) const {
  const detail::TrilinearSampler sampler(*this);
  values.resize(points.cols());
  if (gradients != nullptr) gradients->resize(3, points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    values[i] =
        sampler.sample(points.col(i).data(), gradients != nullptr ? gradients->col(i).data() : nullptr);
  }
}

float TsdfVolume::value_at(const Eigen::Vector3f& point) const {
  return detail::TrilinearSampler(*this).sample(point.data(), nullptr);
}

void TsdfVolume::add_volume(const TsdfVolume& other, const Eigen::Isometry3f& T_volume_other) {
  if (!T_volume_other.matrix().allFinite()) throw InputError("TSDF add volume: the pose is not finite");
  const TsdfGrid& og = other.grid();
  const Eigen::Vector3f other_max =
      og.origin + og.voxel_size * (og.dims - Eigen::Vector3i::Ones()).cast<float>();
  Eigen::AlignedBox3f box;  // the other's sampled box, in this frame
  for (int c = 0; c < 8; ++c) {
    box.extend(T_volume_other * Eigen::Vector3f((c & 1) ? other_max.x() : og.origin.x(),
                                                (c & 2) ? other_max.y() : og.origin.y(),
                                                (c & 4) ? other_max.z() : og.origin.z()));
  }
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, static_cast<int>(std::ceil((box.min()[a] - grid_.origin[a]) / grid_.voxel_size)));
    hi[a] = std::min(grid_.dims[a] - 1,
                     static_cast<int>(std::floor((box.max()[a] - grid_.origin[a]) / grid_.voxel_size)));
    if (lo[a] > hi[a]) return;
  }
  // Straight to the other's grid coordinates: g = (T_other_volume p - origin) / voxel.
  const Eigen::Isometry3f T_other_volume = T_volume_other.inverse();
  const Eigen::Matrix3f M = T_other_volume.linear() * (grid_.voxel_size / og.voxel_size);
  const Eigen::Vector3f t = (T_other_volume * grid_.origin - og.origin) / og.voxel_size;
  const Eigen::Vector3f limit = (og.dims - Eigen::Vector3i::Ones()).cast<float>();
  const detail::TrilinearSampler sampler(other);
  for (int k = lo[2]; k <= hi[2]; ++k) {
    for (int j = lo[1]; j <= hi[1]; ++j) {
      const Eigen::Vector3f row = M * Eigen::Vector3f(0, static_cast<float>(j), static_cast<float>(k)) + t;
      const std::size_t offset = index(0, j, k);
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const Eigen::Vector3f g = row + static_cast<float>(i) * M.col(0);
        if (!((g.array() >= 0).all() && (g.array() <= limit.array()).all())) continue;
        const float value = std::min(sampler.sample_grid(g.x(), g.y(), g.z(), nullptr), grid_.truncation);
        values_[offset + i] = std::min(values_[offset + i], value);
        weights_[offset + i] = std::max(weights_[offset + i], 1.0f);
      }
    }
  }
}

std::size_t TsdfVolume::observed_count() const {
  return static_cast<std::size_t>(
      std::count_if(weights_.begin(), weights_.end(), [](float w) { return w > 0; }));
}

}  // namespace gopla::geometry
