// euclidean_clusters with `method: lccp` (supervoxels + LCCP): a book lying
// on a box, which Euclidean clustering merges, comes apart from it at their
// concave edge; a can standing alone stays whole.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include <unistd.h>

#include "detector_fixture.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/geometry/scene_io.hpp"

namespace gopla::test {
namespace {

const std::filesystem::path& book_on_box() {
  static const std::filesystem::path dir = [] {
    const auto base =
        std::filesystem::temp_directory_path() / ("gopla-convexity-" + std::to_string(::getpid()));
    std::filesystem::create_directories(base);
    std::ofstream(base / "layout.yaml") << R"(
support: { size: [1.0, 0.8] }
objects:
  - { id: 2, class: box, position: [-0.05, 0.05], size: [0.22, 0.16, 0.10], colour: red }
  - { id: 3, class: book, position: [-0.05, 0.05], size: [0.12, 0.10, 0.04], on: 2, colour: red }
  - { id: 4, class: can, position: [0.30, -0.05], colour: blue }
)";
    const geometry::RenderedLayout layout =
        geometry::render_layout(geometry::read_layout(base / "layout.yaml"));
    geometry::write_scene(layout.scene, base / "scene");
    return base / "scene";
  }();
  return dir;
}

// For each labelled object, the detection holding most of its points and the share it holds.
std::map<int, std::pair<int, double>> best_detection(const Detections& truth, const Detections& found) {
  const Eigen::VectorXi& a = truth.scene->cloud.instance;
  const Eigen::VectorXi& b = found.scene->cloud.instance;
  std::map<int, std::map<int, long>> common;
  std::map<int, long> size;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (a(i) <= 1) continue;
    ++size[a(i)];
    if (b(i) > 1) ++common[a(i)][b(i)];
  }
  std::map<int, std::pair<int, double>> out;
  for (const auto& [object, by_detection] : common) {
    std::pair<int, long> best{0, 0};
    for (const auto& [id, n] : by_detection)
      if (n > best.second) best = {id, n};
    out[object] = {best.first, double(best.second) / double(size[object])};
  }
  return out;
}

TEST(Convexity, EuclideanMergesTheBookWithTheBoxUnderIt) {
  const Detections truth = detect("gt_instances", book_on_box());
  const auto best = best_detection(truth, detect("euclidean_clusters", book_on_box()));
  ASSERT_EQ(best.size(), 3u);
  EXPECT_EQ(best.at(2).first, best.at(3).first) << "the premise: one cluster for the book and the box";
}

TEST(Convexity, LccpSplitsTheBookFromTheBoxAndKeepsTheCanWhole) {
  const Detections truth = detect("gt_instances", book_on_box());
  const Detections d = detect("euclidean_clusters", book_on_box(), "{method: lccp}");
  const auto best = best_detection(truth, d);
  ASSERT_EQ(best.size(), 3u);
  EXPECT_NE(best.at(2).first, best.at(3).first) << "the book and the box share a segment";
  EXPECT_NE(best.at(2).first, best.at(4).first);
  for (const auto& [object, match] : best)
    EXPECT_GT(match.second, 0.8) << "object " << object << " torn apart";
  for (const Detection& det : d.items) EXPECT_EQ(det.class_name, "object");
}

TEST(Convexity, SeedSpacingBelowTheVoxelIsRefused) {
  EXPECT_THROW((void)detect("euclidean_clusters", book_on_box(),
                            "{method: lccp, lccp_voxel: 0.02, lccp_seed: 0.01}"),
               InputError);
}

}  // namespace
}  // namespace gopla::test
