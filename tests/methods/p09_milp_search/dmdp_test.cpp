// The reachable DMDP of p09 Sec. III-B: sizes against the note's table, actions and topological order.
#include "methods/p09_milp_search/dmdp.h"

#include <gtest/gtest.h>

#include "tests/methods/p09_milp_search/p09_test_problems.h"

namespace perceptbench::p09 {
namespace {

struct DmdpSize {
  int n, m, states, binaries;
};

// p09 note Sec. 2.7 (states without the final one; (s, a) binaries).
constexpr DmdpSize kNoteTable[] = {{6, 1, 193, 679},    {6, 2, 385, 2317},   {6, 3, 577, 4915},
                                   {6, 4, 769, 8473},   {6, 5, 961, 12991},  {7, 1, 449, 1800},
                                   {7, 2, 897, 6287},   {7, 3, 1345, 13462}, {7, 4, 1793, 23325},
                                   {7, 5, 2241, 35876}};

TEST(P09DmdpTest, SizesEqualTheNotesTable) {
  for (const DmdpSize& row : kNoteTable) {
    Result<Dmdp> dmdp = BuildDmdp(testing::RandomSearchProblem(7, row.n, row.m));
    ASSERT_TRUE(dmdp.ok()) << dmdp.status().message();
    EXPECT_EQ(dmdp->num_states, row.states) << "n = " << row.n << ", m = " << row.m;
    EXPECT_EQ(dmdp->num_actions(), row.binaries) << "n = " << row.n << ", m = " << row.m;
  }
}

TEST(P09DmdpTest, ActionsAddOneUnidentifiedObjectAndGoForwardInOrder) {
  const SearchProblem problem = testing::RandomSearchProblem(3, 4, 2);
  Result<Dmdp> dmdp = BuildDmdp(problem);
  ASSERT_TRUE(dmdp.ok());
  for (const DmdpAction& a : dmdp->actions) {
    if (a.viewpoint < 0) {
      EXPECT_EQ(a.to, dmdp->final_state());
      EXPECT_EQ(a.reward, 0.0);
      EXPECT_DOUBLE_EQ(a.cost, -problem.Travel(dmdp->location[a.from], 0));
      continue;
    }
    const int object = problem.viewpoint_object[a.viewpoint];
    EXPECT_FALSE(dmdp->identified[a.from] & (1u << object));
    EXPECT_EQ(dmdp->identified[a.to], dmdp->identified[a.from] | (1u << object));
    EXPECT_EQ(dmdp->location[a.to], 1 + a.viewpoint);
    EXPECT_GT(a.to, a.from);  // topological order
    EXPECT_EQ(a.reward, 1.0);
    EXPECT_DOUBLE_EQ(a.cost, -(problem.Travel(dmdp->location[a.from], 1 + a.viewpoint) + problem.recognition_s));
  }
}

TEST(P09DmdpTest, RejectsBadProblems) {
  SearchProblem problem = testing::RandomSearchProblem(3, 3, 1);
  problem.viewpoint_object[0] = 5;
  EXPECT_FALSE(BuildDmdp(problem).ok());
  EXPECT_FALSE(BuildDmdp(testing::RandomSearchProblem(3, kMaxDmdpObjects + 1, 1)).ok());
  problem = testing::RandomSearchProblem(3, 3, 1);
  problem.travel_s.pop_back();
  EXPECT_NE(BuildDmdp(problem).status().message().find("travel_s"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::p09
