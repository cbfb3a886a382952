#pragma once
// What the study tests share: the built `dhsim` binary run as a user would, and fresh folders for
// a test's files.

#include <filesystem>
#include <string>

namespace dhsim::test {

struct CommandRun {
  int exit_code = -1;
  std::string output;
};

/// Runs `build/bin/dhsim args`; `redirect` chooses what is captured ("2>&1": both streams,
/// "2>/dev/null": stdout only); `environment` is put before the command ("NAME=value ...").
CommandRun runDhsim(const std::string& args, const std::string& redirect = "2>&1",
                    const std::string& environment = "");

/// Runs `mpiexec --oversubscribe -np ranks build/bin/dhsim args` (allowed to run as root, as CI
/// does; AddressSanitizer's leak check off, see the definition), both streams captured.
CommandRun runDhsimOnMpi(int ranks, const std::string& args);

/// The folder `name` for one test's files, in a folder of this test process's own under the
/// system's temporary folder: whatever was there removed, then made anew and empty, or left absent
/// when `create` is false (a result folder the command under test is to make).
std::filesystem::path freshDir(const std::string& name, bool create = true);

}  // namespace dhsim::test
