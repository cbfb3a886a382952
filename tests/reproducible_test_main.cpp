// The test programs' main: the BLAS kernels dhsim itself runs with
// (engine/optimal_control/reproducible_linear_algebra.h), then GoogleTest.

#include <gtest/gtest.h>

#include "engine/optimal_control/reproducible_linear_algebra.h"

int main(int argc, char** argv) {
  dhsim::engine::useReproducibleLinearAlgebra(argv);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
