#include "methods/p01_cvfh/histogram_metric.h"

#include <gtest/gtest.h>

namespace perceptbench::p01 {
namespace {

TEST(P01HistogramDistanceTest, MatchesAHandComputedValue) {
  // min: 1 + 2 + 1 = 4, max: 2 + 2 + 3 = 7 -> 1 - (1 + 4) / (1 + 7) = 0.375.
  EXPECT_DOUBLE_EQ(P01HistogramDistance({1, 2, 3}, {2, 2, 1}), 0.375);
  // Symmetric.
  EXPECT_DOUBLE_EQ(P01HistogramDistance({2, 2, 1}, {1, 2, 3}), 0.375);
  // Disjoint support: min 0, max 3 + 1 = 4 -> 1 - 1 / 5.
  EXPECT_DOUBLE_EQ(P01HistogramDistance({0, 0}, {3, 1}), 0.8);
  // Counts (not normalised): 10 vs 5 in one bin -> 1 - 6 / 11.
  EXPECT_DOUBLE_EQ(P01HistogramDistance({10}, {5}), 1.0 - 6.0 / 11.0);
}

TEST(P01HistogramDistanceTest, IsZeroForEqualHistogramsIncludingEmptyOnes) {
  EXPECT_DOUBLE_EQ(P01HistogramDistance({4, 0, 7.5f}, {4, 0, 7.5f}), 0.0);
  EXPECT_DOUBLE_EQ(P01HistogramDistance({0, 0, 0}, {0, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(P01HistogramDistance({}, {}), 0.0);
}

TEST(P01HistogramDistanceTest, AnOutlierBinWeighsByItsShareOfTheMass) {
  // The paper's argument against L1 / L2: one missing part (a bin of 10 of 100 points) moves the
  // distance by about its share of the mass, not by its squared size.
  std::vector<float> full(10, 10.0f);
  std::vector<float> occluded = full;
  occluded[3] = 0.0f;
  EXPECT_NEAR(P01HistogramDistance(full, occluded), 10.0 / 101.0, 1e-12);
}

}  // namespace
}  // namespace perceptbench::p01
