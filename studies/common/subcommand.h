#pragma once
// A subcommand of the dhsim command line, as each study adds its own (add<Study>Command in its
// folder): its CLI11 app, whose flags are bound to the study's options, and what runs when the
// user chose it.

#include <functional>
#include <ostream>

namespace CLI {
class App;
}

namespace dhsim::studies {

struct Subcommand {
  CLI::App* app = nullptr;
  /// Runs the command with the parsed flags; returns its exit code (0 done, 1 failed, 2 bad
  /// input).
  std::function<int(std::ostream& out, std::ostream& err)> run;
};

}  // namespace dhsim::studies
