#pragma once
// Runs the built `dhsim` binary as a user would, for the command-line tests.

#include <string>

namespace dhsim::test {

struct CommandRun {
  int exit_code = -1;
  std::string output;
};

/// Runs `build/bin/dhsim args`; `redirect` chooses what is captured ("2>&1": both streams,
/// "2>/dev/null": stdout only).
CommandRun runDhsim(const std::string& args, const std::string& redirect = "2>&1");

/// Runs `mpiexec --oversubscribe -np ranks build/bin/dhsim args` (allowed to run as root, as CI
/// does; AddressSanitizer's leak check off, see the definition), both streams captured.
CommandRun runDhsimOnMpi(int ranks, const std::string& args);

}  // namespace dhsim::test
