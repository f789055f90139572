// Paper p04 runtime (issue 20 goal, one core: <= 35 ms a 640x480 frame with the line detector
// included; training <= 60 s). The paper reports 50 % recall at ~140 ms a frame for 10 objects on a
// 2.53 GHz laptop.
//
// Data (fixed seeds): training views are 200 x 160 images of one random filled polygon (6-9 vertices,
// grey 40-90 on 200); the frame is 640 x 480 with 40 random polygons and rectangles of random grey,
// 6 of them training shapes under a random similarity, plus Gaussian noise sigma 3 (the RGB noise of
// the stand-in). Counters: edgelets, pairs tried, full matches, library entries verified, detections.
#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <random>
#include <vector>

#include "methods/p04_edgelets/ice.h"
#include "methods/p04_edgelets/p04_edgelets.h"

namespace perceptbench::p04 {
namespace {

std::vector<cv::Point2d> RandomPolygon(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> count(6, 9);
  std::uniform_real_distribution<double> radius(35, 70), jitter(-0.25, 0.25);
  const int n = count(rng);
  std::vector<cv::Point2d> poly;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * (i + 0.5 + jitter(rng)) / n, r = radius(rng);
    poly.emplace_back(100 + r * std::cos(a), 80 + r * std::sin(a) * 0.8);
  }
  return poly;
}

void Fill(cv::Mat& img, const std::vector<cv::Point2d>& poly, double angle, double scale, double tx, double ty,
          int grey) {
  std::vector<cv::Point> pts;
  for (const cv::Point2d& p : poly) {
    const double x = scale * (std::cos(angle) * (p.x - 100) - std::sin(angle) * (p.y - 80)) + tx;
    const double y = scale * (std::sin(angle) * (p.x - 100) + std::cos(angle) * (p.y - 80)) + ty;
    pts.emplace_back(int(std::lround(x * 256)), int(std::lround(y * 256)));
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(grey, grey, grey), cv::LINE_AA, 8);
}

Sample ToSample(const cv::Mat& img, const std::string& id) {
  Sample s;
  s.id = id;
  s.rgb = RgbImage(img.cols, img.rows, 3);
  std::copy(img.datastart, img.dataend, s.rgb.data.begin());
  return s;
}

struct BenchData {
  std::vector<LabeledSample> views;
  Sample frame;
  cv::Mat frame_grey;
};

const BenchData& Data(int view_count) {
  static std::map<int, BenchData> cache;
  auto it = cache.find(view_count);
  if (it != cache.end()) return it->second;
  BenchData& d = cache[view_count];
  std::mt19937_64 rng(42);
  std::vector<std::vector<cv::Point2d>> shapes;
  for (int v = 0; v < view_count; ++v) {
    shapes.push_back(RandomPolygon(rng));
    cv::Mat img(160, 200, CV_8UC3, cv::Scalar(200, 200, 200));
    Fill(img, shapes.back(), 0, 1, 100, 80, 40 + int(rng() % 50));
    d.views.push_back({ToSample(img, "shape_" + std::to_string(v) + "/view"), "shape_" + std::to_string(v % 10)});
  }
  cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(170, 170, 170));
  std::uniform_real_distribution<double> x(40, 600), y(40, 440), angle(-M_PI, M_PI), scale(0.5, 1.0);
  for (int k = 0; k < 34; ++k) {
    if (k % 2 == 0) {
      Fill(frame, RandomPolygon(rng), angle(rng), scale(rng), x(rng), y(rng), int(rng() % 256));
    } else {
      const int w = 10 + int(rng() % 80), h = 10 + int(rng() % 80);
      cv::rectangle(frame, cv::Rect(int(x(rng)) - w / 2, int(y(rng)) - h / 2, w, h),
                    cv::Scalar::all(double(rng() % 256)), cv::FILLED);
    }
  }
  for (int k = 0; k < 6; ++k) {
    const double a = angle(rng), px = x(rng), py = y(rng);
    Fill(frame, shapes[size_t(k) % shapes.size()], a, 1.0, px, py, 50);
  }
  cv::Mat noise(frame.size(), CV_16SC3);
  cv::RNG noise_rng(7);
  noise_rng.fill(noise, cv::RNG::NORMAL, 0, 3);
  frame.convertTo(frame, CV_16SC3);
  frame += noise;
  frame.convertTo(frame, CV_8UC3);
  d.frame = ToSample(frame, "frame");
  cv::cvtColor(frame, d.frame_grey, cv::COLOR_RGB2GRAY);
  return d;
}

void BM_Edgelets640x480(benchmark::State& state) {
  const LineDetector detector = state.range(0) == 0 ? LineDetector::kLsd : LineDetector::kFld;
  const cv::Mat& grey = Data(10).frame_grey;
  size_t count = 0;
  for (auto _ : state) {
    Result<std::vector<Edgelet>> e = ExtractEdgelets(grey, detector, 10, 5);
    count = e->size();
    benchmark::DoNotOptimize(e);
  }
  state.counters["edgelets"] = double(count);
  state.SetLabel(detector == LineDetector::kLsd ? "lsd" : "fld");
}
BENCHMARK(BM_Edgelets640x480)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

EdgeletDetectorParams BenchParams(LineDetector detector) {
  EdgeletDetectorParams p;
  p.line_detector = detector;
  p.view_box = ViewBox::kForeground;
  return p;
}

// Training on `range(0)` views (the shapes under 10 labels).
void BM_Train(benchmark::State& state) {
  const BenchData& d = Data(int(state.range(0)));
  size_t entries = 0;
  for (auto _ : state) {
    EdgeletDetector detector(BenchParams(LineDetector::kFld));
    const Status s = detector.Train(d.views);
    if (!s.ok()) state.SkipWithError(s.message().c_str());
    entries = 0;
    for (const PathLibrary& l : detector.Libraries()) entries += l.EntryCount() / size_t(l.path.size());
  }
  state.counters["entries"] = double(entries);
}
BENCHMARK(BM_Train)->Arg(10)->Arg(80)->Unit(benchmark::kMillisecond)->Iterations(1);

// The search on the frame's edgelets, 80 views in the library; range(1): the pair budget (20000 is
// the default, 0 searches every pair of every path); range(2): search_eps in milliradians (0: eps).
void BM_Search(benchmark::State& state) {
  const LineDetector line = state.range(0) == 0 ? LineDetector::kLsd : LineDetector::kFld;
  const BenchData& d = Data(80);
  EdgeletDetectorParams params = BenchParams(line);
  params.max_pairs = int(state.range(1));
  params.search_eps = state.range(2) * 1e-3;
  EdgeletDetector detector(params);
  if (!detector.Train(d.views).ok()) state.SkipWithError("training failed");
  const std::vector<Edgelet> edgelets = ExtractEdgelets(d.frame_grey, line, 10, 5).value();
  SearchOutcome out;
  for (auto _ : state) {
    out = detector.SearchEdgelets(edgelets, 7);
    benchmark::DoNotOptimize(out);
  }
  state.counters["edgelets"] = double(edgelets.size());
  state.counters["pairs"] = double(out.stats.pairs_tried);
  state.counters["full"] = double(out.stats.full_matches);
  state.counters["verified"] = double(out.stats.verified);
  state.counters["detections"] = double(out.matches.size());
  state.SetLabel(line == LineDetector::kLsd ? "lsd" : "fld");
}
BENCHMARK(BM_Search)
    ->Args({0, 20000, 0})
    ->Args({1, 20000, 0})
    ->Args({1, 0, 0})
    ->Args({1, 20000, 60})
    ->Unit(benchmark::kMillisecond);

// The whole Detect (line detector + search + boxes) on the frame, 80 views.
void BM_DetectFrame(benchmark::State& state) {
  const LineDetector line = state.range(0) == 0 ? LineDetector::kLsd : LineDetector::kFld;
  const BenchData& d = Data(80);
  EdgeletDetector detector(BenchParams(line));
  if (!detector.Train(d.views).ok()) state.SkipWithError("training failed");
  size_t detections = 0;
  for (auto _ : state) {
    const DetectionResult r = detector.Detect(d.frame);
    detections = r.detections.size();
    benchmark::DoNotOptimize(detections);
  }
  state.counters["detections"] = double(detections);
  state.SetLabel(line == LineDetector::kLsd ? "lsd" : "fld");
}
BENCHMARK(BM_DetectFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// ICE of one view (its edgelets) against the frame's edgelets from a start 2 px off.
void BM_Ice(benchmark::State& state) {
  const BenchData& d = Data(10);
  EdgeletDetector detector(BenchParams(LineDetector::kFld));
  if (!detector.Train(d.views).ok()) state.SkipWithError("training failed");
  const std::vector<Edgelet> frame = ExtractEdgelets(d.frame_grey, LineDetector::kFld, 10, 5).value();
  const EdgeletGrid grid(frame, 8);
  const std::vector<Edgelet>& view = detector.Views()[0].edgelets;
  Affine start;
  start.tx = 200, start.ty = 150;
  IceResult r;
  for (auto _ : state) {
    r = RefineIce(view, grid, start, IceSettings{}, nullptr);
    benchmark::DoNotOptimize(r);
  }
  state.counters["view_edgelets"] = double(view.size());
  state.counters["frame_edgelets"] = double(frame.size());
}
BENCHMARK(BM_Ice)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace perceptbench::p04

BENCHMARK_MAIN();
