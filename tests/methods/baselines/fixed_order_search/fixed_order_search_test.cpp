// fixed_order_search in the row of rooms of sequence_conformance_data.h.
#include "methods/baselines/fixed_order_search/fixed_order_search.h"

#include <gtest/gtest.h>

#include <vector>

#include "methods/api/sequence_runs.h"
#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench {
namespace {

// The room id of every view the searcher asked for, in order.
std::vector<int> ViewedRooms(const SearchEpisode& e) {
  std::vector<int> rooms;
  for (const auto& d : e.decisions) {
    if (d.action.kind == SearchAction::Kind::kView) rooms.push_back(d.action.room);
  }
  return rooms;
}

std::vector<int> Repeat(const std::vector<int>& rooms, int times) {
  std::vector<int> out;
  for (int r : rooms) out.insert(out.end(), times, r);
  return out;
}

// The mug is in room 12, seen from its centre at the 7th heading (308.6 degrees): 7 views each of
// rooms 10 (the start) and 11, then 7 of room 12, and "found" where the mug is.
TEST(FixedOrderSearchTest, FindsTheObjectInTheRoomItIsIn) {
  testing::RoomRowWorld world(4, {{"mug", {10.5, 1.0, 0.75}}});
  FixedOrderSearch searcher{FixedOrderSearchParams()};
  const SearchEpisode e = RunSearchEpisode(searcher, world, world.Task("mug"), 100);
  ASSERT_TRUE(e.claimed);
  EXPECT_EQ(ViewedRooms(e), Repeat({10, 11, 12}, 7));
  EXPECT_EQ(e.views, 21u);
  EXPECT_EQ(e.observations.back().room, 12);
  EXPECT_EQ(e.decisions.back().action.position, Eigen::Vector3d(10.5, 1.0, 0.75));
  // Camera 1.2 m above the floor at each room's centre.
  EXPECT_NEAR(e.observations.back().T_world_camera.translation().z(), 1.2, 1e-12);
  EXPECT_NEAR(e.observations.back().T_world_camera.translation().x(), 10.0, 1e-12);
}

TEST(FixedOrderSearchTest, GivesUpAfterEveryRoomWhenTheObjectIsAbsent) {
  testing::RoomRowWorld world(4, {{"book", {3.0, 3.0, 0.8}}});
  FixedOrderSearch searcher{FixedOrderSearchParams()};
  const SearchEpisode e = RunSearchEpisode(searcher, world, world.Task("mug"), 100);
  EXPECT_FALSE(e.claimed);
  EXPECT_FALSE(e.budget_spent);
  EXPECT_EQ(e.decisions.back().action.kind, SearchAction::Kind::kGiveUp);
  EXPECT_EQ(ViewedRooms(e), Repeat({10, 11, 12, 13}, 7));
}

TEST(FixedOrderSearchTest, StartsInTheRoomItIsInThenAscendingIds) {
  testing::RoomRowWorld world(4, {});
  FixedOrderSearch searcher{FixedOrderSearchParams()};
  ASSERT_TRUE(searcher.Begin(world.Task("mug")).ok());
  SearchObservation start;
  start.room = 12;
  std::vector<int> rooms;
  for (SearchDecision d = searcher.Step(start); d.action.kind == SearchAction::Kind::kView; d = searcher.Step({})) {
    rooms.push_back(d.action.room);
  }
  EXPECT_EQ(rooms, Repeat({12, 10, 11, 13}, 7));
}

TEST(FixedOrderSearchTest, StopsWhenTheBudgetIsSpent) {
  testing::RoomRowWorld world(4, {{"mug", {10.5, 1.0, 0.75}}});
  FixedOrderSearch searcher{FixedOrderSearchParams()};
  const SearchEpisode e = RunSearchEpisode(searcher, world, world.Task("mug"), 10);
  EXPECT_FALSE(e.claimed);
  EXPECT_TRUE(e.budget_spent);
  EXPECT_EQ(e.views, 10u);
}

}  // namespace
}  // namespace perceptbench
