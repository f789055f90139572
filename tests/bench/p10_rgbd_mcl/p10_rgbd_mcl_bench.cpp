// p10 (Fallon and Leonard 2012) speed, issue 24 "Speed" (one core, LP_NUM_THREADS=0, CPU time):
//   BM_Eq9to11Update     one measurement update: 150 particles x 200 points x 30 planes, Eqs. 9-11 plus
//                        the weight normalisation (goal <= 2 ms; the paper: 100 ms a frame at 10 Hz).
//                        Arg: 0 infinite planes (the vectorised form), 1 bounded polygons.
//   BM_Algorithm1        plane extraction on one 640 x 480 depth frame of a 6 x 4 x 2.5 m box room.
//   BM_Algorithms1and2   the same plus transforming the planes to the world and merging them with the
//                        previous frame's (goal <= 20 ms a frame for both).
//   BM_DepthViewsOnePerDraw  depth-only views of the planes-only floor (worlds defaults, one floor,
//                        seed 3), each its own Render and read-back (the one-view-per-draw candidate of
//                        the many-views path), at 16x12, 32x24, 64x48 and 80x60 (goal >= 6000 views/s
//                        at 16x12).
//   BM_DepthViews        the three candidates of renderers/depth_views.h on the same floor: one view per
//                        draw, an atlas of tiles in one framebuffer, instanced tiles (gl_InstanceID);
//                        args: method (0 one per draw, 1 atlas, 2 instanced), width (16, 32, 64; height
//                        3/4 of it), views per call (150 particles, 1000 particles).
// Run on a quiet machine:  LP_NUM_THREADS=0 build/tests/bench/p10_rgbd_mcl/p10_rgbd_mcl_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

#include "datasets/worlds/building.h"
#include "datasets/worlds/building_export.h"
#include "datasets/worlds/routes.h"
#include "methods/p10_rgbd_mcl/likelihood.h"
#include "methods/p10_rgbd_mcl/plane_extraction.h"
#include "methods/p10_rgbd_mcl/plane_merging.h"
#include "renderers/depth_views.h"
#include "renderers/osmesa/osmesa_renderer.h"

namespace perceptbench::p10 {
namespace {

// 30 planes around a 6 x 6 m submap: vertical walls at random headings and offsets, floor, ceiling;
// each a 4 x 2.5 m polygon; 200 level-frame points within 5 m; 150 particle poses within 0.5 m.
struct UpdateCase {
  std::vector<PlanarPolygon> planes;
  Eigen::Matrix4Xf points{4, 200};
  std::vector<Eigen::Vector3d> particles;
};

const UpdateCase& TheUpdateCase() {
  static const UpdateCase c = [] {
    UpdateCase u;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 30; ++i) {
      const double a = i < 28 ? 2 * 3.14159265358979 * unit(rng) : 0.0;
      const Eigen::Vector3d n = i < 28 ? Eigen::Vector3d(std::cos(a), std::sin(a), 0) : Eigen::Vector3d::UnitZ();
      const double offset = i < 28 ? 6.0 * unit(rng) - 3.0 : (i == 28 ? 0.0 : 2.5);
      Eigen::Vector3d e1, e2;
      PlaneBasis(n, &e1, &e2);
      std::vector<Eigen::Vector3d> corners;
      for (double s : {-2.0, 2.0}) {
        for (double t : {-1.25, 1.25}) corners.push_back(offset * n + s * e1 + t * e2 + Eigen::Vector3d(0, 0, 1.25));
      }
      u.planes.push_back(PolygonOnPlane(corners, n, n.dot(corners[0]), 0));
    }
    for (int i = 0; i < 200; ++i) u.points.col(i) << float(5 * unit(rng)), float(4 * unit(rng) - 2), float(2.5 * unit(rng)), 1.0f;
    for (int i = 0; i < 150; ++i) u.particles.emplace_back(unit(rng) - 0.5, unit(rng) - 0.5, 0.2 * unit(rng));
    return u;
  }();
  return c;
}

void BM_Eq9to11Update(benchmark::State& state) {
  const UpdateCase& c = TheUpdateCase();
  LikelihoodParams params;
  params.distance = state.range(0) == 0 ? DistanceKind::kInfinitePlane : DistanceKind::kPolygon;
  std::vector<size_t> subset(c.planes.size());
  for (size_t i = 0; i < subset.size(); ++i) subset[i] = i;
  std::vector<double> w(c.particles.size(), 1.0 / double(c.particles.size()));
  for (auto _ : state) {
    const LikelihoodTerms terms(params);
    const PlaneRows rows = PlaneRowsOf(c.planes, subset);
    std::vector<double> log_p(c.particles.size());
    for (size_t i = 0; i < c.particles.size(); ++i) {
      const Eigen::Vector3d& x = c.particles[i];
      if (params.distance == DistanceKind::kInfinitePlane) {
        log_p[i] = LogLikelihoodInfinite(c.points, x, 0.0, rows, terms);
      } else {
        Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
        T.linear() = Eigen::AngleAxisf(float(x.z()), Eigen::Vector3f::UnitZ()).toRotationMatrix();
        T.translation() = Eigen::Vector3f(float(x.x()), float(x.y()), 0.0f);
        log_p[i] = LogLikelihood(T * c.points.topRows<3>(), c.planes, subset, params);
      }
    }
    const double best = *std::max_element(log_p.begin(), log_p.end());
    double sum = 0.0;
    for (size_t i = 0; i < w.size(); ++i) sum += (w[i] = std::exp(log_p[i] - best));
    for (double& v : w) v /= sum;
    benchmark::DoNotOptimize(w.data());
  }
  state.counters["point_plane_pairs"] = 150.0 * 200.0 * 30.0;
}
BENCHMARK(BM_Eq9to11Update)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Depth of the inside of an axis-aligned box from T_world_camera (exact ray casts).
DepthImage BoxRoomDepth(const Eigen::AlignedBox3d& room, const CameraIntrinsics& k, const Pose& T) {
  DepthImage depth(k.width, k.height, 1, 0.0f);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d ray = k.Unproject(u, v, 1.0);
      const Eigen::Vector3d d = T.linear() * ray, o = T.translation();
      double t = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        if (d[a] > 1e-12) t = std::min(t, (room.max()[a] - o[a]) / d[a]);
        if (d[a] < -1e-12) t = std::min(t, (room.min()[a] - o[a]) / d[a]);
      }
      depth.at(u, v) = float(t);  // ray z = 1: t is the depth
    }
  }
  return depth;
}

Pose RoomCamera(double x, double yaw) {
  const Eigen::Vector3d eye(x, 2.0, 1.0);
  const Eigen::Vector3d forward(std::cos(yaw) * std::cos(0.26), std::sin(yaw) * std::cos(0.26), -std::sin(0.26));
  return LookAt(eye, eye + forward, Eigen::Vector3d::UnitZ());
}

void BM_Algorithm1(benchmark::State& state) {
  const Eigen::AlignedBox3d room(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4, 2.5));
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  const DepthImage depth = BoxRoomDepth(room, k, RoomCamera(1.2, 0.0));
  size_t planes = 0;
  for (auto _ : state) planes = ExtractPlanes(depth, RgbImage(), k, PlaneExtractionParams()).value().planes.size();
  state.counters["planes"] = double(planes);
}
BENCHMARK(BM_Algorithm1)->Unit(benchmark::kMillisecond);

void BM_Algorithms1and2(benchmark::State& state) {
  const Eigen::AlignedBox3d room(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4, 2.5));
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  const Pose prev_pose = RoomCamera(1.1, 0.05), pose = RoomCamera(1.2, 0.0);
  std::vector<PlanarPolygon> previous;
  const PlaneExtraction first = ExtractPlanes(BoxRoomDepth(room, k, prev_pose), RgbImage(), k, PlaneExtractionParams()).value();
  for (const PlanarPolygon& p : first.planes) previous.push_back(TransformPolygon(p, prev_pose));
  const DepthImage depth = BoxRoomDepth(room, k, pose);
  size_t merged = 0;
  for (auto _ : state) {
    std::vector<PlanarPolygon> all = previous;
    const PlaneExtraction now = ExtractPlanes(depth, RgbImage(), k, PlaneExtractionParams()).value();
    for (const PlanarPolygon& p : now.planes) all.push_back(TransformPolygon(p, pose));
    merged = MergePlanes(all, pose.translation(), PlaneMergingParams()).size();
  }
  state.counters["merged_planes"] = double(merged);
}
BENCHMARK(BM_Algorithms1and2)->Unit(benchmark::kMillisecond);

struct FloorViews {
  std::unique_ptr<Renderer> renderer;
  MeshHandle mesh = -1;
  std::unique_ptr<DepthViewRenderer> views;
  MeshHandle views_mesh = -1;
  size_t triangles = 0;
  std::vector<Pose> poses;  // 1000 evenly along the room tour
};

// Created on first use and never destroyed (OSMesa teardown from static destructors crashes llvmpipe).
FloorViews& TheFloorViews() {
  static auto* f = new FloorViews;
  if (!f->renderer) {
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    worlds::BuildingParams params;
    params.num_floors = 1;
    const worlds::Building b = worlds::GenerateBuilding(params, 3).value();
    const Mesh planes = worlds::StructureMesh(b, /*planes_only=*/true);
    f->triangles = planes.triangles.size();
    f->renderer = CreateOsmesaRenderer().value();
    f->mesh = f->renderer->Upload(planes).value();
    f->views = CreateOffscreenDepthViewRenderer().value();
    f->views_mesh = f->views->Upload(planes).value();
    const Trajectory route = worlds::MakeRouteTrajectory(b, 0, worlds::RoomTour(b, 0), worlds::RouteParams{}, 1).value();
    for (int i = 0; i < 1000; ++i) f->poses.push_back(route[size_t(i) * route.size() / 1000].pose());
  }
  return *f;
}

// Arg: width (height = 3/4 width).
void BM_DepthViewsOnePerDraw(benchmark::State& state) {
  FloorViews& f = TheFloorViews();
  const int width = int(state.range(0));
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(width, width * 3 / 4);
  const std::vector<RenderItem> items = {{f.mesh, Pose::Identity(), 1}};
  RenderOptions options;
  options.rgb = false;
  options.mask = false;
  int64_t views = 0, submitted = 0;
  for (auto _ : state) {
    for (const Pose& T_world_cam : f.poses) {
      const RenderedView view = f.renderer->Render(k, T_world_cam, items, options).value();
      submitted += f.renderer->LastRenderStats().triangles_submitted;
      benchmark::DoNotOptimize(view.depth.data.data());
    }
    views += int64_t(f.poses.size());
  }
  state.counters["views_per_s"] = benchmark::Counter(double(views), benchmark::Counter::kIsRate);
  state.counters["tris_total"] = double(f.triangles);
  state.counters["tris_submitted"] = views > 0 ? double(submitted) / double(views) : 0.0;
}
BENCHMARK(BM_DepthViewsOnePerDraw)->Arg(16)->Arg(32)->Arg(64)->Arg(80)->Unit(benchmark::kMillisecond);

void BM_DepthViews(benchmark::State& state) {
  FloorViews& f = TheFloorViews();
  const auto method = DepthViewsMethod(state.range(0));
  const int width = int(state.range(1));
  const size_t batch = size_t(state.range(2));
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(width, width * 3 / 4);
  std::vector<Pose> poses;  // evenly over the 1000
  for (size_t i = 0; i < batch; ++i) poses.push_back(f.poses[i * f.poses.size() / batch]);
  RenderOptions options;
  options.rgb = false;
  options.mask = false;
  std::vector<float> depth;
  int64_t views = 0;
  for (auto _ : state) {
    const Status s = f.views->RenderDepthViews(k, poses, f.views_mesh, method, &depth, options);
    if (!s.ok()) return state.SkipWithError(s.message().c_str());
    benchmark::DoNotOptimize(depth.data());
    views += int64_t(batch);
  }
  state.SetLabel(DepthViewsMethodName(method));
  state.counters["views_per_s"] = benchmark::Counter(double(views), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DepthViews)
    ->ArgsProduct({{0, 1, 2}, {16, 32, 64}, {150, 1000}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace perceptbench::p10

BENCHMARK_MAIN();
