#include "gopla/placement/affordance_maps.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/core.hpp>

#include "gopla/kernel/error.hpp"

namespace gopla::placement {

double half_extent_along(const Detection& d, const Eigen::Vector2d& direction) {
  const Eigen::Vector2d u(std::cos(d.yaw), std::sin(d.yaw));
  const Eigen::Vector2d v(-u.y(), u.x());
  return std::abs(direction.dot(u)) * d.size.x() / 2 + std::abs(direction.dot(v)) * d.size.y() / 2;
}

Eigen::Vector3d relation_target(const Detection& anchor, Relation relation,
                                const Eigen::Vector3d& object_size, const TargetOptions& options) {
  const std::optional<double> angle = relation_angle(relation);
  if (!angle) return {anchor.center.x(), anchor.center.y(), anchor.center.z() + anchor.size.z() / 2};
  const Eigen::Vector2d d(std::cos(*angle), std::sin(*angle));
  // The object may turn to present its narrow side: half its smaller extent.
  const double object_half = std::min(object_size.x(), object_size.y()) / 2;
  const double diagonal = anchor.size.head<2>().norm();
  const double distance =
      half_extent_along(anchor, d) + object_half + options.gap + options.gap_scale * diagonal;
  const Eigen::Vector2d xy = anchor.center.head<2>() + distance * d;
  return {xy.x(), xy.y(), 0.0};
}

Eigen::VectorXd compose_fine(const std::vector<Eigen::VectorXd>& maps) {
  if (maps.empty()) return {};
  if (maps.size() == 1) return maps.front();
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(maps.front().size());
  for (const auto& m : maps) mean += m;
  mean /= static_cast<double>(maps.size());
  Eigen::VectorXd fine = Eigen::VectorXd::Zero(mean.size());
  for (const auto& m : maps) fine = fine.cwiseMax(0.5 * (m + mean));
  return fine;
}

const ParamBindings<CoarseOptions>& coarse_params() {
  using O = CoarseOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::clusters, ParamSpec::integer("clusters")
                                  .def(2)
                                  .range(1, 16)
                                  .describe("k of the k-means of the coarse map"))
          .bind(&O::top_k, ParamSpec::integer("top_k").def(2).range(1, 16).describe(
                               "cluster centres kept for the coarse map"))
          .bind(&O::high_fraction, ParamSpec::real("high_fraction")
                                       .def(0.8)
                                       .range(0.0, 1.0)
                                       .describe("points at this fraction of the peak or more are clustered"))
          .bind(&O::radius, ParamSpec::real("coarse_radius")
                                .def(0.1)
                                .range(0.005, 2.0)
                                .describe("R of the coarse activation around the centres (m)"));
  return bindings;
}

CoarseMap compose_coarse(const Eigen::Matrix3Xd& points, const Eigen::VectorXd& fine,
                         const CoarseOptions& options) {
  if (points.cols() != fine.size()) throw InputError("coarse map: points and affordance differ in size");
  CoarseMap out;
  out.values = Eigen::VectorXd::Zero(fine.size());
  if (fine.size() == 0) return out;
  const double peak = fine.maxCoeff();
  if (!(peak > 0)) return out;
  std::vector<Eigen::Index> high;
  for (Eigen::Index i = 0; i < fine.size(); ++i) {
    if (fine(i) >= options.high_fraction * peak) high.push_back(i);
  }
  const int k = std::max(1, std::min<int>(options.clusters, static_cast<int>(high.size())));
  cv::Mat samples(static_cast<int>(high.size()), 3, CV_32F);
  for (std::size_t r = 0; r < high.size(); ++r) {
    for (int c = 0; c < 3; ++c)
      samples.at<float>(static_cast<int>(r), c) = static_cast<float>(points(c, high[r]));
  }
  cv::Mat labels, centers;
  cv::theRNG().state = options.seed + 0x9E3779B97F4A7C15ULL;  // OpenCV's k-means++ draws from theRNG()
  cv::kmeans(samples, k, labels, cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-5),
             3, cv::KMEANS_PP_CENTERS, centers);
  // Rank the clusters by the mean fine affordance of their members.
  std::vector<double> score(static_cast<std::size_t>(k), 0.0);
  std::vector<int> members(static_cast<std::size_t>(k), 0);
  for (std::size_t r = 0; r < high.size(); ++r) {
    const int l = labels.at<int>(static_cast<int>(r));
    score[static_cast<std::size_t>(l)] += fine(high[r]);
    members[static_cast<std::size_t>(l)] += 1;
  }
  std::vector<int> order(static_cast<std::size_t>(k));
  std::iota(order.begin(), order.end(), 0);
  auto mean_of = [&](int l) {
    const auto i = static_cast<std::size_t>(l);
    return members[i] > 0 ? score[i] / members[i] : 0.0;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return mean_of(a) > mean_of(b); });
  const int kept = std::max(1, std::min(options.top_k, k));
  out.centers.resize(3, kept);
  for (int j = 0; j < kept; ++j) {
    for (int c = 0; c < 3; ++c) out.centers(c, j) = centers.at<float>(order[static_cast<std::size_t>(j)], c);
  }
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double d = (out.centers.colwise() - points.col(i)).colwise().norm().minCoeff();
    out.values(i) = affordance_label(d, options.radius);
  }
  return out;
}

}  // namespace gopla::placement
