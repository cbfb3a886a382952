#pragma once
// A PostureProblem checked against the avatar, with point and DOF names resolved to indices, and
// the start posture of a prediction (internal to engine/posture).

#include <Eigen/Core>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/posture/posture_problem.h"

namespace dhsim::models {
class JointStrength;
}

namespace dhsim::engine {

/// Exponent of the superquadric that stands for an obstacle box.
constexpr double kBoxExponent = 16.0;

/// A posture problem checked against the avatar, with names resolved to indices.
struct ResolvedPostureProblem {
  struct Target {
    int point;
    Eigen::Vector3d position;
    /// Ground axes the free DOFs can move the point along (a planar arm cannot move off its
    /// plane); the others get no constraint row, which would be identically zero.
    bool moves[3] = {true, true, true};
  };
  struct Direction {
    int point;
    Eigen::Vector3d axis_F, direction_G;
    double min_cos;
  };
  struct Box {
    Eigen::Vector3d centre, half;  ///< half: scaled half-widths of the superquadric
    int point;
  };
  std::vector<Target> targets;
  std::vector<Direction> directions;
  std::vector<int> floors;
  double floor_z = 0.0;
  std::vector<Box> boxes;
  MeasureWeights weights;
  Eigen::VectorXd neutral;
  Eigen::VectorXd q_base;     ///< locked values; free entries overwritten from x
  std::vector<int> free;      ///< DOF indices of the variables
  std::vector<int> measured;  ///< non-global DOFs with a finite range
  std::vector<double> gamma;  ///< discomfort weight per DOF
  std::vector<int> actuated;  ///< DOFs with strength
  Eigen::VectorXd scale;      ///< x_i = scale_i q_free(i)
  double objective_scale = 1.0;
  double reach_tolerance = 1e-5;
  int max_iterations = 500;
};

/// Checks `problem` against the avatar and resolves its names; throws std::invalid_argument naming
/// the field. `strength` may be null if effort is not weighted.
ResolvedPostureProblem resolvePostureProblem(const AvatarSystem& avatar,
                                             const models::JointStrength* strength,
                                             const PostureProblem& problem);

/// The start posture (dim numDofs): the locked values, with the free DOFs from `warm_start` when
/// it is given (dim numDofs, or empty).
Eigen::VectorXd startPosture(const AvatarSystem& avatar, const ResolvedPostureProblem& r,
                             const Eigen::VectorXd& warm_start);

/// Marks the ground axes along which no free DOF can move each target's point: its Jacobian row
/// is zero at the start posture and at two fixed pseudo-random postures within the limits.
void findMovingAxes(const AvatarSystem& avatar, SimTK::State& state, ResolvedPostureProblem& r,
                    const Eigen::VectorXd& start);

}  // namespace dhsim::engine
