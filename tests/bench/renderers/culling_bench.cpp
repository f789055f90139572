// Building-floor render throughput of the OSMesa renderer with and without view-frustum culling
// (issue 14, "Speed"; one core). The scene: one furnished floor of the procedural building generator
// (BuildingParams defaults with num_floors = 1, seed 3: corridor, rooms, stairwell, furniture and
// objects; exported as one mesh), the camera on the route through every room (RouteParams defaults,
// 1 m high, level).
//   BM_RouteRgbd      RGB + depth + mask along the route, then Kinect v1 noise (ApplyKinectNoise,
//                     Nguyen 2012 model): frames/s at 320x240 and 640x480 (goals >= 300 and >= 100).
//   BM_RouteRgbdStage the same views, render only or noise only, to split the frame time.
//   BM_DepthViews     depth-only 80x60 views at the route poses, each its own Render and read-back
//                     (the particle filter's case, goal >= 3000 views/s), of the furnished floor and of
//                     the planes-only model a localizer gets.
// Run on a quiet machine with one llvmpipe thread:
//   LP_NUM_THREADS=0 build/tests/bench/renderers/culling_bench
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include "datasets/worlds/building.h"
#include "datasets/worlds/building_export.h"
#include "datasets/worlds/routes.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/sensors/kinect_model.h"

namespace perceptbench {
namespace {

struct Floor {
  Mesh furnished, planes;
  std::vector<Pose> route;  // every pose of the route trajectory
  int rooms = 0;
};

const Floor& TheFloor() {
  static const Floor floor = [] {
    worlds::BuildingParams params;
    params.num_floors = 1;
    const worlds::Building b = worlds::GenerateBuilding(params, 3).value();
    Floor f;
    f.furnished = worlds::BuildingMesh(b);
    f.planes = worlds::StructureMesh(b, /*planes_only=*/true);
    const Trajectory route =
        worlds::MakeRouteTrajectory(b, 0, worlds::RoomTour(b, 0), worlds::RouteParams{}, 1).value();
    for (const StampedPose& p : route) f.route.push_back(p.pose());
    f.rooms = int(b.rooms.size());
    return f;
  }();
  return floor;
}

// One renderer per culling setting and scene mesh, created on first use (Google Benchmark runs every
// benchmark on the main thread) and never destroyed: destroying OSMesa contexts from static destructors
// at exit crashes in llvmpipe's teardown.
struct Setup {
  std::unique_ptr<Renderer> renderer;
  MeshHandle mesh = -1;
};

Setup& GetSetup(bool culled, bool planes_only) {
  static auto* setups = new Setup[2][2];
  Setup& s = setups[culled][planes_only];
  if (!s.renderer) {
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    OsmesaOptions options;
    options.frustum_culling = culled;
    s.renderer = CreateOsmesaRenderer(options).value();
    s.mesh = s.renderer->Upload(planes_only ? TheFloor().planes : TheFloor().furnished).value();
  }
  return s;
}

// Poses at which a benchmark iterates: `count` evenly along the route.
std::vector<Pose> RouteSample(int count) {
  const std::vector<Pose>& route = TheFloor().route;
  std::vector<Pose> poses;
  for (int i = 0; i < count; ++i) poses.push_back(route[size_t(i) * route.size() / count]);
  return poses;
}

void Report(benchmark::State& state, int64_t views, int64_t submitted, const Setup& s, const Mesh& mesh) {
  state.counters["frames_per_s"] = benchmark::Counter(double(views), benchmark::Counter::kIsRate);
  state.counters["tris_total"] = double(mesh.triangles.size());
  state.counters["tris_submitted"] = views > 0 ? double(submitted) / views : 0.0;
  state.counters["rooms"] = TheFloor().rooms;
  state.SetLabel(s.renderer->Description());
}

// Args: width, culled (0/1), stage (0 render + noise, 1 render only, 2 noise only).
void BM_RouteRgbd(benchmark::State& state) {
  const int width = int(state.range(0)), stage = int(state.range(2));
  Setup& s = GetSetup(state.range(1) != 0, false);
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(width, width * 3 / 4);
  const std::vector<Pose> poses = RouteSample(100);
  const std::vector<RenderItem> items = {{s.mesh, Pose::Identity(), 1}};
  RenderOptions options;  // rgb + depth + mask
  const KinectNoiseParams noise;
  const RenderedView fixed = s.renderer->Render(k, poses[0], items, options).value();
  int64_t views = 0, submitted = 0;
  uint64_t seed = 1;
  for (auto _ : state) {
    for (const Pose& T_world_cam : poses) {
      RenderedView clean = fixed;
      if (stage != 2) {
        clean = s.renderer->Render(k, T_world_cam, items, options).value();
        submitted += s.renderer->LastRenderStats().triangles_submitted;
      }
      if (stage != 1) {
        const RenderedView noisy = ApplyKinectNoise(clean, noise, seed++).value();
        benchmark::DoNotOptimize(noisy.depth.data.data());
      }
      benchmark::DoNotOptimize(clean.depth.data.data());
    }
    views += int64_t(poses.size());
  }
  Report(state, views, stage == 2 ? 0 : submitted, s, TheFloor().furnished);
}
BENCHMARK(BM_RouteRgbd)
    ->ArgNames({"width", "culled", "stage"})
    ->Args({320, 1, 0})
    ->Args({320, 0, 0})
    ->Args({640, 1, 0})
    ->Args({640, 0, 0})
    ->Args({320, 1, 1})
    ->Args({320, 1, 2})
    ->Args({640, 1, 1})
    ->Args({640, 1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->MinTime(2.0);

// Args: culled (0/1), planes_only (0/1).
void BM_DepthViews(benchmark::State& state) {
  const bool planes_only = state.range(1) != 0;
  Setup& s = GetSetup(state.range(0) != 0, planes_only);
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(80, 60);
  const std::vector<Pose> poses = RouteSample(500);
  const std::vector<RenderItem> items = {{s.mesh, Pose::Identity(), 1}};
  RenderOptions options;
  options.rgb = false;
  options.mask = false;
  int64_t views = 0, submitted = 0;
  for (auto _ : state) {
    for (const Pose& T_world_cam : poses) {
      const RenderedView view = s.renderer->Render(k, T_world_cam, items, options).value();
      submitted += s.renderer->LastRenderStats().triangles_submitted;
      benchmark::DoNotOptimize(view.depth.data.data());
    }
    views += int64_t(poses.size());
  }
  Report(state, views, submitted, s, planes_only ? TheFloor().planes : TheFloor().furnished);
}
BENCHMARK(BM_DepthViews)
    ->ArgNames({"culled", "planes_only"})
    ->Args({1, 0})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace perceptbench

BENCHMARK_MAIN();
