#pragma once
// What drives a forward simulation: the commanded joint torques at a state. Implementations live in
// controllers/. The joint actuators clamp the command to the joint's dynamic strength.

#include <Eigen/Core>

namespace SimTK {
class State;
}

namespace dhsim::engine {

class AvatarSystem;

class Controller {
 public:
  virtual ~Controller() = default;
  /// Writes the commanded torque of every DOF (N m or N, DH order, dim numDofs; entries of global
  /// DOFs are ignored) for `state`, which is realized to Velocity. Called from inside Simbody's
  /// force evaluation: no heap allocation, no Simbody realization.
  virtual void commandTorques(const AvatarSystem& avatar, const SimTK::State& state,
                              Eigen::VectorXd& tau) const = 0;
};

}  // namespace dhsim::engine
