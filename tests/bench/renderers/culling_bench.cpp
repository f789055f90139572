// Building-floor render throughput of the OSMesa renderer with and without view-frustum culling
// (issue 14, "Speed"; one core). The scene: one furnished floor of the procedural building generator
// (BuildingParams defaults with num_floors = 1, seed 3: corridor, rooms, stairwell, furniture and
// objects; exported as one mesh), the camera on the route through every room (RouteParams defaults,
// 1 m high, level).
//   BM_RouteRgbd      RGB + depth + mask along the route, then Kinect v1 noise (ApplyKinectNoise,
//                     Nguyen 2012 model) with the default engine or the sequences' fast one:
//                     frames/s at 320x240 and 640x480 (goals >= 300 and >= 100).
//   BM_RouteRgbdStage the same views, render only or noise only, to split the frame time.
//   BM_DepthViews     depth-only 80x60 views at the route poses, each its own Render and read-back
//                     (the particle filter's case, goal >= 3000 views/s), of the furnished floor as one
//                     mesh, of the planes-only model a localizer gets, and of the furnished floor as
//                     the structure plus one item per object at the level of detail
//                     lod::PickLodLevel picks for the view (datasets/lod; depth within the LOD budget
//                     of the full mesh, not identical).
// Run on a quiet machine with one llvmpipe thread:
//   LP_NUM_THREADS=0 build/tests/bench/renderers/culling_bench
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "datasets/lod/lod_chain.h"
#include "datasets/worlds/building.h"
#include "datasets/worlds/building_export.h"
#include "datasets/worlds/routes.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/sensors/kinect_model.h"

namespace perceptbench {
namespace {

struct Floor {
  Mesh furnished, planes, structure;
  std::map<std::string, lod::LodChain> chains;         // per model id
  std::vector<std::pair<std::string, Pose>> objects;  // model id, T_world_obj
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
    f.structure = worlds::StructureMesh(b, /*planes_only=*/false);
    for (const auto& [id, model] : b.models) f.chains[id] = lod::BuildLodChain(*model.mesh).value();
    for (const worlds::WorldObject& o : b.objects) f.objects.emplace_back(o.model_id, o.T_world_obj);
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

// The structure and every object's levels of detail in one renderer (culled).
struct LodSetup {
  std::unique_ptr<Renderer> renderer;
  MeshHandle structure = -1;
  std::map<std::string, std::vector<MeshHandle>> levels;  // per model id
};

LodSetup& GetLodSetup() {
  static auto* s = new LodSetup;
  if (!s->renderer) {
    s->renderer = CreateOsmesaRenderer().value();
    s->structure = s->renderer->Upload(TheFloor().structure).value();
    for (const auto& [id, chain] : TheFloor().chains) {
      for (const Mesh& level : chain.levels) s->levels[id].push_back(s->renderer->Upload(level).value());
    }
  }
  return *s;
}

// The structure plus each object at the level picked for this view.
std::vector<RenderItem> LodItems(const LodSetup& s, const CameraIntrinsics& k, const Pose& T_world_cam) {
  std::vector<RenderItem> items = {{s.structure, Pose::Identity(), 1}};
  const Pose T_cam_world = T_world_cam.inverse();
  for (const auto& [id, T_world_obj] : TheFloor().objects) {
    const int level = lod::PickLodLevel(TheFloor().chains.at(id), k, T_cam_world * T_world_obj, lod::kLodMaxErrorPx);
    items.push_back({s.levels.at(id)[level], T_world_obj, 1});
  }
  return items;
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

// Args: width, culled (0/1), stage (0 render + noise, 1 render only, 2 noise only), engine (0 the
// Kinect model's default mt19937_64 draws and reference stages, 1 the xoshiro256++ / ziggurat engine
// and fast stages of rendered sequences, renderers/sensors/kinect_model_fast.h, 2 the xoshiro128++
// lanes / Box-Muller engine and its vectorised float stages, renderers/sensors/kinect_model_simd.h).
void BM_RouteRgbd(benchmark::State& state) {
  const int width = int(state.range(0)), stage = int(state.range(2));
  Setup& s = GetSetup(state.range(1) != 0, false);
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(width, width * 3 / 4);
  const std::vector<Pose> poses = RouteSample(100);
  const std::vector<RenderItem> items = {{s.mesh, Pose::Identity(), 1}};
  RenderOptions options;  // rgb + depth + mask
  KinectNoiseParams noise;
  if (state.range(3) == 1) noise.generator = KinectNoiseParams::Generator::kXoshiroZiggurat;
  if (state.range(3) == 2) noise.generator = KinectNoiseParams::Generator::kXoshiro128Lanes;
  const RenderedView fixed = s.renderer->Render(k, poses[0], items, options).value();
  int64_t views = 0, submitted = 0;
  uint64_t seed = 1;
  for (auto _ : state) {
    for (const Pose& T_world_cam : poses) {
      RenderedView rendered;  // noise only: the noise applies to `fixed`, the view at the first pose
      if (stage != 2) {
        rendered = s.renderer->Render(k, T_world_cam, items, options).value();
        submitted += s.renderer->LastRenderStats().triangles_submitted;
      }
      const RenderedView& clean = stage == 2 ? fixed : rendered;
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
    ->ArgNames({"width", "culled", "stage", "engine"})
    ->Args({320, 1, 0, 0})
    ->Args({320, 0, 0, 0})
    ->Args({640, 1, 0, 0})
    ->Args({640, 0, 0, 0})
    ->Args({320, 1, 0, 1})
    ->Args({640, 1, 0, 1})
    ->Args({320, 1, 0, 2})
    ->Args({640, 1, 0, 2})
    ->Args({320, 1, 1, 0})
    ->Args({320, 0, 1, 0})
    ->Args({320, 1, 2, 0})
    ->Args({320, 1, 2, 1})
    ->Args({320, 1, 2, 2})
    ->Args({640, 1, 1, 0})
    ->Args({640, 0, 1, 0})
    ->Args({640, 1, 2, 0})
    ->Args({640, 1, 2, 1})
    ->Args({640, 1, 2, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->MinTime(2.0);

// Args: culled (0/1), scene (0 furnished one mesh, 1 planes only, 2 structure + objects at their LOD;
// the level pick is timed with the render).
void BM_DepthViews(benchmark::State& state) {
  const int scene = int(state.range(1));
  Setup& s = GetSetup(state.range(0) != 0, scene == 1);
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(80, 60);
  const std::vector<Pose> poses = RouteSample(500);
  Renderer* renderer = scene == 2 ? GetLodSetup().renderer.get() : s.renderer.get();
  std::vector<RenderItem> items = {{s.mesh, Pose::Identity(), 1}};
  RenderOptions options;
  options.rgb = false;
  options.mask = false;
  int64_t views = 0, submitted = 0;
  for (auto _ : state) {
    for (const Pose& T_world_cam : poses) {
      if (scene == 2) items = LodItems(GetLodSetup(), k, T_world_cam);
      const RenderedView view = renderer->Render(k, T_world_cam, items, options).value();
      submitted += renderer->LastRenderStats().triangles_submitted;
      benchmark::DoNotOptimize(view.depth.data.data());
    }
    views += int64_t(poses.size());
  }
  Report(state, views, submitted, s, scene == 1 ? TheFloor().planes : TheFloor().furnished);
}
BENCHMARK(BM_DepthViews)
    ->ArgNames({"culled", "scene"})
    ->Args({1, 0})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace perceptbench

// main(): tests/bench/common/bench_main.cpp (perceptbench's allocator settings).
