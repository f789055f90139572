// p15 speed (issue 5 "Speed"; paper Table I and Sec. III): VOSCH of a 4632-point cluster (the paper's
// real-data average; 0.26 s in 2011, goal < 26 ms on one core) and LSM classification against 63
// classes (paper 0.1 ms; SVM < 50 ms). Single-threaded: PCL's NormalEstimation/RSDEstimation run
// on the calling thread.
#include <benchmark/benchmark.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <memory>
#include <random>

#include "datasets/core/rng.h"
#include "datasets/core/params_codec.h"
#include "methods/p15_vosch/subspace_models.h"
#include "methods/p15_vosch/vosch_descriptor.h"

namespace perceptbench::p15 {
namespace {

/// A Kinect-like view of a can at 0.8 m: the camera-facing half of a 3.3 cm radius, 12 cm cylinder
/// plus its top cap rim, ~1.4 mm spacing, colour stripes; 4632 points.
Sample CanCluster(int target_points = 4632) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  const double radius = 0.033, height = 0.12, pi = 3.14159265358979;
  // spacing chosen so that arc x height / spacing^2 ~ target
  const double spacing = std::sqrt(pi * radius * height / target_points);
  Rng rng(StreamSeed(1, "p15_bench", "jitter"));
  std::normal_distribution<double> noise(0.0, 0.0005);
  for (double y = -height / 2; y <= height / 2 && int(cloud->size()) < target_points; y += spacing) {
    const int arc = static_cast<int>(pi * radius / spacing);
    for (int k = 0; k <= arc && int(cloud->size()) < target_points; ++k) {
      const double a = pi * k / arc;
      pcl::PointXYZRGB p;
      p.x = static_cast<float>(radius * std::cos(a) + noise(rng));
      p.y = static_cast<float>(y + noise(rng));
      p.z = static_cast<float>(0.8 - radius * std::sin(a) + noise(rng));
      const bool stripe = std::fmod(y + 1.0, 0.03) < 0.015;
      p.r = stripe ? 200 : 30;
      p.g = static_cast<uint8_t>(50 + 150 * k / std::max(arc, 1));
      p.b = stripe ? 40 : 180;
      cloud->push_back(p);
    }
  }
  cloud->width = static_cast<uint32_t>(cloud->size());
  cloud->height = 1;
  Sample s;
  s.id = "can";
  s.cloud = cloud;
  return s;
}

void BM_VoschDescriptor4632Points(benchmark::State& state) {
  const Sample sample = CanCluster();
  VoschFeatureParams params;  // the paper's 1 cm voxels, 2 cm normals, 1 cm RSD
  params.surface_leaf_m = 0.001 * state.range(1);  // optional surface downsampling (mm), 0 = none
  params.surface_search = static_cast<SurfaceSearch>(state.range(2));
  const ColorThresholds thresholds;
  const auto kind = static_cast<DescriptorKind>(state.range(0));
  for (auto _ : state) {
    Result<std::vector<float>> d = ComputeDescriptorFromSample(sample, kind, params, thresholds, nullptr);
    if (!d.ok()) state.SkipWithError(d.status().message().c_str());
    benchmark::DoNotOptimize(d);
  }
  state.counters["points"] = double(sample.cloud->size());
  // Time per point (Table I's t_point) = time per iteration / points.
  state.SetLabel(DescriptorName(kind) + ", surface_leaf_m " + std::to_string(params.surface_leaf_m) + ", " +
                 params::EnumToString(params.surface_search));
}
constexpr int kCells = static_cast<int>(SurfaceSearch::kVoxelCells);
constexpr int kKdTree = static_cast<int>(SurfaceSearch::kPclKdTree);
BENCHMARK(BM_VoschDescriptor4632Points)
    ->Args({static_cast<int>(DescriptorKind::kVosch), 0, kCells})   // the default: paper settings
    ->Args({static_cast<int>(DescriptorKind::kVosch), 0, kKdTree})  // PCL k-d tree reference path
    ->Args({static_cast<int>(DescriptorKind::kConVosch), 0, kCells})
    ->Args({static_cast<int>(DescriptorKind::kVosch), 3, kCells})  // 3 mm surface leaf (not the paper's)
    ->Unit(benchmark::kMillisecond);

/// Voxelisation (normals + RSD) alone and the histogram alone, to see where the time goes.
void BM_VoschStages(benchmark::State& state) {
  const Sample sample = CanCluster();
  VoschFeatureParams params;
  params.surface_search = static_cast<SurfaceSearch>(state.range(1));
  const ColorThresholds thresholds;
  Result<VoxelizedView> view = VoxelizeView(sample, params, "bench", nullptr);
  if (!view.ok()) {
    state.SkipWithError(view.status().message().c_str());
    return;
  }
  if (state.range(0) == 0) {
    for (auto _ : state) benchmark::DoNotOptimize(VoxelizeView(sample, params, "bench", nullptr));
    state.SetLabel(std::string("voxelize+normals+rsd, ") + params::EnumToString(params.surface_search));
  } else {
    for (auto _ : state) benchmark::DoNotOptimize(ComputeDescriptor(view.value(), DescriptorKind::kVosch, thresholds));
    state.SetLabel("vosch histogram of " + std::to_string(view.value().size()) + " voxels");
  }
}
BENCHMARK(BM_VoschStages)
    ->Args({0, kCells})
    ->Args({0, kKdTree})
    ->Args({1, kCells})
    ->Unit(benchmark::kMillisecond);

/// A trained model over 63 classes of random 137-bin (VOSCH) training vectors, 40 per class.
struct SixtyThree {
  std::vector<std::vector<float>> rows;
  std::vector<int> classes;
  MinMaxScaler scaler;
  std::vector<float> query;
  SixtyThree(int bins) {
    Rng rng(StreamSeed(2, "p15_bench", "rows"));
    std::uniform_real_distribution<float> u(0.0f, 100.0f);
    for (int c = 0; c < 63; ++c) {
      std::vector<float> centre(bins);
      for (auto& v : centre) v = u(rng);
      for (int i = 0; i < 40; ++i) {
        std::vector<float> x = centre;
        for (auto& v : x) v += 0.2f * u(rng);
        rows.push_back(x);
        classes.push_back(c);
      }
    }
    scaler.Fit(rows);
    query = rows[17];
  }
};

void BM_LsmClassify63Classes(benchmark::State& state) {
  const int bins = static_cast<int>(state.range(0));
  SixtyThree data(bins);
  LinearSubspaceModel lsm;
  const int d = bins > 100 ? 100 : 0;  // Table II: d = 100 (GRSD2 uncompressed), c = 50 (10 for GRSD2)
  const int c = bins > 100 ? 50 : 10;
  if (!lsm.Train(data.rows, data.classes, 63, data.scaler, d, c, 1e-12).ok()) {
    state.SkipWithError("LSM training failed");
    return;
  }
  for (auto _ : state) {
    const Eigen::VectorXd x = data.scaler.Apply(data.query);
    benchmark::DoNotOptimize(lsm.Similarities(x));
  }
  state.SetLabel(std::to_string(bins) + " bins, d " + std::to_string(d) + ", c " + std::to_string(c));
}
BENCHMARK(BM_LsmClassify63Classes)->Arg(kVoschBins)->Arg(kConVoschBins)->Arg(kGrsd2Bins)->Unit(benchmark::kMicrosecond);

void BM_SvmClassify63Classes(benchmark::State& state) {
  const int bins = static_cast<int>(state.range(0));
  SixtyThree data(bins);
  RbfSvmModel svm;
  RbfSvmModel::Options options;
  if (!svm.Train(data.rows, data.classes, 63, data.scaler, options).ok()) {
    state.SkipWithError("SVM training failed");
    return;
  }
  for (auto _ : state) {
    const Eigen::VectorXd x = data.scaler.Apply(data.query);
    benchmark::DoNotOptimize(svm.Scores(x));
  }
  state.SetLabel(std::to_string(bins) + " bins");
}
BENCHMARK(BM_SvmClassify63Classes)->Arg(kVoschBins)->Arg(kConVoschBins)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace perceptbench::p15

BENCHMARK_MAIN();
