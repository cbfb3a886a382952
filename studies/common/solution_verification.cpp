#include "studies/common/solution_verification.h"

#include <Simbody.h>

#include <cmath>
#include <stdexcept>

#include "controllers/pd_gains.h"
#include "controllers/tracking_controller.h"

namespace dhsim::studies {

engine::Conversion replayConversion(const engine::AvatarSystem& avatar,
                                    const std::vector<std::string>& free_dofs) {
  std::vector<bool> is_free(avatar.model().numDofs(), false);
  for (const std::string& name : free_dofs) is_free[avatar.model().dofIndex(name)] = true;
  for (const engine::MobilizerInfo& m : avatar.mobilizers()) {
    for (int k : m.dofs) {
      if (is_free[k] != is_free[m.dofs.front()]) return engine::Conversion::PerDof;
    }
  }
  return engine::Conversion::Merged;
}

VerificationReport verifySolution(engine::AvatarSystem& avatar, const engine::OcpProblem& problem,
                                  const engine::OcpSolution& solution,
                                  const VerificationOptions& o) {
  const engine::Trajectory& ref = solution.trajectory;
  if (ref.numRows() < 2)
    throw std::invalid_argument("verifySolution: the solution has no trajectory");
  const models::AvatarModel& model = avatar.model();
  constexpr double kRadToDeg = 180.0 / M_PI;

  std::vector<int> free, q_col;
  std::vector<bool> is_free(model.numDofs(), false);
  for (const std::string& name : problem.free_dofs) {
    free.push_back(model.dofIndex(name));
    is_free[free.back()] = true;
    q_col.push_back(ref.findColumn("q/" + name));
    if (q_col.back() < 0)
      throw std::invalid_argument("verifySolution: the solution has no column q/" + name);
  }
  Eigen::VectorXd q0 = problem.held_posture.size() ? problem.held_posture : model.neutralPosture();

  const controllers::PdGains gains =
      controllers::motionTrackingGains(avatar, ref, problem.free_dofs, q0, o.feedback_frequency_hz,
                                       o.feedback_damping_ratio, o.feedback_scale);
  avatar.setController(std::make_shared<controllers::TrackingController>(avatar, ref, gains));

  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(model.numDofs());
  for (size_t i = 0; i < free.size(); ++i) {
    q0[free[i]] = ref.value(0, q_col[i]);
    u0[free[i]] = ref.value(0, ref.findColumn("u/" + problem.free_dofs[i]));
  }
  SimTK::State state = avatar.makeState();
  avatar.setQ(state, q0);
  avatar.setU(state, u0);
  std::vector<int> held;
  for (int k = 0; k < model.numDofs(); ++k) {
    if (!is_free[k]) held.push_back(k);
  }
  avatar.lockDofs(state, held);

  engine::SimulationOptions sim;
  sim.integrator = o.integrator;
  sim.accuracy = o.accuracy;
  const double duration = ref.time_s().back() - ref.time_s().front();
  sim.report_interval_s = duration / (ref.numRows() - 1);
  // Open loop, the replay is integrated one report interval at a time and stops once it leaves
  // the window: a diverging open-loop body is not worth integrating to the end.
  const bool open_loop = o.feedback_scale == 0.0;
  sim.duration_s = open_loop ? sim.report_interval_s : duration;
  engine::SimulationResult r = engine::simulate(avatar, state, sim);
  auto worstError = [&](const engine::Trajectory& states, int row) {
    double worst = 0.0;
    for (size_t i = 0; i < free.size(); ++i) {
      worst = std::max(worst, std::abs(states.value(row, free[i]) -
                                       ref.valueAt(q_col[i], states.time_s()[row])) *
                                  kRadToDeg);
    }
    return worst;
  };
  while (open_loop && r.end_reason == "duration" &&
         r.states.time_s().back() < duration - 1e-9 * duration &&
         worstError(r.states, r.states.numRows() - 1) <= o.open_loop_window_deg) {
    const Eigen::VectorXd last = r.states.row(r.states.numRows() - 1);
    SimTK::State next = state;
    next.setTime(r.states.time_s().back());
    avatar.setQ(next, last.head(model.numDofs()));
    avatar.setU(next, last.segment(model.numDofs(), model.numDofs()));
    sim.duration_s = std::min(sim.report_interval_s, duration - r.states.time_s().back());
    const engine::SimulationResult chunk = engine::simulate(avatar, next, sim);
    for (int row = 1; row < chunk.states.numRows(); ++row) {
      r.states.append(chunk.states.time_s()[row], chunk.states.row(row));
    }
    r.end_reason = chunk.end_reason;
    r.max_limit_violation_Nm = std::max(r.max_limit_violation_Nm, chunk.max_limit_violation_Nm);
    for (const std::string& dof : chunk.saturated_dofs) r.saturated_dofs.push_back(dof);
  }
  if (open_loop && r.end_reason == "duration" && r.states.time_s().back() < duration - 1e-9)
    r.end_reason = "left the window";

  VerificationReport report;
  report.end_reason = r.end_reason;
  report.within_strength = r.saturated_dofs.empty() && r.max_limit_violation_Nm <= 0.0;
  double sum_all = 0.0;
  bool left_window = false;
  std::vector<double> sum(free.size(), 0.0);
  SimTK::State replay = avatar.makeState();
  for (int row = 0; row < r.states.numRows(); ++row) {
    const double t = r.states.time_s()[row];
    double worst_here = 0.0;
    for (size_t i = 0; i < free.size(); ++i) {
      const double e = (r.states.value(row, free[i]) - ref.valueAt(q_col[i], t)) * kRadToDeg;
      sum[i] += e * e;
      sum_all += e * e;
      worst_here = std::max(worst_here, std::abs(e));
    }
    report.max_joint_error_deg = std::max(report.max_joint_error_deg, worst_here);
    if (!left_window && worst_here <= o.open_loop_window_deg) report.within_window_s = t;
    if (worst_here > o.open_loop_window_deg) left_window = true;
    avatar.setQ(replay, r.states.row(row).head(model.numDofs()));
    for (const engine::PointTarget& target : problem.point_targets) {
      if (!target.whole_motion && std::abs(t - target.time_s) > 0.5 * sim.report_interval_s)
        continue;
      const double miss =
          (avatar.pointPosition(replay, target.point) - target.target_G_m(t)).norm() -
          target.tolerance_m;
      report.max_point_error_cm = std::max(report.max_point_error_cm, 100.0 * miss);
    }
  }
  const int n = r.states.numRows();
  for (size_t i = 0; i < free.size(); ++i)
    report.rms_joint_error_deg[problem.free_dofs[i]] = std::sqrt(sum[i] / n);
  report.rms_joint_error_deg_all = std::sqrt(sum_all / (n * static_cast<double>(free.size())));
  return report;
}

}  // namespace dhsim::studies
