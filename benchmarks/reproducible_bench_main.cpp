// The benchmarks' main: the BLAS kernels dhsim itself runs with
// (engine/optimal_control/reproducible_linear_algebra.h), so that the figures are those a user gets.

#include <benchmark/benchmark.h>

#include "engine/optimal_control/reproducible_linear_algebra.h"

int main(int argc, char** argv) {
  dhsim::engine::useReproducibleLinearAlgebra(argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
