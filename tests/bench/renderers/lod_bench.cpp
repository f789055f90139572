// Levels of detail on the YCB mustard bottle's 80 training views at 150x150 (issue 14 goal:
// >= 2000 views/s; one core). Each view renders depth + mask and reads both back, the object drawn at
// its full mesh (lod = 0) or at the level lod::PickLodLevel picks with lod::kLodMaxErrorPx (lod = 1).
// The chain is built once (BuildLodChain; its build time is reported on stderr, not timed here).
//   LP_NUM_THREADS=0 build/tests/bench/renderers/lod_bench
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "datasets/lod/lod_chain.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "tests/renderers/osmesa/training_views.h"

namespace perceptbench {
namespace {

struct LodFixture {
  testing::TrainingViews views;
  lod::LodChain chain;
  std::unique_ptr<Renderer> renderer;
  std::vector<MeshHandle> handles;
};

// Built on first use and never destroyed (OSMesa contexts must not be torn down from static destructors).
LodFixture* GetLodFixture() {
  static LodFixture* f = [] {
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    auto* fx = new LodFixture;
    fx->views = testing::MustardTrainingViews();
    if (!fx->views.error.empty()) return fx;
    const auto start = std::chrono::steady_clock::now();
    fx->chain = lod::BuildLodChain(fx->views.mesh).value();
    const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "lod chain of %zu triangles built in %.2f s:", fx->views.mesh.triangles.size(), build_s);
    for (size_t i = 0; i < fx->chain.levels.size(); ++i) {
      std::fprintf(stderr, " L%zu %zu tris %.3f mm;", i, fx->chain.levels[i].triangles.size(),
                   fx->chain.deviation_m[i] * 1e3);
    }
    std::fprintf(stderr, "\n");
    fx->renderer = CreateOsmesaRenderer().value();
    for (const Mesh& level : fx->chain.levels) fx->handles.push_back(fx->renderer->Upload(level).value());
    return fx;
  }();
  return f;
}

void BM_MustardTrainingViews(benchmark::State& state) {
  LodFixture* f = GetLodFixture();
  if (!f->views.error.empty()) {
    state.SkipWithError(f->views.error.c_str());
    return;
  }
  const bool use_lod = state.range(0) != 0;
  const CameraIntrinsics k = testing::PclWindow(int(state.range(1)));
  RenderOptions options;
  options.rgb = false;
  std::vector<std::vector<RenderItem>> items;  // per view, the level picked once (it depends on the pose only)
  double triangles = 0;
  for (const Pose& T_world_cam : f->views.poses) {
    const int level =
        use_lod ? lod::PickLodLevel(f->chain, k, T_world_cam.inverse() * f->views.T_world_obj, lod::kLodMaxErrorPx)
                : 0;
    items.push_back({{f->handles[level], f->views.T_world_obj, 1}});
    triangles += double(f->chain.levels[level].triangles.size()) / f->views.poses.size();
  }
  int64_t views = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < f->views.poses.size(); ++i) {
      const RenderedView view = f->renderer->Render(k, f->views.poses[i], items[i], options).value();
      benchmark::DoNotOptimize(view.depth.data.data());
    }
    views += int64_t(f->views.poses.size());
  }
  state.counters["views_per_s"] = benchmark::Counter(double(views), benchmark::Counter::kIsRate);
  state.counters["tris_drawn"] = triangles;
  state.SetLabel(f->renderer->Description());
}
BENCHMARK(BM_MustardTrainingViews)
    ->ArgNames({"lod", "size"})
    ->Args({0, 150})
    ->Args({1, 150})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace perceptbench

// main(): tests/bench/common/bench_main.cpp (perceptbench's allocator settings).
