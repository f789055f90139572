// Conformance suite of the search-planning family: the same checks over every registered
// SearchPlanner. A new planner registered in RegisterBuiltinMethods is picked up without edits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"

namespace perceptbench {
namespace {

// Four objects on a 2 x 2 grid around the start, two viewpoints each (1 m/s, t_rec = 2 s).
SearchProblem ConformanceSearchProblem() {
  SearchProblem p;
  p.num_objects = 4;
  std::vector<double> x{0.0}, y{0.0};
  const double ox[] = {3, -3, 3, -4}, oy[] = {2, 2, -3, -3};
  for (int o = 0; o < 4; ++o) {
    for (int j = 0; j < 2; ++j) {
      x.push_back(ox[o] + (j == 0 ? 0.8 : -0.8));
      y.push_back(oy[o]);
      p.viewpoint_object.push_back(o);
    }
  }
  for (size_t a = 0; a < x.size(); ++a) {
    for (size_t b = 0; b < x.size(); ++b) p.travel_s.push_back(std::hypot(x[a] - x[b], y[a] - y[b]));
  }
  p.recognition_s = 2.0;
  p.r_min = 3;
  p.t_max_s = 30.0;
  return p;
}

class SearchPlannerConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<SearchPlanner> Make(const nlohmann::json& params = nlohmann::json::object()) const {
    auto m = testing::BuiltinRegistries().search_planners.Create(GetParam(), params);
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
};

TEST_P(SearchPlannerConformanceTest, NameAndParamsRoundTrip) {
  auto planner = Make();
  ASSERT_NE(planner, nullptr);
  EXPECT_EQ(planner->Name(), GetParam());
  auto again = Make(planner->ParamsJson());
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(again->ParamsJson(), planner->ParamsJson());
  auto bad = testing::BuiltinRegistries().search_planners.Create(GetParam(), {{"no_such_key", 1}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("no_such_key"), std::string::npos) << bad.status().message();
}

TEST_P(SearchPlannerConformanceTest, PlanIsAValidRouteWithItsTimeAndIsDeterministic) {
  auto planner = Make();
  ASSERT_NE(planner, nullptr);
  const SearchProblem problem = ConformanceSearchProblem();
  const SearchPlan plan = planner->Plan(problem);
  ASSERT_TRUE(plan.status.ok()) << plan.status.message();
  ASSERT_EQ(plan.route.size(), plan.objects.size());
  std::set<int> objects;
  for (size_t i = 0; i < plan.route.size(); ++i) {
    ASSERT_GE(plan.route[i], 0);
    ASSERT_LT(plan.route[i], problem.num_viewpoints());
    EXPECT_EQ(plan.objects[i], problem.viewpoint_object[plan.route[i]]);
    objects.insert(plan.objects[i]);
  }
  EXPECT_EQ(objects.size(), plan.objects.size()) << "an object observed twice";
  EXPECT_NEAR(plan.time_s, RouteTime(problem, plan.route), 1e-9);
  EXPECT_FALSE(plan.stats.solve_status.empty());
  const SearchPlan again = planner->Plan(problem);
  EXPECT_EQ(again.route, plan.route);
  std::vector<SearchPlan> parallel(2);
  std::thread a([&] { parallel[0] = planner->Plan(problem); });
  std::thread b([&] { parallel[1] = planner->Plan(problem); });
  a.join();
  b.join();
  EXPECT_EQ(parallel[0].route, plan.route);
  EXPECT_EQ(parallel[1].route, plan.route);
}

TEST_P(SearchPlannerConformanceTest, BadProblemGivesAStatusNotACrash) {
  auto planner = Make();
  ASSERT_NE(planner, nullptr);
  SearchProblem problem = ConformanceSearchProblem();
  problem.travel_s.resize(3);
  const SearchPlan plan = planner->Plan(problem);
  EXPECT_FALSE(plan.status.ok());
  EXPECT_TRUE(plan.route.empty());
  problem = ConformanceSearchProblem();
  problem.num_objects = 0;
  EXPECT_FALSE(planner->Plan(problem).status.ok());
}

INSTANTIATE_TEST_SUITE_P(AllSearchPlanners, SearchPlannerConformanceTest,
                         ::testing::ValuesIn(testing::BuiltinRegistries().search_planners.Names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace perceptbench
