#include "studies/lever/lever_results.h"

#include <Simbody.h>

#include <cmath>

namespace dhsim::studies {

void applyLeverGuess(LeverSetup& setup) {
  setup.problem.initial_guess = setup.guess;
}

LeverPathCheck checkLeverPath(const LeverSetup& setup, const LeverScenario& sc,
                              const engine::Trajectory& solution) {
  const engine::AvatarSystem& avatar = *setup.avatar;
  SimTK::State state = avatar.makeState();
  const Eigen::Vector3d wheel_G = setup.hip_point_G_m + sc.wheel_m;
  std::vector<int> dofs, columns;
  for (const std::string& name : setup.problem.free_dofs) {
    dofs.push_back(avatar.model().dofIndex(name));
    columns.push_back(solution.findColumn("q/" + name));
    if (columns.back() < 0)
      throw std::invalid_argument("checkLeverPath: the solution has no column q/" + name);
  }
  LeverPathCheck check;
  check.hand_path = engine::Trajectory(
      {"hand/x_m", "hand/y_m", "hand/z_m", "handle/x_m", "handle/y_m", "handle/z_m"});
  for (int row = 0; row < solution.numRows(); ++row) {
    Eigen::VectorXd q = setup.seat_posture;
    for (size_t i = 0; i < dofs.size(); ++i) q[dofs[i]] = solution.value(row, columns[i]);
    avatar.setQ(state, q);
    const double t = solution.time_s()[row];
    const Eigen::Vector3d hand_G = avatar.pointPosition(state, sc.handle_point);
    const Eigen::Vector3d handle_G = handleTarget_G_m(sc, setup.hip_point_G_m, t);
    Eigen::VectorXd path_row(6);
    path_row << hand_G, handle_G;
    check.hand_path.append(t, path_row);
    check.max_handle_error_m = std::max(check.max_handle_error_m, (hand_G - handle_G).norm());
    check.max_wheel_error_m = std::max(
        check.max_wheel_error_m, (avatar.pointPosition(state, sc.wheel_point) - wheel_G).norm());
  }
  return check;
}

nlohmann::json verificationJson(const VerificationReport& r) {
  nlohmann::json j;
  j["rms_joint_error_deg"] = r.rms_joint_error_deg_all;
  j["rms_joint_error_deg_per_dof"] = r.rms_joint_error_deg;
  j["max_joint_error_deg"] = r.max_joint_error_deg;
  j["max_point_error_cm"] = r.max_point_error_cm;
  j["within_strength"] = r.within_strength;
  j["within_window_s"] = r.within_window_s;
  j["end_reason"] = r.end_reason;
  return j;
}

engine::Trajectory fullMotion(const LeverSetup& setup, const engine::Trajectory& solution) {
  return wholeBodyMotion(setup.avatar->model(), setup.seat_posture, solution);
}

}  // namespace dhsim::studies
