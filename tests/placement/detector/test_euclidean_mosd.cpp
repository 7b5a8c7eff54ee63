// euclidean_clusters on real mOSD frames, judged against their labels: the
// number of clusters, and how well the best cluster of each big labelled
// object covers it (IoU over the scene points; both detectors read the same
// file, so their clouds are the same points in the same order).
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "detector_fixture.hpp"

namespace gopla::test {
namespace {

struct Overlap {
  double iou = 0;       // of the labelled object and its best cluster
  double coverage = 0;  // share of the object's points in that cluster
  bool alone = false;   // that cluster holds (almost) no other labelled object
};

// Best-matching cluster (highest IoU) of every labelled object with at least `min_points` points.
std::map<int, Overlap> best_overlaps(const Scene& truth, const Scene& clusters, long min_points) {
  const Eigen::VectorXi& a = truth.cloud.instance;
  const Eigen::VectorXi& b = clusters.cloud.instance;
  std::map<int, long> size_a, size_b, labelled_b;
  std::map<std::pair<int, int>, long> both;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const bool obj_a = a(i) != 0 && a(i) != truth.support_instance;
    const bool obj_b = b(i) != 0 && b(i) != clusters.support_instance;
    if (obj_a) ++size_a[a(i)];
    if (obj_b) ++size_b[b(i)];
    if (obj_a && obj_b) ++both[{a(i), b(i)}], ++labelled_b[b(i)];
  }
  std::map<int, Overlap> out;
  for (const auto& [id, n] : size_a) {
    if (n < min_points) continue;
    Overlap best;
    for (const auto& [key, common] : both) {
      if (key.first != id) continue;
      const double iou = static_cast<double>(common) / static_cast<double>(n + size_b[key.second] - common);
      if (iou <= best.iou) continue;
      const long others = labelled_b[key.second] - common;
      best = {iou, static_cast<double>(common) / static_cast<double>(n),
              static_cast<double>(others) < 0.02 * static_cast<double>(common)};
    }
    out[id] = best;
  }
  return out;
}

struct Expectation {
  std::string frame;
  int max_count_error;  // |clusters - labelled objects|
};

class EuclideanMosd : public ::testing::TestWithParam<Expectation> {};

// Objects that touch (stacked, leaning) share a cluster; what must hold is that
// no object is torn apart (its best cluster holds most of it) and that an
// object alone in its cluster is not padded with background.
TEST_P(EuclideanMosd, ClustersCoverLabelledObjects) {
  const Expectation& e = GetParam();
  GOPLA_REQUIRE_MOSD(file, e.frame);
  const Detections truth = detect("gt_instances", file);
  const auto start = std::chrono::steady_clock::now();
  const Detections found = detect("euclidean_clusters", file);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_NE(found.scene, nullptr);
  ASSERT_EQ(found.scene->cloud.size(), truth.scene->cloud.size());

  const std::map<int, Overlap> overlaps = best_overlaps(*truth.scene, *found.scene, 2000);
  ASSERT_FALSE(overlaps.empty());
  double sum = 0;
  std::cout << e.frame << ": " << found.items.size() << " clusters, " << truth.items.size() << " labelled, "
            << ms << " ms; big objects id:IoU/coverage:";
  for (const auto& [id, o] : overlaps) {
    std::cout << " " << id << ":" << o.iou << "/" << o.coverage << (o.alone ? "*" : "");
    sum += o.iou;
    EXPECT_GE(o.coverage, 0.55) << "object " << id << " is split over clusters";
    if (o.alone) {  // then the cluster holds little besides it (no background swept in)
      EXPECT_GE(o.iou, 0.95 * o.coverage) << "object " << id << "'s cluster holds other points";
    }
  }
  std::cout << " (mean IoU " << sum / static_cast<double>(overlaps.size()) << "; * = alone in its cluster)\n";
  EXPECT_LE(std::abs(static_cast<int>(found.items.size()) - static_cast<int>(truth.items.size())),
            e.max_count_error);
  for (const Detection& d : found.items) {
    EXPECT_EQ(d.class_name, "object");
    EXPECT_GE(d.points, 100);
    EXPECT_GT(d.size.z(), 0.0);
  }
  // The support is the fitted plane's inliers, instance 1, and its extent is the desk's.
  EXPECT_EQ(found.scene->support_instance, 1);
  EXPECT_NEAR(found.support_max.x() - found.support_min.x(), truth.support_max.x() - truth.support_min.x(),
              0.15);
  EXPECT_NEAR(found.support_max.y() - found.support_min.y(), truth.support_max.y() - truth.support_min.y(),
              0.15);
}

// test44 and test50: the objects stand in one or two touching groups; test54
// and test62: mostly apart.
INSTANTIATE_TEST_SUITE_P(Frames, EuclideanMosd,
                         ::testing::Values(Expectation{"test44", 4}, Expectation{"test50", 5},
                                           Expectation{"test54", 2}, Expectation{"test62", 2}),
                         [](const auto& info) { return info.param.frame; });

// Hints name the clusters they point at; others stay "object".
TEST(EuclideanHints, PixelPointAndNear) {
  GOPLA_REQUIRE_MOSD(file, "test62");
  const Detections truth = detect("gt_instances", file);
  const Detections plain = detect("euclidean_clusters", file);
  // The bowl's cluster: `near` takes support-frame coordinates of this detector's own fit.
  const Eigen::VectorXi& a = truth.scene->cloud.instance;
  const Eigen::VectorXi& b = plain.scene->cloud.instance;
  std::map<int, long> on_bowl;
  Eigen::Vector3d carton = Eigen::Vector3d::Zero();
  long carton_points = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (a(i) == 15 && b(i) > 1) ++on_bowl[b(i)];
    if (a(i) == 12) carton += truth.scene->cloud.xyz.col(i).cast<double>(), ++carton_points;
  }
  ASSERT_FALSE(on_bowl.empty());
  ASSERT_GT(carton_points, 0);
  carton /= static_cast<double>(carton_points);
  const int bowl_cluster = std::max_element(on_bowl.begin(), on_bowl.end(), [](auto x, auto y) {
                             return x.second < y.second;
                           })->first;
  const Detection* bowl = plain.find(bowl_cluster);
  const Detection* bottle = truth.find(2);
  ASSERT_TRUE(bowl != nullptr && bottle != nullptr);

  const auto dir = std::filesystem::temp_directory_path() / "gopla-detector-hints";
  std::filesystem::create_directories(dir);
  const auto hints = dir / "hints.yaml";
  {
    std::ofstream out(hints);
    out << "test62:\n"
        << "  - { class: bowl, near: [" << bowl->center.x() << ", " << bowl->center.y() << "] }\n"
        << "  - { class: bottle, pixel: [" << bottle->box.x + bottle->box.width / 2 << ", "
        << bottle->box.y + bottle->box.height / 2 << "] }\n"
        << "  - { class: milk carton, point: [" << carton.x() << ", " << carton.y() << ", " << carton.z()
        << "] }\n"
        << "  - { class: ghost, near: [5.0, 5.0] }\n"  // nothing there: ignored
        << "test44: []\n";
  }
  const Detections found = detect("euclidean_clusters", file, "{hints: " + hints.string() + "}");
  ASSERT_EQ(found.items.size(), plain.items.size());
  std::map<std::string, int> named;
  for (const Detection& d : found.items) ++named[d.class_name];
  EXPECT_EQ(named["bowl"], 1);
  EXPECT_EQ(named["bottle"], 1);
  EXPECT_EQ(named["milk carton"], 1);
  EXPECT_EQ(named.count("ghost"), 0u);
  EXPECT_EQ(found.find(bowl_cluster)->class_name, "bowl");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gopla::test
