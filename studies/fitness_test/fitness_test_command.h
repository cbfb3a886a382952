#pragma once
// `dhsim fitness-test`: a person's Army fitness test, each event a predicted motion of the avatar
// within its dynamic strength, verified by forward simulation and scored on the published tables
// (studies/fitness_test/fitness_scoring.h).

#include <optional>
#include <ostream>
#include <string>
#include <vector>
#include "models/field_range.h"
#include "studies/common/body_flags.h"
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct FitnessTestCommandOptions {
  bool report = true;  ///< writes report.html with the result (--no-report: does not)
  BodyFlags body;      ///< --sex, --percentile, --stature, --mass
  /// A scenario file (studies/fitness_test/fitness_test_scenario.h); the flags below override it.
  /// Without one and without a flag: age 25, strength scale 1, the aft and its general standard.
  std::optional<std::string> scenario;
  std::optional<double> age_years;
  std::optional<double> vo2max_ml_kg_min;
  std::optional<double> strength_scale;
  std::optional<std::string> version;   ///< aft | acft-2020
  std::optional<std::string> standard;  ///< general | combat (aft only)
  std::optional<std::string> events;    ///< comma-separated; none: every event dhsim predicts
  /// The gait library's folder (the run's gaits); none: GaitLibrary::defaultFolder().
  std::optional<std::string> cache_dir;
  std::string out_dir;
  bool quiet = false;
};

/// The events dhsim predicts so far, in the order they are run.
const std::vector<std::string>& predictedFitnessEvents();

/// Runs the command: per event a subfolder (solution.sto, motion.glb, verification.json, a plot
/// and its summary.json) and the overall summary.json (version, standard, the person, events
/// {raw, unit, points, scale, limiting_factor, verified}, total_points, passed when every event
/// of the test was run, not_run otherwise). Returns 0 when every event was predicted, 1 when a
/// solve failed (summary.json with status and message only), 2 for bad input (no files).
int runFitnessTestCommand(const FitnessTestCommandOptions& options, std::ostream& out,
                          std::ostream& err);

/// The documented ranges of the numeric flags of `dhsim fitness-test` ("fitness-test --flag").
const models::FieldRanges& fitnessTestFlagRanges();

/// Adds `dhsim fitness-test` with its flags to the command line `dhsim`.
Subcommand addFitnessTestCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
