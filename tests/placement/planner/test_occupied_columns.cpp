// OccupiedColumns: the space under observed points is taken, within the
// reach of a point and no further; and the exact check with
// occupied_columns rejects a pose under an observed top that the point
// distances alone accept.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "gopla/kernel/error.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/placement/occupied_columns.hpp"
#include "gopla/placement/pose_validation.hpp"
#include "stage_fixture.hpp"

namespace gopla::placement {
namespace {

// The top of a 0.2 x 0.2 m box 5 cm high, seen from above: points at z = 0.05 only.
Eigen::Matrix3Xf box_top() {
  Eigen::Matrix3Xf points(3, 41 * 41);
  for (int i = 0; i < 41; ++i)
    for (int j = 0; j < 41; ++j) points.col(i * 41 + j) << -0.1F + 0.005F * i, -0.1F + 0.005F * j, 0.05F;
  return points;
}

TEST(OccupiedColumns, UnderAnObservedTopIsTakenBesideItIsNot) {
  const OccupiedColumns columns(box_top(), 0.003, 0.003);
  EXPECT_NEAR(columns.height_at(0.0, 0.0), 0.05, 1e-6);
  EXPECT_NEAR(columns.height_at(0.101, 0.0), 0.05, 1e-6);  // within reach of the edge
  EXPECT_EQ(columns.height_at(0.12, 0.0), -std::numeric_limits<float>::infinity());
  // A thin object inside the box's volume, 3 cm below its top: 3 cm from every observed point.
  Eigen::Matrix3Xd inside(3, 1);
  inside << 0.0, 0.0, 0.02;
  EXPECT_TRUE(columns.collides(inside, 0.0));
  Eigen::Matrix3Xd above(3, 1);
  above << 0.0, 0.0, 0.06;
  EXPECT_FALSE(columns.collides(above, 0.0));
  EXPECT_TRUE(columns.collides(above, 0.02));  // the tolerance lifts the columns
  Eigen::Matrix3Xd beside(3, 1);
  beside << 0.15, 0.0, 0.0;
  EXPECT_FALSE(columns.collides(beside, 0.0));
  Eigen::Matrix3Xd nowhere(3, 1);
  nowhere << std::nan(""), 0.0, 0.0;
  EXPECT_TRUE(columns.collides(nowhere, 0.0));
}

TEST(OccupiedColumns, EmptyAndBadInput) {
  const OccupiedColumns none(Eigen::Matrix3Xf(3, 0), 0.003, 0.003);
  Eigen::Matrix3Xd p(3, 1);
  p << 0.0, 0.0, 0.0;
  EXPECT_FALSE(none.collides(p, 0.01));
  EXPECT_THROW(OccupiedColumns(box_top(), 0.003, 0.0), InputError);
  Eigen::Matrix3Xf bad = box_top();
  bad(2, 7) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(OccupiedColumns(bad, 0.003, 0.003), InputError);
  // A room-sized cloud stays a bounded map (a coarser cell), not gigabytes.
  Eigen::Matrix3Xf room(3, 2);
  room << -50.0F, 50.0F, -50.0F, 50.0F, 1.0F, 1.0F;
  const OccupiedColumns coarse(room, 0.003, 0.003);
  EXPECT_NEAR(coarse.height_at(50.0, 50.0), 1.0, 1e-6);
}

TEST(OccupiedColumns, TheExactCheckRejectsAPhoneInsideTheBook) {
  // The single book, 5 cm high, placing a phone (about 1 cm thick): at the
  // book's centre every point of the phone is some 4 cm from the observed
  // cover, free by the distances; under the cover it is inside the book.
  static const auto scene =
      test::render_table_scene("phone-and-book",
                               "support: { size: [1.2, 0.8] }\n"
                               "objects:\n"
                               "  - { id: 2, class: book, position: [0.0, 0.05], yaw: 0.0, "
                               "size: [0.15, 0.25, 0.05], colour: blue }\n",
                               "phone");
  const auto model = object_model_for(scene->request);
  ASSERT_LT(model->size().z(), 0.02);
  const Eigen::Vector2d in_book = scene->support_xy(0.0, 0.05), beside = scene->support_xy(0.3, 0.05);
  Placement ranked;
  ranked.candidates = {{{in_book.x(), in_book.y(), 0.0}, 1.0, {}}, {{beside.x(), beside.y(), 0.0}, 2.0, {}}};
  ValidationOptions points_only;
  points_only.occupied_columns = false;
  points_only.seen_share = 0;  // the table under the book is unseen: that preference is test_seen_support's
  Placement distances = ranked;
  choose_first_valid(distances, *scene->detections.scene, *model, scene->detections, nullptr, points_only);
  ASSERT_TRUE(distances.feasible);
  EXPECT_EQ(distances.chosen->candidate, 0);  // what occupied_columns is for
  ValidationOptions columns;                  // on by default
  ASSERT_TRUE(columns.occupied_columns);
  columns.seen_share = 0;
  Placement solid = ranked;
  choose_first_valid(solid, *scene->detections.scene, *model, scene->detections, nullptr, columns);
  ASSERT_TRUE(solid.feasible) << solid.reason << ": " << solid.note;
  EXPECT_EQ(solid.chosen->candidate, 1);
}

}  // namespace
}  // namespace gopla::placement
