// Every real mOSD frame of ../shared/data: a scanned YCB mug next to a named
// instance and a procedural book next to one, each checked against the
// real cloud (the paper's 1 cm criterion). Skipped where the data is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "e2e_support.hpp"
#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/scene_io.hpp"

namespace gopla_testing {
namespace {

const fs::path kMosd = fs::path(GOPLA_SHARED_DATA) / "real/mosd";
// The validator guarantees 1 cm on its own 2048 surface samples; this check,
// on 4096 others, allows for the sampling's spacing (about 3 mm on a mug).
constexpr double kCheckTolerance = 0.008;

// The class of an instance whose class is unique in the frame, so that "the
// <class>" names one object: of those, the one nearest the middle of all the
// objects (an anchor at the image border has its free sides out of view).
std::string unique_class(const std::string& frame) {
  const gopla::Scene scene = gopla::geometry::read_scene(kMosd / (frame + ".pcd"));
  std::map<std::string, int> count;
  for (const auto& [id, name] : scene.frame.classes) count[name] += 1;
  Eigen::Vector2d middle = Eigen::Vector2d::Zero();
  const auto footprints = gopla::geometry::instance_footprints(scene);
  for (const auto& f : footprints) middle += f.footprint.center / static_cast<double>(footprints.size());
  std::string best;
  double best_distance = 1e9;
  for (const auto& f : footprints) {
    const auto it = scene.frame.classes.find(f.id);
    if (it == scene.frame.classes.end() || count[it->second] != 1 || f.points < 500) continue;
    const double d = (f.footprint.center - middle).norm();
    if (d < best_distance) {
      best_distance = d;
      best = it->second;
    }
  }
  return best.empty() ? scene.frame.classes.begin()->second : best;
}

class MosdFrame : public testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    if (!fs::exists(kMosd / "objects.yaml")) GTEST_SKIP() << "SKIPPED: no " << kMosd << " (the shared data)";
  }
};

TEST_P(MosdFrame, YcbMugNextToANamedInstanceIsCollisionFree) {
  const std::string frame = "test" + std::to_string(GetParam());
  const std::string anchor = unique_class(frame);
  const gopla::PlaceResult r =
      place(kMosd / (frame + ".pcd"), (fs::path(GOPLA_SHARED_DATA) / "meshes/ycb/mug/mesh.obj").string(),
            "put the mug next to the " + anchor);
  ASSERT_TRUE(r.placed()) << frame << " next to the " << anchor << ": " << r.status_text() << ": " << r.note;
  EXPECT_FALSE(collides_with_cloud(r, kCheckTolerance)) << frame;
}

TEST_P(MosdFrame, ProceduralBookNextToANamedInstanceIsCollisionFree) {
  const std::string frame = "test" + std::to_string(GetParam());
  const std::string anchor = unique_class(frame);
  const gopla::PlaceResult r = place(kMosd / (frame + ".pcd"), "book", "put the book next to the " + anchor);
  ASSERT_TRUE(r.placed()) << frame << " next to the " << anchor << ": " << r.status_text() << ": " << r.note;
  EXPECT_FALSE(collides_with_cloud(r, kCheckTolerance)) << frame;
}

INSTANTIATE_TEST_SUITE_P(Real, MosdFrame,
                         testing::Values(44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 57, 59, 60, 61, 62,
                                         63, 64),
                         [](const testing::TestParamInfo<int>& info) {
                           return "test" + std::to_string(info.param);
                         });

}  // namespace
}  // namespace gopla_testing
