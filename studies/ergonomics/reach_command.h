#pragma once
// `dhsim reach`: workspace zone differentiation of a scenario's reach box.

#include <ostream>
#include <string>
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct ReachCommandOptions {
  bool report = true;    ///< writes report.html with the result (--no-report: does not)
  std::string scenario;  ///< file or built-in name (cab-reach)
  std::string out_dir;   ///< points.csv, zone.vti, <measure>_z<k>.png, summary.json
  bool quiet = false;    ///< no progress lines
};

/// Runs the command; returns the process exit code (0 ok, 2 bad input, 1 other failure).
int runReachCommand(const ReachCommandOptions& options, std::ostream& out, std::ostream& err);

/// Adds `dhsim reach` with its flags to the command line `dhsim`.
Subcommand addReachCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
