// Judging poses against a synthetic layout and a real-like scene: the
// evaluation frame follows the camera's heading, anchors are the layout's
// objects, an unlabelled real point makes a right place implausible, and an
// infeasible answer counts as a failure in the rates.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "gopla/evaluation/ground_truth.hpp"
#include "gopla/evaluation/report.hpp"
#include "gopla/evaluation/splits.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::evaluation {
namespace {

geometry::Layout bowl_layout() {
  geometry::Layout layout;
  layout.support_size = {1.0, 0.8};
  geometry::LayoutObject bowl;
  bowl.id = 2;
  bowl.category = "bowl";
  bowl.position = {0.0, 0.1};
  layout.objects.push_back(bowl);
  return layout;
}

Mesh small_box() {
  Mesh m = geometry::make_box_mesh({0.06f, 0.06f, 0.06f});
  return geometry::rest_on_ground(m);
}

// T_camera_object of an object at (x, y) on the table of `truth`'s frame, resting on it.
Eigen::Matrix4d placed_at(const GroundTruth& truth, double x, double y, double z = 0) {
  Eigen::Isometry3d T_frame_object = Eigen::Isometry3d::Identity();
  T_frame_object.translation() = Eigen::Vector3d(x, y, z);
  return (truth.T_frame_camera().inverse() * T_frame_object).matrix();
}

Plan plan(int anchor, Relation r) {
  Plan p;
  p.anchor_id = anchor;
  p.relation = r;
  return p;
}

TEST(GroundTruthLayout, JudgesPlacesAroundTheLayoutsObjects) {
  const GroundTruth truth = GroundTruth::from_layout(bowl_layout());
  ASSERT_NE(truth.footprint(2), nullptr);
  EXPECT_EQ(truth.footprint(3), nullptr);
  const Mesh box = small_box();
  const Verdict left = truth.judge(box, placed_at(truth, -0.2, 0.1), {plan(2, Relation::Left)});
  EXPECT_TRUE(left.accurate);
  EXPECT_TRUE(left.plausible()) << left.plausibility.why;
  EXPECT_TRUE(left.success());
  EXPECT_NEAR(left.pose.x(), -0.2, 1e-9);
  const Verdict wrong = truth.judge(box, placed_at(truth, 0.2, 0.1), {plan(2, Relation::Left)});
  EXPECT_FALSE(wrong.accurate);
  EXPECT_TRUE(wrong.plausible());
  const Verdict inside = truth.judge(box, placed_at(truth, 0.0, 0.1), {plan(2, Relation::Front)});
  EXPECT_FALSE(inside.plausible());
  EXPECT_EQ(inside.plausibility.colliding, std::vector<int>{2});
  const Verdict missing = truth.judge(box, placed_at(truth, -0.2, 0.1), {plan(9, Relation::Left)});
  EXPECT_FALSE(missing.accurate);
  EXPECT_EQ(missing.plans.at(0).why, "anchor_missing");
}

TEST(GroundTruthLayout, TheFrameFollowsTheCamerasHeading) {
  geometry::Layout layout = bowl_layout();
  layout.camera.eye = {0.8, 0.0, 0.6};  // looking along −x
  layout.camera.target = {0.0, 0.0, 0.0};
  const GroundTruth truth = GroundTruth::from_layout(layout);
  const Eigen::Vector3d forward = truth.T_frame_camera().linear().col(2);  // the optical axis
  EXPECT_NEAR(forward.x(), 0.0, 1e-9);
  EXPECT_GT(forward.y(), 0.5);
  // The camera's image x axis (to the viewer's right) is +x of the frame.
  EXPECT_GT(truth.T_frame_camera().linear().col(0).x(), 0.99);
}

// A real-like scene: a table (instance 1) on the plane z = 0.8 m ahead of the camera, seen from above.
Scene table_scene() {
  Scene scene;
  scene.source = "synthetic-real";
  scene.support_instance = 1;
  Eigen::Isometry3d T_camera_support = Eigen::Isometry3d::Identity();
  T_camera_support.linear() << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // support z up = camera −y, support y = camera z
  T_camera_support.translation() = Eigen::Vector3d(0, 0.3, 0.8);
  scene.support.T_camera_support = T_camera_support;
  scene.support.normal = -Eigen::Vector3d::UnitY();
  scene.support.offset = 0.3;
  scene.support.inliers = 1000;
  std::vector<Eigen::Vector3d> support_pts;
  std::vector<int> ids;
  for (int i = -25; i <= 25; ++i)
    for (int j = -25; j <= 25; ++j) {
      support_pts.emplace_back(0.02 * i, 0.02 * j, 0);
      ids.push_back(1);
    }
  // Object 2: a 10 cm cube at support (0, 0.1).
  for (int i = 0; i <= 5; ++i)
    for (int j = 0; j <= 5; ++j)
      for (int k = 0; k <= 5; ++k) {
        support_pts.emplace_back(-0.05 + 0.02 * i, 0.05 + 0.02 * j, 0.02 * k);
        ids.push_back(2);
      }
  // Unlabelled clutter: a thin post at support (−0.2, 0.1).
  for (int k = 0; k < 20; ++k) {
    support_pts.emplace_back(-0.2, 0.1, 0.005 * k);
    ids.push_back(0);
  }
  scene.cloud.xyz.resize(3, Eigen::Index(support_pts.size()));
  scene.cloud.instance.resize(Eigen::Index(support_pts.size()));
  for (std::size_t i = 0; i < support_pts.size(); ++i) {
    scene.cloud.xyz.col(Eigen::Index(i)) = (T_camera_support * support_pts[i]).cast<float>();
    scene.cloud.instance(Eigen::Index(i)) = ids[i];
  }
  return scene;
}

TEST(GroundTruthScene, ARightPlaceThatHitsAnUnlabelledPointIsImplausible) {
  const GroundTruth truth = GroundTruth::from_scene(table_scene());
  ASSERT_NE(truth.footprint(2), nullptr);
  const Mesh box = small_box();
  const Verdict clear = truth.judge(box, placed_at(truth, 0.2, 0.1), {plan(2, Relation::Right)});
  EXPECT_TRUE(clear.success()) << clear.plausibility.why;
  // Left of the cube, as asked, but on the unlabelled post.
  const Verdict on_post = truth.judge(box, placed_at(truth, -0.2, 0.1), {plan(2, Relation::Left)});
  EXPECT_TRUE(on_post.accurate);
  EXPECT_FALSE(on_post.plausible());
  EXPECT_EQ(on_post.plausibility.colliding, std::vector<int>{0});
  EXPECT_FALSE(on_post.success());
}

TEST(GroundTruthScene, ASceneWithoutLabelledSupportIsRefused) {
  Scene scene = table_scene();
  scene.support_instance = 0;
  EXPECT_THROW((void)GroundTruth::from_scene(scene), InputError);
}

TEST(Rates, InfeasibleAnswersAndErrorsAreFailures) {
  std::vector<CaseOutcome> outcomes(4);
  outcomes[0].status = "placed";
  outcomes[0].verdict.accurate = true;
  outcomes[0].verdict.plausibility.plausible = true;
  outcomes[1].status = "placed";
  outcomes[1].verdict.accurate = true;
  outcomes[1].verdict.plausibility.plausible = false;
  outcomes[1].verdict.plausibility.why = "collision";
  outcomes[2].status = "no_free_space";
  outcomes[3].status = "error";
  for (auto& o : outcomes) o.split = "syn-hard";
  const Rates r = rates_of(outcomes, "syn-hard");
  EXPECT_EQ(r.cases, 4u);
  EXPECT_DOUBLE_EQ(r.pa(), 50.0);
  EXPECT_DOUBLE_EQ(r.pp(), 25.0);
  EXPECT_DOUBLE_EQ(r.sr(), 25.0);
  EXPECT_EQ(r.infeasible, 1u);
  EXPECT_EQ(r.errors, 1u);
  EXPECT_EQ(outcomes[2].failure(), "no_free_space");
  EXPECT_EQ(rates_of(outcomes, "real").cases, 0u);
  const auto reasons = failure_counts(outcomes);
  ASSERT_EQ(reasons.size(), 3u);  // collision, error, no_free_space: one each
  EXPECT_EQ(reasons[0].second, 1u);
}

TEST(Rates, WilsonIntervalsMatchTheirClosedForms) {
  // 0 of n: [0, z^2 / (n + z^2)]; n of n: its mirror; 50 of 100: 50 +- 9.617.
  const double z2 = 1.959963985 * 1.959963985;
  const Interval none = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 100 * z2 / (10 + z2), 1e-9);
  const Interval all = wilson_interval(10, 10);
  EXPECT_NEAR(all.low, 100 - none.high, 1e-9);
  EXPECT_DOUBLE_EQ(all.high, 100.0);
  const Interval half = wilson_interval(50, 100);
  EXPECT_NEAR(half.low, 40.383, 1e-3);
  EXPECT_NEAR(half.high, 59.617, 1e-3);
  const Interval empty = wilson_interval(0, 0);
  EXPECT_DOUBLE_EQ(empty.low, 0.0);
  EXPECT_DOUBLE_EQ(empty.high, 100.0);
  // The rates carry theirs: 1 success of 4.
  std::vector<CaseOutcome> outcomes(4);
  outcomes[0].status = "placed";
  outcomes[0].verdict.accurate = true;
  outcomes[0].verdict.plausibility.plausible = true;
  const Rates r = rates_of(outcomes);
  EXPECT_DOUBLE_EQ(r.sr_interval().low, wilson_interval(1, 4).low);
  EXPECT_LT(r.sr_interval().low, r.sr());
  EXPECT_GT(r.sr_interval().high, r.sr());
}

TEST(Latency, PercentilesInterpolate) {
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5}, 50), 3);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5}, 90), 4.6);
  EXPECT_DOUBLE_EQ(percentile({}, 50), 0);
}

TEST(RealCases, AMalformedCasesFileNamesItsLine) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gopla-test-real-cases";
  std::filesystem::create_directories(dir / "real" / "mosd");
  std::ofstream(dir / "real" / "mosd" / "test44.pcd") << "not read here";
  const std::filesystem::path file = dir / "cases.yaml";
  std::ofstream(file) << "gopla_bench_cases: 1\ncases:\n  - id: a\n    frame: test44\n    object: mug\n"
                         "    instruction: put it left\n    plans: [{anchor: 2, relation: sideways}]\n";
  try {
    (void)read_real_cases(file, dir);
    FAIL() << "accepted an unknown relation";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cases.yaml:7:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sideways"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "gopla_bench_cases: 1\ncases:\n  - id: a\n    frame: test99\n    object: mug\n"
                         "    instruction: x\n    plans: [{anchor: 2, relation: left}]\n";
  EXPECT_THROW((void)read_real_cases(file, dir), InputError);
  std::ofstream(file)
      << "gopla_bench_cases: 1\ncases: [ {id: a, frame: test44, object: unicorn, instruction: x, "
         "plans: [{anchor: 2, relation: left}]} ]\n";
  EXPECT_THROW((void)read_real_cases(file, dir), InputError);
  std::ofstream(file) << "gopla_bench_cases: 2\ncases: []\n";
  EXPECT_THROW((void)read_real_cases(file, dir), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gopla::evaluation
