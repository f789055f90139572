// RenderedSequence throughput (issue 14 "Speed": >= 300 RGB-D frames/s at 320 x 240 and >= 100 at
// 640 x 480 along a trajectory in a ~10-room floor, noise included). The floor: floor 0 of the default
// building (BuildingParams{}, seed 7: furnished, 6 x 3 cells), its room tour at the default route
// params; 600 consecutive poses (20 s at 30 Hz) cycled, so the 4-frame window never serves a frame.
// No render cache: every frame is drawn, read back and (with noise) passed through the Kinect model.
// Run on an idle machine with one llvmpipe thread:
//   LP_NUM_THREADS=0 build/tests/bench/datasets/sequence_bench
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include "datasets/sequences/rendered_sequence.h"
#include "datasets/worlds/building_export.h"
#include "datasets/worlds/routes.h"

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

}  // namespace
}  // namespace perceptbench

BENCHMARK_MAIN();
