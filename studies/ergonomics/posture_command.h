#pragma once
// `dhsim posture`: predict the posture of an operator touching targets; from a scenario file
// (summary.json and posture.glb in a folder) or from the command line.

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/posture/posture_solution.h"
#include "models/field_range.h"
#include "studies/common/subcommand.h"

namespace dhsim::studies {

struct PostureCommandOptions {
  bool report = true;  ///< writes report.html with the result (--no-report: does not)
  std::optional<std::string> scenario;  ///< file or built-in name (cab)
  std::optional<std::string> out_dir;   ///< writes summary.json, posture.glb
  std::optional<std::string> sex;       ///< quick use: male | female (default male)
  std::optional<int> percentile;        ///< quick use: 5 | 50 | 95 (default 50)
  bool seated = false;                  ///< quick use: the seat of the built-in cab
  bool hands = false;                   ///< quick use: the 105-DOF avatar with hands
  std::vector<std::string> targets;     ///< quick use: POINT=x,y,z (m, ground)
  std::optional<std::string> measure;   ///< discomfort (default) | displacement | effort
  bool json = false;                    ///< print the JSON object instead of the table
};

/// The JSON object of a predicted posture: status, reached and residual_m per target, each
/// measure, q per DOF (rad or m), near_limit, gravity_torque_pct per actuated DOF, iterations,
/// solve_time_ms.
nlohmann::json postureJson(const engine::AvatarSystem& avatar,
                           const engine::PostureSolution& solution);

/// Runs the command; returns the process exit code (0: a posture was found, reached or not;
/// 1: the optimizer failed; 2: bad input).
int runPostureCommand(const PostureCommandOptions& options, std::ostream& out, std::ostream& err);

/// The documented ranges of the numeric flags of `dhsim posture` ("posture --flag").
const models::FieldRanges& postureFlagRanges();

/// Adds `dhsim posture` with its flags to the command line `dhsim`.
Subcommand addPostureCommand(CLI::App& dhsim);

}  // namespace dhsim::studies
