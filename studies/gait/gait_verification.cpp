#include "studies/gait/gait_verification.h"

#include <Simbody.h>

#include <cmath>
#include <stdexcept>

#include "controllers/pd_gains.h"
#include "controllers/tracking_controller.h"
#include "engine/simulation/simulator.h"
#include "studies/common/solution_verification.h"
#include "studies/gait/gait_analysis.h"

namespace dhsim::studies {

GaitVerification verifyGait(const GaitSetup& setup, const engine::Trajectory& stride,
                            const GaitVerificationOptions& o) {
  if (stride.numRows() < 2) throw std::invalid_argument("verifyGait: the stride has no rows");
  const models::AvatarModel& model = setup.avatar->model();
  const int n = model.numDofs();
  constexpr double kRadToDeg = 180.0 / M_PI;

  const engine::Trajectory reference = repeatedStrides(stride, o.strides);
  const engine::Trajectory reactions = groundReactions(setup, reference);
  std::vector<int> free, q_col;
  std::vector<bool> is_free(n, false);
  for (const std::string& name : setup.problem.free_dofs) {
    free.push_back(model.dofIndex(name));
    is_free[free.back()] = true;
    q_col.push_back(reference.findColumn("q/" + name));
  }
  engine::AvatarSystem avatar(setup.avatar->modelPtr(),
                              replayConversion(*setup.avatar, setup.problem.free_dofs),
                              setup.avatar->options());
  const controllers::PdGains gains = controllers::motionTrackingGains(
      avatar, stride, setup.problem.free_dofs, setup.standing_posture, o.feedback_frequency_hz,
      o.feedback_damping_ratio);
  avatar.setController(std::make_shared<controllers::TrackingController>(avatar, reference, gains));

  Eigen::VectorXd q0 = setup.standing_posture, u0 = Eigen::VectorXd::Zero(n);
  for (size_t i = 0; i < free.size(); ++i) {
    q0[free[i]] = reference.value(0, q_col[i]);
    u0[free[i]] = reference.value(0, reference.findColumn("u/" + setup.problem.free_dofs[i]));
  }
  SimTK::State state = avatar.makeState();
  avatar.setQ(state, q0);
  avatar.setU(state, u0);
  std::vector<int> held;
  for (int k = 0; k < n; ++k) {
    if (!is_free[k]) held.push_back(k);
  }
  avatar.lockDofs(state, held);

  engine::SimulationOptions sim;
  sim.integrator = o.integrator;
  sim.accuracy = o.accuracy;
  sim.progress = o.progress;
  sim.duration_s = reference.duration_s();
  sim.report_interval_s = stride.duration_s() / (stride.numRows() - 1);
  {
    SimTK::State standing = avatar.makeState();
    avatar.setQ(standing, setup.standing_posture);
    sim.fall_height_m = o.fall_fraction * avatar.pointPosition(standing, "hip_point").z();
  }
  const engine::SimulationResult r = engine::simulate(avatar, state, sim);

  GaitVerification v;
  v.strides_simulated = o.strides;
  v.end_reason = r.end_reason;
  v.fell = r.end_reason.rfind("fall", 0) == 0;
  v.simulated_s = r.simulated_s;
  const double stride_s = stride.duration_s();
  v.strides_completed =
      v.fell ? static_cast<int>(std::floor(r.simulated_s / stride_s + 1e-9)) : o.strides;

  // Joint errors.
  double sum = 0.0;
  long count = 0;
  const engine::Trajectory& states = r.states;
  for (int row = 0; row < states.numRows(); ++row) {
    const double t = states.time_s()[row];
    for (size_t i = 0; i < free.size(); ++i) {
      if (model.dof(free[i]).type != models::JointType::Revolute) continue;
      const double e = (states.value(row, free[i]) - reference.valueAt(q_col[i], t)) * kRadToDeg;
      sum += e * e;
      ++count;
    }
  }
  v.rms_joint_error_deg = count ? std::sqrt(sum / count) : 0.0;

  // Foot slip: each sphere's horizontal travel while it presses into the ground.
  const std::vector<engine::ContactSphereInfo> spheres = avatar.contactSpheres();
  std::vector<double> travel(spheres.size(), 0.0);
  std::vector<Eigen::Vector3d> last(spheres.size());
  std::vector<bool> pressing(spheres.size(), false);
  for (int row = 0; row < states.numRows(); ++row) {
    const Eigen::VectorXd q = states.row(row).head(n);
    for (size_t s = 0; s < spheres.size(); ++s) {
      const Eigen::Vector3d c = model.framePose(q, spheres[s].frame) * spheres[s].centre_F_m;
      const bool in = c.z() < spheres[s].radius_m;
      if (in && pressing[s]) {
        travel[s] += (c - last[s]).head<2>().norm();
        v.max_foot_slip_cm = std::max(v.max_foot_slip_cm, 100.0 * travel[s]);
      }
      if (!in) travel[s] = 0.0;
      pressing[s] = in;
      last[s] = c;
    }
  }

  // Ground reactions, simulated against collocated.
  const double body_weight = setup.body_mass_kg * engine::kStandardGravity_m_s2;
  double grf_sum = 0.0;
  long grf_count = 0;
  for (int row = 0; row < r.forces.numRows(); ++row) {
    const double t = r.forces.time_s()[row];
    for (const char* foot : {"foot_r", "foot_l"}) {
      Eigen::Vector3d d;
      for (int a = 0; a < 3; ++a) {
        const std::string axis(1, "xyz"[a]);
        d[a] =
            r.forces.value(row, r.forces.findColumn("grf/" + std::string(foot) + "/" + axis)) -
            reactions.valueAt(reactions.findColumn(std::string(foot) + "/force_" + axis + "_N"), t);
      }
      grf_sum += d.squaredNorm();
      ++grf_count;
    }
  }
  v.grf_rms_difference_bw = grf_count ? std::sqrt(grf_sum / grf_count) / body_weight : 0.0;
  return v;
}

nlohmann::json gaitVerificationJson(const GaitVerification& v) {
  return {{"strides_simulated", v.strides_simulated},
          {"strides_completed", v.strides_completed},
          {"fell", v.fell},
          {"end_reason", v.end_reason},
          {"simulated_s", v.simulated_s},
          {"rms_joint_error_deg", v.rms_joint_error_deg},
          {"max_foot_slip_cm", v.max_foot_slip_cm},
          {"grf_rms_difference_bw", v.grf_rms_difference_bw}};
}

}  // namespace dhsim::studies
