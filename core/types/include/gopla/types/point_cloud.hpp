// Point clouds as structure-of-arrays: positions, optional colour, optional
// instance id, and any number of named per-point scalar fields.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace gopla {

struct PointCloud {
  Eigen::Matrix3Xf xyz;                                         // metres
  Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> rgb;           // empty or one column per point
  Eigen::VectorXi instance;                                     // empty or one id per point (0 = none)
  std::vector<std::pair<std::string, Eigen::VectorXf>> fields;  // named scalars, one per point

  [[nodiscard]] Eigen::Index size() const { return xyz.cols(); }
  [[nodiscard]] bool empty() const { return xyz.cols() == 0; }
  [[nodiscard]] bool has_rgb() const { return rgb.cols() == xyz.cols() && xyz.cols() > 0; }
  [[nodiscard]] bool has_instance() const { return instance.size() == xyz.cols() && xyz.cols() > 0; }

  // Adds or replaces a field; throws gopla::Error if its length differs from size().
  void set_field(const std::string& name, Eigen::VectorXf values);
  [[nodiscard]] const Eigen::VectorXf* field(const std::string& name) const;

  // The points at `indices`, with every attribute.
  [[nodiscard]] PointCloud select(const std::vector<Eigen::Index>& indices) const;
  void reserve_like(const PointCloud& other, Eigen::Index n);
};

}  // namespace gopla
