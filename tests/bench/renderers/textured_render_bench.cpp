// Textured RGB-D render throughput of the OSMesa renderer (issue 15 goal: >= 300 views/s at 640 x 480
// for a 10k-triangle textured object on one core). The object: a 12 cm latitude-longitude sphere of
// exactly 10,000 triangles (51 rings x 100 segments) with uvs, textured with 1024 x 512 rich label
// artwork (datasets/textures); 80 views on a 0.3 m sphere around it (the object covers ~11% of the image). Each view
// renders RGB (trilinear or 16x anisotropic), depth and mask and reads all three back; two-sided (the
// renderer's default) or with back faces culled.
// Run on an idle machine with one llvmpipe thread:
//   LP_NUM_THREADS=0 build/tests/bench/renderers/textured_render_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "datasets/textures/label_artwork.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "tests/renderers/osmesa/mesh_test_util.h"

namespace perceptbench {
namespace {

constexpr int kRings = 51, kSegments = 100;  // 2 * 100 pole triangles + 49 * 200 = 10,000

Mesh TexturedSphere(double radius_m) {
  Mesh m = testing::LatLongSphere(radius_m, kRings, kSegments);
  auto art = textures::MakeLabelArtwork(textures::ArtworkStyle::kRich, 1024, 512, 15);
  m.texture = std::make_shared<RgbImage>(std::move(art).value());
  return m;
}

std::vector<Pose> ViewsAround(double distance_m, int count) {
  std::vector<Pose> poses;
  for (int i = 0; i < count; ++i) {  // a Fibonacci sphere of directions
    const double z = 1 - (2 * i + 1.0) / count, r = std::sqrt(1 - z * z), phi = i * M_PI * (3 - std::sqrt(5.0));
    const Eigen::Vector3d eye = distance_m * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
    const Eigen::Vector3d up = std::abs(z) > 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
    poses.push_back(LookAt(eye, Eigen::Vector3d::Zero(), up));
  }
  return poses;
}

// One renderer per back-face setting (the default two-sided one, and OsmesaOptions::cull_back_faces,
// which is lossless for a closed mesh such as this sphere), created on first use and never destroyed
// (destroying OSMesa contexts from static destructors at exit crashes in llvmpipe's teardown).
struct TexturedSetup {
  std::unique_ptr<Renderer> renderer;
  MeshHandle handle = -1;
};

void BM_TexturedRgbdViews(benchmark::State& state) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  static auto* setups = new TexturedSetup[2];
  static const Mesh mesh = TexturedSphere(0.06);
  TexturedSetup& setup = setups[state.range(1) != 0];
  if (!setup.renderer) {
    OsmesaOptions osmesa;
    osmesa.cull_back_faces = state.range(1) != 0;
    auto created = CreateOsmesaRenderer(osmesa);
    if (!created.ok()) {
      state.SkipWithError(created.status().message().c_str());
      return;
    }
    setup.renderer = std::move(created).value();
    setup.handle = setup.renderer->Upload(mesh).value();
  }
  Renderer* renderer = setup.renderer.get();
  const MeshHandle handle = setup.handle;
  static const std::vector<Pose> poses = ViewsAround(0.3, 80);
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  RenderOptions options;  // rgb + depth + mask
  options.max_anisotropy = float(state.range(0));
  const std::vector<RenderItem> items = {{handle, Pose::Identity(), 1}};
  int64_t views = 0;
  for (auto _ : state) {
    for (const Pose& T_world_cam : poses) {
      auto view = renderer->Render(k, T_world_cam, items, options);
      if (!view.ok()) {
        state.SkipWithError(view.status().message().c_str());
        return;
      }
      benchmark::DoNotOptimize(view->rgb.data.data());
    }
    views += int64_t(poses.size());
  }
  state.counters["views_per_s"] = benchmark::Counter(double(views), benchmark::Counter::kIsRate);
  state.counters["triangles"] = double(mesh.triangles.size());
  state.counters["max_anisotropy_gl"] = renderer->MaxTextureAnisotropy();
  state.SetLabel(renderer->Description());
}
BENCHMARK(BM_TexturedRgbdViews)
    ->ArgNames({"anisotropy", "cull_back"})
    ->Args({1, 0})
    ->Args({16, 0})
    ->Args({1, 1})
    ->Args({16, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace perceptbench

// main(): tests/bench/common/bench_main.cpp (perceptbench's allocator settings).
