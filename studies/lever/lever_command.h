#pragma once
// `dhsim lever`: the lever-pull study (studies/lever/lever_scenario.h) solved by direct
// collocation, verified by forward simulation and written to a results folder.

#include <optional>
#include <ostream>
#include <string>
#include "models/field_range.h"
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct LeverCommandOptions {
  bool report = true;              ///< writes report.html with the result (--no-report: does not)
  std::optional<int> percentile;   ///< 5, 50 or 95; overrides the scenario's
  std::string scenario = "lever";  ///< file path or the built-in name
  std::string out_dir;
  std::optional<int> intervals;  ///< overrides motion.intervals
  bool quiet = false;            ///< no progress lines
};

/// Runs the command: writes solution.sto, metabolic.sto, hand_path.sto, verification.json,
/// motion.glb, the plots, scenario.yaml (the scenario as read), summary.json and report.html.
/// Returns the exit code: 0 solved, 1 not solved (summary.json and scenario.yaml say why; no
/// solution files), 2 bad input (no files).
int runLeverCommand(const LeverCommandOptions& options, std::ostream& out, std::ostream& err);

/// The documented ranges of the numeric flags of `dhsim lever` ("lever --flag").
const models::FieldRanges& leverFlagRanges();

/// Adds `dhsim lever` with its flags to the command line `dhsim`.
Subcommand addLeverCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
