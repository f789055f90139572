// The p04 timing protocols (experiments/families/p04_edgelets/p04_timing.h): a timed search stopped at its first
// correct detection on a drawn shape, the libraries around a target, the clip's camera circle, Fig. 8's read-off of the
// frame rate at 50 % recall, the ratio of mean times with its interval, and the rows' text columns.
#include "experiments/families/p04_edgelets/p04_timing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tests/methods/p04_edgelets/p04_drawing.h"

namespace perceptbench::experiments::p04 {
namespace {

using p04_drawing::P04Drawing;
using p04_drawing::P04ShapeBox;
using p04_drawing::P04Similarity;
using ::perceptbench::p04::EdgeletDetector;
using ::perceptbench::p04::EdgeletDetectorParams;
using ::perceptbench::p04::ViewBox;

const P04Similarity kP04TimingWarp{0.5, 1.0, 210, 40};

std::unique_ptr<EdgeletDetector> P04TimingDetector() {
  EdgeletDetectorParams p;
  p.view_box = ViewBox::kForeground;  // the drawn view is not cropped to the shape
  auto detector = std::make_unique<EdgeletDetector>(p);
  EXPECT_TRUE(detector->Train({{P04Drawing("shape/view", 200, 160, {}, {}), "shape"}}).ok());
  return detector;
}

TEST(P04Timing, StopsAtTheFirstCorrectDetectionAndTimesIt) {
  const std::unique_ptr<EdgeletDetector> trained = P04TimingDetector();
  const EdgeletDetector& detector = *trained;
  const Sample scene = P04Drawing("scene", 400, 300, kP04TimingWarp, {{20, 200, 70, 50}, {300, 220, 60, 30}});
  const std::vector<TruthBox> truth = {{"shape", P04ShapeBox(kP04TimingWarp)}};
  TimedSearchSettings stop;
  stop.stop_at_first_correct = true;
  const Result<TimedSearch> first = RunTimedSearch(detector, scene, truth, stop, 11);
  ASSERT_TRUE(first.ok()) << first.status().message();
  ASSERT_GE(first->first_correct, 0);
  EXPECT_EQ(first->first_correct + 1,
            int(first->matches.size()));  // nothing after the stop
  EXPECT_TRUE(first->stats.stopped);
  const ScoredMatch& m = first->matches.back();
  EXPECT_EQ(m.truth, 0);
  EXPECT_EQ(m.pairs_tried, first->stats.pairs_tried);
  EXPECT_GT(m.search_ms, 0.0);
  EXPECT_LE(m.search_ms, first->search_ms);
  EXPECT_GT(first->edgelets, 0);
  EXPECT_GT(first->edgelets_ms, 0.0);
  // Without the stop, the same search goes on; its first correct match is the one the stopped search ended at.
  const Result<TimedSearch> whole = RunTimedSearch(detector, scene, truth, TimedSearchSettings{}, 11);
  ASSERT_TRUE(whole.ok());
  ASSERT_EQ(whole->first_correct, first->first_correct);
  EXPECT_EQ(whole->matches[size_t(whole->first_correct)].pairs_tried, m.pairs_tried);
  EXPECT_GE(whole->stats.pairs_tried, first->stats.pairs_tried);
  // A wrong label is never correct.
  const Result<TimedSearch> other = RunTimedSearch(detector, scene, {{"other", P04ShapeBox(kP04TimingWarp)}}, stop, 11);
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(other->first_correct, -1);
  for (const ScoredMatch& x : other->matches) EXPECT_EQ(x.truth, -1);
}

TEST(P04Timing, LibrariesHoldTheTargetFirstThenTheOthersInOrder) {
  const std::vector<std::string> objects = {"a", "b", "c", "d"};
  EXPECT_EQ(LibraryObjects(objects, "c", 1), (std::vector<std::string>{"c"}));
  EXPECT_EQ(LibraryObjects(objects, "c", 3), (std::vector<std::string>{"c", "a", "b"}));
  EXPECT_EQ(LibraryObjects(objects, "a", 4), (std::vector<std::string>{"a", "b", "c", "d"}));
}

TEST(P04Timing, ClipCirclesThePivotAtTheCamerasHeight) {
  Pose cam = Pose::Identity();
  cam.translation() = Eigen::Vector3d(1.0, 0.0, 1.3);
  const Eigen::Vector3d pivot(0.2, 0.0, 0.75);
  const std::vector<Pose> poses = ClipCameraPoses(cam, pivot, 5, 90.0);
  ASSERT_EQ(poses.size(), 5u);
  EXPECT_NEAR(poses[2].translation().x(), 1.0,
              1e-12);  // the middle frame is camera 0
  for (const Pose& p : poses) {
    EXPECT_NEAR(p.translation().z(), 1.3, 1e-12);
    EXPECT_NEAR((p.translation() - pivot).head<2>().norm(), 0.8, 1e-12);
  }
  // -45 and +45 degrees about the pivot at the ends.
  EXPECT_NEAR(poses[0].translation().y(), -0.8 * std::sin(M_PI / 4), 1e-12);
  EXPECT_NEAR(poses[4].translation().y(), 0.8 * std::sin(M_PI / 4), 1e-12);
  EXPECT_TRUE(ClipCameraPoses(cam, pivot, 1, 90.0)[0].translation().isApprox(cam.translation()));
}

TEST(P04Timing, FrameRateAtRecallInterpolatesTheDownwardCrossing) {
  const std::vector<double> rates = {1, 5, 9, 13};
  EXPECT_DOUBLE_EQ(*FrameRateAtRecall(rates, {0.9, 0.7, 0.3, 0.1}, 0.5),
                   7.0);  // halfway from 0.7 to 0.3
  EXPECT_DOUBLE_EQ(*FrameRateAtRecall(rates, {0.9, 0.8, 0.7, 0.6}, 0.5), 13.0);
  EXPECT_FALSE(FrameRateAtRecall(rates, {0.4, 0.3, 0.2, 0.1}, 0.5).has_value());
}

TEST(P04Timing, RatioOfMeansHasALogSymmetricInterval) {
  const auto r = RatioOfMeans(20, 4, 100, 10, 2, 100);
  ASSERT_TRUE(r.has_value());
  EXPECT_DOUBLE_EQ(r->ratio, 2.0);
  // se of the log ratio: sqrt(0.2^2 / 100 + 0.2^2 / 100) = 0.02 sqrt(2).
  EXPECT_NEAR(r->high, 2.0 * std::exp(1.96 * 0.02 * std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(r->low * r->high, 4.0, 1e-12);
  EXPECT_FALSE(RatioOfMeans(20, 4, 1, 10, 2, 100).has_value());
  EXPECT_FALSE(RatioOfMeans(20, 4, 10, 0, 2, 100).has_value());
}

TEST(P04Timing, TextColumnsRoundTrip) {
  const std::string truth = EncodeTruth({{"plier", {}}, {"wood", {}}}, {false, true});
  EXPECT_EQ(truth, "plier 0;wood 1");
  const auto t = DecodeTruth(truth);
  ASSERT_TRUE(t.ok());
  ASSERT_EQ(t->size(), 2u);
  EXPECT_TRUE((*t)[1].ignored);
  const std::vector<ScoredMatch> matches = {{"wood", std::nullopt, -1, 12, 3.25}, {"plier", std::nullopt, 0, 40, 7.5}};
  const auto m = DecodeMatches(EncodeMatches(matches));
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m->size(), 2u);
  EXPECT_EQ((*m)[1].label, "plier");
  EXPECT_EQ((*m)[1].truth, 0);
  EXPECT_EQ((*m)[1].pairs_tried, 40);
  EXPECT_EQ((*m)[0].search_ms,
            0.0);  // times are in the rows' match_ms.<i> columns
  EXPECT_EQ(MatchTimeKey(7), "match_ms.007");
  EXPECT_FALSE(DecodeMatches("wood x").ok());
  EXPECT_TRUE(DecodeMatches("")->empty());
}

}  // namespace
}  // namespace perceptbench::experiments::p04
