// experiments/evaluators/retrieval_metrics.h on hand-computed rankings.
#include "experiments/evaluators/retrieval_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::evaluators {
namespace {

// Q0: a b c d, relevant {a, c}: AP = (1/1 + 2/3) / 2 = 0.833333.
// Q1: x y z, relevant {z, w} (w not returned): AP = (1/3) / 2 = 0.166667.
// Q2: p, relevant {p}: AP = 1.
std::vector<RankedQuery> RetrievalCases() {
  return {{{"a", "b", "c", "d"}, {"a", "c"}}, {{"x", "y", "z"}, {"z", "w"}}, {{"p"}, {"p"}}};
}

TEST(RetrievalMetricsTest, TopKOfHandCases) {
  const auto queries = RetrievalCases();
  EXPECT_NEAR(RetrievalTopK(queries, 1).value(), 2.0 / 3.0, 1e-12);  // Q0 (a), Q2 (p); Q1 misses
  EXPECT_NEAR(RetrievalTopK(queries, 2).value(), 2.0 / 3.0, 1e-12);  // Q1's z is 3rd
  EXPECT_NEAR(RetrievalTopK(queries, 3).value(), 1.0, 1e-12);
  EXPECT_NEAR(RetrievalTopK(queries, 10).value(), 1.0, 1e-12);  // rankings shorter than k used as is
  EXPECT_TRUE(std::isnan(RetrievalTopK({}, 1).value()));
}

TEST(RetrievalMetricsTest, AveragePrecisionOfHandCases) {
  const auto queries = RetrievalCases();
  EXPECT_NEAR(AveragePrecisionOfRanking(queries[0]).value(), 0.833333, 1e-6);
  EXPECT_NEAR(AveragePrecisionOfRanking(queries[1]).value(), 0.166667, 1e-6);
  EXPECT_NEAR(AveragePrecisionOfRanking(queries[2]).value(), 1.0, 1e-12);
  // mAP = (0.833333 + 0.166667 + 1) / 3 = 0.666667.
  EXPECT_NEAR(MeanAveragePrecision(queries).value(), 0.666667, 1e-6);
  EXPECT_NEAR(AveragePrecisionOfRanking({{"b", "a"}, {"a"}}).value(), 0.5, 1e-12);  // 1/2 at rank 2
  EXPECT_EQ(AveragePrecisionOfRanking({{}, {"a"}}).value(), 0.0);
}

TEST(RetrievalMetricsTest, BadInputIsAnError) {
  EXPECT_FALSE(RetrievalTopK(RetrievalCases(), 0).ok());
  const Status repeat = RetrievalTopK({{{"a"}, {"a"}}, {{"b", "b"}, {"b"}}}, 1).status();
  EXPECT_EQ(repeat.message(), "RetrievalTopK: query 1: the ranking holds \"b\" twice");
  EXPECT_FALSE(AveragePrecisionOfRanking({{"a"}, {}}).ok());
  EXPECT_NE(MeanAveragePrecision({{{"a"}, {"a"}}, {{"a"}, {}}}).status().message().find("query 1"),
            std::string::npos);
}

}  // namespace
}  // namespace perceptbench::evaluators
