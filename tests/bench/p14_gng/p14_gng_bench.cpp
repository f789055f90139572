// Paper p14 runtime: the modified GNG (Algorithm 2, registered defaults) grown on a 1000-point
// partial view until eps(G) < t_alpha, one core. Goal (issue #6): < 50 ms per cloud (the paper
// reports 115 ms on average over its 70 Kinect clouds of <= 1000 points). Also Fritzke's GNG to 100
// neurons and the read-outs (3-clique triangles, APSP) on their own.
//
// The clouds: the camera-facing half of a 5 cm sphere (1000 points) and a half cylinder "cup side"
// (r 4 cm, h 10 cm, 1000 points), with 1 mm Gaussian noise along the view ray (Kinect-like at ~0.8 m);
// fixed seeds. Counters: epochs, nodes, edges, triangles, eps(G) (mm) of the last iteration.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "methods/p14_gng/graph_tools.h"
#include "methods/p14_gng/p14_gng.h"

namespace perceptbench::p14 {
namespace {

using Eigen::Vector3f;

std::vector<Vector3f> HalfSphere(int n, float noise_m) {
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0.0f, noise_m);
  const Vector3f c(0, 0, 0.8f);
  const float r = 0.05f;
  std::vector<Vector3f> out;
  const float golden = static_cast<float>(M_PI) * (3.0f - std::sqrt(5.0f));
  for (int i = 0; i < n; ++i) {  // Fibonacci lattice on the half facing the sensor (z < centre)
    const float z = -(i + 0.5f) / n, rr = std::sqrt(1.0f - z * z), phi = golden * i;
    Vector3f p = c + r * Vector3f(rr * std::cos(phi), rr * std::sin(phi), z);
    out.push_back(p + noise(rng) * p.normalized());
  }
  return out;
}

std::vector<Vector3f> HalfCylinder(int n, float noise_m) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::normal_distribution<float> noise(0.0f, noise_m);
  std::vector<Vector3f> out;
  for (int i = 0; i < n; ++i) {
    const float a = static_cast<float>(M_PI) * u(rng), y = -0.05f + 0.1f * u(rng);
    Vector3f p(0.04f * std::cos(a), y, 0.8f - 0.04f * std::sin(a));
    out.push_back(p + noise(rng) * p.normalized());
  }
  return out;
}

void SetCounters(benchmark::State& state, const GngRun& run) {
  state.counters["epochs"] = run.epochs;
  state.counters["nodes"] = static_cast<double>(run.neurons.size());
  state.counters["edges"] = static_cast<double>(run.edges.size());
  state.counters["triangles"] = static_cast<double>(run.triangles.size());
  state.counters["eps_g_mm"] = run.eps_history_m.empty() ? 0.0 : run.eps_history_m.back() * 1e3;
  state.counters["reached_t_alpha"] = run.reached_t_alpha ? 1 : 0;
  state.counters["gng_ms"] = run.times.Get("gng");
}

void BM_ModifiedGng(benchmark::State& state, std::vector<Vector3f> (*make)(int, float)) {
  const std::vector<Vector3f> points = make(1000, 0.001f);
  const ModifiedGngParams params;
  GngRun last;
  uint64_t seed = 0;
  for (auto _ : state) {
    Result<GngRun> run = RunModifiedGng(points, params, seed++ % 8);
    if (!run.ok()) {
      state.SkipWithError(run.status().message().c_str());
      return;
    }
    last = std::move(run).value();
    benchmark::DoNotOptimize(last.neurons.data());
  }
  SetCounters(state, last);
}
BENCHMARK_CAPTURE(BM_ModifiedGng, half_sphere_1000, &HalfSphere)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ModifiedGng, half_cylinder_1000, &HalfCylinder)->Unit(benchmark::kMillisecond);

void BM_ModifiedGng100Epochs(benchmark::State& state) {
  const std::vector<Vector3f> points = HalfSphere(1000, 0.001f);
  ModifiedGngParams params;
  params.t_alpha_spacing = 0.0;  // the paper's 100-epoch runs (Figs. 4-6)
  GngRun last;
  for (auto _ : state) {
    Result<GngRun> run = RunModifiedGng(points, params, 1);
    last = std::move(run).value();
    benchmark::DoNotOptimize(last.neurons.data());
  }
  SetCounters(state, last);
}
BENCHMARK(BM_ModifiedGng100Epochs)->Unit(benchmark::kMillisecond);

void BM_FritzkeGng(benchmark::State& state) {
  const std::vector<Vector3f> points = HalfSphere(1000, 0.001f);
  const FritzkeGngParams params;
  GngRun last;
  for (auto _ : state) {
    Result<GngRun> run = RunFritzkeGng(points, params, 1);
    last = std::move(run).value();
    benchmark::DoNotOptimize(last.neurons.data());
  }
  SetCounters(state, last);
}
BENCHMARK(BM_FritzkeGng)->Unit(benchmark::kMillisecond);

void BM_ReadOuts(benchmark::State& state) {
  Result<GngRun> run = RunModifiedGng(HalfSphere(1000, 0.001f), ModifiedGngParams(), 1);
  for (auto _ : state) {
    auto t = CliqueTriangles(static_cast<int>(run->neurons.size()), run->edges);
    auto m = MeanShortestPathLengths(run->neurons, run->edges);
    benchmark::DoNotOptimize(t.data());
    benchmark::DoNotOptimize(m.data());
  }
  state.counters["nodes"] = static_cast<double>(run->neurons.size());
}
BENCHMARK(BM_ReadOuts)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace perceptbench::p14

BENCHMARK_MAIN();
