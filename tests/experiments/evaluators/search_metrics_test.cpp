#include "experiments/evaluators/search_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::evaluators {
namespace {

TEST(SearchMetricsTest, HandComputedSummary) {
  const std::vector<SearchEpisode> e = {{true, 10.0, 3, 5.0}, {true, 4.0, 1, 8.0}, {false, 20.0, 10, 6.0},
                                        {true, 6.0, 5, 6.0}};
  const SearchSummary s = SummarizeSearch(e).value();
  EXPECT_EQ(s.episodes, 4u);
  EXPECT_EQ(s.successes, 3u);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.75);
  EXPECT_NEAR(s.mean_path_length_m, 20.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.mean_views, 3.0);
  EXPECT_DOUBLE_EQ(s.median_views, 3.0);
  EXPECT_NEAR(s.spl, (5.0 / 10.0 + 1.0 + 0.0 + 1.0) / 4.0, 1e-12);
}

TEST(SearchMetricsTest, NoSuccessAndUnknownShortestPathAreNaN) {
  const SearchSummary s = SummarizeSearch({{false, 3.0, 2}, {false, 1.0, 1}}).value();
  EXPECT_DOUBLE_EQ(s.success_rate, 0.0);
  EXPECT_TRUE(std::isnan(s.mean_path_length_m));
  EXPECT_TRUE(std::isnan(s.median_views));
  EXPECT_TRUE(std::isnan(s.spl));
  EXPECT_FALSE(SummarizeSearch({}).ok());
  const Result<SearchSummary> bad = SummarizeSearch({{true, 1.0, 1}, {true, -1.0, 1}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("episode 1"), std::string::npos);
}

TEST(SearchMetricsTest, PathLengthSumsTheSegments) {
  Trajectory t(3);
  t[1].translation = {3, 4, 0};
  t[2].translation = {3, 4, 2};
  EXPECT_DOUBLE_EQ(PathLength(t), 7.0);
  EXPECT_DOUBLE_EQ(PathLength(Trajectory(1)), 0.0);
}

}  // namespace
}  // namespace perceptbench::evaluators
