#pragma once
// Demand from a motion: joint torques and speeds per DOF over time -> metabolic rate by the Santos
// estimate (methods.md) and per-joint-group load as a fraction of strength. Free of engine types:
// callers pass the columns of a Trajectory.

#include <memory>
#include <vector>

#include "models/joint_strength.h"

#include "physiology/joint_group.h"
#include "physiology/person.h"
#include "physiology/scenario.h"

namespace dhsim::physiology {

/// One actuated DOF of the motion.
struct MotionDof {
  MotionDof() = default;
  /// A DOF of a constant strength.
  MotionDof(JointGroup group_, double maintenance_W_Nm_, double max_torque_Nm_)
      : group(group_), maintenance_W_Nm(maintenance_W_Nm_), max_torque_Nm(max_torque_Nm_) {}

  JointGroup group = JointGroup::Hip;
  /// Maintenance-heat coefficient h_i, W per N m of |torque| (methods.md).
  double maintenance_W_Nm = 0.0;
  /// Strength: the torque magnitude that is a target load of 1, N m (when `strength` is null).
  double max_torque_Nm = 1.0;
  /// Dynamic strength: when set, DOF `strength_dof` of this model gives the target load,
  /// tau / tau_max(q, u) for tau >= 0 and tau / tau_min(q, u) for tau < 0: the fraction of the
  /// torque the forward simulator allows at that angle and speed.
  std::shared_ptr<const models::JointStrength> strength;
  int strength_dof = -1;
};

/// Joint torques, speeds and angles sampled at increasing times; torque_Nm[k][i],
/// speed_rad_s[k][i] and angle_rad[k][i] are DOF i at time_s[k]. angle_rad may be empty when no
/// DOF has a dynamic strength.
struct MotionSamples {
  std::vector<double> time_s;
  std::vector<std::vector<double>> torque_Nm;
  std::vector<std::vector<double>> speed_rad_s;
  std::vector<std::vector<double>> angle_rad;
};

/// One demand sample per motion sample: metabolic rate
/// E_dot = sum_i |tau_i qd_i| + sum_i h_i |tau_i| + basal_W (the Santos estimate,
/// models/joint_metabolic_cost.h, at efficiency 1), and each joint group's target load = the
/// largest load of its DOFs (muscle_pool_load.h: |tau_i| / strength_i, capped at 1), the strength
/// being max_torque_Nm or the dynamic strength of MotionDof::strength.
/// Times are shifted so that the first sample is at 0; each sample ramps linearly into the next
/// (the last holds). Throws std::invalid_argument naming the field for mismatched sizes, times out
/// of order, non-finite values, h < 0, strength <= 0 or basal_W <= 0.
std::vector<DemandSample> demandFromMotion(const std::vector<MotionDof>& dofs,
                                           const MotionSamples& motion, double basal_W);

/// Basal metabolic rate, W, from Mifflin-St Jeor (kcal/day x 4184 J/kcal / 86400 s/day).
double basalMetabolicRate_W(const Person& person);

}  // namespace dhsim::physiology
