// main() of the benchmarks that render frame after frame: the allocator settings of perceptbench
// itself (datasets/core/process_memory.h), so a benchmark times what a run pays, then Google
// Benchmark's own main.
#include <benchmark/benchmark.h>

#include "datasets/core/process_memory.h"

int main(int argc, char** argv) {
  perceptbench::KeepLargeFrameBlocksMapped();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
