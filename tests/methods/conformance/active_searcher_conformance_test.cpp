// Conformance suite of the active-search family: the same checks over every registered
// ActiveSearcher, in episodes against the row of rooms of sequence_conformance_data.h.
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "methods/api/sequence_runs.h"
#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/methods/conformance/image_conformance_data.h"
#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench {
namespace {

std::vector<std::string> SearcherNames() { return testing::BuiltinRegistries().searchers.Names(); }

void ExpectSameEpisode(const SearchEpisode& a, const SearchEpisode& b, const std::string& what) {
  EXPECT_EQ(a.claimed, b.claimed) << what;
  EXPECT_EQ(a.views, b.views) << what;
  EXPECT_EQ(a.path_length_m, b.path_length_m) << what;
  ASSERT_EQ(a.decisions.size(), b.decisions.size()) << what;
  for (size_t i = 0; i < a.decisions.size(); ++i) {
    const SearchAction &x = a.decisions[i].action, &y = b.decisions[i].action;
    EXPECT_EQ(x.kind, y.kind) << what << " decision " << i;
    EXPECT_EQ(x.room, y.room) << what << " decision " << i;
    EXPECT_EQ(x.T_world_camera.matrix(), y.T_world_camera.matrix()) << what << " decision " << i;
    EXPECT_EQ(x.position, y.position) << what << " decision " << i;
  }
}

// Four rooms; a mug in the third (id 12), a book in the first (id 10).
testing::RoomRowWorld MugWorld() {
  return testing::RoomRowWorld(4, {{"book", {3.0, 3.0, 0.8}}, {"mug", {10.5, 1.0, 0.75}}});
}

constexpr size_t kBudget = 200;  // world actions per episode

class ActiveSearcherConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<ActiveSearcher> Make() const {
    auto m = testing::BuiltinRegistries().searchers.Create(GetParam(), nlohmann::json::object());
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
};

TEST_P(ActiveSearcherConformanceTest, ReportsItsNameParamsRoundTripAndUnknownKeys) {
  testing::ExpectNameParamsRoundTripAndUnknownKeyError(testing::BuiltinRegistries().searchers, GetParam());
}

TEST_P(ActiveSearcherConformanceTest, FindsAnObjectInAReachableRoom) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  testing::RoomRowWorld world = MugWorld();
  const SearchEpisode e = RunSearchEpisode(*m, world, world.Task("mug"), kBudget);
  ASSERT_TRUE(e.begin.ok()) << e.begin.message();
  ASSERT_TRUE(e.claimed) << "views " << e.views;
  EXPECT_FALSE(e.budget_spent);
  EXPECT_LT((e.decisions.back().action.position - Eigen::Vector3d(10.5, 1.0, 0.75)).norm(), 0.5);
  EXPECT_EQ(e.observations.back().room, 12) << "the claim is made where the mug is seen";
  EXPECT_GT(e.path_length_m, 0.0);
  EXPECT_TRUE(e.summary.status.ok()) << e.summary.status.message();
}

TEST_P(ActiveSearcherConformanceTest, BadInputGivesAnErrorStatusNotACrash) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  testing::RoomRowWorld world = MugWorld();
  EXPECT_FALSE(m->Step(world.Start()).status.ok()) << "Step before Begin";
  SearchTask no_rooms = world.Task("mug");
  no_rooms.knowledge.rooms.clear();
  no_rooms.knowledge.connections.clear();
  EXPECT_FALSE(m->Begin(no_rooms).ok());
  SearchTask duplicate = world.Task("mug");
  duplicate.knowledge.rooms[1].id = duplicate.knowledge.rooms[0].id;
  EXPECT_FALSE(m->Begin(duplicate).ok());
  SearchTask dangling = world.Task("mug");
  dangling.knowledge.connections.push_back({10, 99});
  const Status s = m->Begin(dangling);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("99"), std::string::npos) << s.message();
  EXPECT_FALSE(m->Begin(world.Task("")).ok()) << "empty target";
  ASSERT_TRUE(m->Begin(world.Task("mug")).ok());
  SearchObservation elsewhere = world.Start();
  elsewhere.room = 42;
  EXPECT_FALSE(m->Step(elsewhere).status.ok()) << "an unknown room";
}

TEST_P(ActiveSearcherConformanceTest, IsDeterministicAcrossInstances) {
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  testing::RoomRowWorld wa = MugWorld(), wb = MugWorld();
  ExpectSameEpisode(RunSearchEpisode(*a, wa, wa.Task("mug"), kBudget), RunSearchEpisode(*b, wb, wb.Task("mug"), kBudget),
                    "two instances");
  ExpectSameEpisode(RunSearchEpisode(*a, wa, wa.Task("mug"), kBudget), RunSearchEpisode(*b, wb, wb.Task("mug"), kBudget),
                    "Begin again");
}

// Two episodes (different targets) stepped alternately give what each gives alone.
TEST_P(ActiveSearcherConformanceTest, InterleavedInstancesMatchSeparateRuns) {
  auto alone = Make();
  ASSERT_NE(alone, nullptr);
  testing::RoomRowWorld w1 = MugWorld(), w2 = MugWorld();
  const SearchEpisode mug_alone = RunSearchEpisode(*alone, w1, w1.Task("mug"), kBudget);
  const SearchEpisode book_alone = RunSearchEpisode(*alone, w2, w2.Task("book", 2), kBudget);
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  testing::RoomRowWorld wa = MugWorld(), wb = MugWorld();
  SearchEpisode ea, eb;
  ASSERT_TRUE(a->Begin(wa.Task("mug")).ok());
  ASSERT_TRUE(b->Begin(wb.Task("book", 2)).ok());
  SearchObservation oa = wa.Start(), ob = wb.Start();
  bool done_a = false, done_b = false;
  auto step = [](ActiveSearcher& m, SearchWorld& w, SearchObservation& o, SearchEpisode& e, bool& done) {
    if (done) return;
    e.decisions.push_back(m.Step(o));
    const SearchAction::Kind kind = e.decisions.back().action.kind;
    if (kind == SearchAction::Kind::kFound) e.claimed = true;
    done = !e.decisions.back().status.ok() || kind == SearchAction::Kind::kFound ||
           kind == SearchAction::Kind::kGiveUp || e.views >= kBudget;
    if (done) return;
    o = w.Act(e.decisions.back().action);
    ++e.views;
    e.path_length_m += o.travelled_m;
  };
  while (!done_a || !done_b) {
    step(*a, wa, oa, ea, done_a);
    step(*b, wb, ob, eb, done_b);
  }
  ExpectSameEpisode(mug_alone, ea, "mug interleaved");
  ExpectSameEpisode(book_alone, eb, "book interleaved");
}

INSTANTIATE_TEST_SUITE_P(AllSearchers, ActiveSearcherConformanceTest, ::testing::ValuesIn(SearcherNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace perceptbench
