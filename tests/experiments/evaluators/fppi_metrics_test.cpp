#include "experiments/evaluators/fppi_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace perceptbench::evaluators {
namespace {

GroundTruthBox Truth(int image, const std::string& label, double x, double y, bool ignore = false) {
  return {image, label, {x, y, x + 10, y + 10}, ignore};
}
DetectionBox Det(int image, const std::string& label, double x, double y, double score) {
  return {image, label, {x, y, x + 10, y + 10}, score};
}

TEST(FppiCurvesTest, HandComputedCurveOverThreeImages) {
  // Class "a": two boxes (images 0 and 1). Detections by score: 0.9 hits image 0; 0.8 is a duplicate there;
  // 0.7 is off every box (IoU 0 < 0.5); 0.6 hits image 1; 0.6 (tie, later) on image 2 without a box.
  const std::vector<GroundTruthBox> truth = {Truth(0, "a", 0, 0), Truth(1, "a", 50, 50), Truth(2, "b", 0, 0)};
  const std::vector<DetectionBox> dets = {Det(0, "a", 1, 0, 0.9), Det(0, "a", 0, 1, 0.8), Det(1, "a", 0, 0, 0.7),
                                          Det(1, "a", 50, 50, 0.6), Det(2, "a", 0, 0, 0.6)};
  const auto curves = FppiCurves(truth, dets, 3).value();
  ASSERT_EQ(curves.size(), 2u);
  const ClassFppiCurve& a = curves[0];
  EXPECT_EQ(a.label, "a");
  EXPECT_EQ(a.num_positive, 2u);
  // (+inf: 0, 0) (0.9: 1 TP) (0.8: +1 FP) (0.7: +1 FP) (0.6: +1 TP +1 FP, one point for the tie).
  ASSERT_EQ(a.points.size(), 5u);
  const std::vector<size_t> tp = {0, 1, 1, 1, 2}, fp = {0, 0, 1, 2, 3};
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].true_positives, tp[i]) << i;
    EXPECT_EQ(a.points[i].false_positives, fp[i]) << i;
    EXPECT_DOUBLE_EQ(a.points[i].detection_rate, tp[i] / 2.0) << i;
    EXPECT_DOUBLE_EQ(a.points[i].fppi, fp[i] / 3.0) << i;
  }
  EXPECT_TRUE(std::isinf(a.points[0].score_threshold));
  EXPECT_DOUBLE_EQ(a.points[4].score_threshold, 0.6);
  EXPECT_DOUBLE_EQ(DetectionRateAtFppi(a, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(DetectionRateAtFppi(a, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(DetectionRateAtFppi(a, 0.5), 0.5);
  // Class "b": one box, no detection.
  EXPECT_EQ(curves[1].points.size(), 1u);
  EXPECT_DOUBLE_EQ(DetectionRateAtFppi(curves[1], 10.0), 0.0);
}

TEST(FppiCurvesTest, IgnoredBoxesAndBadInput) {
  const std::vector<GroundTruthBox> truth = {Truth(0, "a", 0, 0, /*ignore=*/true)};
  const auto curves = FppiCurves(truth, {Det(0, "a", 0, 0, 1.0)}, 1).value();
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_EQ(curves[0].points.back().false_positives, 0u);  // on an ignored box: neither
  EXPECT_TRUE(std::isnan(curves[0].points.back().detection_rate));
  EXPECT_TRUE(std::isnan(DetectionRateAtFppi(curves[0], 1.0)));
  EXPECT_FALSE(FppiCurves(truth, {}, 0).ok());
  EXPECT_FALSE(FppiCurves({Truth(3, "a", 0, 0)}, {}, 2).ok());
  EXPECT_FALSE(FppiCurves({}, {Det(-1, "a", 0, 0, 1.0)}, 2).ok());
  EXPECT_FALSE(FppiCurves({}, {}, 2, 0.0).ok());
}

TEST(ClutterShareTest, ClutterShareOnKnownMask) {
  // 10 x 10 image: the target mask is the square [2, 5] x [2, 5]; edges: the square's outline just outside it
  // (row 1 and row 6, columns 2-5: 8 pixels, within 1 px of the mask) and a clutter line at column 9 (10 pixels).
  Image<uint8_t> edges(10, 10, 1, 0), target(10, 10, 1, 0);
  for (int v = 2; v <= 5; ++v) {
    for (int u = 2; u <= 5; ++u) target.at(u, v) = 1;
  }
  for (int u = 2; u <= 5; ++u) edges.at(u, 1) = edges.at(u, 6) = 255;
  for (int v = 0; v < 10; ++v) edges.at(9, v) = 255;
  EXPECT_DOUBLE_EQ(ClutterShare(edges, target, 1).value(), 10.0 / 18.0);
  // Without the boundary allowance the outline (outside the mask) is clutter too.
  EXPECT_DOUBLE_EQ(ClutterShare(edges, target, 0).value(), 1.0);
  // A 4 px allowance reaches column 9 from column 5 for rows 0..9 within 4 rows of the mask (rows 0-9 all are).
  EXPECT_DOUBLE_EQ(ClutterShare(edges, target, 4).value(), 0.0);
  EXPECT_TRUE(std::isnan(ClutterShare(Image<uint8_t>(10, 10, 1, 0), target).value()));
  EXPECT_FALSE(ClutterShare(Image<uint8_t>(9, 10, 1, 0), target).ok());
  EXPECT_FALSE(ClutterShare(Image<uint8_t>(10, 10, 3, 0), target).ok());
}

}  // namespace
}  // namespace perceptbench::evaluators
