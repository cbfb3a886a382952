#include "tests/studies/study_test_support.h"

#include <sys/wait.h>
#include <unistd.h>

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

CommandRun runDhsim(const std::string& args, const std::string& redirect,
                    const std::string& environment) {
  return runShell(environment + " " + DHSIM_BINARY_DIR + "/bin/dhsim " + args + " " + redirect);
}

CommandRun runDhsimOnMpi(int ranks, const std::string& args) {
  // Under AddressSanitizer the ranks' leak check is off: Open MPI's components are shared objects
  // it opens and closes again in MPI_Finalize, so what they keep for the life of the process is
  // reported against "<unknown module>" and cannot be told from a leak by library. The same sweep
  // code is leak-checked through the local worker pool's tests.
  return runShell(
      "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" "
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
      std::string(DHSIM_MPIEXEC) + " --oversubscribe -np " + std::to_string(ranks) + " " +
      DHSIM_BINARY_DIR + "/bin/dhsim " + args + " 2>&1");
}

std::filesystem::path freshDir(const std::string& name, bool create) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("dhsim_tests_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  if (create) {
    std::filesystem::create_directories(dir);
  } else {
    std::filesystem::create_directories(dir.parent_path());
  }
  return dir;
}

}  // namespace dhsim::test
