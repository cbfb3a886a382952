#include "physiology/motion_demand.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "models/joint_metabolic_cost.h"
#include "physiology/checks.h"
#include "physiology/metabolic_equations.h"
#include "physiology/muscle_pool_load.h"

namespace dhsim::physiology {

std::vector<DemandSample> demandFromMotion(const std::vector<MotionDof>& dofs,
                                           const MotionSamples& motion, double basal_W) {
  const std::string where = "demandFromMotion";
  detail::checkPositive(where, "basal_W", basal_W);
  const size_t n = motion.time_s.size();
  if (motion.torque_Nm.size() != n || motion.speed_rad_s.size() != n) {
    detail::failField(where, "torque_Nm.size()", static_cast<double>(motion.torque_Nm.size()),
                      "torque_Nm and speed_rad_s need one row per time_s (" + std::to_string(n) +
                          "); speed_rad_s has " + std::to_string(motion.speed_rad_s.size()));
  }
  bool need_angles = false;
  for (size_t i = 0; i < dofs.size(); ++i) {
    const std::string field = "dofs[" + std::to_string(i) + "].";
    detail::checkRange(where, field + "maintenance_W_Nm", dofs[i].maintenance_W_Nm, 0.0, 1e3);
    if (dofs[i].strength) {
      const int d = dofs[i].strength_dof;
      if (d < 0 || d >= dofs[i].strength->numDofs() || !dofs[i].strength->isActuated(d)) {
        detail::failField(where, field + "strength_dof", d, "must be an actuated DOF of the model");
      }
      need_angles = true;
    } else {
      detail::checkPositive(where, field + "max_torque_Nm", dofs[i].max_torque_Nm);
    }
  }
  if (need_angles && motion.angle_rad.size() != n) {
    detail::failField(
        where, "angle_rad.size()", static_cast<double>(motion.angle_rad.size()),
        "a dynamic strength needs one row of joint angles per time_s (" + std::to_string(n) + ")");
  }
  std::vector<DemandSample> demand(n);
  for (size_t k = 0; k < n; ++k) {
    const std::string row = "[" + std::to_string(k) + "]";
    const double t = motion.time_s[k];
    if (!std::isfinite(t) || (k > 0 && !(t > motion.time_s[k - 1]))) {
      detail::failField(where, "time_s" + row, t,
                        "must be finite and after time_s[" + std::to_string(k - 1) + "]");
    }
    if (motion.torque_Nm[k].size() != dofs.size() || motion.speed_rad_s[k].size() != dofs.size()) {
      detail::failField(where, "torque_Nm" + row + ".size()",
                        static_cast<double>(motion.torque_Nm[k].size()),
                        "need one value per DOF (" + std::to_string(dofs.size()) + ")");
    }
    DemandSample& d = demand[k];
    d.time_s = t - motion.time_s[0];
    d.kind = DemandKind::MetabolicRate;
    d.ramp = k + 1 < n;
    double rate_W = basal_W;
    for (size_t i = 0; i < dofs.size(); ++i) {
      const double tau = motion.torque_Nm[k][i];
      const double qd = motion.speed_rad_s[k][i];
      if (!std::isfinite(tau) || !std::isfinite(qd)) {
        detail::failField(where, "torque_Nm/speed_rad_s" + row + "[" + std::to_string(i) + "]",
                          std::isfinite(tau) ? qd : tau, "must be finite");
      }
      const models::JointMetabolicCost cost{1.0, 1.0, dofs[i].maintenance_W_Nm};
      rate_W += cost.workRate_W(tau, qd) + cost.maintenanceRate_W(tau);
      double dof_load = 0.0;
      if (dofs[i].strength) {
        if (motion.angle_rad[k].size() != dofs.size()) {
          detail::failField(where, "angle_rad" + row + ".size()",
                            static_cast<double>(motion.angle_rad[k].size()),
                            "need one value per DOF (" + std::to_string(dofs.size()) + ")");
        }
        const double q = motion.angle_rad[k][i];
        if (!std::isfinite(q)) {
          detail::failField(where, "angle_rad" + row + "[" + std::to_string(i) + "]", q,
                            "must be finite");
        }
        dof_load = dofLoad(*dofs[i].strength, dofs[i].strength_dof, q, qd, tau);
      } else {
        dof_load = poolLoad(std::fabs(tau), dofs[i].max_torque_Nm);
      }
      double& load = d.target_load[static_cast<int>(dofs[i].group)];
      load = std::max(load, dof_load);
    }
    d.metabolic_rate_W = rate_W;
  }
  return demand;
}

double basalMetabolicRate_W(const Person& person) {
  return mifflinStJeorBmr_kcal_day(person.sex, person.mass_kg, person.stature_m * 100.0,
                                   person.age_years) *
         4184.0 / 86400.0;
}

}  // namespace dhsim::physiology
