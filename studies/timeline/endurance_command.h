#pragma once
// `dhsim endurance`: predicted endurance time of an isometric hold, sustained or intermittent.

#include <optional>
#include <ostream>
#include <string>
#include "models/field_range.h"
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct EnduranceCommandOptions {
  std::string joint;                ///< joint group name: ankle, knee, hip, ... (joint_group.h)
  double load = 0.0;                ///< target load, fraction of maximum strength, (0, 1]
  std::optional<std::string> rest;  ///< "WORK_S,REST_S": hold WORK_S s, rest REST_S s, repeat
  bool json = false;                ///< print one JSON object instead of a sentence
};

/// Runs the command; returns the process exit code (0 ok, 2 bad input, 1 other failure).
int runEnduranceCommand(const EnduranceCommandOptions& options, std::ostream& out,
                        std::ostream& err);

/// The documented ranges of the numeric flags of `dhsim endurance` ("endurance --flag").
const models::FieldRanges& enduranceFlagRanges();

/// Adds `dhsim endurance` with its flags to the command line `dhsim`.
Subcommand addEnduranceCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
