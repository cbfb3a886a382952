#include "tests/studies/dhsim_runner.h"

#include <sys/wait.h>

#include <cstdio>

namespace dhsim::test {

namespace {

CommandRun runShell(const std::string& cmd) {
  CommandRun run;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace

CommandRun runDhsim(const std::string& args, const std::string& redirect) {
  return runShell(std::string(DHSIM_BINARY_DIR) + "/bin/dhsim " + args + " " + redirect);
}

CommandRun runDhsimOnMpi(int ranks, const std::string& args) {
  return runShell("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
                  std::string(DHSIM_MPIEXEC) + " --oversubscribe -np " + std::to_string(ranks) +
                  " " + DHSIM_BINARY_DIR + "/bin/dhsim " + args + " 2>&1");
}

}  // namespace dhsim::test
