#include "gopla/types/point_cloud.hpp"

#include "gopla/kernel/error.hpp"

namespace gopla {

void PointCloud::set_field(const std::string& name, Eigen::VectorXf values) {
  if (values.size() != size()) {
    throw Error("field '" + name + "' has " + std::to_string(values.size()) + " values for " +
                std::to_string(size()) + " points");
  }
  for (auto& [n, v] : fields) {
    if (n == name) {
      v = std::move(values);
      return;
    }
  }
  fields.emplace_back(name, std::move(values));
}

const Eigen::VectorXf* PointCloud::field(const std::string& name) const {
  for (const auto& [n, v] : fields) {
    if (n == name) return &v;
  }
  return nullptr;
}

PointCloud PointCloud::select(const std::vector<Eigen::Index>& indices) const {
  PointCloud out;
  const auto n = static_cast<Eigen::Index>(indices.size());
  out.xyz.resize(3, n);
  if (has_rgb()) out.rgb.resize(3, n);
  if (has_instance()) out.instance.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index i = indices[static_cast<std::size_t>(k)];
    out.xyz.col(k) = xyz.col(i);
    if (has_rgb()) out.rgb.col(k) = rgb.col(i);
    if (has_instance()) out.instance(k) = instance(i);
  }
  for (const auto& [name, values] : fields) {
    Eigen::VectorXf v(n);
    for (Eigen::Index k = 0; k < n; ++k) v(k) = values(indices[static_cast<std::size_t>(k)]);
    out.fields.emplace_back(name, std::move(v));
  }
  return out;
}

void PointCloud::reserve_like(const PointCloud& other, Eigen::Index n) {
  xyz.resize(3, n);
  if (other.has_rgb()) rgb.resize(3, n);
  if (other.has_instance()) instance.resize(n);
}

}  // namespace gopla
