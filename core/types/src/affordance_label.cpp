#include "gopla/types/affordance_label.hpp"

#include <algorithm>
#include <cmath>

namespace gopla {

double affordance_label(double distance_m, double radius_m, double exponent) {
  const double r_mm = radius_m * 1000.0;
  const double d_mm = std::max(0.0, distance_m) * 1000.0;
  return 1.0 - std::min(std::pow(d_mm, exponent), r_mm) / r_mm;
}

Eigen::VectorXd affordance_labels(const Eigen::Matrix3Xf& points, const Eigen::Vector3d& target,
                                  double radius_m, double exponent) {
  Eigen::VectorXd out(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    out[i] = affordance_label((points.col(i).cast<double>() - target).norm(), radius_m, exponent);
  return out;
}

}  // namespace gopla
