#pragma once
// A posture prediction problem (optimization-based inverse kinematics, methods.md): the joint
// angles that minimize a weighted human performance measure while named points touch their
// targets, joints stay within their limits, some DOFs are held and points keep clear of the floor
// and of obstacle boxes. Ground frame G (x forward, y left, z up), m and rad.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "models/avatar_model.h"

namespace dhsim::engine {

/// A named point of the avatar that must touch a position in ground.
struct PostureTarget {
  std::string point;
  Eigen::Vector3d position_G_m = Eigen::Vector3d::Zero();
};

/// An axis fixed in the DH frame of a named point that must point along a ground direction, within
/// an angle: (R_GF axis_F) . direction_G >= cos(tolerance_rad). E.g. the palm normal facing the
/// steering wheel.
struct DirectionTarget {
  std::string point;
  Eigen::Vector3d axis_F = Eigen::Vector3d::UnitZ();       ///< in the point's frame; normalized
  Eigen::Vector3d direction_G = Eigen::Vector3d::UnitX();  ///< in ground; normalized
  double tolerance_rad = 5.0 * M_PI / 180.0;               ///< in (0, pi)
};

/// An axis-aligned obstacle box in ground that the listed points keep clear of. The constraint is
/// the smooth superquadric sum_i ((p_i - c_i) / (s h_i))^16 >= 1, s = 3^(1/16) = 1.071, which
/// circumscribes the box (it touches the box's corners and lies 7% outside its faces).
struct ObstacleBox {
  std::string name;
  Eigen::Vector3d lower_G_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper_G_m = Eigen::Vector3d::Zero();
  std::vector<std::string> points;
};

/// Weights of the measures in the objective (each >= 0, at least one > 0). Displacement,
/// discomfort and effort sum over the free (not locked) non-global DOFs; what holds a locked DOF
/// (a seat, the floor) carries its load:
///   displacement: sum_i (q_i - q_N,i)^2, rad^2
///   discomfort:   Marler's sum (engine/posture/human_performance_measures.h), dimensionless
///   effort:       sum_i (tau_g,i / S_i)^2, tau_g the joint torques holding the posture against
///                 gravity and S_i the isometric strength in their direction (dimensionless)
///   potential:    whole-body potential energy m g z_CoM, J
struct MeasureWeights {
  double displacement = 0.0;
  double discomfort = 1.0;
  double effort = 0.0;
  double potential = 0.0;
};

struct PostureProblem {
  std::vector<PostureTarget> targets;
  std::vector<DirectionTarget> directions;
  /// DOF name -> value held (rad or m). Every other DOF is free within its limits.
  std::map<std::string, double> locked_dofs;
  /// Points kept at or above the floor, z >= floor_z_m.
  std::vector<std::string> above_floor;
  double floor_z_m = 0.0;
  std::vector<ObstacleBox> obstacles;
  MeasureWeights weights;
  /// The measures' neutral posture q_N (dim numDofs, rad or m); empty: comfortableNeutral().
  Eigen::VectorXd neutral;
  /// A target counts as reached when its residual distance is at most this, m.
  double reach_tolerance_m = 1e-5;
  int max_iterations = 500;
};

/// The neutral posture of the measures: the model's neutral (DhFrame::neutral) with every joint
/// whose neutral lies closer than 25% of its range to a limit moved to 25% of the range from it.
/// The model's neutral is the standing reference posture (knees and elbows straight, at their
/// limits), where Marler's limit penalty is 1, so it cannot be the least uncomfortable posture;
/// at 25% of the range the penalty is below 1e-18 and its slope below 1e-15, so the comfortable
/// neutral is the discomfort's minimum. For santos55 this flexes the elbows by 36 deg, the knees
/// by 34 deg and abducts the shoulders by 22 deg, close to the relaxed neutral body posture
/// measured in weightlessness (NASA-STD-3000; Mount et al. 2003: elbow ~45 deg, shoulder
/// abduction ~20 deg). Global and unlimited DOFs keep their value.
Eigen::VectorXd comfortableNeutral(const models::AvatarModel& model);

/// Fraction of a joint's range that comfortableNeutral() keeps between the neutral and a limit.
constexpr double kComfortMargin = 0.25;

}  // namespace dhsim::engine
