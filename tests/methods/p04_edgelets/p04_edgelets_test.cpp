// p04_edgelets: the search's early stop, seeded determinism, detection of a drawn shape after a known
// similarity, and params checks (methods/p04_edgelets/).
#include "methods/p04_edgelets/p04_edgelets.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/test_support.h"

namespace perceptbench::p04 {
namespace {

using test_support::kPi;

// An asymmetric filled polygon (view pixels) drawn dark on a light background.
const std::vector<cv::Point2d> kP04Shape = {{30, 30}, {160, 30}, {160, 60}, {100, 60}, {100, 90},
                                            {130, 90}, {130, 130}, {50, 130}, {50, 60}, {30, 60}};

// A similarity about the origin then a translation, view pixels -> scene pixels.
struct P04Similarity {
  double angle = 0, scale = 1, tx = 0, ty = 0;
  cv::Point2d Apply(const cv::Point2d& p) const {
    return {scale * (std::cos(angle) * p.x - std::sin(angle) * p.y) + tx,
            scale * (std::sin(angle) * p.x + std::cos(angle) * p.y) + ty};
  }
};

// A width x height grey image (as 3-channel RGB) with `shape` mapped by `t` filled at grey 60 on 200,
// plus the given distractor rectangles at grey 120.
Sample P04Drawing(const std::string& id, int width, int height, const P04Similarity& t,
                  const std::vector<cv::Rect>& distractors) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(200, 200, 200));
  for (const cv::Rect& r : distractors) cv::rectangle(img, r, cv::Scalar(120, 120, 120), cv::FILLED);
  std::vector<cv::Point> poly;
  // 8 fractional bits keep the anti-aliased polygon exact to 1/256 px.
  for (const cv::Point2d& p : kP04Shape) {
    const cv::Point2d q = t.Apply(p);
    poly.emplace_back(int(std::lround(q.x * 256)), int(std::lround(q.y * 256)));
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(60, 60, 60), cv::LINE_AA, 8);
  Sample s;
  s.id = id;
  s.rgb = RgbImage(width, height, 3);
  std::copy(img.datastart, img.dataend, s.rgb.data.begin());
  return s;
}

ImageBox P04ShapeBox(const P04Similarity& t) {
  ImageBox b{1e9, 1e9, -1e9, -1e9};
  for (const cv::Point2d& p : kP04Shape) {
    const cv::Point2d q = t.Apply(p);
    b.x_min = std::min(b.x_min, q.x), b.y_min = std::min(b.y_min, q.y);
    b.x_max = std::max(b.x_max, q.x), b.y_max = std::max(b.y_max, q.y);
  }
  return b;
}

double P04Iou(const ImageBox& a, const ImageBox& b) {
  const double w = std::min(a.x_max, b.x_max) - std::max(a.x_min, b.x_min);
  const double h = std::min(a.y_max, b.y_max) - std::max(a.y_min, b.y_min);
  if (w <= 0 || h <= 0) return 0;
  return w * h / (a.width() * a.height() + b.width() * b.height() - w * h);
}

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

}  // namespace
}  // namespace perceptbench::p04
