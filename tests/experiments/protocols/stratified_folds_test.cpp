#include "experiments/protocols/stratified_folds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace perceptbench::experiments {
namespace {

// p03's field segments (its Sec. V-A counts, 374 in all), in the order of the counts.
std::vector<std::string> P03Labels() {
  const std::vector<std::pair<std::string, int>> counts = {{"car", 134},  {"pedestrian", 47}, {"tree", 51},
                                                           {"building", 13}, {"trunk", 32},   {"pole", 50},
                                                           {"traffic_sign", 47}};
  std::vector<std::string> labels;
  for (const auto& [label, n] : counts) labels.insert(labels.end(), n, label);
  return labels;
}

TEST(StratifiedFoldsTest, AreStratifiedBalancedAndSeeded) {
  const auto labels = P03Labels();
  const auto folds = StratifiedFolds(labels, 4, 1, "p03_folds");
  ASSERT_EQ(folds.size(), labels.size());
  std::vector<int> size(4, 0);
  std::map<std::string, std::vector<int>> per_class;
  for (size_t i = 0; i < labels.size(); ++i) {
    ASSERT_GE(folds[i], 0);
    ASSERT_LT(folds[i], 4);
    ++size[folds[i]];
    per_class[labels[i]].resize(4);
    ++per_class[labels[i]][folds[i]];
  }
  for (int n : size) EXPECT_NEAR(n, 374 / 4.0, 1.0);
  for (const auto& [label, n] : per_class) {
    const int lo = *std::min_element(n.begin(), n.end()), hi = *std::max_element(n.begin(), n.end());
    EXPECT_LE(hi - lo, 1) << label;
  }
  EXPECT_EQ(folds, StratifiedFolds(labels, 4, 1, "p03_folds"));
  EXPECT_NE(folds, StratifiedFolds(labels, 4, 2, "p03_folds"));
  EXPECT_NE(folds, StratifiedFolds(labels, 4, 1, "other_stream"));
}

// Classes are dealt in class_order, then alphabetically: with one sample per class and 3 folds the
// first three classes dealt get folds 0, 1, 2.
TEST(StratifiedFoldsTest, SplitFoldSeparatesTheTestFoldAndTrainingSizesAverage) {
  const std::vector<int> fold = {0, 1, 2, 0, 1, 0};
  const FoldSplit split = SplitFold(fold, 0);
  EXPECT_EQ(split.test, (std::vector<size_t>{0, 3, 5}));
  EXPECT_EQ(split.train, (std::vector<size_t>{1, 2, 4}));
  EXPECT_TRUE(SplitFold(fold, 3).test.empty());
  // Training sizes 3, 4, 5 for test folds 0, 1, 2.
  EXPECT_DOUBLE_EQ(MeanTrainingSize(fold, 3), 4.0);
  EXPECT_DOUBLE_EQ(MeanTrainingSize(fold, 0), 0.0);
}

TEST(StratifiedFoldsTest, ClassOrderDecidesWhoIsDealtFirst) {
  const std::vector<std::string> labels = {"a", "b", "c", "d"};
  EXPECT_EQ(StratifiedFolds(labels, 3, 7, "s"), (std::vector<int>{0, 1, 2, 0}));
  EXPECT_EQ(StratifiedFolds(labels, 3, 7, "s", {"d", "c"}), (std::vector<int>{2, 0, 1, 0}));
  EXPECT_EQ(StratifiedFolds(labels, 3, 7, "s", {"d", "absent", "d"}), (std::vector<int>{1, 2, 0, 0}));
}

TEST(StratifiedFoldsTest, FewerThanOneFoldIsAllZeros) {
  EXPECT_EQ(StratifiedFolds({"a", "b"}, 0, 1, "s"), (std::vector<int>{0, 0}));
  EXPECT_TRUE(StratifiedFolds({}, 4, 1, "s").empty());
}

}  // namespace
}  // namespace perceptbench::experiments
