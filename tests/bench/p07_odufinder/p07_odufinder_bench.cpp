// ODUfinder speed (methods/p07_odufinder/odufinder.h; issue 22, "Speed and memory"), one core
// (cv::setNumThreads(1)):
//  - BM_P07CatalogueBuild: the Germandeli-sized database, 3500 documents x 714 SIFT-sized rows
//    (2.5 M rows of 128 bytes, uniform, L2-normalised to 512 as OpenCV's SIFT and stored as its CV_8U
//    descriptors), tree K = L = 6 trained on all rows, documents added, idf computed (goal <= 3 min;
//    paper Table I: 1 h including SIFT). Counters: seconds, peak RSS (MB), descriptor MB (320; float
//    rows would take 1.28 GB).
//  - BM_P07FrameClustersVsCatalogue: a 640x480 frame's keypoints (SIFT on label artwork, 4 products
//    side by side) with descriptors replaced by catalogue rows (so they hit the catalogue's words):
//    clustering + quantisation + find of every cluster against the 3500 documents (goal <= 5 ms).
//  - BM_P07SmallBuildWithSift: 170 database images of label artwork (640x480), SIFT + tree K = L = 5
//    + documents (goal <= 15 s; paper: 1 min).
//  - BM_P07FrameWithSift: SIFT on a 640x480 frame + clusters + find against the 170 images
//    (goal <= 50 ms; paper: 10 FPS).
//  - BM_P07SmallBuildWithLibSiftFast, BM_P07FrameWithLibSiftFast: the same two with the paper's SIFT
//    (libsiftfast), skipped when perceptbench was built without it.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "datasets/textures/label_artwork.h"
#include "methods/p07_odufinder/odufinder.h"
#include "methods/register_builtin.h"

namespace perceptbench::p07 {
namespace {

constexpr int kCatalogueImages = 3500;
constexpr int kRowsPerImage = 714;  // 2 500 000 / 3500 (Table I)
constexpr int kSmallImages = 170;

double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux: kilobytes
}

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// SIFT-like rows as ODUfinder stores them (CV_8U, DescriptorElement::kByte): uniform values,
// L2-normalised to 512 as OpenCV's SIFT, rounded and saturated to 0-255.
std::shared_ptr<LocalFeatures> RandomFeatures(int rows, uint64_t seed) {
  auto f = std::make_shared<LocalFeatures>();
  f->element = DescriptorElement::kByte;
  f->dims = 128;
  cv::Mat m(rows, 128, CV_32F);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0.0, 1.0);
  for (int r = 0; r < rows; ++r) {
    cv::Mat row = m.row(r);
    row *= 512.0 / cv::norm(row);
  }
  f->binary_rows.resize(static_cast<size_t>(rows) * 128);
  cv::Mat bytes(rows, 128, CV_8U, f->binary_rows.data());
  m.convertTo(bytes, CV_8U);
  f->keypoints.resize(static_cast<size_t>(rows));
  return f;
}

// Label artwork products side by side on a grey 640x480 frame (the query of a shelf or table view).
Sample Frame(uint64_t first_seed, int products) {
  RgbImage frame(640, 480, 3);
  std::fill(frame.data.begin(), frame.data.end(), uint8_t{120});
  for (int p = 0; p < products; ++p) {
    const RgbImage art = textures::MakeLabelArtwork(textures::ArtworkStyle::kRich, 150, 220, first_seed + p).value();
    for (int v = 0; v < art.height; ++v) {
      for (int u = 0; u < art.width; ++u) {
        for (int c = 0; c < 3; ++c) frame.at(10 + 158 * p + u, 130 + v, c) = art.at(u, v, c);
      }
    }
  }
  Sample s;
  s.id = "frame/" + std::to_string(first_seed);
  s.rgb = frame;
  return s;
}

std::unique_ptr<OduFinder> MakeOdu(int k, int l) {
  OduFinderParams p;
  p.tree.branching = k;
  p.tree.depth = l;
  return std::make_unique<OduFinder>(p);
}

struct Catalogue {
  std::unique_ptr<OduFinder> odu;
  double build_s = 0, rss_mb = 0;
};

const Catalogue& CatalogueOnce() {
  static Catalogue* c = [] {
    cv::setNumThreads(1);
    auto* cat = new Catalogue;
    cat->odu = MakeOdu(6, 6);
    std::vector<OduFinder::Document> docs;
    for (int i = 0; i < kCatalogueImages; ++i) {
      docs.push_back({"product_" + std::to_string(i), "catalogue/" + std::to_string(i), RandomFeatures(kRowsPerImage, i + 1)});
    }
    const auto t0 = std::chrono::steady_clock::now();
    const Status s = cat->odu->TrainOnFeatures(docs, 2011);
    cat->build_s = SecondsSince(t0);
    cat->rss_mb = PeakRssMb();
    std::fprintf(stderr, "catalogue: %s, %d leaves, %.1f s, peak RSS %.0f MB\n", s.ok() ? "ok" : s.message().c_str(),
                 cat->odu->tree()->num_leaves(), cat->build_s, cat->rss_mb);
    return cat;
  }();
  return *c;
}

void BM_P07CatalogueBuild(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(CatalogueOnce().odu.get());
  const Catalogue& c = CatalogueOnce();
  state.counters["build_s"] = c.build_s;
  state.counters["peak_rss_mb"] = c.rss_mb;
  state.counters["rows"] = double(kCatalogueImages) * kRowsPerImage;
  state.counters["descriptor_mb"] = double(kCatalogueImages) * kRowsPerImage * 128 / 1e6;  // CV_8U rows
  state.counters["leaves"] = c.odu->tree()->num_leaves();
}
BENCHMARK(BM_P07CatalogueBuild)->Iterations(1)->Unit(benchmark::kSecond);

// The frame's SIFT keypoints with each descriptor replaced by a catalogue row of the product under it.
LocalFeatures FrameFeaturesWithCatalogueRows() {
  auto sift = MakeOpenCvDetector(ByteSift());
  const LocalFeatureResult r = sift->Detect(Frame(500, 4));
  LocalFeatures f = *r.features;
  std::vector<std::shared_ptr<LocalFeatures>> products;
  for (int p = 0; p < 4; ++p) products.push_back(RandomFeatures(kRowsPerImage, 100 * p + 1));  // catalogue 100 p
  for (size_t i = 0; i < f.size(); ++i) {
    const int product = std::max(0, std::min(3, static_cast<int>((f.keypoints[i].u - 10) / 158)));
    const size_t row = i % kRowsPerImage;
    std::copy_n(products[product]->binary_rows.begin() + row * 128, 128, f.binary_rows.begin() + i * 128);
  }
  return f;
}

void BM_P07FrameClustersVsCatalogue(benchmark::State& state) {
  const Catalogue& c = CatalogueOnce();
  const LocalFeatures f = FrameFeaturesWithCatalogueRows();
  OduQueryDetail d;
  for (auto _ : state) {
    d = OduQueryDetail{};
    c.odu->QueryFeatures(f, "frame", &d);
    benchmark::DoNotOptimize(d);
  }
  state.counters["keypoints"] = d.keypoints;
  state.counters["clusters_queried"] = d.clusters_queried;
  state.counters["radius_px"] = d.radius_px;
}
BENCHMARK(BM_P07FrameClustersVsCatalogue)->Unit(benchmark::kMillisecond);

std::vector<LabeledSample> SmallDatabase() {
  std::vector<LabeledSample> db;
  for (int i = 0; i < kSmallImages; ++i) {
    LabeledSample s;
    s.label = "object_" + std::to_string(i / 4);
    s.sample.id = "small/" + std::to_string(i);
    s.sample.rgb = textures::MakeLabelArtwork(textures::ArtworkStyle::kRich, 640, 480, 1000 + i).value();
    s.sample.seed = 170;
    db.push_back(std::move(s));
  }
  return db;
}

struct Small {
  std::unique_ptr<OduFinder> odu;
  double build_s = 0;
};

Small* BuildSmall(OpenCvFeatureKind features) {
  cv::setNumThreads(1);
  auto* small = new Small;
  const std::vector<LabeledSample> db = SmallDatabase();
  OduFinderParams p;
  p.tree.branching = 5;
  p.tree.depth = 5;
  p.detector.features = features;
  small->odu = std::make_unique<OduFinder>(p);
  const auto t0 = std::chrono::steady_clock::now();
  const Status st = small->odu->Train(db);
  small->build_s = SecondsSince(t0);
  std::fprintf(stderr, "small database (%s): %s, %.1f s with SIFT\n",
               features == OpenCvFeatureKind::kLibSiftFast ? "libsiftfast" : "cv::SIFT",
               st.ok() ? "ok" : st.message().c_str(), small->build_s);
  return small;
}

/// The 170-image database with cv::SIFT (the default) or libsiftfast (the paper's SIFT), built once.
const Small& SmallOnce(OpenCvFeatureKind features = OpenCvFeatureKind::kSift) {
  if (features == OpenCvFeatureKind::kLibSiftFast) {
    static Small* s = BuildSmall(features);
    return *s;
  }
  static Small* s = BuildSmall(features);
  return *s;
}

/// Arg 0: cv::SIFT (the default); arg 1: libsiftfast (the paper's SIFT, Debian's libotbsiftfast),
/// skipped when the build did not find it.
OpenCvFeatureKind FeaturesOfArg(benchmark::State& state) {
  if (state.range(0) == 0) return OpenCvFeatureKind::kSift;
  if (!LibSiftFastAvailable()) state.SkipWithError("built without libsiftfast");
  return OpenCvFeatureKind::kLibSiftFast;
}

void BM_P07SmallBuild(benchmark::State& state) {
  const OpenCvFeatureKind features = FeaturesOfArg(state);
  if (state.error_occurred()) return;
  for (auto _ : state) benchmark::DoNotOptimize(SmallOnce(features).odu.get());
  state.counters["build_s"] = SmallOnce(features).build_s;
  state.counters["images"] = kSmallImages;
}
BENCHMARK(BM_P07SmallBuild)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);

void BM_P07Frame(benchmark::State& state) {
  const OpenCvFeatureKind features = FeaturesOfArg(state);
  if (state.error_occurred()) return;
  const Small& s = SmallOnce(features);
  const Sample frame = Frame(1000, 4);  // four database artworks, resized into the frame
  OduQueryDetail d;
  for (auto _ : state) {
    d = s.odu->QueryDetailed(frame);
    benchmark::DoNotOptimize(d);
  }
  state.counters["keypoints"] = d.keypoints;
  state.counters["clusters_queried"] = d.clusters_queried;
}
BENCHMARK(BM_P07Frame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace perceptbench::p07

BENCHMARK_MAIN();
