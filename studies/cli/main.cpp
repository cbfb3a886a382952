// The dhsim command line.

#include <iostream>

#include "engine/optimal_control/reproducible_linear_algebra.h"
#include "studies/cli/command_line.h"

int main(int argc, char** argv) {
  dhsim::engine::useReproducibleLinearAlgebra(argv);
  dhsim::studies::CommandLine command_line;
  const int parsed = command_line.parse(argc, argv, std::cout, std::cerr);
  if (parsed >= 0) return parsed;
  return command_line.run(std::cout, std::cerr);
}
