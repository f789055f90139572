// RenderedSequence throughput (issue 14 "Speed": >= 300 RGB-D frames/s at 320 x 240 and >= 100 at
// 640 x 480 along a trajectory in a ~10-room floor, noise included). The floor: floor 0 of the default
// building (BuildingParams{}, seed 7: furnished, 6 x 3 cells), its room tour at the default route
// params; 600 consecutive poses (20 s at 30 Hz) cycled, so the 4-frame window never serves a frame.
// No render cache: every frame is drawn, read back and (with noise) passed through the Kinect model.
// Beside it: the Kinect model alone on one view, and frames served by a warm render cache.
// Run on an idle machine with one llvmpipe thread:
//   LP_NUM_THREADS=0 build/tests/bench/renderers/sequence_bench
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "datasets/cache/content_cache.h"
#include "datasets/core/rng.h"
#include "datasets/worlds/building_export.h"
#include "datasets/worlds/routes.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/sequences/rendered_sequence.h"

namespace perceptbench {
namespace {

const RenderedSequenceInput& TourInput() {
  static const RenderedSequenceInput in = [] {
    RenderedSequenceInput i;
    i.building = std::make_shared<const worlds::Building>(worlds::GenerateBuilding(worlds::BuildingParams{}, 7).value());
    const worlds::RouteParams route;
    Trajectory tour = worlds::MakeRouteTrajectory(*i.building, 0, worlds::RoomTour(*i.building, 0), route, 1).value();
    if (tour.size() > 600) tour.resize(600);
    i.T_world_camera = std::move(tour);
    i.mount = {route.sensor_height_m, route.sensor_pitch_deg};
    i.seed = 1;
    i.trial_id = "bench";
    return i;
  }();
  return in;
}

// Args: width, height, Kinect noise (0/1).
void BM_RenderedSequenceFrames(benchmark::State& state) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  RenderedSequenceParams p;
  p.intrinsics = CameraIntrinsics::KinectV1(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  p.kinect_noise = state.range(2) != 0;
  auto sequence = RenderedSequence::Create(TourInput(), p);
  if (!sequence.ok()) {
    state.SkipWithError(sequence.status().message().c_str());
    return;
  }
  size_t i = 0;
  for (auto _ : state) {
    auto frame = (*sequence)->Frame(i);
    if (!frame.ok()) {
      state.SkipWithError(frame.status().message().c_str());
      return;
    }
    benchmark::DoNotOptimize(frame->depth.data.data());
    i = (i + 1) % (*sequence)->size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = static_cast<double>(worlds::BuildingMesh(*TourInput().building).triangles.size());
}
BENCHMARK(BM_RenderedSequenceFrames)
    ->ArgNames({"width", "height", "noise"})
    ->Args({320, 240, 1})
    ->Args({640, 480, 1})
    ->Args({320, 240, 0})
    ->Args({640, 480, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The clean view (depth, rgb, normals) of the tour's first pose, rendered by a renderer of its own.
Result<RenderedView> CleanTourView(const CameraIntrinsics& k) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  PB_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, CreateOsmesaRenderer());
  PB_ASSIGN_OR_RETURN(MeshHandle mesh, renderer->Upload(worlds::BuildingMesh(*TourInput().building)));
  RenderOptions options;
  options.mask = false;
  options.normals = true;
  return renderer->Render(k, TourInput().T_world_camera[0].pose(), {RenderItem{mesh, Pose::Identity(), 1}}, options);
}

// The Kinect model alone on one clean 640 x 480 (or 320 x 240) view of the tour (with normals), to
// separate its share of a noisy frame from the render's. Args: width, height.
void BM_KinectNoiseOnTourView(benchmark::State& state) {
  RenderedSequenceParams p;
  p.intrinsics = CameraIntrinsics::KinectV1(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  p.kinect_noise = false;
  const Result<RenderedView> view = CleanTourView(p.intrinsics);
  if (!view.ok()) {
    state.SkipWithError(view.status().message().c_str());
    return;
  }
  const RenderedView& clean = *view;
  uint64_t i = 0;
  for (auto _ : state) {
    auto noisy = ApplyKinectNoise(clean, p.kinect, StreamSeed(1, "bench", std::to_string(i++)));
    benchmark::DoNotOptimize(noisy->depth.data.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_KinectNoiseOnTourView)->ArgNames({"width", "height"})->Args({320, 240})->Args({640, 480})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// The Kinect model's stages on the 320 x 240 tour view (with normals), to split its cost. Args: the
// engine (0 mt19937_64, 1 xoshiro256++ / ziggurat, 2 xoshiro128++ lanes / Box-Muller), the stage switched off (0 none, 1 lateral noise,
// 2 axial noise, 3 quantisation, 4 projector shadow, 5 all three noise stages: dropouts only).
void BM_KinectNoiseStages(benchmark::State& state) {
  const Result<RenderedView> view = CleanTourView(CameraIntrinsics::KinectV1(320, 240));
  if (!view.ok()) {
    state.SkipWithError(view.status().message().c_str());
    return;
  }
  const RenderedView& clean = *view;
  KinectNoiseParams p;
  if (state.range(0) == 1) p.generator = KinectNoiseParams::Generator::kXoshiroZiggurat;
  if (state.range(0) == 2) p.generator = KinectNoiseParams::Generator::kXoshiro128Lanes;
  const int off = int(state.range(1));
  p.lateral_noise = off != 1 && off != 5;
  p.axial_noise = off != 2 && off != 5;
  p.quantize_disparity = off != 3 && off != 5;
  p.projector_shadow = off != 4;
  uint64_t i = 0;
  for (auto _ : state) {
    auto noisy = ApplyKinectNoise(clean, p, StreamSeed(1, "bench", std::to_string(i++)));
    benchmark::DoNotOptimize(noisy->depth.data.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_KinectNoiseStages)->ArgNames({"engine", "off"})->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3, 4, 5}})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

// Frames served by a warm render cache (30 poses, filled before timing; the window holds 4): the
// cache read, verification and zstd decode of a 640 x 480 render, and the Kinect noise drawn on it.
void BM_RenderedSequenceFramesWarmCache(benchmark::State& state) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("pb_sequence_bench_cache_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  RenderedSequenceInput in = TourInput();
  in.T_world_camera.resize(30);
  RenderedSequenceParams p;
  {
    ContentCache cache(dir.string());
    auto sequence = RenderedSequence::Create(in, p, nullptr, &cache);
    for (size_t i = 0; sequence.ok() && i < (*sequence)->size(); ++i) (void)(*sequence)->Frame(i);
    ContentCache reader(dir.string());
    auto warm = RenderedSequence::Create(in, p, nullptr, &reader);
    if (!warm.ok()) {
      state.SkipWithError(warm.status().message().c_str());
      return;
    }
    size_t i = 0;
    for (auto _ : state) {
      auto frame = (*warm)->Frame(i);
      benchmark::DoNotOptimize(frame->depth.data.data());
      i = (i + 1) % (*warm)->size();
    }
    state.counters["cache_hits"] = static_cast<double>((*warm)->cache_hits());
  }
  state.SetItemsProcessed(state.iterations());
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RenderedSequenceFramesWarmCache)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace perceptbench

// main(): tests/bench/common/bench_main.cpp (perceptbench's allocator settings).
