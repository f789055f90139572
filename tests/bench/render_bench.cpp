// Render throughput of the OSMesa renderer on the YCB mustard bottle (~16k triangles) from the 80
// views of PCL's tesselated sphere (icosahedron level-1 face centres), one core (LP_NUM_THREADS=0),
// including read-back of depth + RGB + mask and unprojection to an organized PointXYZRGB cloud.
// Goals (issue #3): >= 300 views/s at 150x150 and >= 100 views/s at 640x480.
//
// The mesh comes from datasets/mesh_io LoadMesh (its diffuse colour as vertex colours: the texture is
// not shipped).
//
// Also times PCL's own renderer (pcl::apps::RenderViewsTesselatedSphere, VTK) on the same mesh in
// the same process and prints the ratio. That part needs an X server: run
//   LP_NUM_THREADS=0 xvfb-run -a build/tests/bench/render_bench
// Without a display the PCL benchmark is skipped with a message.
#include <benchmark/benchmark.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <string>

#include "datasets/core/data_root.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "tests/renderers/osmesa/mesh_test_util.h"
#include "tests/renderers/osmesa/pcl_render_util.h"

namespace perceptbench {
namespace {

constexpr const char* kMeshPath = "ycb/YcbMustardBottle/textured_simple_reoriented.obj";
constexpr double kPclViewAngleDeg = 57.0;  // PCL's default vertical view angle

struct Fixture {
  std::string error;
  Mesh mesh;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double camera_distance_m = 0;  // PCL's effective viewing distance: 2 x largest bounding-box side
  std::vector<Pose> poses;       // T_world_cam, object centred at its centroid
  std::unique_ptr<Renderer> renderers[2];  // [0] default (two-sided), [1] cull_back_faces
  MeshHandle handles[2] = {-1, -1};
};

Fixture& GetFixture() {
  static Fixture* f = [] {
    auto* fx = new Fixture;
    auto path = FindDataPath(kMeshPath);
    if (!path.ok()) {
      fx->error = path.status().message();
      return fx;
    }
    auto mesh = LoadMesh(*path);
    if (!mesh.ok()) {
      fx->error = mesh.status().message();
      return fx;
    }
    fx->mesh = std::move(mesh).value();
    fx->centroid = testing::AreaWeightedCentroid(fx->mesh);
    fx->camera_distance_m = 2.0 * fx->mesh.Bounds().sizes().maxCoeff();
    ViewSamplingParams vp;
    vp.kind = ViewKind::kIcosahedronFaces;
    vp.subdivision_level = 1;
    vp.radius_m = fx->camera_distance_m;
    fx->poses = SampleViews(vp).value();
    for (int cull = 0; cull < 2; ++cull) {
      OsmesaOptions options;
      options.cull_back_faces = cull == 1;
      auto r = CreateOsmesaRenderer(options);
      if (!r.ok()) {
        fx->error = r.status().message();
        return fx;
      }
      fx->renderers[cull] = std::move(r).value();
      fx->handles[cull] = fx->renderers[cull]->Upload(fx->mesh).value();
    }
    return fx;
  }();
  return *f;
}

// Views per second measured by each benchmark (last run), wall clock and process CPU time, for the
// summary printed at the end. On a busy machine the CPU-time rate is the better estimate of what
// one idle core achieves (LP_NUM_THREADS=0 keeps llvmpipe on the calling thread).
struct Rate {
  double wall = 0, cpu = 0;
};
std::map<std::string, Rate>& Rates() {
  static std::map<std::string, Rate> rates;
  return rates;
}

double ProcessCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

CameraIntrinsics IntrinsicsFor(int width, int height) {
  if (width == 640 && height == 480) return CameraIntrinsics::KinectV1();  // fx = fy = 525
  // PCL's square window with a 57-degree vertical view angle.
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fy = (height / 2.0) / std::tan(kPclViewAngleDeg / 2.0 * M_PI / 180.0);
  k.fx = k.fy;
  k.cx = (width - 1) / 2.0;
  k.cy = (height - 1) / 2.0;
  return k;
}

// range(2) = what one view includes: 0 depth only, 1 depth + rgb + mask, 2 (the goal metric)
// depth + rgb + mask + organized PointXYZRGB cloud. range(3) = 1: OsmesaOptions::cull_back_faces
// (lossless for this closed mesh seen from outside; the goal metric uses the default, 0).
void BM_OsmesaTesselatedSphere80Views(benchmark::State& state) {
  Fixture& f = GetFixture();
  if (!f.error.empty()) {
    state.SkipWithError(f.error.c_str());
    return;
  }
  const CameraIntrinsics k = IntrinsicsFor(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  Pose T_world_obj = Pose::Identity();
  T_world_obj.translation() = -f.centroid;
  const int mode = static_cast<int>(state.range(2));
  const int cull = static_cast<int>(state.range(3));
  Renderer& renderer = *f.renderers[cull];
  const std::vector<RenderItem> items = {{f.handles[cull], T_world_obj, 1}};
  RenderOptions options;
  options.rgb = options.mask = mode >= 1;
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  size_t valid = 0;
  int64_t views = 0;
  double seconds = 0, cpu_seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = ProcessCpuSeconds();
    for (const Pose& T_world_cam : f.poses) {
      auto view = renderer.Render(k, T_world_cam, items, options);
      if (!view.ok()) {
        state.SkipWithError(view.status().message().c_str());
        return;
      }
      if (mode >= 2) ToOrganizedCloud(*view, &cloud);
      benchmark::DoNotOptimize(cloud.points.data());
      if (views == 0) {  // first pass only: keep the count out of the timed work
        valid += std::count_if(view->depth.data.begin(), view->depth.data.end(), [](float z) { return z > 0; });
      }
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu_seconds += ProcessCpuSeconds() - cpu_start;
    views += static_cast<int64_t>(f.poses.size());
  }
  state.SetItemsProcessed(views);
  state.counters["views_per_s"] = benchmark::Counter(static_cast<double>(views), benchmark::Counter::kIsRate);
  state.counters["valid_px_per_view"] = static_cast<double>(valid) / f.poses.size();
  state.counters["triangles"] = static_cast<double>(f.mesh.triangles.size());
  if (mode == 2) {
    Rates()[std::string(cull ? "osmesa_cull_" : "osmesa_") + std::to_string(k.width) + "x" + std::to_string(k.height)] =
        {views / seconds, views / cpu_seconds};
  }
  state.SetLabel(renderer.Description());
}
BENCHMARK(BM_OsmesaTesselatedSphere80Views)
    ->ArgNames({"w", "h", "outputs", "cull"})
    ->Args({150, 150, 2, 0})
    ->Args({640, 480, 2, 0})
    ->Args({150, 150, 0, 0})
    ->Args({640, 480, 0, 0})
    ->Args({640, 480, 1, 0})
    ->Args({150, 150, 2, 1})
    ->Args({640, 480, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()  // CPU column = all threads; with LP_NUM_THREADS=0 it equals one core's work
    ->MinTime(2.0);

void BM_PclRenderViewsTesselatedSphere80Views(benchmark::State& state) {
#ifdef PB_HAVE_PCL_APPS
  Fixture& f = GetFixture();
  if (!f.error.empty()) {
    state.SkipWithError(f.error.c_str());
    return;
  }
  if (!testing::XDisplayAvailable()) {
    state.SkipWithError("no X display for PCL's VTK renderer: run under `xvfb-run -a`");
    return;
  }
  const int resolution = static_cast<int>(state.range(0));
  int64_t views = 0;
  double seconds = 0, cpu_seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = ProcessCpuSeconds();
    const testing::PclViews v = testing::RenderWithPcl(f.mesh, resolution);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu_seconds += ProcessCpuSeconds() - cpu_start;
    views += static_cast<int64_t>(v.clouds.size());
    benchmark::DoNotOptimize(v.clouds.data());
  }
  state.SetItemsProcessed(views);
  state.counters["views_per_s"] = benchmark::Counter(static_cast<double>(views), benchmark::Counter::kIsRate);
  Rates()["pcl_" + std::to_string(resolution) + "x" + std::to_string(resolution)] = {views / seconds,
                                                                                     views / cpu_seconds};
#else
  state.SkipWithError("built without PCL apps (pcl/apps/render_views_tesselated_sphere.h, libpcl_apps)");
#endif
}
// Process CPU time includes PCL's worker thread and VTK's in-process llvmpipe (not the X server).
BENCHMARK(BM_PclRenderViewsTesselatedSphere80Views)
    ->Arg(150)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(2);

}  // namespace
}  // namespace perceptbench

int main(int argc, char** argv) {
  // llvmpipe on the calling thread only: "one core", and no exit hang (reliability.md 1.4).
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  auto& rates = perceptbench::Rates();
  std::printf("\nrender_bench summary (views/s, 80 views of the YCB mustard bottle, LP_NUM_THREADS=%s)\n",
              std::getenv("LP_NUM_THREADS"));
  std::printf("  %-20s %12s %12s\n", "", "wall", "cpu");
  for (const auto& [name, rate] : rates) {
    std::printf("  %-20s %12.1f %12.1f\n", name.c_str(), rate.wall, rate.cpu);
  }
  const auto ours = rates.find("osmesa_150x150"), pcl = rates.find("pcl_150x150");
  if (ours != rates.end() && pcl != rates.end()) {
    std::printf("  ratio osmesa / PCL RenderViewsTesselatedSphere at 150x150: %.1fx wall, %.1fx cpu\n",
                ours->second.wall / pcl->second.wall, ours->second.cpu / pcl->second.cpu);
  } else {
    std::printf("  ratio to PCL: not measured (PCL part skipped; run under `xvfb-run -a`)\n");
  }
  return 0;
}
