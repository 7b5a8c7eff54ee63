// The exact check's preference for support the camera saw (seen_share): a
// pose in the shadow of a tall box, where the camera saw no table and a low
// object could hide, yields to a free pose in the open, unless the
// preference is off; and the chosen pose reports its share.
#include <gtest/gtest.h>

#include "gopla/placement/object_source.hpp"
#include "gopla/placement/pose_validation.hpp"
#include "stage_fixture.hpp"

namespace gopla::placement {
namespace {

// A box 0.35 m tall at the front of the table, the camera low in front of
// it: the table behind the box is in its shadow.
const test::TableScene& box_with_a_shadow() {
  static const auto scene = test::render_table_scene(
      "box-with-a-shadow",
      "support: { size: [1.2, 0.8] }\n"
      "camera: { eye: [0.0, -0.9, 0.5], target: [0.0, 0.0, 0.0] }\n"
      "objects:\n"
      "  - { id: 2, class: box, position: [0.0, -0.1], yaw: 0.0, size: [0.3, 0.06, 0.35], colour: red }\n",
      "phone");
  return *scene;
}

TEST(SeenSupport, TheShadowOfABoxIsNotSeenTheOpenTableIs) {
  const test::TableScene& scene = box_with_a_shadow();
  const auto model = object_model_for(scene.request);
  const PoseValidator validator(*scene.detections.scene, *model, scene.detections, nullptr);
  const Eigen::Vector2d hidden = scene.support_xy(0.0, 0.12), open = scene.support_xy(0.4, -0.1);
  EXPECT_LT(validator.seen_share({hidden.x(), hidden.y(), 0.0}), 0.25);
  EXPECT_GT(validator.seen_share({open.x(), open.y(), 0.0}), 0.95);
}

TEST(SeenSupport, TheCheckPrefersAFreePoseOverSeenSupport) {
  const test::TableScene& scene = box_with_a_shadow();
  const auto model = object_model_for(scene.request);
  const Eigen::Vector2d hidden = scene.support_xy(0.0, 0.12), open = scene.support_xy(0.4, -0.1);
  Placement ranked;  // the hidden pose ranked first
  ranked.candidates = {{{hidden.x(), hidden.y(), 0.0}, 1.0, {}}, {{open.x(), open.y(), 0.0}, 2.0, {}}};
  const ValidationOptions preferring;  // on by default
  ASSERT_GT(preferring.seen_share, 0.0);
  Placement seen = ranked;
  choose_first_valid(seen, *scene.detections.scene, *model, scene.detections, nullptr, preferring);
  ASSERT_TRUE(seen.feasible) << seen.reason << ": " << seen.note;
  EXPECT_EQ(seen.chosen->candidate, 1);
  EXPECT_GT(seen.chosen->seen_support, 0.95);

  ValidationOptions indifferent;
  indifferent.seen_share = 0;
  Placement first = ranked;
  choose_first_valid(first, *scene.detections.scene, *model, scene.detections, nullptr, indifferent);
  ASSERT_TRUE(first.feasible) << first.reason << ": " << first.note;
  EXPECT_EQ(first.chosen->candidate, 0);
  EXPECT_LT(first.chosen->seen_support, 0.25);  // measured whether preferred or not
}

}  // namespace
}  // namespace gopla::placement
