#include "gopla/nn/hidden_bottom.hpp"

#include <algorithm>
#include <random>

#include "gopla/geometry/object_descriptor.hpp"
#include "gopla/geometry/quantile.hpp"

namespace gopla::nn {

namespace {

// FNV-1a: a seed from the sample's name that does not change between runs
// or platforms, unlike std::hash.
std::uint64_t name_hash(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace

std::vector<ObjectView> with_hidden_bottoms(std::vector<ObjectView> views,
                                            const std::map<int, Eigen::Matrix3Xd>& points,
                                            const std::map<int, geometry::RgbPoints>& colours,
                                            const HiddenBottom& how, const std::string& sample) {
  if (how.views <= 0) return views;
  const std::size_t whole = views.size();
  for (std::size_t v = 0; v < whole; ++v) {
    const auto found = points.find(views[v].id);
    if (found == points.end() || found->second.cols() < 10) continue;
    const Eigen::Matrix3Xd& p = found->second;
    const auto coloured = colours.find(views[v].id);
    const bool has_colour = coloured != colours.end() && coloured->second.cols() == p.cols();
    std::vector<double> z(static_cast<std::size_t>(p.cols()));
    for (Eigen::Index i = 0; i < p.cols(); ++i) z[static_cast<std::size_t>(i)] = p(2, i);
    // The height range as the descriptor measures it (2 % / 98 % quantiles), not the outliers'.
    const double low = geometry::quantile(z, 0.02), high = geometry::quantile(std::move(z), 0.98);
    std::mt19937_64 rng(how.seed ^ name_hash(sample) ^
                        (static_cast<std::uint64_t>(views[v].id) * 0x9E3779B97F4A7C15ULL));
    std::uniform_real_distribution<double> share(how.lowest, how.highest);
    for (int k = 0; k < how.views; ++k) {
      const double cut = low + share(rng) * (high - low);
      std::vector<Eigen::Index> kept;
      for (Eigen::Index i = 0; i < p.cols(); ++i)
        if (p(2, i) >= cut) kept.push_back(i);
      if (static_cast<int>(kept.size()) < std::max(10, how.min_points)) continue;
      Eigen::Matrix3Xf upper(3, static_cast<Eigen::Index>(kept.size()));
      geometry::RgbPoints rgb(3, has_colour ? static_cast<Eigen::Index>(kept.size()) : 0);
      for (std::size_t j = 0; j < kept.size(); ++j) {
        const auto col = static_cast<Eigen::Index>(j);
        upper.col(col) = p.col(kept[j]).cast<float>();
        if (has_colour) rgb.col(col) = coloured->second.col(kept[j]);
      }
      ObjectView cutview = views[v];
      cutview.points = static_cast<long>(kept.size());
      cutview.descriptor = geometry::object_descriptor(upper, has_colour ? &rgb : nullptr);
      views.push_back(std::move(cutview));
    }
  }
  return views;
}

}  // namespace gopla::nn
