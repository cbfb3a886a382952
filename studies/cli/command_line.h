#pragma once
// The dhsim command line: the subcommands each study adds (add<Study>Command, in its own folder)
// and `dhsim ranges`; parses the arguments and runs the chosen one.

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
