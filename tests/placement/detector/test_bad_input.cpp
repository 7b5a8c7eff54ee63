// Bad input: errors of the InputError class (exit 2 in the command) that name
// the file and the reason.
#include <unistd.h>

#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "detector_fixture.hpp"
#include "gopla/kernel/error.hpp"
#include "synthetic_scene.hpp"

namespace gopla::test {
namespace {

class DetectorBadInput : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("gopla-detector-bad-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The InputError message of running the plugin on `scene`, or a failure.
  static std::string error_of(const std::string& plugin, const std::filesystem::path& scene,
                              const std::string& params = "{}") {
    try {
      (void)detect(plugin, scene, params);
    } catch (const InputError& e) {
      return e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what();
      return {};
    }
    ADD_FAILURE() << plugin << " accepted " << scene;
    return {};
  }

  // A scene directory of the given depth image (millimetres; 0 = invalid).
  void write_depth_scene(const std::filesystem::path& dir, int width, int height,
                         const std::function<std::uint16_t(int, int)>& depth) const {
    Scene scene;
    CameraIntrinsics& cam = scene.frame.camera;
    cam.fx = cam.fy = 525.0 * width / 640.0;
    cam.cx = (width - 1) / 2.0, cam.cy = (height - 1) / 2.0;
    cam.width = width, cam.height = height;
    scene.frame.depth = DepthImage(width, height);
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) scene.frame.depth.at(u, v) = depth(u, v);
    }
    geometry::write_scene(scene, dir);
  }

  std::filesystem::path dir_;
};

TEST_P(DetectorBadInput, MissingScene) {
  const auto missing = dir_ / "nowhere" / "test99.pcd";
  const std::string message = error_of(GetParam(), missing);
  EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
  EXPECT_NE(message.find("no such scene"), std::string::npos) << message;
  Request none;
  EXPECT_THROW((void)detect(GetParam(), none), InputError);  // the request names no scene
}

TEST_P(DetectorBadInput, EmptyCloud) {
  const auto scene = dir_ / "empty";
  write_depth_scene(scene, 64, 48, [](int, int) { return std::uint16_t{0}; });
  const std::string message = error_of(GetParam(), scene);
  EXPECT_NE(message.find(scene.string()), std::string::npos) << message;
  EXPECT_NE(message.find("no valid depth"), std::string::npos) << message;
}

TEST_P(DetectorBadInput, NanDepth) {
  // An organized PCD whose every point is NaN (how sensors mark missing depth).
  const auto pcd = dir_ / "nan.pcd";
  {
    std::ofstream out(pcd);
    out << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
           "WIDTH 4\nHEIGHT 3\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 12\nDATA ascii\n";
    for (int i = 0; i < 12; ++i) out << "nan nan nan\n";
  }
  const std::string message = error_of(GetParam(), pcd);
  EXPECT_NE(message.find(pcd.string()), std::string::npos) << message;
  EXPECT_NE(message.find("no valid point"), std::string::npos) << message;
}

TEST_P(DetectorBadInput, NoSupportPlane) {
  // 60 scattered points at random depths: no plane of 100 inliers.
  const auto scene = dir_ / "scattered";
  write_depth_scene(scene, 64, 48, [](int u, int v) {
    if ((u * 7 + v * 13) % 50 != 0) return std::uint16_t{0};
    return static_cast<std::uint16_t>(500 + (u * 7919 + v * 104729) % 2500);
  });
  const std::string message = error_of(GetParam(), scene);
  EXPECT_NE(message.find(scene.string()), std::string::npos) << message;
  EXPECT_NE(message.find("plane"), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Plugins, DetectorBadInput, ::testing::Values("gt_instances", "euclidean_clusters"));

TEST(GtInstancesBadInput, SceneWithoutLabels) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gopla-detector-nolabels-" + std::to_string(::getpid()));
  write_synthetic_scene(dir, known_objects());
  std::filesystem::remove(dir / "instances.png");
  std::filesystem::remove(dir / "objects.yaml");
  try {
    (void)detect("gt_instances", dir);
    ADD_FAILURE() << "gt_instances accepted a scene without labels";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no instance labels"), std::string::npos) << e.what();
  }
  // euclidean_clusters needs none.
  EXPECT_EQ(detect("euclidean_clusters", dir).items.size(), known_objects().size());
  std::filesystem::remove_all(dir);
}

TEST(EuclideanBadInput, BadHintsFiles) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gopla-detector-badhints-" + std::to_string(::getpid()));
  write_synthetic_scene(dir, {});
  auto error_of_hints = [&](const std::string& text) -> std::string {
    const auto file = dir / "hints.yaml";
    std::ofstream(file) << text;
    try {
      (void)detect("euclidean_clusters", dir, "{hints: " + file.string() + "}");
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(error_of_hints("- { pixel: [1, 2] }\n").find("hints.yaml:1: a hint needs a 'class'"),
            std::string::npos);
  EXPECT_NE(error_of_hints("- { class: mug }\n").find("exactly one of"), std::string::npos);
  EXPECT_NE(error_of_hints("- { class: mug, pixel: [1, 2], near: [0, 0] }\n").find("exactly one of"),
            std::string::npos);
  EXPECT_NE(error_of_hints("- { class: mug, point: [1, 2] }\n").find("list of 3 numbers"), std::string::npos);
  EXPECT_NE(error_of_hints("- { class: mug, near: [a, 2] }\n").find("not a number"), std::string::npos);
  EXPECT_NE(error_of_hints("other_scene: []\n").find("names no scene '" + dir.filename().string() + "'"),
            std::string::npos);
  EXPECT_NE(error_of_hints("[unclosed\n").find("invalid YAML"), std::string::npos);
  try {
    (void)detect("euclidean_clusters", dir, "{hints: " + (dir / "absent.yaml").string() + "}");
    ADD_FAILURE() << "accepted a missing hints file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.yaml: no such hints file"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// The recogniser's checkpoint is read with the pipeline: a missing file or
// another model's is refused by name before any scene is read.
TEST(EuclideanBadInput, BadRecogniserCheckpoints) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gopla-recogniser-bad-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_synthetic_scene(dir, known_objects());
  auto error_of_checkpoint = [&](const std::filesystem::path& checkpoint) -> std::string {
    try {
      (void)detect("euclidean_clusters", dir, "{method: lccp, recogniser: '" + checkpoint.string() + "'}");
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted the recogniser " << checkpoint;
    return {};
  };
  const std::filesystem::path missing = dir / "no-such-recogniser.pt";
  const std::string absent = error_of_checkpoint(missing);
  EXPECT_NE(absent.find("no-such-recogniser.pt"), std::string::npos) << absent;
  EXPECT_NE(absent.find("gopla train recogniser"), std::string::npos) << absent;
  std::ofstream(dir / "garbage.pt") << "not a checkpoint";
  EXPECT_NE(error_of_checkpoint(dir / "garbage.pt").find("garbage.pt"), std::string::npos);
#ifdef GOPLA_SOURCE_DIR
  const std::filesystem::path mapper = std::filesystem::path(GOPLA_SOURCE_DIR) / "models" / "mapper.pt";
  if (std::filesystem::exists(mapper)) {
    const std::string other = error_of_checkpoint(mapper);
    EXPECT_NE(other.find("mapper.pt"), std::string::npos) << other;
  }
#endif
  std::filesystem::remove_all(dir);
}

#ifdef GOPLA_SOURCE_DIR
// An ensemble averages its members' probabilities: the shipped checkpoint
// beside itself names every segment as it alone does. A member that is no
// recogniser, or an ensemble without a first checkpoint, is refused by name.
TEST(EuclideanRecogniser, AnEnsembleAveragesItsMembers) {
  const std::filesystem::path models = std::filesystem::path(GOPLA_SOURCE_DIR) / "models";
  const std::filesystem::path shipped = models / "recogniser.pt";
  if (!std::filesystem::exists(shipped)) GTEST_SKIP() << "no " << shipped;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gopla-recogniser-ensemble-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_synthetic_scene(dir, known_objects());
  Detections alone, twice;
  try {
    alone = detect("euclidean_clusters", dir, "{method: lccp, recogniser: '" + shipped.string() + "'}");
    twice = detect("euclidean_clusters", dir,
                   "{method: lccp, recogniser: '" + shipped.string() + "', ensemble: ['" + shipped.string() +
                       "', '" + shipped.string() + "']}");
  } catch (const InputError& e) {
    if (std::string(e.what()).find("libtorch") != std::string::npos) GTEST_SKIP() << e.what();
    throw;
  }
  ASSERT_EQ(alone.items.size(), twice.items.size());
  int named = 0;
  for (std::size_t k = 0; k < alone.items.size(); ++k) {
    EXPECT_EQ(alone.items[k].class_name, twice.items[k].class_name);
    ASSERT_EQ(alone.items[k].guesses.size(), twice.items[k].guesses.size());
    for (std::size_t g = 0; g < alone.items[k].guesses.size(); ++g) {
      EXPECT_EQ(alone.items[k].guesses[g].category, twice.items[k].guesses[g].category);
      EXPECT_NEAR(alone.items[k].guesses[g].score, twice.items[k].guesses[g].score, 1e-6);
    }
    named += alone.items[k].guesses.empty() ? 0 : 1;
  }
  EXPECT_GT(named, 0);
  auto error_of = [&](const std::string& params) -> std::string {
    try {
      (void)detect("euclidean_clusters", dir, params);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted " << params;
    return {};
  };
  const std::filesystem::path mapper = models / "mapper.pt";
  if (std::filesystem::exists(mapper))
    EXPECT_NE(error_of("{method: lccp, recogniser: '" + shipped.string() + "', ensemble: ['" +
                       mapper.string() + "']}")
                  .find("mapper.pt"),
              std::string::npos);
  EXPECT_NE(error_of("{method: lccp, ensemble: ['" + shipped.string() + "']}").find("`recogniser`"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}
#endif

}  // namespace
}  // namespace gopla::test
