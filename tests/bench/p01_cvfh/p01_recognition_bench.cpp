// Whole recognition of one segmented object by the p01 pipeline (issue 4 "Speed"; goal < 100 ms on one
// core with N = 10). Training: the paper's 6 objects (procedural stand-ins: cylinder, ball, book,
// open box, mug, bowl), 42 icosahedron-vertex views each at 0.8 m, 320 x 240 Kinect-like camera,
// rendered once with OSMesa (LP_NUM_THREADS=0: single-threaded llvmpipe). Test: a held-out view of
// the mug from an icosahedron face centre (between training views). The per-stage times are
// reported as counters (ms per recognition).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "datasets/procedural/cad_library.h"
#include "methods/p01_cvfh/p01_recognizer.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench {
namespace {

struct BenchData {
  PoseTrainingSet training;
  Sample test;      // 320 x 240
  Sample test_vga;  // the same held-out view at 640 x 480 (a full-size table-top cluster: ~3-4k raw points)
  bool ok = false;
};

const BenchData& Data() {
  static const BenchData data = [] {
    BenchData d;
    setenv("LP_NUM_THREADS", "0", 0);
    auto renderer = CreateOsmesaRenderer();
    if (!renderer.ok()) {
      std::cerr << "OSMesa unavailable: " << renderer.status().message() << "\n";
      return d;
    }
    const CameraIntrinsics K = CameraIntrinsics::KinectV1(320, 240);
    ViewSamplingParams train_views;
    train_views.kind = ViewKind::kIcosahedronVertices;
    train_views.subdivision_level = 1;
    train_views.radius_m = 0.8;
    ViewSamplingParams test_views = train_views;
    test_views.kind = ViewKind::kIcosahedronFaces;
    test_views.subdivision_level = 0;
    const auto train_poses = SampleViews(train_views).value();
    const auto test_poses = SampleViews(test_views).value();
    RenderOptions options;
    options.rgb = false;
    options.mask = false;
    for (const char* category : {"cylinder", "ball", "book", "open_box", "mug", "bowl"}) {
      const CadModel model = procedural::MakeCadModel(category, 0, 1).value();
      const MeshHandle mesh = renderer.value()->Upload(*model.mesh).value();
      d.training.models.push_back(model);
      auto render = [&](const Pose& T_obj_cam, const std::string& id, const CameraIntrinsics& intrinsics) {
        const RenderedView view =
            renderer.value()->Render(intrinsics, T_obj_cam, {RenderItem{mesh, Pose::Identity(), 1}}, options).value();
        Sample s;
        s.id = id;
        s.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(ToOrganizedCloud(view));
        return s;
      };
      for (size_t i = 0; i < train_poses.size(); ++i) {
        d.training.views.push_back(
            TrainingView{model.id, render(train_poses[i], model.id + "/train_" + std::to_string(i), K),
                         train_poses[i].inverse()});
      }
      if (std::string(category) == "mug") {
        d.test = render(test_poses[7], "mug_00/test_7", K);
        d.test_vga = render(test_poses[7], "mug_00/test_7_vga", CameraIntrinsics::KinectV1(640, 480));
      }
    }
    d.ok = true;
    return d;
  }();
  return data;
}

void BM_P01Recognize(benchmark::State& state, const char* name, p01::P01Descriptor descriptor,
                     nlohmann::json params = nlohmann::json{{"num_candidates", 10}}, bool vga = false) {
  const BenchData& data = Data();
  if (!data.ok) {
    state.SkipWithError("rendering failed");
    return;
  }
  auto method = p01::P01Recognizer::Create(descriptor, params);
  if (!method.ok() || !method.value()->Train(data.training).ok()) {
    state.SkipWithError("training failed");
    return;
  }
  StageTimes total;
  int64_t runs = 0;
  for (auto _ : state) {
    RecognitionResult r = method.value()->Recognize(vga ? data.test_vga : data.test);
    if (!r.status.ok()) {
      state.SkipWithError(r.status.message().c_str());
      return;
    }
    benchmark::DoNotOptimize(r.hypotheses.data());
    total.Merge(r.times);
    ++runs;
  }
  for (const char* stage : {"normals", "descriptor", "search", "crh", "icp"}) {
    state.counters[std::string(stage) + "_ms"] = total.Get(stage) / std::max<int64_t>(runs, 1);
  }
  size_t finite = 0;
  for (const auto& p : *(vga ? data.test_vga : data.test).cloud) finite += std::isfinite(p.z) ? 1 : 0;
  state.counters["input_points"] = static_cast<double>(finite);
  state.counters["all_stages_ms"] = total.TotalMs() / std::max<int64_t>(runs, 1);
  const auto size = static_cast<p01::P01Recognizer*>(method.value().get())->DatabaseSize();
  state.counters["db_views"] = static_cast<double>(size.first);
  state.counters["db_descriptors"] = static_cast<double>(size.second);
  state.SetLabel(name);
}

BENCHMARK_CAPTURE(BM_P01Recognize, cvfh, "p01_cvfh", p01::P01Descriptor::kCvfh)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_P01Recognize, vfh, "p01_vfh", p01::P01Descriptor::kVfh263)->Unit(benchmark::kMillisecond);
// The held-out view at 640 x 480 (the experiments' camera): more raw points, about as many voxels.
BENCHMARK_CAPTURE(BM_P01Recognize, cvfh_vga, "p01_cvfh 640x480", p01::P01Descriptor::kCvfh,
                  nlohmann::json{{"num_candidates", 10}}, true)
    ->Unit(benchmark::kMillisecond);
// Sensitivity of the dominant stage: PCL's default of 10 ICP iterations instead of our 20.
BENCHMARK_CAPTURE(BM_P01Recognize, cvfh_icp10, "p01_cvfh icp_iterations=10", p01::P01Descriptor::kCvfh,
                  nlohmann::json{{"num_candidates", 10}, {"icp_iterations", 10}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace perceptbench

BENCHMARK_MAIN();
