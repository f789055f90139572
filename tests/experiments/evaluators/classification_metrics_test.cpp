#include "experiments/evaluators/classification_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace perceptbench::evaluators {
namespace {

// Fixture: 6 samples over {cat, dog, fox}; "" = the method rejected the sample.
//   truth:     cat cat cat dog dog fox
//   predicted: cat dog ""  dog dog cat
const std::vector<std::string> kLabels = {"cat", "dog", "fox"};
const std::vector<std::string> kTruth = {"cat", "cat", "cat", "dog", "dog", "fox"};
const std::vector<std::string> kPredicted = {"cat", "dog", "", "dog", "dog", "cat"};

TEST(ClassificationMetricsTest, Accuracy) {
  // Correct: samples 0, 3, 4 -> 3 / 6.
  const Result<double> acc = Accuracy(kTruth, kPredicted);
  ASSERT_TRUE(acc.ok()) << acc.status().message();
  EXPECT_DOUBLE_EQ(*acc, 0.5);
}

TEST(ClassificationMetricsTest, ConfusionMatrixRowsAreTruthAndUnknownPredictionsGoToOther) {
  const Result<ConfusionMatrix> m = MakeConfusionMatrix(kLabels, kTruth, kPredicted);
  ASSERT_TRUE(m.ok()) << m.status().message();
  ASSERT_EQ(m->other_column(), 3u);
  //            cat dog fox other
  // cat  ->     1   1   0   1
  // dog  ->     0   2   0   0
  // fox  ->     1   0   0   0
  const std::vector<std::vector<int64_t>> expected = {{1, 1, 0, 1}, {0, 2, 0, 0}, {1, 0, 0, 0}};
  EXPECT_EQ(m->counts, expected);
  EXPECT_EQ(m->total(), 6);
}

TEST(ClassificationMetricsTest, PerClassAndAveragedScoresByHand) {
  const Result<ConfusionMatrix> m = MakeConfusionMatrix(kLabels, kTruth, kPredicted);
  ASSERT_TRUE(m.ok());
  const ClassificationReport r = MakeClassificationReport(*m);
  ASSERT_EQ(r.per_class.size(), 3u);
  // cat: TP 1, column sum 1 + 1 (fox->cat) = 2 -> P = 1/2; row sum 3 (incl. rejected) -> R = 1/3;
  //      F1 = 2 TP / (2 TP + FP + FN) = 2 / (2 + 1 + 2) = 0.4.
  const ClassScores& cat = r.per_class[0];
  EXPECT_EQ(cat.label, "cat");
  EXPECT_DOUBLE_EQ(cat.precision, 0.5);
  EXPECT_DOUBLE_EQ(cat.recall, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(cat.f1, 0.4);
  EXPECT_EQ(cat.support, 3);
  EXPECT_EQ(cat.predicted_count, 2);
  // dog: TP 2, column 1 + 2 = 3 -> P = 2/3; row 2 -> R = 1; F1 = 4 / (4 + 1 + 0) = 0.8.
  const ClassScores& dog = r.per_class[1];
  EXPECT_DOUBLE_EQ(dog.precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(dog.recall, 1.0);
  EXPECT_DOUBLE_EQ(dog.f1, 0.8);
  // fox: never predicted -> precision 0/0: reported 0 with the flag (sklearn zero_division=0);
  //      R = 0 / 1 = 0 (defined); F1 = 0 / (0 + 0 + 1) = 0 (defined).
  const ClassScores& fox = r.per_class[2];
  EXPECT_DOUBLE_EQ(fox.precision, 0.0);
  EXPECT_TRUE(fox.precision_undefined);
  EXPECT_DOUBLE_EQ(fox.recall, 0.0);
  EXPECT_FALSE(fox.recall_undefined);
  EXPECT_DOUBLE_EQ(fox.f1, 0.0);
  EXPECT_FALSE(fox.f1_undefined);
  // Macro: P = (1/2 + 2/3 + 0) / 3 = 7/18; R = (1/3 + 1 + 0) / 3 = 4/9; F1 = (0.4 + 0.8 + 0) / 3 = 0.4.
  EXPECT_DOUBLE_EQ(r.macro.precision, 7.0 / 18.0);
  EXPECT_DOUBLE_EQ(r.macro.recall, 4.0 / 9.0);
  EXPECT_DOUBLE_EQ(r.macro.f1, 0.4);
  EXPECT_FALSE(r.macro.undefined);
  // Weighted by support 3, 2, 1 (of 6): P = (3/2 + 4/3) / 6 = 17/36; R = (1 + 2) / 6 = 1/2;
  // F1 = (1.2 + 1.6) / 6 = 7/15.
  EXPECT_NEAR(r.weighted.precision, 17.0 / 36.0, 1e-15);
  EXPECT_NEAR(r.weighted.recall, 0.5, 1e-15);
  EXPECT_NEAR(r.weighted.f1, 7.0 / 15.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.accuracy, 0.5);
}

TEST(ClassificationMetricsTest, ClassWithoutSamplesIsFlaggedAndEntersMacroAsZero) {
  const std::vector<std::string> labels = {"cat", "dog", "fox", "emu"};
  const Result<ConfusionMatrix> m = MakeConfusionMatrix(labels, kTruth, kPredicted);
  ASSERT_TRUE(m.ok());
  const ClassificationReport r = MakeClassificationReport(*m);
  const ClassScores& emu = r.per_class[3];
  EXPECT_EQ(emu.support, 0);
  EXPECT_TRUE(emu.precision_undefined);
  EXPECT_TRUE(emu.recall_undefined);
  EXPECT_TRUE(emu.f1_undefined);
  EXPECT_DOUBLE_EQ(emu.f1, 0.0);
  // Macro now divides by 4: F1 = (0.4 + 0.8) / 4 = 0.3; the weighted average is unchanged (weight 0).
  EXPECT_DOUBLE_EQ(r.macro.f1, 0.3);
  EXPECT_NEAR(r.weighted.f1, 7.0 / 15.0, 1e-15);
}

TEST(ClassificationMetricsTest, TopKAccuracy) {
  // truth a b c d; rankings (best first): {a b c} {c b a} {a b c} {x}.
  // k=1: only sample 0 -> 1/4; k=2: samples 0, 1 -> 2/4; k=3: 0, 1, 2 -> 3/4; k=10: still 3/4
  // (rankings shorter than k are used as they are).
  const std::vector<std::string> truth = {"a", "b", "c", "d"};
  const std::vector<std::vector<std::string>> ranked = {{"a", "b", "c"}, {"c", "b", "a"}, {"a", "b", "c"}, {"x"}};
  EXPECT_DOUBLE_EQ(*TopKAccuracy(truth, ranked, 1), 0.25);
  EXPECT_DOUBLE_EQ(*TopKAccuracy(truth, ranked, 2), 0.5);
  EXPECT_DOUBLE_EQ(*TopKAccuracy(truth, ranked, 3), 0.75);
  EXPECT_DOUBLE_EQ(*TopKAccuracy(truth, ranked, 10), 0.75);
  // k = 1 agrees with Accuracy on the first entries.
  EXPECT_DOUBLE_EQ(*TopKAccuracy(truth, ranked, 1), *Accuracy(truth, {"a", "c", "a", "x"}));
}

TEST(ClassificationMetricsTest, BadAndDegenerateInput) {
  EXPECT_FALSE(Accuracy({"a"}, {"a", "b"}).ok());
  EXPECT_TRUE(std::isnan(*Accuracy({}, {})));
  EXPECT_TRUE(std::isnan(*TopKAccuracy({}, {}, 1)));
  EXPECT_FALSE(TopKAccuracy({"a"}, {{"a"}}, 0).ok());
  EXPECT_FALSE(TopKAccuracy({"a"}, {}, 1).ok());

  const Result<ConfusionMatrix> dup = MakeConfusionMatrix({"a", "a"}, {"a"}, {"a"});
  ASSERT_FALSE(dup.ok());
  EXPECT_NE(dup.status().message().find("duplicate label 'a'"), std::string::npos);
  const Result<ConfusionMatrix> unknown = MakeConfusionMatrix({"a"}, {"a", "zebra"}, {"a", "a"});
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("'zebra'"), std::string::npos);
  EXPECT_FALSE(MakeConfusionMatrix({"a"}, {"a"}, {}).ok());

  // Zero samples: an all-zero matrix; every score flagged, accuracy NaN, weighted average undefined.
  const Result<ConfusionMatrix> empty = MakeConfusionMatrix({"a", "b"}, {}, {});
  ASSERT_TRUE(empty.ok());
  const ClassificationReport r = MakeClassificationReport(*empty);
  EXPECT_TRUE(std::isnan(r.accuracy));
  EXPECT_TRUE(r.weighted.undefined);
  EXPECT_FALSE(r.macro.undefined);
  EXPECT_TRUE(r.per_class[0].f1_undefined);
  // No labels at all: the macro average is undefined too.
  const ClassificationReport none = MakeClassificationReport(*MakeConfusionMatrix({}, {}, {}));
  EXPECT_TRUE(none.macro.undefined);
  EXPECT_TRUE(none.per_class.empty());
}

TEST(FoldStatsTest, MeanPopulationStdAndPooled) {
  // Fold 0: 2/2 right, fold 1: 1/4 right -> mean 0.625, population std 0.375, pooled 3/6.
  const std::vector<int> fold = {0, 0, 1, 1, 1, 1};
  const std::vector<std::string> truth = {"a", "b", "a", "a", "b", "b"};
  const std::vector<std::string> pred = {"a", "b", "a", "b", "a", ""};
  const auto s = ComputeFoldStats(fold, truth, pred, 2);
  ASSERT_EQ(s.per_fold.size(), 2u);
  EXPECT_DOUBLE_EQ(s.per_fold[0], 1.0);
  EXPECT_DOUBLE_EQ(s.per_fold[1], 0.25);
  EXPECT_DOUBLE_EQ(s.mean, 0.625);
  EXPECT_DOUBLE_EQ(s.std, 0.375);
  EXPECT_DOUBLE_EQ(s.pooled, 0.5);
}

TEST(MergedAccuracyTest, ReproducesP03TableI) {
  // p03 Table I (global PCA, field-trained): rows truth, columns inferred. The paper: accuracy 0.68,
  // 0.86 with trunk, pole and traffic sign merged (256/374 and 322/374).
  const std::vector<std::string> c = {"car", "pedestrian", "tree", "building", "trunk", "pole", "traffic_sign"};
  const int m[7][7] = {{126, 4, 1, 2, 1, 0, 0}, {3, 38, 0, 1, 0, 0, 5}, {11, 0, 34, 4, 0, 2, 0}, {4, 2, 7, 0, 0, 0, 0},
                       {1, 0, 1, 0, 10, 7, 13}, {0, 0, 0, 0, 12, 28, 10}, {0, 3, 0, 0, 9, 15, 20}};
  std::vector<std::string> truth, pred;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      truth.insert(truth.end(), m[i][j], c[i]);
      pred.insert(pred.end(), m[i][j], c[j]);
    }
  }
  ASSERT_EQ(truth.size(), 374u);
  EXPECT_NEAR(ComputeFoldStats(std::vector<int>(374, 0), truth, pred, 1).pooled, 256.0 / 374, 1e-12);
  EXPECT_NEAR(MergedAccuracy(truth, pred, {"trunk", "pole", "traffic_sign"}), 322.0 / 374, 1e-12);
  EXPECT_NEAR(MergedAccuracy(truth, pred, {}), 256.0 / 374, 1e-12);
}

}  // namespace
}  // namespace perceptbench::evaluators
