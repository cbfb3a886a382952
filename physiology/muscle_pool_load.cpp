#include "physiology/muscle_pool_load.h"

namespace dhsim::physiology {

double poolLoad(double torque_Nm, double strength_Nm) {
  if (!(torque_Nm > 0.0)) return 0.0;
  return strength_Nm > torque_Nm ? torque_Nm / strength_Nm : 1.0;
}

double poolLoad(const models::JointStrength& strength, int dof, double q_rad, double u_rad_s,
                double tau_Nm, int direction) {
  double tau_min = 0.0, tau_max = 0.0;
  strength.limitsAt(dof, q_rad, u_rad_s, tau_min, tau_max);
  return direction > 0 ? poolLoad(tau_Nm, tau_max) : poolLoad(-tau_Nm, -tau_min);
}

double dofLoad(const models::JointStrength& strength, int dof, double q_rad, double u_rad_s,
               double tau_Nm) {
  return poolLoad(strength, dof, q_rad, u_rad_s, tau_Nm, tau_Nm >= 0.0 ? 1 : -1);
}

}  // namespace dhsim::physiology
