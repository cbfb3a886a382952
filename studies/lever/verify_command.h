#pragma once
// `dhsim verify`: replays a solution folder written by `dhsim lever` in the forward simulator
// (TrackingController: the solution's torques as feedforward plus PD feedback, or open loop) and
// reports how closely the replay follows it.

#include <ostream>
#include <string>
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct VerifyCommandOptions {
  bool report = true;        ///< writes report.html with the result (--no-report: does not)
  std::string solution_dir;  ///< holds scenario.yaml, summary.json and solution.sto
  bool open_loop = false;    ///< feedback gains zero: how long the replay stays within 5 deg
};

/// Writes verification.json (closed loop) or verification_open_loop.json into the folder and
/// prints the report. Returns 0, 2 for bad input (a missing or unreadable file), 1 otherwise.
int runVerifyCommand(const VerifyCommandOptions& options, std::ostream& out, std::ostream& err);

/// Adds `dhsim verify` with its flags to the command line `dhsim`.
Subcommand addVerifyCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
