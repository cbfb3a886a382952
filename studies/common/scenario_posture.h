#pragma once
// A scenario's posture or speeds: values per DOF name added to a base (the neutral posture, or
// zero speeds), in degrees (deg/s) for revolute DOFs and metres (m/s) otherwise.

#include <Eigen/Core>
#include <map>
#include <string>

#include "models/avatar_model.h"

namespace dhsim::studies {

/// How scenarioPosture treats a value that puts its DOF outside the joint's limits.
struct JointLimitCheck {
  bool enabled = false;
  /// Appended to the refusal, e.g. how to start beyond the limits on purpose.
  std::string hint;
};

/// `base` (dim numDofs, rad or m) with each of `values` added to its DOF. Throws ScenarioError
/// "<source>: <field>.<dof> ..." for an unknown DOF and, when `limits` is enabled, for a result
/// outside the joint's limits (the value, the limits in the value's unit and the hint).
Eigen::VectorXd scenarioPosture(const models::AvatarModel& model,
                                const std::map<std::string, double>& values,
                                const std::string& source, const std::string& field,
                                Eigen::VectorXd base, const JointLimitCheck& limits = {});

}  // namespace dhsim::studies
