// The main of the benchmark program: Google Benchmark's, with the allocator set as the ingress
// command sets it (core/allocator.h), so the figures are the command's.
#include <benchmark/benchmark.h>

#include "core/allocator.h"

int main(int argc, char** argv) {
  ingress::KeepFreedMemoryForReuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
