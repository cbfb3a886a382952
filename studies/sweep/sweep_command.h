#pragma once
// `dhsim sweep`: a study run over the cases of a sweep file (sweep_file.h) on a pool of local
// worker processes, gathered into one table (sweep_runner.h).

#include <optional>
#include <ostream>
#include <string>
#include "models/field_range.h"
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct SweepCommandOptions {
  bool report = true;       ///< writes report.html with the result (--no-report: does not)
  std::string sweep_file;   ///< the sweep file
  std::string out_dir;      ///< the sweep folder
  std::optional<int> jobs;  ///< cases run at once (default: the machine's cores)
  bool resume = false;      ///< run only the cases not yet complete in out_dir
  bool quiet = false;       ///< no progress lines on stderr
};

/// Runs the command; returns the process exit code (0: every case ran, whether it succeeded or
/// failed, and the table is written; 2: bad input; 1: the sweep itself failed).
int runSweepCommand(const SweepCommandOptions& options, std::ostream& out, std::ostream& err);

/// The documented ranges of the numeric flags of `dhsim sweep` ("sweep --flag").
const models::FieldRanges& sweepFlagRanges();

/// Adds `dhsim sweep` with its flags to the command line `dhsim`.
Subcommand addSweepCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
