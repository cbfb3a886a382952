#pragma once
// The dhsim command line: every subcommand with its flags, their documented ranges
// (studies/common/input_ranges.h) and the command each one runs.

#include <memory>
#include <ostream>

namespace dhsim::studies {

class CommandLine {
 public:
  CommandLine();
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// Parses the arguments (argv[0] the program). Returns -1 when a command is ready to run, else
  /// the exit code after printing to `out` (--help: 0) or `err` (a bad or missing flag: 2).
  int parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err);
  /// Runs the parsed command; returns its exit code (0 done, 1 failed, 2 bad input).
  int run(std::ostream& out, std::ostream& err);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dhsim::studies
