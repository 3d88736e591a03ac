// The sparse wall slot list: a slot for each element within reach of a wall
// (its radius plus twice its clump's margin), in wall order; a slot that may
// hold history (live) is kept however far its element has gone, and keeps its
// contents; a slot known to be zero and out of reach is dropped.
#include "kernels/wall_slot_list.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace regolith::test {
namespace {

struct Column {
  std::vector<Vec3> position;
  std::vector<double> radius;
  std::vector<ClumpId> owner;
  std::vector<double> margin;
  WallSlotInput input() const { return {position, radius, owner, margin}; }
};

// Elements on a line up the z axis, radius 1, one clump each with margin 0.25:
// within reach of the floor z = 0 while z < 1.5.
Column column(const std::vector<double>& heights) {
  Column c;
  for (double z : heights) {
    c.owner.push_back(static_cast<ClumpId>(c.position.size()));
    c.position.emplace_back(0.0, 0.0, z);
    c.radius.push_back(1.0);
    c.margin.push_back(0.25);
  }
  return c;
}

std::vector<Wall> floor_and_roof() {
  return {plane_wall("floor", Vec3::Zero(), Vec3::UnitZ()), plane_wall("roof", Vec3(0.0, 0.0, 10.0), -Vec3::UnitZ())};
}

TEST(WallSlotList, HoldsOnlyElementsWithinReachInWallOrder) {
  const Executor exec(2);
  const Column c = column({1.2, 1.6, 5.0, 9.0, 0.9});
  WallSlotList slots;
  build_wall_slot_list(exec, floor_and_roof(), c.input(), WallSlotList{}, slots);
  ASSERT_EQ(slots.start.size(), 6u);
  const std::vector<std::uint32_t> start{0, 1, 1, 1, 2, 3};
  const std::vector<std::uint32_t> wall{0, 1, 0};
  EXPECT_EQ(slots.start, start);
  EXPECT_EQ(slots.wall, wall);
  for (std::size_t k = 0; k < slots.size(); ++k) {
    EXPECT_EQ(slots.live[k], 0) << "a new slot is known zero";
    EXPECT_EQ(slots.tangential_spring[k], Vec3::Zero());
  }
}

TEST(WallSlotList, KeepsLiveSlotsAndTheirHistoryAndDropsZeroOnesOutOfReach) {
  const Executor exec(1);
  Column c = column({1.0, 1.0, 9.5});
  const std::vector<Wall> walls = floor_and_roof();
  WallSlotList before;
  before.keeps_rolling_torque = true;
  build_wall_slot_list(exec, walls, c.input(), WallSlotList{}, before);
  ASSERT_EQ(before.size(), 3u);
  // Element 0 touched the floor and holds history; element 1 did not.
  before.live = {1, 0, 1};
  before.tangential_spring[0] = Vec3(1.0, 2.0, 0.0);
  before.rolling_torque[0] = Vec3(0.0, 3.0, 0.0);
  before.force[0] = Vec3(0.0, 0.0, 4.0);
  // All three move out of the floor's and the roof's reach.
  c.position = {Vec3(0.0, 0.0, 5.0), Vec3(0.0, 0.0, 5.0), Vec3(0.0, 0.0, 5.0)};
  WallSlotList after;
  after.keeps_rolling_torque = true;
  build_wall_slot_list(exec, walls, c.input(), before, after);
  const std::vector<std::uint32_t> start{0, 1, 1, 2};
  EXPECT_EQ(after.start, start);
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after.wall[0], 0u);
  EXPECT_EQ(after.live[0], 1);
  EXPECT_EQ(after.tangential_spring[0], Vec3(1.0, 2.0, 0.0));
  EXPECT_EQ(after.rolling_torque[0], Vec3(0.0, 3.0, 0.0));
  EXPECT_EQ(after.force[0], Vec3(0.0, 0.0, 4.0));
  EXPECT_EQ(after.wall[1], 1u) << "element 2's live roof slot is kept";

  // Without a rolling-torque column the list holds none.
  WallSlotList plain;
  plain.keeps_rolling_torque = false;
  build_wall_slot_list(exec, walls, c.input(), before, plain);
  EXPECT_TRUE(plain.rolling_torque.empty());
  EXPECT_EQ(plain.tangential_spring[0], Vec3(1.0, 2.0, 0.0));
}

// More walls than the 32 a per-element bit mask could mark: an element near
// all of them gets a slot for each, in order.
TEST(WallSlotList, HandlesManyWalls) {
  const Executor exec(2);
  const Column c = column({0.5});
  std::vector<Wall> walls;
  for (int w = 0; w < 40; ++w) walls.push_back(plane_wall("floor", Vec3(0.0, 0.0, -0.01 * w), Vec3::UnitZ()));
  WallSlotList slots;
  build_wall_slot_list(exec, walls, c.input(), WallSlotList{}, slots);
  ASSERT_EQ(slots.size(), 40u);
  for (std::uint32_t w = 0; w < 40; ++w) EXPECT_EQ(slots.wall[w], w);
}

}  // namespace
}  // namespace regolith::test
