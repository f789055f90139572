// experiments/evaluators/detection_metrics.h on hand-computed cases: VOC all-point AP with a duplicate,
// a difficult box and a miss; COCO AP over IoU 0.50:0.95 with 101 recall points; a case where VOC's
// "best box, even if taken" and COCO's "best box not yet taken" differ.
#include "experiments/evaluators/detection_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perceptbench::evaluators {
namespace {

// Class "cup": image 0 holds G1 [0,0,10,10] and G2 [20,20,30,30]; image 1 holds G3 [0,0,10,10] and
// the difficult / ignored G4 [50,50,60,60]. Detections:
//   D1 img 0 [0,0,10,10]   0.9  IoU(G1) = 1
//   D2 img 0 [1,0,11,10]   0.8  IoU(G1) = 90 / 110 = 0.818 (G1 taken: a duplicate)
//   D3 img 1 [50,50,60,60] 0.7  IoU(G4) = 1 (ignored box)
//   D4 img 1 [0,0,10,20]   0.6  IoU(G3) = 100 / 200 = 0.5 (a hit at 0.5 only)
//   D5 img 0 [40,40,50,50] 0.5  no overlap
// Class "box": one box in image 1, no detection. Class "ghost": one detection, no box.
std::vector<GroundTruthBox> DetectionTruth() {
  return {{0, "cup", {0, 0, 10, 10}, false},
          {0, "cup", {20, 20, 30, 30}, false},
          {1, "cup", {0, 0, 10, 10}, false},
          {1, "cup", {50, 50, 60, 60}, true},
          {1, "box", {0, 0, 5, 5}, false}};
}
std::vector<DetectionBox> DetectionGuesses() {
  return {{0, "cup", {0, 0, 10, 10}, 0.9},   {0, "cup", {1, 0, 11, 10}, 0.8},    {1, "cup", {50, 50, 60, 60}, 0.7},
          {1, "cup", {0, 0, 10, 20}, 0.6},   {0, "cup", {40, 40, 50, 50}, 0.5}, {2, "ghost", {0, 0, 1, 1}, 0.4}};
}

TEST(DetectionMetricsTest, IntersectionOverUnion) {
  EXPECT_NEAR(IntersectionOverUnion({0, 0, 10, 10}, {1, 0, 11, 10}), 90.0 / 110.0, 1e-12);
  EXPECT_NEAR(IntersectionOverUnion({0, 0, 10, 20}, {0, 0, 10, 10}), 0.5, 1e-12);
  EXPECT_EQ(IntersectionOverUnion({0, 0, 10, 10}, {10, 0, 20, 10}), 0.0);  // touching edges
  EXPECT_EQ(IntersectionOverUnion({3, 3, 3, 3}, {3, 3, 3, 3}), 0.0);      // empty union
}

TEST(DetectionMetricsTest, InclusivePixelBoxesCountTheirPixels) {
  const Box2d a = FromInclusivePixels(0, 0, 9, 9);   // 100 pixels
  const Box2d b = FromInclusivePixels(5, 0, 14, 9);  // 100 pixels, 50 shared
  EXPECT_DOUBLE_EQ(IntersectionOverUnion(a, b), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(IntersectionOverUnion(a, FromInclusivePixels(10, 10, 12, 12)), 0.0);
  const Box2d empty = FromInclusivePixels(0, 0, -1, -1);
  EXPECT_DOUBLE_EQ((empty.x_max - empty.x_min) * (empty.y_max - empty.y_min), 0.0);
  EXPECT_DOUBLE_EQ(IntersectionOverUnion(empty, empty), 0.0);
  EXPECT_DOUBLE_EQ(IntersectionOverUnion(empty, a), 0.0);
}

TEST(DetectionMetricsTest, VocAllPointApOfHandCase) {
  const DetectionSummary summary = VocAveragePrecision(DetectionTruth(), DetectionGuesses()).value();
  ASSERT_EQ(summary.per_class.size(), 3u);  // box, cup, ghost (sorted)
  const ClassAveragePrecision& cup = summary.per_class[1];
  ASSERT_EQ(cup.label, "cup");
  EXPECT_EQ(cup.num_positive, 3u);  // G4 is difficult
  // D1 TP, D2 FP (duplicate), D3 neither (difficult), D4 TP (IoU 0.5 >= 0.5), D5 FP; npos 3:
  // precision 1, 1/2, 1/2, 2/3, 1/2; recall 1/3, 1/3, 1/3, 2/3, 2/3.
  const std::vector<double> precision{1.0, 0.5, 0.5, 2.0 / 3.0, 0.5};
  const std::vector<double> recall{1.0 / 3, 1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3};
  ASSERT_EQ(cup.precision.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(cup.precision[i], precision[i], 1e-12) << i;
    EXPECT_NEAR(cup.recall[i], recall[i], 1e-12) << i;
  }
  // Envelope over mrec = [0, 1/3, 1/3, 1/3, 2/3, 2/3, 1]: 1 up to recall 1/3, 2/3 up to 2/3, 0 after:
  // AP = 1/3 x 1 + 1/3 x 2/3 + 1/3 x 0 = 0.555556.
  EXPECT_NEAR(cup.average_precision, 0.555556, 1e-6);
  EXPECT_EQ(summary.per_class[0].label, "box");
  EXPECT_EQ(summary.per_class[0].average_precision, 0.0);  // a box never detected
  EXPECT_TRUE(summary.per_class[2].undefined);             // ghost: no box
  EXPECT_TRUE(std::isnan(summary.per_class[2].average_precision));
  EXPECT_NEAR(summary.mean_ap, (0.555556 + 0.0) / 2, 1e-6);  // ghost left out
  // At IoU 0.6 D4 misses: TP, FP, -, FP, FP: envelope 1 up to recall 1/3, AP = 1/3.
  EXPECT_NEAR(VocAveragePrecision(DetectionTruth(), DetectionGuesses(), 0.6).value().per_class[1].average_precision,
              1.0 / 3.0, 1e-12);
}

TEST(DetectionMetricsTest, CocoApOfHandCase) {
  const CocoSummary summary = CocoAveragePrecision(DetectionTruth(), DetectionGuesses()).value();
  // cup at t = 0.50: by score D1 TP, D2 FP, D3 ignored (matched to the ignored G4), D4 TP, D5 FP;
  // npig 3: recall 1/3 1/3 1/3 2/3 2/3, precision 1 .5 .5 .667 .5 -> envelope 1 .667 .667 .667 .5.
  // Recall thresholds 0..0.33 (34 of them) take 1, 0.34..0.66 (33) take 2/3, 0.67..1 none:
  // AP50 = (34 + 33 x 2/3) / 101 = 56 / 101 = 0.554455.
  // cup at t >= 0.55: D4 misses (IoU 0.5): recall stays 1/3, 34 thresholds take 1: AP = 34 / 101.
  // cup mean over 10 thresholds = (56 + 9 x 34) / 1010 = 362 / 1010 = 0.358416; box: 0; ghost: none.
  ASSERT_EQ(summary.per_class.size(), 3u);
  EXPECT_EQ(summary.per_class[1].first, "cup");
  EXPECT_NEAR(summary.per_class[1].second, 362.0 / 1010.0, 1e-12);
  EXPECT_EQ(summary.per_class[0].second, 0.0);
  EXPECT_TRUE(std::isnan(summary.per_class[2].second));
  EXPECT_NEAR(summary.ap, 362.0 / 1010.0 / 2, 1e-12);  // 0.179208
  EXPECT_NEAR(summary.ap50, 56.0 / 101.0 / 2, 1e-12);  // 0.277228
  EXPECT_NEAR(summary.ap75, 34.0 / 101.0 / 2, 1e-12);  // 0.168317
  // max_detections 1 per image and class: image 0 keeps D1 (TP), image 1 keeps D3 (ignored): at every
  // threshold recall 1/3 with precision 1: AP = 34 / 101.
  EXPECT_NEAR(CocoAveragePrecision(DetectionTruth(), DetectionGuesses(), 1).value().per_class[1].second, 34.0 / 101.0,
              1e-12);
}

// Two overlapping boxes G5 [0,0,10,10], G6 [0,5,10,15]; E1 [0,0,10,10] 0.9 takes G5; E2 [0,2,10,12] 0.8
// has IoU(G5) = 80 / 120 = 0.667 and IoU(G6) = 70 / 130 = 0.538.
TEST(DetectionMetricsTest, VocAndCocoDifferOnATakenBestBox) {
  const std::vector<GroundTruthBox> truth{{0, "pen", {0, 0, 10, 10}, false}, {0, "pen", {0, 5, 10, 15}, false}};
  const std::vector<DetectionBox> guesses{{0, "pen", {0, 0, 10, 10}, 0.9}, {0, "pen", {0, 2, 10, 12}, 0.8}};
  // VOC: E2's best box G5 is taken: a duplicate. Precision 1, 1/2 at recall 1/2: AP = 0.5.
  EXPECT_NEAR(VocAveragePrecision(truth, guesses).value().mean_ap, 0.5, 1e-12);
  // COCO at 0.50: E2 takes G6 (0.538 >= 0.5): recall 1 at precision 1, AP50 = 1. At t >= 0.55 E2 misses:
  // recall 1/2, thresholds 0..0.5 (51) take 1: AP = 51 / 101. Mean = (101 + 9 x 51) / 1010 = 560 / 1010.
  const CocoSummary coco = CocoAveragePrecision(truth, guesses).value();
  EXPECT_NEAR(coco.ap50, 1.0, 1e-12);
  EXPECT_NEAR(coco.ap75, 51.0 / 101.0, 1e-12);
  EXPECT_NEAR(coco.ap, 560.0 / 1010.0, 1e-12);
}

TEST(DetectionMetricsTest, BadInputIsAnError) {
  EXPECT_FALSE(VocAveragePrecision({{0, "a", {5, 0, 4, 1}, false}}, {}).ok());
  EXPECT_FALSE(VocAveragePrecision({}, {{0, "a", {0, 0, 1, 1}, NAN}}).ok());
  EXPECT_FALSE(VocAveragePrecision({}, {}, 0.0).ok());
  EXPECT_FALSE(CocoAveragePrecision({}, {}, 0).ok());
  EXPECT_TRUE(std::isnan(CocoAveragePrecision({}, {}).value().ap));
}

}  // namespace
}  // namespace perceptbench::evaluators
