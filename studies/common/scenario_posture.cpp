#include "studies/common/scenario_posture.h"

#include <cmath>

#include "models/yaml_reader.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {

Eigen::VectorXd scenarioPosture(const models::AvatarModel& model,
                                const std::map<std::string, double>& values,
                                const std::string& source, const std::string& field,
                                Eigen::VectorXd base, const JointLimitCheck& limits) {
  constexpr double kDegToRad = M_PI / 180.0;
  for (const auto& [dof, value] : values) {
    const int f = model.findFrame(dof);
    if (f < 0 || model.frames()[f].dof < 0)
      throw ScenarioError(source + ": " + field + "." + dof + ": unknown DOF");
    const models::DhFrame& frame = model.frames()[f];
    const bool revolute = frame.type == models::JointType::Revolute;
    double& q = base[frame.dof];
    q += revolute ? value * kDegToRad : value;
    if (!limits.enabled || (q >= frame.lower && q <= frame.upper)) continue;
    const double scale = revolute ? 1.0 / kDegToRad : 1.0;
    const char* unit = revolute ? " deg" : " m";
    using Reader = models::YamlReader<ScenarioError>;
    throw ScenarioError(source + ": " + field + "." + dof + " = " + Reader::format(value) + unit +
                        ": outside the joint's limits [" + Reader::format(frame.lower * scale) +
                        ", " + Reader::format(frame.upper * scale) + "]" + unit +
                        (limits.hint.empty() ? "" : " (" + limits.hint + ")"));
  }
  return base;
}

}  // namespace dhsim::studies
