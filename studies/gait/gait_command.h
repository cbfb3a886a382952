#pragma once
// `dhsim gait`: the walking study (studies/gait/gait_scenario.h, gait_problem.h) solved by direct
// collocation, verified by forward simulation over three strides and written to a results folder.

#include <optional>
#include <ostream>
#include <string>
#include "models/field_range.h"
#include "studies/common/body_flags.h"
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct GaitCommandOptions {
  bool report = true;             ///< writes report.html with the result (--no-report: does not)
  std::string scenario = "walk";  ///< file path or a built-in name (walk, loaded-walk)
  BodyFlags body;                 ///< --sex, --percentile, --stature, --mass
  std::optional<double> speed_m_s, load_kg, grade_pct;
  std::optional<std::string> terrain;
  std::string out_dir;
  bool quiet = false;  ///< no progress lines
};

/// Runs the command: writes solution.sto (the whole stride: q, u, udot, tau of the free DOFs),
/// grf.sto, metabolic.sto, motion.glb (three strides), verification.json, plots over the gait
/// cycle, scenario.yaml and summary.json. Returns the exit code: 0 solved, 1 not solved
/// (summary.json says why and names the worst constraint; no solution files), 2 bad input (no
/// files).
int runGaitCommand(const GaitCommandOptions& options, std::ostream& out, std::ostream& err);

/// The documented ranges of the numeric flags of `dhsim gait` ("gait --flag").
const models::FieldRanges& gaitFlagRanges();

/// Adds `dhsim gait` with its flags to the command line `dhsim`.
Subcommand addGaitCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
