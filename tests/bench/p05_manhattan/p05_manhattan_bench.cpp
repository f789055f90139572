// p05 (Olufs and Vincze) speed, issue 21 "Speed" (one core, CPU time), on 640 x 480 exact depth of an
// empty 6 x 4 x 2.5 m box room seen from (1.5, 1.2, 1.2 m) turned 0.4 rad, pitched 15 degrees down:
//   BM_Normals             hole fill + PCL integral-image normals (defaults; Arg 0 no fill, 1 diffusion,
//                          2 inpaint over a 5 % band of holes). The paper: 100 ms (PCL 0.9.0).
//   BM_Variant192          the variant's 192 hypotheses over every valid pixel (goal <= 50 ms; the
//                          paper: 305 ms threaded on a 2.2 GHz dual core).
//   BM_ConstrainedIcp      constrained ICP of the frame's labelled pixels (every pixel: ~300 k) against
//                          the per-label map of the previous frame's 2.5 cm cells, from a start 3 cm
//                          and 0.5 degrees away (goal <= 50 ms; the paper: 250 ms). Args: pixel stride,
//                          frame_cell_m in mm (0: every point; 25: per-label centroids of 2.5 cm cells).
//   BM_MapInsert           one frame's labelled pixels into the per-label OctoMap (the paper: 5 ms).
//   BM_MapperFrame         one whole frame of the paper's mapper (manhattan_mapper.h, defaults: normals,
//                          the variant's 192 draws, labels, local map, constrained ICP, map insert)
//                          after a first frame 5 cm and 0.6 degrees away; counters: each stage's ms
//                          (goal: constrained ICP <= 50 ms, the whole frame <= 100 ms). Arg: image width
//                          (Kinect v1 intrinsics scaled; 640 = native).
//   BM_MapperTour          the same mapper along a closed 12 m loop of the room (0.1 m a frame, 10
//                          degree turns at the corners: 156 frames); counters: registration and map
//                          ms per frame over the first and the last 30 frames (flat along a tour?),
//                          the map's cells at the end and the process's peak RSS (run it alone for a
//                          per-tour figure). Arg: image width.
// main() is pb_bench_main's: perceptbench's allocator settings (datasets/core/process_memory.h), so
// the per-frame buffers (PCL's integral images and normals, ~30 MB a 640 x 480 frame) are not mapped
// and faulted in again every frame, as in a run.
// Run on a quiet machine:  build/tests/bench/p05_manhattan/p05_manhattan_bench
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <sys/resource.h>

#include <cmath>
#include <limits>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/check.h"
#include "methods/p05_manhattan/constrained_icp.h"
#include "methods/p05_manhattan/label_map.h"
#include "methods/p05_manhattan/manhattan_mapper.h"
#include "methods/p05_manhattan/manhattan_msac.h"
#include "methods/p05_manhattan/normals.h"

namespace perceptbench::p05 {
namespace {

constexpr double kBenchPi = 3.14159265358979323846;

Pose BenchCamera(double x, double y, double yaw) {
  const double pitch = 15.0 * kBenchPi / 180.0;
  const Eigen::Vector3d eye(x, y, 1.2);
  const Eigen::Vector3d forward(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), -std::sin(pitch));
  return LookAt(eye, eye + forward, Eigen::Vector3d::UnitZ());
}

// Exact depth of the inside of the room [0, 6] x [0, 4] x [0, 2.5] m.
DepthImage RoomDepth(const CameraIntrinsics& k, const Pose& T_world_camera) {
  DepthImage depth(k.width, k.height, 1, 0.0f);
  const Eigen::Vector3d lo(0, 0, 0), hi(6, 4, 2.5);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d d = T_world_camera.linear() * k.Unproject(u, v, 1.0);  // unit camera z
      double t = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        if (d[a] > 1e-12) t = std::min(t, (hi[a] - T_world_camera.translation()[a]) / d[a]);
        if (d[a] < -1e-12) t = std::min(t, (lo[a] - T_world_camera.translation()[a]) / d[a]);
      }
      depth.at(u, v) = float(t);
    }
  }
  return depth;
}

struct BenchFrame {
  CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  Pose T_world_camera = BenchCamera(1.5, 1.2, 0.4);
  DepthImage depth;
  OrientedGrid grid;
  ScoringSet set;
  LabeledPoints labelled;  // camera frame, labels from the true rotation
};

const BenchFrame& TheFrame() {
  static const BenchFrame frame = [] {
    BenchFrame f;
    f.depth = RoomDepth(f.k, f.T_world_camera);
    Result<OrientedGrid> grid = EstimateIntegralNormals(f.depth, f.k, NormalParams(), nullptr);
    PB_CHECK(grid.ok()) << grid.status().message();
    f.grid = std::move(grid).value();
    f.set = CollectValidPixels(f.grid);
    const Eigen::Matrix3d R_cam_world = f.T_world_camera.linear().transpose();
    f.labelled = LabeledPointsOf(f.grid, LabelPixels(f.grid, R_cam_world, 5.0), false);
    return f;
  }();
  return frame;
}

void BM_Normals(benchmark::State& state) {
  const BenchFrame& f = TheFrame();
  DepthImage depth = f.depth;
  // Arg > 0: knock out every 20th row (5 % holes, 1 px tall) for the fill to work on.
  if (state.range(0) > 0) {
    for (int v = 0; v < depth.height; v += 20) {
      for (int u = 0; u < depth.width; ++u) depth.at(u, v) = 0.0f;
    }
  }
  NormalParams params;
  params.hole_fill = state.range(0) == 0 ? HoleFill::kNone : state.range(0) == 1 ? HoleFill::kDiffusion : HoleFill::kInpaint;
  for (auto _ : state) {
    Result<OrientedGrid> grid = EstimateIntegralNormals(depth, f.k, params, nullptr);
    benchmark::DoNotOptimize(grid);
  }
}
BENCHMARK(BM_Normals)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Variant192(benchmark::State& state) {
  const BenchFrame& f = TheFrame();
  uint64_t seed = 1;
  for (auto _ : state) {
    auto best = BestAtBudgets(f.set, {192}, {Scorer::kVariant}, ScoringParams(), 0.01, seed++);
    benchmark::DoNotOptimize(best);
  }
  state.counters["valid_pixels"] = double(f.set.size());
}
BENCHMARK(BM_Variant192)->Unit(benchmark::kMillisecond);

void BM_ConstrainedIcp(benchmark::State& state) {
  const BenchFrame& f = TheFrame();
  const Pose T_prev = BenchCamera(1.45, 1.18, 0.39);
  const CameraIntrinsics k = f.k;
  const DepthImage prev_depth = RoomDepth(k, T_prev);
  Result<OrientedGrid> prev = EstimateIntegralNormals(prev_depth, k, NormalParams(), nullptr);
  PB_CHECK(prev.ok());
  LabelOctreeMap map(0.025);
  map.Insert(LabeledPointsOf(prev.value(), LabelPixels(prev.value(), T_prev.linear().transpose(), 5.0), false), T_prev);
  const LabeledIndex index(map.OccupiedCells());
  LabeledPoints frame;
  for (size_t i = 0; i < f.labelled.size(); i += size_t(state.range(0))) {
    frame.points.push_back(f.labelled.points[i]);
    frame.labels.push_back(f.labelled.labels[i]);
  }
  Pose start = f.T_world_camera;
  start.translation() += Eigen::Vector3d(0.02, -0.02, 0.01);
  start.linear() = Eigen::AngleAxisd(0.5 * kBenchPi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() * start.linear();
  ConstrainedIcpParams params;
  params.frame_cell_m = state.range(1) / 1000.0;
  int iterations = 0;
  double error_m = 0.0;
  for (auto _ : state) {
    const ConstrainedIcpResult r = ConstrainedIcp(index, frame, start, params);
    iterations = r.iterations;
    error_m = (r.T_map_camera.translation() - f.T_world_camera.translation()).norm();
    benchmark::DoNotOptimize(r);
  }
  state.counters["frame_points"] = double(frame.size());
  state.counters["map_cells"] = double(index.size(ManhattanLabel::kX) + index.size(ManhattanLabel::kY) +
                                       index.size(ManhattanLabel::kZ));
  state.counters["iterations"] = iterations;
  state.counters["error_m"] = error_m;
}
BENCHMARK(BM_ConstrainedIcp)->Args({1, 0})->Args({4, 0})->Args({16, 0})->Args({1, 25})->Unit(benchmark::kMillisecond);

void BM_MapInsert(benchmark::State& state) {
  const BenchFrame& f = TheFrame();
  LabelOctreeMap map(0.025);
  for (auto _ : state) map.Insert(f.labelled, f.T_world_camera);
  state.counters["cells"] = double(map.OccupiedCells().size());
}
BENCHMARK(BM_MapInsert)->Unit(benchmark::kMillisecond);

void BM_MapperFrame(benchmark::State& state) {
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(int(state.range(0)), int(state.range(0)) * 3 / 4);
  const Pose T_first = BenchCamera(1.45, 1.18, 0.39), T_second = BenchCamera(1.5, 1.2, 0.4);
  SequenceFrame first, second;
  first.intrinsics = second.intrinsics = k;
  first.depth = RoomDepth(k, T_first);
  second.depth = RoomDepth(k, T_second);
  second.index = 1;
  second.timestamp_s = 0.16;
  ManhattanMapper mapper(MapperRegistration::kConstrainedIcp, ManhattanMapperParams());
  StageTimes stages;
  double iterations = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    PB_CHECK(mapper.Begin({}).ok());
    PB_CHECK(mapper.Step(first).status.ok());
    state.ResumeTiming();
    const OdometryStepResult step = mapper.Step(second);
    state.PauseTiming();
    PB_CHECK(step.status.ok()) << step.status.message();
    stages.Merge(step.times);
    for (const auto& [key, value] : step.diagnostics) iterations = key == "icp_iterations" ? value : iterations;
    state.ResumeTiming();
  }
  for (const StageTime& s : stages.stages) state.counters[s.stage + "_ms"] = s.ms / double(state.iterations());
  state.counters["icp_iterations"] = iterations;
}
BENCHMARK(BM_MapperFrame)->Arg(640)->Arg(160)->Unit(benchmark::kMillisecond);

// The loop (x, y, yaw): 1.2 -> 4.8 m along x at y = 1.0, up to y = 3.0, back, down, turning on the spot
// at each corner; the room's mapper sees walls at 1-5 m.
std::vector<Eigen::Vector3d> TourPoses() {
  const double step = 0.1, turn = 10.0 * kBenchPi / 180.0;
  const Eigen::Vector2d corners[4] = {{1.2, 1.0}, {4.8, 1.0}, {4.8, 3.0}, {1.2, 3.0}};
  std::vector<Eigen::Vector3d> poses;
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector2d a = corners[side], b = corners[(side + 1) % 4];
    const double yaw = side * kBenchPi / 2.0;
    const int n = int(std::lround((b - a).norm() / step));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (double(i) / n);
      poses.emplace_back(p.x(), p.y(), yaw);
    }
    for (int i = 0; i < 9; ++i) poses.emplace_back(b.x(), b.y(), yaw + i * turn);
  }
  return poses;
}

void BM_MapperTour(benchmark::State& state) {
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(int(state.range(0)), int(state.range(0)) * 3 / 4);
  const std::vector<Eigen::Vector3d> poses = TourPoses();
  std::vector<SequenceFrame> frames(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    frames[i].intrinsics = k;
    frames[i].depth = RoomDepth(k, BenchCamera(poses[i].x(), poses[i].y(), poses[i].z()));
    frames[i].index = int(i);
    frames[i].timestamp_s = 0.16 * double(i);
  }
  constexpr size_t kWindow = 30;
  double first_registration = 0, last_registration = 0, first_map = 0, last_map = 0, cells = 0, lost = 0;
  for (auto _ : state) {
    ManhattanMapper mapper(MapperRegistration::kConstrainedIcp, ManhattanMapperParams());
    PB_CHECK(mapper.Begin({}).ok());
    first_registration = last_registration = first_map = last_map = lost = 0;
    for (size_t i = 0; i < frames.size(); ++i) {
      const OdometryStepResult step = mapper.Step(frames[i]);
      lost += step.status.ok() ? 0 : 1;
      // Frame 0 has no registration (the map is empty): the first window starts at frame 1.
      if (i >= 1 && i <= kWindow) {
        first_registration += step.times.Get("registration") / kWindow;
        first_map += step.times.Get("map") / kWindow;
      }
      if (i + kWindow >= frames.size()) {
        last_registration += step.times.Get("registration") / kWindow;
        last_map += step.times.Get("map") / kWindow;
      }
    }
    cells = double(mapper.End().map.points.size());
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["frames"] = double(frames.size());
  state.counters["lost_frames"] = lost;
  state.counters["registration_ms_first30"] = first_registration;
  state.counters["registration_ms_last30"] = last_registration;
  state.counters["map_ms_first30"] = first_map;
  state.counters["map_ms_last30"] = last_map;
  state.counters["map_cells"] = cells;
  state.counters["peak_rss_mib"] = double(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_MapperTour)->Arg(160)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace perceptbench::p05
