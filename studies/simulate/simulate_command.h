#pragma once
// `dhsim simulate`: a forward simulation described by a scenario file.

#include <ostream>
#include <string>
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct SimulateCommandOptions {
  bool report = true;    ///< writes report.html with the result (--no-report: does not)
  std::string scenario;  ///< file path or built-in name (stand, drop)
  std::string out_dir;   ///< writes states.sto, forces.sto, motion.glb, summary.json
  bool quiet = false;    ///< no progress lines
};

/// Runs the command; returns the process exit code (0 ok, 2 bad input, 1 other failure).
int runSimulateCommand(const SimulateCommandOptions& options, std::ostream& out, std::ostream& err);

/// Adds `dhsim simulate` with its flags to the command line `dhsim`.
Subcommand addSimulateCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
