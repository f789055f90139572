// Classification time per segment of the p03 methods against 43 templates (paper p03 Table VII's
// template count; Table XII reports minutes per object for the paper's Python). Synthetic
// LIDAR-scale segments (car, pole, wall, tree stand-ins) at 5-15 cm spacing; the test segment is a
// car of ~1,500 points. Run: p03_lidar_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "methods/register_builtin.h"
#include "tests/methods/p03_lidar_templates/p03_test_shapes.h"

namespace perceptbench {
namespace {

using p03::Cloud;
using p03::testing::Apply;
using p03::testing::SegmentSample;
using p03::testing::YawOffset;

/// 43 templates with Table VII's class split (car 8, pedestrian 16, tree 2, building 8, trunk 3,
/// pole 2, traffic sign 4), built from the four test shapes at varied yaws and sizes.
std::vector<LabeledSample> Templates43() {
  struct Split {
    const char* label;
    int count;
    int shape;  // 0 car, 1 pole, 2 wall, 3 tree
    double scale;
  };
  const Split splits[] = {{"car", 8, 0, 1.0},  {"pedestrian", 16, 1, 0.45}, {"tree", 2, 3, 1.0}, {"building", 8, 2, 1.5},
                          {"trunk", 3, 1, 0.5}, {"pole", 2, 1, 1.5},        {"traffic_sign", 4, 1, 0.8}};
  std::vector<LabeledSample> out;
  for (const Split& s : splits) {
    for (int k = 0; k < s.count; ++k) {
      Cloud shape = s.shape == 0   ? p03::testing::CarLike(0.1)
                    : s.shape == 1 ? p03::testing::Pole(0.15, 4.0 * s.scale, 0.05)
                    : s.shape == 2 ? p03::testing::Wall(0.1 * s.scale)
                                   : p03::testing::Tree(M_PI / 30);
      const Cloud world = Apply(shape, YawOffset(k * 2 * M_PI / s.count, Eigen::Vector3d(10, 0, 0)));
      out.push_back({SegmentSample(std::string(s.label) + "/" + std::to_string(k), world,
                                   YawOffset(0, Eigen::Vector3d(0, 0, 1.8))),
                     s.label});
    }
  }
  return out;
}

Sample TestCar() {
  const Cloud world = Apply(p03::testing::CarLike(0.1), YawOffset(0.3, Eigen::Vector3d(20, 5, 0.2)));
  return SegmentSample("car/test", world, YawOffset(0.1, Eigen::Vector3d(8, 0, 2.0)), true, 0.2);
}

void BM_Classify(benchmark::State& state, const std::string& name, const nlohmann::json& params) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  auto m = std::move(registries.classifiers.Create(name, params)).value();
  const auto templates = Templates43();
  if (!m->Train(templates).ok()) {
    state.SkipWithError("training failed");
    return;
  }
  const Sample test = TestCar();
  StageTimes total;
  for (auto _ : state) {
    const ClassificationResult r = m->Classify(test);
    if (!r.status.ok()) {
      state.SkipWithError(r.status.message().c_str());
      return;
    }
    total.Merge(r.times);
    benchmark::DoNotOptimize(r.ranking.data());
  }
  for (const StageTime& s : total.stages) state.counters[s.stage + "_ms"] = s.ms / state.iterations();
  state.counters["templates"] = static_cast<double>(templates.size());
}

BENCHMARK_CAPTURE(BM_Classify, icp_2d_eq2_default, std::string("p03_template_icp"), nlohmann::json::object())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Classify, icp_2d_eq2_voxel_0_2, std::string("p03_template_icp"),
                  nlohmann::json{{"voxel_leaf_m", 0.2}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Classify, icp_2d_eq2_voxel_0_1_nocap, std::string("p03_template_icp"),
                  nlohmann::json{{"voxel_leaf_m", 0.1}, {"max_points", 0}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Classify, icp_2_5d_eq2, std::string("p03_template_icp"), nlohmann::json{{"alignment", "icp_2_5d"}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Classify, icp_3d_eq2, std::string("p03_template_icp"), nlohmann::json{{"alignment", "icp_3d"}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Classify, none_eq2, std::string("p03_template_icp"), nlohmann::json{{"alignment", "none"}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Classify, global_pca, std::string("p03_global_pca"), nlohmann::json::object())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Classify, spin_images_5m, std::string("p03_spin_images"),
                  nlohmann::json{{"support_m", 5.0}, {"keypoint_spacing_m", 0.3}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Classify, fpfh_5m, std::string("p03_fpfh"), nlohmann::json{{"radius_m", 5.0}, {"subsample_spacing_m", 0.3}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace perceptbench

BENCHMARK_MAIN();
