#include "gopla/placement/occupied_columns.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gopla/kernel/error.hpp"

namespace gopla::placement {

namespace {
constexpr float kNothing = -std::numeric_limits<float>::infinity();
}  // namespace

OccupiedColumns::OccupiedColumns(const Eigen::Matrix3Xf& points, double reach, double cell) : cell_(cell) {
  if (!(cell > 0) || !(reach >= 0))
    throw InputError("OccupiedColumns: the cell must be positive, the reach not negative");
  if (points.cols() == 0) return;
  if (!points.allFinite()) throw InputError("OccupiedColumns: a non-finite obstacle point");
  const Eigen::Vector2f lo = points.topRows<2>().rowwise().minCoeff(),
                        hi = points.topRows<2>().rowwise().maxCoeff();
  origin_ = lo.cast<double>().array() - reach - cell;
  const Eigen::Vector2d extent = hi.cast<double>() - origin_ + Eigen::Vector2d::Constant(reach + cell);
  // At most about 4 million cells (a room-sized cloud at 5 mm would be more): coarser where needed.
  cell_ = cell = std::max(cell, std::sqrt(extent.x() * extent.y() / 4e6));
  width_ = static_cast<int>(std::ceil(extent.x() / cell)) + 1;
  height_ = static_cast<int>(std::ceil(extent.y() / cell)) + 1;
  std::vector<float> seen(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), kNothing);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const int u = static_cast<int>(std::floor((points(0, i) - origin_.x()) / cell));
    const int v = static_cast<int>(std::floor((points(1, i) - origin_.y()) / cell));
    float& top = seen[static_cast<std::size_t>(v) * width_ + u];
    top = std::max(top, points(2, i));
  }
  // Dilate by `reach`: a cell takes the highest cell whose centre lies within
  // reach plus half a diagonal (so no point within reach of a spot is missed).
  const int r = static_cast<int>(std::ceil(reach / cell)) + 1;
  const double limit = reach + cell * std::sqrt(0.5);
  std::vector<std::pair<int, int>> disc;
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du)
      if (std::hypot(du * cell, dv * cell) <= limit) disc.emplace_back(du, dv);
  top_.assign(seen.size(), kNothing);
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; ++u) {
      const float own = seen[static_cast<std::size_t>(v) * width_ + u];
      if (own == kNothing) continue;
      for (const auto& [du, dv] : disc) {
        const int x = u + du, y = v + dv;
        if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
        float& top = top_[static_cast<std::size_t>(y) * width_ + x];
        top = std::max(top, own);
      }
    }
  }
}

float OccupiedColumns::height_at(double x, double y) const {
  if (top_.empty()) return kNothing;
  const int u = static_cast<int>(std::floor((x - origin_.x()) / cell_));
  const int v = static_cast<int>(std::floor((y - origin_.y()) / cell_));
  if (u < 0 || v < 0 || u >= width_ || v >= height_) return kNothing;
  return top_[static_cast<std::size_t>(v) * width_ + u];
}

bool OccupiedColumns::collides(const Eigen::Matrix3Xd& points, double tolerance) const {
  if (top_.empty()) return false;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    if (!points.col(i).allFinite()) return true;  // a pose that is no pose is not free
    const float top = height_at(points(0, i), points(1, i));
    if (top != kNothing && points(2, i) <= top + tolerance) return true;
  }
  return false;
}

}  // namespace gopla::placement
