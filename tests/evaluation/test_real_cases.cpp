// The real split's cases (data/bench/real.yaml) are well-formed and fair:
// each frame is used, and for every case some pose of its object satisfies
// all its plans and collides with nothing (the judges of docs/benchmark.md,
// searched on a 1 cm grid). Skipped where the shared data is absent.
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "gopla/evaluation/ground_truth.hpp"
#include "gopla/evaluation/splits.hpp"
#include "gopla/geometry/footprint.hpp"

namespace gopla::evaluation {
namespace {

namespace fs = std::filesystem;

// The object's footprint at (x, y, z, yaw) from its footprint at yaw about
// the origin: translated, not recomputed (the YCB scans have ~8k vertices).
geometry::Footprint moved(const geometry::Footprint& f, double x, double y, double z) {
  geometry::Footprint out = f;
  const Eigen::Vector2d d(x, y);
  for (Eigen::Vector2d& p : out.hull) p += d;
  out.center += d;
  out.lower += d;
  out.upper += d;
  out.min_z += z;
  out.max_z += z;
  return out;
}

// A pose of the object, resting on the support (or on the `on` anchor's top),
// whose plans all hold and that the judge finds plausible: PA first on the
// footprint (cheap), the full judge on at most `budget` poses.
bool fair(const BenchCase& c, const GroundTruth& truth, int budget) {
  const geometry::Footprint* first = truth.footprint(c.plans.front().anchor_id);
  if (first == nullptr) return false;
  double z = 0;
  for (const Plan& p : c.plans)
    if (p.relation == Relation::On) z = truth.footprint(p.anchor_id)->max_z;
  const Eigen::Matrix3Xd vertices = c.model->mesh.vertices.cast<double>();
  for (const double yaw : {0.0, std::numbers::pi / 2, std::numbers::pi / 4}) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const geometry::Footprint turned = geometry::footprint_of(R * vertices);
    for (double x = first->lower.x() - 0.35; x <= first->upper.x() + 0.35; x += 0.01) {
      for (double y = first->lower.y() - 0.35; y <= first->upper.y() + 0.35; y += 0.01) {
        const geometry::Footprint placed = moved(turned, x, y, z);
        bool accurate = true;
        for (const Plan& p : c.plans)
          accurate = accurate && check_plan(*truth.footprint(p.anchor_id), placed, p).holds;
        if (!accurate) continue;
        if (budget-- <= 0) return false;
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation() = Eigen::Vector3d(x, y, z);
        T.linear() = R;
        const Eigen::Matrix4d T_camera_object = (truth.T_frame_camera().inverse() * T).matrix();
        if (truth.judge(c.model->mesh, T_camera_object, c.plans).success()) return true;
      }
    }
  }
  return false;
}

TEST(RealCases, EveryFrameIsUsedAndEveryCaseIsFair) {
  const fs::path data = GOPLA_SHARED_DATA;
  if (!fs::is_directory(data / "real" / "mosd")) GTEST_SKIP() << "shared data absent: " << data;
  const std::vector<BenchCase> cases =
      read_real_cases(fs::path(GOPLA_SOURCE_DIR) / "data/bench/real.yaml", data);
  EXPECT_GE(cases.size(), 60u);
  std::set<std::string> frames;
  std::map<fs::path, std::unique_ptr<GroundTruth>> truths;
  for (const BenchCase& c : cases) {
    frames.insert(c.scene.stem().string());
    auto& truth = truths[c.scene];
    if (truth == nullptr) truth = std::make_unique<GroundTruth>(GroundTruth::for_case(c));
    for (const Plan& p : c.plans)
      EXPECT_NE(truth->footprint(p.anchor_id), nullptr) << c.id << " anchor " << p.anchor_id;
    EXPECT_TRUE(fair(c, *truth, 2000)) << c.id << ": no pose satisfies \"" << c.instruction << "\"";
  }
  EXPECT_EQ(frames.size(), 19u);
}

}  // namespace
}  // namespace gopla::evaluation
