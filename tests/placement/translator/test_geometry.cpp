// The geometric rules: best free side, between, the outermost member, the work object.
#include <gtest/gtest.h>

#include "free_side.hpp"
#include "handedness.hpp"
#include "plan_builder.hpp"

namespace gopla::plugins::rule_based {
namespace {

Detection box(int id, const std::string& cls, double x, double y, double sx, double sy) {
  Detection d;
  d.id = id;
  d.class_name = cls;
  d.center = {x, y, 0.05};
  d.size = {sx, sy, 0.1};
  return d;
}

const std::vector<Relation> kPreference{Relation::Right, Relation::Left, Relation::Front, Relation::Behind};

TEST(FreeSide, RoomOnEachSide) {
  Detections s;
  s.support_min = {-0.5, -0.4};
  s.support_max = {0.5, 0.4};
  s.items = {box(1, "mug", 0, 0, 0.1, 0.1), box(2, "book", 0.25, 0, 0.1, 0.2),
             box(3, "bottle", -0.15, 0, 0.05, 0.05)};
  const auto rooms = side_rooms(s, s.items[0], {0.1, 0.1});
  EXPECT_NEAR(rooms[0].room, 0.075, 1e-9);  // left: the bottle's edge at -0.125, the mug's at -0.05
  EXPECT_NEAR(rooms[1].room, 0.15, 1e-9);   // right: the book at 0.2
  EXPECT_NEAR(rooms[2].room, 0.35, 1e-9);   // front: the support's edge at -0.4
  EXPECT_NEAR(rooms[3].room, 0.35, 1e-9);
  // Front and behind tie: the preference order decides, front before behind.
  EXPECT_EQ(best_side(rooms, kPreference).side, Relation::Front);
}

TEST(FreeSide, CorridorIgnoresObjectsBesideItAndStackedOnes) {
  Detections s;  // no support extent: only objects limit, capped at 1 m
  s.items = {box(1, "book", 0, 0, 0.2, 0.3), box(2, "mug", 0.3, 0.4, 0.1, 0.1),
             box(3, "pen", 0.02, 0.0, 0.01, 0.15)};
  const auto rooms = side_rooms(s, s.items[0], {0.1, 0.1});
  for (const auto& r : rooms) EXPECT_DOUBLE_EQ(r.room, kRoomCap) << to_string(r.side);
  EXPECT_EQ(best_side(rooms, kPreference).side, Relation::Right);
  // A wide object meets the mug in the corridor behind.
  const auto wide = side_rooms(s, s.items[0], {0.7, 0.7});
  EXPECT_NEAR(wide[3].room, 0.2, 1e-9);
}

TEST(FreeSide, RotatedFootprints) {
  Detections s;
  Detection a = box(1, "keyboard", 0, 0, 0.4, 0.1);
  a.yaw = M_PI / 2;  // now 0.1 wide in x, 0.4 deep in y
  s.items = {a, box(2, "mug", 0.2, 0, 0.1, 0.1)};
  const auto rooms = side_rooms(s, s.items[0], {0.1, 0.1});
  EXPECT_NEAR(rooms[1].room, 0.1, 1e-9);
  EXPECT_NEAR(rooms[3].room, kRoomCap, 1e-9);
}

TEST(Between, RelationsPointAtEachOther) {
  const auto [a, b] = between_plans(box(1, "laptop", -0.3, 0, 0.3, 0.2), box(2, "lamp", 0.3, 0.05, 0.1, 0.1));
  EXPECT_EQ(a.anchor_id, 1);
  EXPECT_EQ(a.relation, Relation::Right);
  EXPECT_EQ(b.anchor_id, 2);
  EXPECT_EQ(b.relation, Relation::Left);
  const auto [c, d] = between_plans(box(1, "mug", 0, 0, 0.1, 0.1), box(2, "bowl", 0.3, 0.3, 0.1, 0.1));
  EXPECT_EQ(c.relation, Relation::RightBehind);
  EXPECT_EQ(d.relation, Relation::LeftFront);
}

TEST(Groups, OutermostMemberAlongTheRelation) {
  const Detection a = box(1, "mug", -0.2, 0, 0.1, 0.1), b = box(2, "mug", 0.2, 0.1, 0.1, 0.1);
  const std::vector<const Detection*> both{&a, &b};
  EXPECT_EQ(extreme_member(both, Relation::Left, {0, 0})->id, 1);
  EXPECT_EQ(extreme_member(both, Relation::Behind, {0, 0})->id, 2);
  EXPECT_EQ(extreme_member(both, Relation::On, {-0.15, 0})->id, 1);
}

}  // namespace
}  // namespace gopla::plugins::rule_based
