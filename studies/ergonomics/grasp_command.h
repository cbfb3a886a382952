#pragma once
// `dhsim grasp`: static finger, wrist, elbow and shoulder torques of a grasp, against strength.

#include <ostream>
#include <string>
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct GraspCommandOptions {
  bool report = true;    ///< writes report.html with the result (--no-report: does not)
  std::string scenario;  ///< file or built-in name (lever-grasp)
  std::string out_dir;   ///< summary.json, posture.glb
};

/// Runs the command; returns the process exit code (0 ok, 2 bad input, 1 other failure).
int runGraspCommand(const GraspCommandOptions& options, std::ostream& out, std::ostream& err);

/// Adds `dhsim grasp` with its flags to the command line `dhsim`.
Subcommand addGraspCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
