#include "engine/optimal_control/collocation.h"

#include <sstream>

#include "engine/optimal_control/collocation_nlp.h"

namespace dhsim::engine {

std::unique_ptr<NlpProblem> makeCollocationNlp(const AvatarSystem& avatar,
                                               const OcpProblem& problem,
                                               const CollocationOptions& options) {
  return std::make_unique<CollocationNlp>(avatar, problem, options);
}

OcpSolution solveCollocation(const AvatarSystem& avatar, const OcpProblem& problem,
                             const CollocationOptions& options) {
  CollocationNlp nlp(avatar, problem, options);
  const IpoptResult r = solveWithIpopt(nlp, options.ipopt);
  OcpSolution s;
  s.success = r.success;
  s.status = r.status;
  s.iterations = r.iterations;
  s.objective = r.objective;
  s.optimality_error = r.optimality_error;
  s.max_constraint_violation = r.constraint_violation;
  s.wall_s = r.wall_s;
  if (r.x.size() == nlp.numVariables()) {
    s.duration_s = nlp.duration(r.x.data());
    s.trajectory = nlp.trajectory(r.x);
    s.goals = nlp.goals(r.x.data());
    int point = 0, dof = 0;
    const double defect = nlp.maxDynamicsDefect(r.x, point, dof);
    if (!s.success) {
      std::ostringstream os;
      os << "the solver stopped with " << r.status << "; largest constraint violation "
         << r.constraint_violation << "; largest dynamics defect " << defect << " (N m) at "
         << nlp.freeDofName(dof) << ", t = " << s.trajectory.time_s()[point] << " s";
      std::string target_point;
      double target_time = 0.0;
      const double miss = nlp.maxTargetMiss(r.x, target_point, target_time);
      if (miss > options.ipopt.constraint_tolerance) {
        os << "; point '" << target_point << "' misses its target by " << miss
           << " m at t = " << target_time << " s";
      }
      if (isInfeasibleStatus(r.status)) {
        s.binding = nlp.bindingConstraint(r.x, r.constraint_multipliers);
        os << "; the constraint it could least meet: " << s.binding.description;
      }
      s.message = os.str();
    }
  } else {
    s.message = "the solver stopped with " + r.status + " before a first iterate";
  }
  if (!s.success) {
    for (const std::string* cause : {&r.invalid_number, &r.callback_error})
      if (!cause->empty()) s.message += "; " + *cause;
  }
  return s;
}

}  // namespace dhsim::engine
