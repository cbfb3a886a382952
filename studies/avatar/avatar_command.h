#pragma once
// `dhsim avatar`: build and scale an avatar, print its summary, optionally write its files.

#include <optional>
#include <ostream>
#include <string>
#include "models/field_range.h"
#include "studies/common/body_flags.h"
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct AvatarCommandOptions {
  bool report = true;  ///< writes report.html with the result (--no-report: does not)
  BodyFlags body;      ///< default: the 50th-percentile male
  std::optional<std::string> model_path;  ///< avatar file; default the built-in description
  bool hands = false;                     ///< built-in description with 25-DOF hands
  std::optional<std::string> out_dir;     ///< writes avatar.yaml, avatar.glb, summary.json
  bool json = false;                      ///< print JSON instead of the table
  std::string conversion = "merged";      ///< "merged" | "per-dof"
};

/// Runs the command; returns the process exit code (0 ok, 2 bad input, 1 other failure).
int runAvatarCommand(const AvatarCommandOptions& options, std::ostream& out, std::ostream& err);

/// The documented ranges of the numeric flags of `dhsim avatar` ("avatar --flag").
const models::FieldRanges& avatarFlagRanges();

/// Adds `dhsim avatar` with its flags to the command line `dhsim`.
Subcommand addAvatarCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
