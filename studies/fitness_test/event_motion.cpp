#include "studies/fitness_test/event_motion.h"

#include "models/joint_strength.h"

namespace dhsim::studies {

engine::Trajectory staticGuess(const engine::MultibodyTwin& twin,
                               const engine::AvatarSystem& avatar, const Eigen::VectorXd& q,
                               const std::vector<std::string>& free_dofs, double duration_s,
                               int rows) {
  const models::AvatarModel& m = avatar.model();
  const int nf = static_cast<int>(free_dofs.size());
  std::vector<std::string> columns;
  for (const char* kind : {"q/", "u/", "udot/", "tau/"})
    for (const std::string& name : free_dofs) columns.push_back(kind + name);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.numDofs());
  const Eigen::VectorXd tau = twin.inverseDynamics(q, zero, zero);
  Eigen::VectorXd row = Eigen::VectorXd::Zero(4 * nf);
  for (int i = 0; i < nf; ++i) {
    const int k = m.dofIndex(free_dofs[i]);
    row[i] = q[k];
    row[3 * nf + i] = avatar.isGlobalDof(k) ? 0.0 : tau[k];
  }
  engine::Trajectory guess(columns);
  for (int r = 0; r < rows; ++r) guess.append(duration_s * r / (rows - 1), row);
  return guess;
}

VerificationReport replayEventMotion(const engine::AvatarSystem& avatar,
                                     const engine::OcpProblem& problem,
                                     const engine::OcpSolution& solution, double feedback_hz) {
  engine::AvatarSystem replay(avatar.modelPtr(), replayConversion(avatar, problem.free_dofs),
                              avatar.options());
  for (int k = 0; k < avatar.model().numDofs(); ++k) {
    if (!avatar.isGlobalDof(k)) replay.updStrength().setScale(k, avatar.strength().scale(k));
  }
  VerificationOptions options;
  options.feedback_frequency_hz = feedback_hz;
  options.integrator = engine::IntegratorKind::CPodes;
  options.accuracy = 1e-4;
  return verifySolution(replay, problem, solution, options);
}

}  // namespace dhsim::studies
