#include "gopla/evaluation/segmentation.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace gopla::evaluation {

// Kuhn-Munkres with row and column potentials on the cost -weight, rows
// padded to a square problem when there are more columns. Written here:
// no library of the project's stack has it (dlib would be a large
// dependency for these lines), and its answer is checked against brute force
// in the tests.
std::vector<int> max_weight_assignment(const Eigen::MatrixXd& weight) {
  const auto rows = static_cast<int>(weight.rows());
  const auto cols = static_cast<int>(weight.cols());
  if (rows == 0 || cols == 0) return std::vector<int>(static_cast<std::size_t>(rows), -1);
  const bool transposed = rows > cols;
  const Eigen::MatrixXd w = transposed ? Eigen::MatrixXd(weight.transpose()) : weight;
  const int n = static_cast<int>(w.rows());  // n <= m
  const int m = static_cast<int>(w.cols());
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based arrays; column 0 is the virtual start of each augmenting path.
  std::vector<double> u(static_cast<std::size_t>(n + 1), 0), v(static_cast<std::size_t>(m + 1), 0);
  std::vector<int> row_of(static_cast<std::size_t>(m + 1), 0), way(static_cast<std::size_t>(m + 1), 0);
  for (int i = 1; i <= n; ++i) {
    row_of[0] = i;
    int j0 = 0;
    std::vector<double> min_to(static_cast<std::size_t>(m + 1), inf);
    std::vector<char> used(static_cast<std::size_t>(m + 1), 0);
    do {
      used[static_cast<std::size_t>(j0)] = 1;
      const int i0 = row_of[static_cast<std::size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[static_cast<std::size_t>(j)] != 0) continue;
        const double cur =
            -w(i0 - 1, j - 1) - u[static_cast<std::size_t>(i0)] - v[static_cast<std::size_t>(j)];
        if (cur < min_to[static_cast<std::size_t>(j)]) {
          min_to[static_cast<std::size_t>(j)] = cur;
          way[static_cast<std::size_t>(j)] = j0;
        }
        if (min_to[static_cast<std::size_t>(j)] < delta) {
          delta = min_to[static_cast<std::size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[static_cast<std::size_t>(j)] != 0) {
          u[static_cast<std::size_t>(row_of[static_cast<std::size_t>(j)])] += delta;
          v[static_cast<std::size_t>(j)] -= delta;
        } else {
          min_to[static_cast<std::size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (row_of[static_cast<std::size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<std::size_t>(j0)];
      row_of[static_cast<std::size_t>(j0)] = row_of[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> col_of_row(static_cast<std::size_t>(n), -1);
  for (int j = 1; j <= m; ++j)
    if (row_of[static_cast<std::size_t>(j)] != 0)
      col_of_row[static_cast<std::size_t>(row_of[static_cast<std::size_t>(j)] - 1)] = j - 1;
  if (!transposed) return col_of_row;
  std::vector<int> out(static_cast<std::size_t>(rows), -1);
  for (int c = 0; c < n; ++c)
    if (col_of_row[static_cast<std::size_t>(c)] >= 0)
      out[static_cast<std::size_t>(col_of_row[static_cast<std::size_t>(c)])] = c;
  return out;
}

std::vector<int> object_ids(const Scene& scene) {
  std::vector<int> out;
  if (!scene.cloud.has_instance()) return out;
  out.resize(static_cast<std::size_t>(scene.cloud.size()));
  for (Eigen::Index i = 0; i < scene.cloud.size(); ++i) {
    const int id = scene.cloud.instance(i);
    out[static_cast<std::size_t>(i)] = id == scene.support_instance ? 0 : id;
  }
  return out;
}

SegmentationScore score_segmentation(const std::vector<int>& truth, const std::vector<int>& predicted) {
  if (truth.size() != predicted.size())
    throw std::invalid_argument("score_segmentation: " + std::to_string(truth.size()) + " true labels but " +
                                std::to_string(predicted.size()) + " predicted");
  std::map<int, int> true_index, predicted_index;
  std::vector<double> true_size, predicted_size;
  std::map<std::pair<int, int>, double> overlap;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    int t = -1, p = -1;
    if (truth[k] != 0) {
      auto [it, fresh] = true_index.emplace(truth[k], static_cast<int>(true_size.size()));
      if (fresh) true_size.push_back(0);
      t = it->second;
      true_size[static_cast<std::size_t>(t)] += 1;
    }
    if (predicted[k] != 0) {
      auto [it, fresh] = predicted_index.emplace(predicted[k], static_cast<int>(predicted_size.size()));
      if (fresh) predicted_size.push_back(0);
      p = it->second;
      predicted_size[static_cast<std::size_t>(p)] += 1;
    }
    if (t >= 0 && p >= 0) overlap[{t, p}] += 1;
  }
  SegmentationScore s;
  s.objects = static_cast<int>(true_size.size());
  s.predicted = static_cast<int>(predicted_size.size());
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(s.objects, s.predicted);
  std::vector<bool> found(static_cast<std::size_t>(s.objects), false);
  for (const auto& [key, n] : overlap) {
    const auto [t, p] = key;
    const double sizes = true_size[static_cast<std::size_t>(t)] + predicted_size[static_cast<std::size_t>(p)];
    f(t, p) = 2 * n / sizes;  // the pair's F-measure: 2 |T ∩ P| / (|T| + |P|)
    if (n / (sizes - n) >= 0.5) found[static_cast<std::size_t>(t)] = true;  // IoU
  }
  s.found = static_cast<int>(std::count(found.begin(), found.end(), true));
  const std::vector<int> match = max_weight_assignment(f);
  std::vector<int> true_id(true_index.size()), predicted_id(predicted_index.size());
  for (const auto& [id, t] : true_index) true_id[static_cast<std::size_t>(t)] = id;
  for (const auto& [id, p] : predicted_index) predicted_id[static_cast<std::size_t>(p)] = id;
  double matched = 0;
  for (int t = 0; t < s.objects; ++t) {
    const int p = match[static_cast<std::size_t>(t)];
    ObjectMatch m;
    m.truth = true_id[static_cast<std::size_t>(t)];
    if (p >= 0 && f(t, p) > 0) {
      const auto it = overlap.find({t, p});
      if (it != overlap.end()) {
        matched += it->second;
        m.predicted = predicted_id[static_cast<std::size_t>(p)];
        const double sizes =
            true_size[static_cast<std::size_t>(t)] + predicted_size[static_cast<std::size_t>(p)];
        m.iou = it->second / (sizes - it->second);
      }
    }
    s.matches.push_back(m);
  }
  std::sort(s.matches.begin(), s.matches.end(),
            [](const ObjectMatch& a, const ObjectMatch& b) { return a.truth < b.truth; });
  double all_true = 0, all_predicted = 0;
  for (const double n : true_size) all_true += n;
  for (const double n : predicted_size) all_predicted += n;
  s.precision = all_predicted > 0 ? matched / all_predicted : (s.objects == 0 ? 1.0 : 0.0);
  s.recall = all_true > 0 ? matched / all_true : 1.0;
  s.f_measure = s.precision + s.recall > 0 ? 2 * s.precision * s.recall / (s.precision + s.recall) : 0.0;
  return s;
}

}  // namespace gopla::evaluation
