#pragma once
// `dhsim march`: the march study (studies/march/march_study.h) on a scenario file or a built-in
// one, written to a results folder.

#include <optional>
#include <ostream>
#include <string>
#include "models/field_range.h"
#include "studies/common/body_flags.h"
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct MarchCommandOptions {
  bool report = true;  ///< writes report.html with the result (--no-report: does not)
  std::string scenario = "hot-march";  ///< file path or a built-in name (hot-march, road-march)
  BodyFlags body;                      ///< --sex, --percentile, --stature, --mass
  /// The gait library's folder; none: GaitLibrary::defaultFolder().
  std::optional<std::string> cache_dir;
  std::string out_dir;
  bool quiet = false;
};

/// Runs the command: writes march.sto (every minute), physiology.sto, gaits/<n>/ (each gait's
/// summary.json, solution.sto and verification.json), motion.glb (the first and the last gait),
/// plots, scenario.yaml, timing.json and summary.json. Returns the exit code: 0 when the march was
/// simulated to its end (the route completed, or a limit ended it: summary.json's completed and
/// end_reason say which), 1 when it could not be (the person left the physiology model's range,
/// a solver or integrator failure: summary.json with status and message only), 2 for bad input
/// (no files).
int runMarchCommand(const MarchCommandOptions& options, std::ostream& out, std::ostream& err);

/// The documented ranges of the numeric flags of `dhsim march` ("march --flag").
const models::FieldRanges& marchFlagRanges();

/// Adds `dhsim march` with its flags to the command line `dhsim`.
Subcommand addMarchCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
