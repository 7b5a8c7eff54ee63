// Rendered layouts with known answers: every relation, on, between, a crowded
// desk, an object too big for the table, an anchor that is not there.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "e2e_support.hpp"

namespace gopla_testing {
namespace {

// A red box in the middle of a table, a bottle and a book out of the way.
const char* kSparse = R"(
support: { size: [1.0, 0.8] }
objects:
  - { id: 2, class: box, position: [0.0, 0.05], size: [0.12, 0.12, 0.10], colour: red }
  - { id: 3, class: bottle, position: [0.38, 0.28] }
  - { id: 4, class: book, position: [-0.38, 0.27], colour: blue }
)";

const RenderedScene& sparse() {
  static const RenderedScene scene = render_scene("sparse", kSparse);
  return scene;
}

struct RelationCase {
  const char* phrase;
  gopla::Relation relation;
};

class EveryRelation : public testing::TestWithParam<RelationCase> {};

TEST_P(EveryRelation, PlacesTheMugInTheRelationsSectorWithoutCollision) {
  const RelationCase c = GetParam();
  const gopla::PlaceResult r =
      place(sparse().dir, "mug", std::string("put the mug ") + c.phrase + " the red box");
  ASSERT_TRUE(r.placed()) << r.status_text() << ": " << r.note;
  ASSERT_NE(r.plans, nullptr);
  ASSERT_EQ(r.plans->items.size(), 1u);
  EXPECT_EQ(r.plans->items[0].anchor_id, 2);
  EXPECT_EQ(r.plans->items[0].relation, c.relation);
  // The paper's accuracy criterion: within +-45 degrees of the relation's direction.
  EXPECT_LT(direction_error_degrees(r, 2, c.relation), 45.0)
      << "pose " << r.pose().pose.x << ", " << r.pose().pose.y;
  EXPECT_GT(clearance_to_layout(r, sparse()), 0.0);
  EXPECT_FALSE(collides_with_cloud(r));
  EXPECT_NEAR(r.pose().z, 0.0, 1e-9);
  EXPECT_TRUE(r.placement->unsatisfied.empty()) << r.placement->unsatisfied.front();
}

INSTANTIATE_TEST_SUITE_P(
    Offline, EveryRelation,
    testing::Values(RelationCase{"to the left of", gopla::Relation::Left},
                    RelationCase{"to the right of", gopla::Relation::Right},
                    RelationCase{"in front of", gopla::Relation::Front},
                    RelationCase{"behind", gopla::Relation::Behind},
                    RelationCase{"in front of and to the left of", gopla::Relation::LeftFront},
                    RelationCase{"in front of and to the right of", gopla::Relation::RightFront},
                    RelationCase{"behind and to the left of", gopla::Relation::LeftBehind},
                    RelationCase{"behind and to the right of", gopla::Relation::RightBehind}),
    [](const testing::TestParamInfo<RelationCase>& info) {
      std::string name(gopla::to_string(info.param.relation));
      for (char& ch : name) ch = ch == '-' ? '_' : ch;
      return name;
    });

TEST(Offline, OnPutsTheMugOnTopOfTheBook) {
  const RenderedScene scene = render_scene("on", R"(
support: { size: [1.0, 0.8] }
objects:
  - { id: 2, class: book, position: [0.0, 0.05], size: [0.30, 0.24, 0.05], colour: blue }
  - { id: 3, class: bottle, position: [0.35, 0.25] }
)");
  const gopla::PlaceResult r = place(scene.dir, "mug", "put the mug on the book");
  ASSERT_TRUE(r.placed()) << r.status_text() << ": " << r.note;
  ASSERT_EQ(r.plans->items.size(), 1u);
  EXPECT_EQ(r.plans->items[0].relation, gopla::Relation::On);
  const gopla::Detection* book = r.detections->find(2);
  ASSERT_NE(book, nullptr);
  EXPECT_NEAR(r.pose().z, book->center.z() + book->size.z() / 2, 0.01);  // on its top
  EXPECT_LT(std::hypot(r.pose().pose.x - book->center.x(), r.pose().pose.y - book->center.y()), 0.1);
  EXPECT_FALSE(collides_with_cloud(r));
}

TEST(Offline, BetweenPutsTheMugBetweenTheTwoAnchors) {
  const RenderedScene scene = render_scene("between", R"(
support: { size: [1.0, 0.8] }
objects:
  - { id: 2, class: bottle, position: [-0.25, 0.05], colour: green }
  - { id: 3, class: can, position: [0.25, 0.05], colour: red }
)");
  const gopla::PlaceResult r = place(scene.dir, "mug", "place the mug between the bottle and the can");
  ASSERT_TRUE(r.placed()) << r.status_text() << ": " << r.note;
  ASSERT_EQ(r.plans->items.size(), 2u);
  const gopla::Detection* a = r.detections->find(2);
  const gopla::Detection* b = r.detections->find(3);
  const Eigen::Vector2d ab = b->center.head<2>() - a->center.head<2>();
  const Eigen::Vector2d ap = Eigen::Vector2d(r.pose().pose.x, r.pose().pose.y) - a->center.head<2>();
  const double along = ap.dot(ab) / ab.squaredNorm();
  const double across = std::abs(ab.x() * ap.y() - ab.y() * ap.x()) / ab.norm();
  EXPECT_GT(along, 0.25);
  EXPECT_LT(along, 0.75);
  EXPECT_LT(across, 0.08);
  EXPECT_GT(clearance_to_layout(r, scene), 0.0);
}

TEST(Offline, CrowdedDeskStillFindsAFreeSpotInFrontOfTheBowl) {
  const RenderedScene scene = render_scene("crowded", R"(
support: { size: [1.2, 0.8] }
objects:
  - { id: 2,  class: monitor,  position: [0.00, 0.28] }
  - { id: 3,  class: keyboard, position: [0.00, -0.02] }
  - { id: 4,  class: mouse,    position: [0.28, -0.03], yaw: 0.1 }
  - { id: 5,  class: mug,      position: [0.40, 0.12], yaw: 0.5, colour: red }
  - { id: 6,  class: book,     position: [-0.42, 0.20], yaw: 0.3, colour: blue }
  - { id: 7,  class: book,     position: [-0.44, -0.12], yaw: -0.2, colour: green }
  - { id: 8,  class: phone,    position: [-0.22, -0.22] }
  - { id: 9,  class: bottle,   position: [0.48, -0.20], colour: green }
  - { id: 10, class: bowl,     position: [0.25, 0.28], colour: white }
  - { id: 11, class: pen,      position: [0.16, -0.25], yaw: 0.4 }
  - { id: 12, class: lamp,     position: [-0.30, 0.30] }
  - { id: 13, class: can,      position: [-0.15, 0.12], colour: red }
  # The obvious spot, straight in front of the bowl, is taken by a box.
  - { id: 14, class: box,      position: [0.25, 0.12], size: [0.10, 0.10, 0.08], colour: yellow }
)");
  const gopla::PlaceResult r = place(scene.dir, "mug", "put the mug in front of the bowl");
  ASSERT_TRUE(r.placed()) << r.status_text() << ": " << r.note;
  EXPECT_GT(clearance_to_layout(r, scene), 0.0);
  EXPECT_FALSE(collides_with_cloud(r));
  EXPECT_LT(direction_error_degrees(r, 10, gopla::Relation::Front), 45.0);
}

TEST(Offline, AnObjectLargerThanTheTableIsInfeasible) {
  const RenderedScene scene = render_scene("too-big", R"(
support: { size: [0.25, 0.25] }
objects:
  - { id: 2, class: can, position: [0.0, 0.0] }
camera: { eye: [0, -0.45, 0.45] }
)");
  const gopla::PlaceResult r = place(scene.dir, "laptop", "put the laptop next to the can");
  EXPECT_FALSE(r.placed());
  EXPECT_EQ(r.reason, "object_too_large") << r.note;
  EXPECT_NE(r.to_json().dump().find("object_too_large"), std::string::npos);
}

TEST(Offline, AnAnchorThatIsNotInTheSceneIsReportedWithTheObjectsThatAre) {
  const gopla::PlaceResult r = place(sparse().dir, "mug", "put the mug next to the teapot");
  EXPECT_FALSE(r.placed());
  EXPECT_EQ(r.reason, "anchor_not_found");
  EXPECT_NE(r.note.find("bottle"), std::string::npos) << r.note;  // lists what is there
  ASSERT_NE(r.detections, nullptr);  // the stages before the translator still report
}

// Two boxes 0.6 m apart: left of the left one and right of the right one
// cannot both hold.
const RenderedScene& apart() {
  static const RenderedScene scene = render_scene("apart", R"(
support: { size: [1.2, 0.8] }
objects:
  - { id: 2, class: box, position: [-0.3, 0.05], size: [0.12, 0.12, 0.10], colour: red }
  - { id: 3, class: box, position: [0.3, 0.05], size: [0.12, 0.12, 0.10], colour: blue }
)");
  return scene;
}

TEST(Offline, PlansThatCannotAllHoldAreNamedOrAnsweredUnsatisfiable) {
  const std::string instruction = "put the mug to the left of the red box and to the right of the blue box";
  const gopla::PlaceResult best_effort = place(apart().dir, "mug", instruction);
  ASSERT_EQ(best_effort.plans->items.size(), 2u);
  ASSERT_TRUE(best_effort.placed()) << best_effort.status_text();
  ASSERT_FALSE(best_effort.placement->unsatisfied.empty());
  const std::string missed = best_effort.placement->unsatisfied.front();
  EXPECT_TRUE(missed.rfind("left box #2: ", 0) == 0 || missed.rfind("right box #3: ", 0) == 0) << missed;
  EXPECT_EQ(best_effort.to_json()["unsatisfied"].size(), best_effort.placement->unsatisfied.size());

  gopla::PlacerOptions options;
  options.plugin_paths = {GOPLA_PLUGIN_DIR};
  options.overrides = {{"plan.on_unsatisfiable=infeasible", 1}};
  gopla::Placer strict(fs::path(GOPLA_SOURCE_DIR) / "pipelines/gopla-offline.yaml", options);
  gopla::Request request;
  request.scene = apart().dir;
  request.object = "mug";
  request.instruction = instruction;
  const gopla::PlaceResult r = strict.place(request);
  EXPECT_FALSE(r.placed());
  EXPECT_EQ(r.reason, "unsatisfiable");
  EXPECT_NE(r.note.find("no pose found where every plan holds"), std::string::npos) << r.note;
  // The best partial pose is still there, the same one best effort returns.
  ASSERT_TRUE(r.placement->chosen.has_value());
  EXPECT_TRUE(r.placement->chosen->T_camera_object.isApprox(best_effort.pose().T_camera_object, 1e-9));
  EXPECT_TRUE(r.to_json().contains("pose"));

  // A request every plan of which holds is placed as before.
  const gopla::PlaceResult fine = strict.place([&] {
    gopla::Request ok = request;
    ok.instruction = "put the mug to the right of the red box";
    return ok;
  }());
  EXPECT_TRUE(fine.placed()) << fine.status_text() << ": " << fine.note;
}

TEST(Offline, TheSameRequestGivesTheSamePose) {
  const gopla::PlaceResult a = place(sparse().dir, "mug", "put the mug to the left of the red box");
  const gopla::PlaceResult b = place(sparse().dir, "mug", "put the mug to the left of the red box");
  ASSERT_TRUE(a.placed() && b.placed());
  EXPECT_DOUBLE_EQ(a.pose().pose.x, b.pose().pose.x);
  EXPECT_DOUBLE_EQ(a.pose().pose.yaw, b.pose().pose.yaw);
}

}  // namespace
}  // namespace gopla_testing
