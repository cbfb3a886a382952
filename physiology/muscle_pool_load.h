#pragma once
// The load of a muscle pool: the share of its strength that a joint torque uses, the target load
// of the three-compartment fatigue model (three_compartment_fatigue.h). Each DOF's agonists of
// positive and of negative torque are pools of their own: a pool works while the DOF's torque has
// its sign and rests while it has the other.

#include "models/joint_strength.h"

namespace dhsim::physiology {

/// The load of a pool from its torque and its strength, both in the pool's direction (N m): 0
/// when the torque does not act in that direction (torque <= 0), 1 when it meets the strength or
/// the pool has none, else torque / strength. Always in [0, 1].
double poolLoad(double torque_Nm, double strength_Nm);

/// The load of DOF `dof`'s pool in `direction` (+1: positive torque, -1: negative) under the
/// torque tau_Nm at angle q_rad and speed u_rad_s (rad, rad/s; m, m/s for a prismatic DOF):
/// poolLoad(direction tau, the dynamic strength in that direction at (q, u)).
double poolLoad(const models::JointStrength& strength, int dof, double q_rad, double u_rad_s,
                double tau_Nm, int direction);

/// The load of the DOF: that of the pool its torque's sign calls on (the other rests).
double dofLoad(const models::JointStrength& strength, int dof, double q_rad, double u_rad_s,
               double tau_Nm);

}  // namespace dhsim::physiology
