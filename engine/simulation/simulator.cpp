#include "engine/simulation/simulator.h"

#include <Simbody.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "models/joint_strength.h"

namespace dhsim::engine {

const char* toString(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::RungeKuttaMerson:
      return "rkm";
    case IntegratorKind::CPodes:
      return "cpodes";
    default:
      return "semi-explicit-euler";
  }
}

IntegratorKind parseIntegratorKind(const std::string& text, const std::string& field) {
  if (text == "rkm" || text == "runge-kutta-merson") return IntegratorKind::RungeKuttaMerson;
  if (text == "cpodes") return IntegratorKind::CPodes;
  if (text == "semi-explicit-euler") return IntegratorKind::SemiExplicitEuler;
  throw std::invalid_argument(field + " = '" + text +
                              "': expected rkm, cpodes or semi-explicit-euler");
}

namespace {

void checkOptions(const SimulationOptions& o) {
  auto positive = [](const char* field, double v) {
    if (!std::isfinite(v) || v <= 0.0) {
      std::ostringstream os;
      os << field << " = " << v << ": must be positive and finite";
      throw std::invalid_argument(os.str());
    }
  };
  positive("duration_s", o.duration_s);
  positive("report_interval_s", o.report_interval_s);
  positive("accuracy", o.accuracy);
  positive("fixed_step_s", o.fixed_step_s);
  if (o.max_step_s < 0.0 || !std::isfinite(o.max_step_s)) {
    throw std::invalid_argument("max_step_s must be >= 0 and finite");
  }
  if (!(o.saturation_limit_s > 0.0))
    throw std::invalid_argument("saturation_limit_s must be positive");
}

std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::MultibodySystem& system,
                                                  const SimulationOptions& o) {
  std::unique_ptr<SimTK::Integrator> integ;
  switch (o.integrator) {
    case IntegratorKind::RungeKuttaMerson:
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      break;
    case IntegratorKind::CPodes:
      integ = std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF,
                                                        SimTK::CPodes::Newton);
      break;
    case IntegratorKind::SemiExplicitEuler:
      integ = std::make_unique<SimTK::SemiExplicitEulerIntegrator>(system, o.fixed_step_s);
      break;
  }
  if (o.integrator != IntegratorKind::SemiExplicitEuler) integ->setAccuracy(o.accuracy);
  if (o.max_step_s > 0.0) integ->setMaximumStepSize(o.max_step_s);
  integ->setReturnEveryInternalStep(false);
  return integ;
}

/// Columns of the forces trajectory.
std::vector<std::string> forceColumns(const AvatarSystem& avatar,
                                      const std::vector<ContactLoad>& loads) {
  std::vector<std::string> cols;
  if (avatar.hasActuators()) {
    for (int k = 0; k < avatar.numDofs(); ++k) {
      if (!avatar.isGlobalDof(k)) cols.push_back("tau/" + avatar.model().dof(k).name);
    }
  }
  for (const ContactLoad& l : loads) {
    for (const char* a : {"x", "y", "z"}) cols.push_back("grf/" + l.group + "/" + a);
    for (const char* a : {"x", "y", "z"}) cols.push_back("moment/" + l.group + "/" + a);
    for (const char* a : {"x", "y"}) cols.push_back("cop/" + l.group + "/" + a);
  }
  for (const char* c : {"com/x", "com/y", "com/z", "energy/kinetic", "energy/potential"})
    cols.push_back(c);
  return cols;
}

}  // namespace

SimulationResult simulate(const AvatarSystem& avatar, const SimTK::State& initial,
                          const SimulationOptions& o) {
  checkOptions(o);
  const auto wall_start = std::chrono::steady_clock::now();
  const models::AvatarModel& model = avatar.model();
  const int n = avatar.numDofs();
  const int hip_point = model.findPoint("hip_point");

  SimulationResult result;
  std::vector<std::string> state_cols;
  for (const char* kind : {"q/", "u/", "udot/"}) {
    for (int k = 0; k < n; ++k) state_cols.push_back(kind + model.dof(k).name);
  }
  result.states = Trajectory(state_cols);

  std::unique_ptr<SimTK::Integrator> integ = makeIntegrator(avatar.system(), o);
  SimTK::State start = initial;
  avatar.system().realize(start, SimTK::Stage::Velocity);
  integ->initialize(start);

  std::vector<double> saturated_for(n, 0.0);
  std::vector<bool> ever_saturated(n, false);
  bool first = true;
  double last_t = integ->getTime();
  auto record = [&](const SimTK::State& s) -> std::string {
    const double t = s.getTime();
    const Eigen::VectorXd q = avatar.getQ(s), u = avatar.getU(s), udot = avatar.getUDot(s);
    Eigen::VectorXd srow(3 * n);
    srow << q, u, udot;
    result.states.append(t, srow);
    const std::vector<ContactLoad> loads = avatar.contactLoads(s);
    if (first) result.forces = Trajectory(forceColumns(avatar, loads));
    std::vector<double> frow;
    std::string reason;
    if (avatar.hasActuators()) {
      const AvatarSystem::ActuatorTorques tau = avatar.actuatorTorques(s);
      for (int k = 0; k < n; ++k) {
        if (avatar.isGlobalDof(k)) continue;
        frow.push_back(tau.applied[k]);
        const double violation = std::max(tau.applied[k] - tau.max[k], tau.min[k] - tau.applied[k]);
        result.max_limit_violation_Nm = std::max(result.max_limit_violation_Nm, violation);
        const bool at_limit = tau.commanded[k] > tau.max[k] || tau.commanded[k] < tau.min[k];
        saturated_for[k] = at_limit ? saturated_for[k] + (first ? 0.0 : t - last_t) : 0.0;
        if (at_limit) ever_saturated[k] = true;
        if (saturated_for[k] >= o.saturation_limit_s && reason.empty()) {
          std::ostringstream os;
          os << "torque limit: " << model.dof(k).name << " held at its strength limit for "
             << saturated_for[k] << " s";
          reason = os.str();
        }
      }
    }
    for (const ContactLoad& l : loads) {
      for (int a = 0; a < 3; ++a) frow.push_back(l.force_G_N[a]);
      for (int a = 0; a < 3; ++a) frow.push_back(l.moment_G_Nm[a]);
      for (int a = 0; a < 2; ++a) frow.push_back(l.cop_G_m[a]);
    }
    const Eigen::Vector3d com = avatar.centerOfMass(s);
    for (int a = 0; a < 3; ++a) frow.push_back(com[a]);
    frow.push_back(avatar.kineticEnergy(s));
    frow.push_back(avatar.potentialEnergy(s));
    result.forces.append(
        t, Eigen::Map<const Eigen::VectorXd>(frow.data(), static_cast<Eigen::Index>(frow.size())));
    if (reason.empty() && hip_point >= 0) {
      const double height = avatar.pointPosition(s, hip_point).z();
      if (height < o.fall_height_m) {
        std::ostringstream os;
        os << "fall: hip point at " << height << " m, below " << o.fall_height_m
           << " m, at t = " << t << " s";
        reason = os.str();
      }
    }
    first = false;
    last_t = t;
    if (o.progress) o.progress(t);
    return reason;
  };

  const double t0 = integ->getTime(), t_end = t0 + o.duration_s;
  std::string reason = record(integ->getState());
  long report = 0;
  while (reason.empty()) {
    const double next = std::min(t0 + (++report) * o.report_interval_s, t_end);
    // stepTo may return early (the start of the interval, a Simbody event); go on until `next`.
    while (integ->getTime() < next - 1e-12) {
      if (integ->stepTo(next) == SimTK::Integrator::EndOfSimulation) break;
    }
    if (integ->getTime() < next - 1e-12) {
      reason = std::string("integrator stopped: ") +
               SimTK::Integrator::getTerminationReasonString(integ->getTerminationReason());
      break;
    }
    reason = record(integ->getState());
    if (reason.empty() && integ->getTime() >= t_end - 1e-12) reason = "duration";
  }
  result.end_reason = reason;
  result.simulated_s = integ->getTime() - t0;
  result.steps = integ->getNumStepsTaken();
  for (int k = 0; k < n; ++k) {
    if (ever_saturated[k]) result.saturated_dofs.push_back(model.dof(k).name);
  }
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace dhsim::engine
