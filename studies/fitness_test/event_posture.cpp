#include "studies/fitness_test/event_posture.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "models/joint_strength.h"

namespace dhsim::studies {

Eigen::Vector3d pointInGround_m(const models::AvatarModel& model, const Eigen::VectorXd& q,
                                const std::string& point) {
  const int index = model.findPoint(point);
  if (index < 0)
    throw std::invalid_argument("pointInGround_m: the avatar has no point '" + point + "'");
  const models::Point& p = model.points()[index];
  return model.framePose(q, p.frame) * p.position_m;
}

double pointHeight_m(const models::AvatarModel& model, const Eigen::VectorXd& q,
                     const std::string& point) {
  return pointInGround_m(model, q, point).z();
}

void solutionStateAt(const models::AvatarModel& model, const Eigen::VectorXd& base_posture,
                     const std::vector<std::string>& dofs, const engine::Trajectory& solution,
                     int row, Eigen::VectorXd& q, Eigen::VectorXd& u, Eigen::VectorXd& udot) {
  q = base_posture;
  u = udot = Eigen::VectorXd::Zero(model.numDofs());
  for (const std::string& dof : dofs) {
    const int k = model.dofIndex(dof);
    const int cq = solution.findColumn("q/" + dof), cu = solution.findColumn("u/" + dof),
              ca = solution.findColumn("udot/" + dof);
    if (cq < 0 || cu < 0 || ca < 0)
      throw std::invalid_argument("solutionStateAt: the solution lacks a column of " + dof);
    q[k] = solution.value(row, cq);
    u[k] = solution.value(row, cu);
    udot[k] = solution.value(row, ca);
  }
}

double lowestSpherePoint_m(const engine::AvatarSystem& avatar, const Eigen::VectorXd& q,
                           const std::string& group) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const engine::ContactSphereInfo& s : avatar.contactSpheres()) {
    if (s.group != group) continue;
    const Eigen::Vector3d c = avatar.model().framePose(q, s.frame) * s.centre_F_m;
    lowest = std::min(lowest, c.z() - s.radius_m);
  }
  if (!std::isfinite(lowest))
    throw std::invalid_argument("lowestSpherePoint_m: no contact spheres in group '" + group + "'");
  return lowest;
}

double tiltLevelling_rad(const engine::AvatarSystem& avatar, Eigen::VectorXd q,
                         const std::string& front, const std::string& back, double low_rad,
                         double high_rad) {
  const int tilt = avatar.model().dofIndex("pelvis_tilt");
  return bisectRoot(
      [&](double angle) {
        q[tilt] = angle;
        return lowestSpherePoint_m(avatar, q, front) - lowestSpherePoint_m(avatar, q, back);
      },
      low_rad, high_rad,
      "tiltLevelling_rad: " + front + " and " + back +
          " do not reach equally low for any tilt in the interval");
}

double supportedHeight_m(const engine::MultibodyTwin& twin, Eigen::VectorXd q, int tz,
                         double weight_N) {
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(q.size());
  double low = q[tz] - 0.5, high = q[tz] + 0.5;  // the vertical force falls as tz rises
  for (int i = 0; i < 80; ++i) {
    q[tz] = 0.5 * (low + high);
    double fz = 0.0;
    for (const engine::ContactLoad& c : twin.contactLoads(q, u)) fz += c.force_G_N.z();
    (fz > weight_N ? low : high) = q[tz];
  }
  return 0.5 * (low + high);
}

Eigen::VectorXd flatFootedSquat(const engine::AvatarSystem& avatar,
                                const engine::MultibodyTwin& twin, double k) {
  constexpr double kDegToRad = M_PI / 180.0;
  const models::AvatarModel& m = avatar.model();
  Eigen::VectorXd q = m.neutralPosture();
  for (const char* side : {"_r", "_l"}) {
    q[m.dofIndex(std::string("knee_flexion") + side)] = k;
    q[m.dofIndex(std::string("ankle_dorsiflexion") + side)] = std::min(0.4 * k, 20.0 * kDegToRad);
    q[m.dofIndex(std::string("hip_flexion") + side)] = std::min(1.3 * k, 125.0 * kDegToRad);
  }
  const int tilt = m.dofIndex("pelvis_tilt");
  q[tilt] = bisectRoot(
      [&](double t) {
        q[tilt] = t;
        return pointHeight_m(m, q, "heel_r") - pointHeight_m(m, q, "toe_tip_r");
      },
      -30.0 * kDegToRad, 90.0 * kDegToRad,
      "flatFootedSquat: no trunk tilt that sets the foot flat in the interval");
  for (const char* side : {"_r", "_l"})
    q[m.dofIndex(std::string("shoulder_flexion") + side)] = q[tilt];
  const int tz = m.dofIndex("pelvis_tz");
  q[tz] = supportedHeight_m(twin, q, tz, avatar.bodyWeight_N());
  return q;
}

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

engine::Trajectory blendedGuess(const engine::MultibodyTwin& twin,
                                const engine::AvatarSystem& avatar, const Eigen::VectorXd& from,
                                const Eigen::VectorXd& to,
                                const std::vector<std::string>& free_dofs, double duration_s,
                                int rows, GuessBlend blend) {
  const models::AvatarModel& m = avatar.model();
  const engine::Trajectory still = staticGuess(twin, avatar, from, free_dofs, duration_s, rows);
  engine::Trajectory guess(still.columns());
  const int nf = static_cast<int>(free_dofs.size());
  for (int r = 0; r < rows; ++r) {
    const double s = static_cast<double>(r) / (rows - 1);
    const bool smooth = blend == GuessBlend::SmoothStep;
    const double w = smooth ? s * s * (3.0 - 2.0 * s) : s * s;
    const double dw_dt = (smooth ? 6.0 * s * (1.0 - s) : 2.0 * s) / duration_s;
    Eigen::VectorXd row = still.row(r);
    for (int i = 0; i < nf; ++i) {
      const int k = m.dofIndex(free_dofs[i]);
      row[i] = from[k] + w * (to[k] - from[k]);
      row[nf + i] = dw_dt * (to[k] - from[k]);
    }
    guess.append(still.time_s()[r], row);
  }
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
