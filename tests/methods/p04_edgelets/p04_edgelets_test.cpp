// p04_edgelets: the search's early stop, seeded determinism, detection of a drawn shape after a known
// similarity, and params checks (methods/p04_edgelets/).
#include "methods/p04_edgelets/p04_edgelets.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "methods/p04_edgelets/recall_stages.h"
#include "tests/methods/p04_edgelets/p04_drawing.h"
#include "tests/support/test_support.h"

namespace perceptbench::p04 {
namespace {

using p04_drawing::P04Drawing;
using p04_drawing::P04Iou;
using p04_drawing::P04ShapeBox;
using p04_drawing::P04Similarity;

using test_support::kPi;

std::vector<LabeledSample> P04TrainingViews() {
  return {{P04Drawing("shape/view", 200, 160, {}, {}), "shape"}};
}

const P04Similarity kP04Warp{0.5, 1.0, 210, 40};  // 28.6 deg, then 210, 40 px
const std::vector<cv::Rect> kP04Distractors = {{20, 200, 70, 50}, {300, 220, 60, 30}, {20, 20, 40, 90}};

// The drawn views are not cropped to the shape: boxes come from the view's foreground.
EdgeletDetectorParams P04ForegroundParams() {
  EdgeletDetectorParams p;
  p.view_box = ViewBox::kForeground;
  return p;
}

// The drawn shape centred in a 400 x 300 scene at `scale` and 0.5 rad, with the distractors, then the
// stand-in camera's effects: a 0.7 px Gaussian blur and Gaussian noise of 2.55 grey levels (seeded).
struct P04ScaledScene {
  Sample scene;
  P04Similarity warp;
};
P04ScaledScene P04NoisyScene(double scale, uint64_t seed) {
  P04Similarity t{0.5, scale, 0, 0};
  const cv::Point2d c = t.Apply({95, 80});
  t.tx = 200 - c.x, t.ty = 150 - c.y;
  Sample s = P04Drawing("scene", 400, 300, t, kP04Distractors);
  cv::Mat img(300, 400, CV_8UC3, s.rgb.data.data());
  cv::GaussianBlur(img, img, cv::Size(0, 0), 0.7);
  cv::Mat noisy;
  img.convertTo(noisy, CV_32FC3);
  cv::Mat noise(noisy.size(), CV_32FC3);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2.55);
  noisy += noise;
  noisy.convertTo(img, CV_8UC3);
  s.seed = seed;
  return {s, t};
}

Affine P04AffineOf(const P04Similarity& t) {
  Affine h;
  h.a = t.scale * std::cos(t.angle), h.b = -t.scale * std::sin(t.angle), h.tx = t.tx;
  h.c = t.scale * std::sin(t.angle), h.d = t.scale * std::cos(t.angle), h.ty = t.ty;
  return h;
}

// Where the search loses the drawn shape at scales 0.75-1.4 against its one view (recall_stages.h), summed
// over 4 noise seeds per scale.
RecallStages P04StagesAtScale(const EdgeletDetectorParams& params, double scale) {
  EdgeletDetector detector{params};
  EXPECT_TRUE(detector.Train(P04TrainingViews()).ok());
  RecallStages sum;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const P04ScaledScene s = P04NoisyScene(scale, seed);
    cv::Mat grey;
    cv::cvtColor(cv::Mat(300, 400, CV_8UC3, const_cast<uint8_t*>(s.scene.rgb.data.data())), grey, cv::COLOR_RGB2GRAY);
    const std::vector<Edgelet> test = detector.Edgelets(grey).value();
    SearchTrace trace;
    detector.SearchEdgelets(test, seed, &trace);
    sum += MeasureRecallStages(detector, test, {0, P04AffineOf(s.warp)}, trace);
  }
  return sum;
}

// Measured (4 seeds per scale): equal pieces keep 80 % of the view's edgelets as twins at scale 1 and 43 %
// at 0.75 and 1.4, where no constellation keeps all five; dyadic cuts keep 82-100 % at every scale (with half
// the edgelets). At scale 1, the twins of 124 view constellations follow the path within 0.06 rad but none
// within the library's 0.02: 0.5-1 px of noise over 20-50 px steps.
TEST(P04EdgeletDetector, RecallStagesOfDrawnShapeUnderScale) {
  EdgeletDetectorParams equal = P04ForegroundParams(), dyadic = P04ForegroundParams(), wide = P04ForegroundParams();
  dyadic.cut = CutMode::kDyadic;
  wide.search_eps = 0.06;
  for (const double scale : {0.75, 1.0, 1.4}) {
    const RecallStages e = P04StagesAtScale(equal, scale), d = P04StagesAtScale(dyadic, scale);
    std::cout << "equal cuts, scale " << scale << ": " << FormatStages(e) << "\ndyadic cuts, scale " << scale << ": "
              << FormatStages(d) << "\n";
    EXPECT_GE(d.twins, 0.8 * d.view_edgelets) << scale;
    if (scale != 1.0) {
      EXPECT_LT(e.twins, 0.6 * e.view_edgelets) << scale;
      EXPECT_EQ(e.all_twins, 0) << scale;
    }
  }
  const RecallStages narrow = P04StagesAtScale(equal, 1.0), w = P04StagesAtScale(wide, 1.0);
  std::cout << "search_eps 0.06, scale 1: " << FormatStages(w) << "\n";
  EXPECT_GT(narrow.all_twins, 0);
  EXPECT_EQ(narrow.on_path, 0);
  EXPECT_GT(w.on_path, 0);
  EXPECT_LE(w.same_key, w.on_path);
}

TEST(P04EdgeletDetector, FindsDrawnShapeAfterKnownSimilarity) {
  EdgeletDetector detector{P04ForegroundParams()};
  ASSERT_TRUE(detector.Train(P04TrainingViews()).ok());
  Sample scene = P04Drawing("scene", 400, 300, kP04Warp, kP04Distractors);
  scene.seed = 3;
  const DetectionResult r = detector.Detect(scene);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  ASSERT_FALSE(r.detections.empty());
  EXPECT_EQ(r.detections.front().label, "shape");
  EXPECT_EQ(r.detections.front().template_id, "shape/view");
  EXPECT_GE(P04Iou(r.detections.front().box, P04ShapeBox(kP04Warp)), 0.8);
  EXPECT_GT(r.detections.front().score, -detector.ParamsJson().at("alpha").get<double>());
}

TEST(P04EdgeletDetector, SameSeedSameDetections) {
  EdgeletDetector a{EdgeletDetectorParams{}}, b{EdgeletDetectorParams{}};
  ASSERT_TRUE(a.Train(P04TrainingViews()).ok());
  ASSERT_TRUE(b.Train(P04TrainingViews()).ok());
  Sample scene = P04Drawing("scene", 400, 300, kP04Warp, kP04Distractors);
  scene.seed = 17;
  const DetectionResult ra = a.Detect(scene), rb = b.Detect(scene);
  ASSERT_EQ(ra.detections.size(), rb.detections.size());
  for (size_t i = 0; i < ra.detections.size(); ++i) {
    EXPECT_EQ(ra.detections[i].score, rb.detections[i].score);
    EXPECT_EQ(ra.detections[i].box.x_min, rb.detections[i].box.x_min);
    EXPECT_EQ(ra.detections[i].box.y_max, rb.detections[i].box.y_max);
  }
  // The seed orders the pairs: with a budget of a few pairs, other seeds try other pairs.
  EdgeletDetectorParams few;
  few.max_pairs = 20;
  EdgeletDetector c{few};
  ASSERT_TRUE(c.Train(P04TrainingViews()).ok());
  cv::Mat grey;
  cv::cvtColor(cv::Mat(300, 400, CV_8UC3, scene.rgb.data.data()), grey, cv::COLOR_RGB2GRAY);
  const Result<std::vector<Edgelet>> edgelets = ExtractEdgelets(grey, few.line_detector, 10, 5);
  ASSERT_TRUE(edgelets.ok());
  const SearchOutcome s1 = c.SearchEdgelets(edgelets.value(), 1), s1_again = c.SearchEdgelets(edgelets.value(), 1);
  EXPECT_EQ(s1.stats.extensions, s1_again.stats.extensions);
  EXPECT_EQ(s1.stats.prefix_stops, s1_again.stats.prefix_stops);
  EXPECT_EQ(s1.stats.pairs_tried, 20);
  bool differs = false;
  for (uint64_t seed = 2; seed < 8; ++seed) {
    const SearchOutcome s = c.SearchEdgelets(edgelets.value(), seed);
    differs |= s.stats.extensions != s1.stats.extensions || s.stats.prefix_stops != s1.stats.prefix_stops;
  }
  EXPECT_TRUE(differs);
}

TEST(P04EdgeletDetector, SearchStopsOnMissingPrefix) {
  // A library of one view of five edgelets along a known path, searched in copies of the view.
  const FixedPath path{{0.8, 1.1, -0.6, 2.0}};
  const std::vector<double> lengths = {40, 55, 35, 60};
  const std::vector<double> oris = {0.4, 2.0, 1.3, 0.1, 2.8};
  std::vector<Edgelet> view = {{200, 200, oris[0]}};
  double direction = oris[0] + path.angles[0];
  for (size_t k = 0; k < lengths.size(); ++k) {
    if (k > 0) direction += path.angles[k];
    view.push_back({view.back().x + lengths[k] * std::cos(direction), view.back().y + lengths[k] * std::sin(direction),
                    oris[k + 1]});
  }
  PathLibrary lib;
  lib.path = path;
  LibrarySettings ls;
  const KeyCodec codec(ls.phi_bin_rad, ls.log_delta_bin);
  for (const FoundConstellation& c : ViewConstellations(PairTable(view, ls.min_step_px), path, ls, codec)) {
    lib.table[c.key].push_back({0, int32_t(lib.tuples.size())});
    lib.tuples.insert(lib.tuples.end(), c.tuple.begin(), c.tuple.end());
    lib.prefixes.insert(c.prefixes.begin(), c.prefixes.end());
  }
  ASSERT_EQ(lib.table.size(), 1u);
  ASSERT_EQ(lib.prefixes.size(), 3u);
  const std::vector<ViewModel> views = {{"five", "five/view", view, {{150, 150}, {300, 300}}}};
  SearchSettings s;
  Rng rng(1);
  const SearchOutcome same = SearchFrame(view, {lib}, views, s, rng);
  EXPECT_EQ(same.stats.full_matches, 1);
  EXPECT_EQ(same.stats.extensions, 3);
  // The third edgelet turned by 0.5 rad: the chain's first pair is in the prefix set, its third
  // edgelet no longer is, so the pair ends there and no full match is verified.
  std::vector<Edgelet> changed = view;
  changed[2].ori += 0.5;
  const SearchOutcome stopped = SearchFrame(changed, {lib}, views, s, rng);
  EXPECT_EQ(stopped.stats.full_matches, 0);
  EXPECT_EQ(stopped.stats.extensions, 0);
  EXPECT_EQ(stopped.stats.verified, 0);
  EXPECT_GE(stopped.stats.prefix_stops, 1);
  EXPECT_GE(stopped.stats.pairs_tried, 1);
}

TEST(P04EdgeletDetector, SharedRankCountsGiveTheSameLibraries) {
  const std::vector<LabeledSample> one = P04TrainingViews();
  std::vector<LabeledSample> two = one;
  two.push_back({P04Drawing("other/view", 400, 300, kP04Warp, kP04Distractors), "other"});
  auto cache = std::make_shared<RankCountCache>();
  EdgeletDetector first{P04ForegroundParams()}, shared{P04ForegroundParams()}, alone{P04ForegroundParams()};
  first.ShareRankCounts(cache);
  shared.ShareRankCounts(cache);
  ASSERT_TRUE(first.Train(one).ok());
  ASSERT_TRUE(shared.Train(two).ok());
  ASSERT_TRUE(alone.Train(two).ok());
  EXPECT_EQ(cache->Computed(), 2);  // each view ranked once
  EXPECT_EQ(cache->Reused(), 1);    // the shape's view, ranked for `first`
  ASSERT_EQ(shared.Libraries().size(), alone.Libraries().size());
  for (size_t i = 0; i < alone.Libraries().size(); ++i) {
    const PathLibrary& a = shared.Libraries()[i];
    const PathLibrary& b = alone.Libraries()[i];
    EXPECT_EQ(a.path.angles, b.path.angles) << i;
    EXPECT_EQ(a.ranked_count, b.ranked_count) << i;
    EXPECT_EQ(a.tuples, b.tuples) << i;
    EXPECT_EQ(a.prefixes, b.prefixes) << i;
  }
}

TEST(P04EdgeletDetector, BadParamsNameTheKey) {
  struct Case {
    nlohmann::json params;
    std::string key;
  };
  const std::vector<Case> cases = {{{{"n", 3}}, "n"},
                                   {{{"eps", 0.0}}, "eps"},
                                   {{{"eps", -0.01}}, "eps"},
                                   {{{"paths_drawn", 5}, {"paths_kept", 6}}, "paths_kept"},
                                   {{{"line_detector", "hough"}}, "line_detector"}};
  for (const Case& c : cases) {
    const Result<std::unique_ptr<ObjectDetector2d>> m = EdgeletDetector::Create(c.params);
    ASSERT_FALSE(m.ok()) << c.params.dump();
    EXPECT_EQ(m.status().message().rfind(c.key + ":", 0), 0u) << m.status().message();
  }
  EXPECT_TRUE(EdgeletDetector::Create({{"n", 4}, {"line_detector", "fld"}}).ok());
}

TEST(P04EdgeletDetector, LsdEdgeletsAlsoFindTheShape) {
  EdgeletDetectorParams p = P04ForegroundParams();
  p.line_detector = LineDetector::kLsd;
  EdgeletDetector detector{p};
  ASSERT_TRUE(detector.Train(P04TrainingViews()).ok());
  Sample scene = P04Drawing("scene", 400, 300, kP04Warp, kP04Distractors);
  const DetectionResult r = detector.Detect(scene);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  ASSERT_FALSE(r.detections.empty());
  EXPECT_GE(P04Iou(r.detections.front().box, P04ShapeBox(kP04Warp)), 0.8);
}


TEST(P04EdgeletDetector, SearchControlStopsAtAnAcceptedMatchAndKeepsItsCounters) {
  EdgeletDetector detector{P04ForegroundParams()};
  ASSERT_TRUE(detector.Train(P04TrainingViews()).ok());
  const Sample scene = P04Drawing("scene", 400, 300, kP04Warp, kP04Distractors);
  const Result<std::vector<Edgelet>> edgelets = detector.ImageEdgelets(scene);
  ASSERT_TRUE(edgelets.ok()) << edgelets.status().message();
  // Without a budget every pair is tried; the matches carry the counters of their acceptance, in order.
  const SearchOutcome all = detector.SearchEdgelets(edgelets.value(), 5, EdgeletDetector::SearchControl{});
  ASSERT_FALSE(all.matches.empty());
  EXPECT_FALSE(all.stats.budget_spent);
  EXPECT_FALSE(all.stats.stopped);
  for (size_t i = 0; i < all.matches.size(); ++i) {
    EXPECT_GE(all.matches[i].pairs_tried, 1);
    EXPECT_LE(all.matches[i].pairs_tried, all.stats.pairs_tried);
    EXPECT_GE(all.matches[i].search_ms, 0.0);
    if (i > 0) EXPECT_GE(all.matches[i].pairs_tried, all.matches[i - 1].pairs_tried);
  }
  const std::optional<ImageBox> box = detector.MatchBox(all.matches.front(), 400, 300);
  ASSERT_TRUE(box.has_value());
  EXPECT_GE(P04Iou(*box, P04ShapeBox(kP04Warp)), 0.8);
  EXPECT_EQ(detector.MatchLabel(all.matches.front()), "shape");
  // Stopping at the first accepted match ends the search right there: the same first match, no later pair.
  EdgeletDetector::SearchControl stop;
  int calls = 0;
  stop.stop_after = [&](const FrameMatch&) { return ++calls == 1; };
  const SearchOutcome first = detector.SearchEdgelets(edgelets.value(), 5, stop);
  EXPECT_EQ(calls, 1);
  ASSERT_EQ(first.matches.size(), 1u);
  EXPECT_TRUE(first.stats.stopped);
  EXPECT_EQ(first.matches[0].pairs_tried, all.matches[0].pairs_tried);
  EXPECT_EQ(first.stats.pairs_tried, first.matches[0].pairs_tried);
  EXPECT_EQ(first.matches[0].view, all.matches[0].view);
  // A pair budget in the control replaces the params' (20000 pairs).
  EdgeletDetector::SearchControl few;
  few.max_pairs = 7;
  const SearchOutcome capped = detector.SearchEdgelets(edgelets.value(), 5, few);
  EXPECT_EQ(capped.stats.pairs_tried, std::min<int64_t>(7, all.stats.pairs_tried));
}

}  // namespace
}  // namespace perceptbench::p04
