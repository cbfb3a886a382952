#pragma once
// What the fitness-test events share to set up and check a predicted motion: postures that rest
// on the floor, a still guess, and the replay in Simbody's forward simulator.

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/multibody_twin.h"
#include "engine/optimal_control/ocp_problem.h"
#include "engine/simulation/trajectory.h"
#include "studies/common/solution_verification.h"

namespace dhsim::studies {

/// The root of f on [low, high] by bisection (60 halvings), f changing sign there. Throws
/// std::invalid_argument(no_root) when it does not.
template <class F>
double bisectRoot(F f, double low, double high, const std::string& no_root) {
  double f_low = f(low);
  if ((f_low > 0.0) == (f(high) > 0.0)) throw std::invalid_argument(no_root);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high), f_mid = f(mid);
    if ((f_mid > 0.0) == (f_low > 0.0)) {
      low = mid;
      f_low = f_mid;
    } else {
      high = mid;
    }
  }
  return 0.5 * (low + high);
}

/// The position in ground of the avatar's named point at posture q (DH order), m. Throws
/// std::invalid_argument for an unknown point.
Eigen::Vector3d pointInGround_m(const models::AvatarModel& model, const Eigen::VectorXd& q,
                                const std::string& point);

/// The height above the floor of the avatar's named point at posture q (DH order), m.
double pointHeight_m(const models::AvatarModel& model, const Eigen::VectorXd& q,
                     const std::string& point);

/// q, u and udot (DH order) at row `row` of a solution (q/, u/, udot/ columns of `dofs`), the
/// other DOFs at `base_posture` and at rest. Throws std::invalid_argument for a missing column.
void solutionStateAt(const models::AvatarModel& model, const Eigen::VectorXd& base_posture,
                     const std::vector<std::string>& dofs, const engine::Trajectory& solution,
                     int row, Eigen::VectorXd& q, Eigen::VectorXd& u, Eigen::VectorXd& udot);

/// The lowest point of a group's contact spheres at posture q (DH order), m.
double lowestSpherePoint_m(const engine::AvatarSystem& avatar, const Eigen::VectorXd& q,
                           const std::string& group);

/// The pelvis tilt in [low_rad, high_rad] at which the contact groups `front` and `back` reach
/// equally low (bisection; the front must rise relative to the back as the tilt grows). Throws
/// std::invalid_argument when they do not cross within the interval.
double tiltLevelling_rad(const engine::AvatarSystem& avatar, Eigen::VectorXd q,
                         const std::string& front, const std::string& back, double low_rad,
                         double high_rad);

/// The value of the vertical DOF `tz` at which the floor's contact carries `weight_N` with the
/// body at rest, the rest of q as given (bisection over +-0.5 m around q[tz]).
double supportedHeight_m(const engine::MultibodyTwin& twin, Eigen::VectorXd q, int tz,
                         double weight_N);

/// A squat with the feet flat: knee flexion k (rad), the ankles dorsiflexed 0.4 k (at most 20 deg),
/// the hips flexed 1.3 k (at most 125 deg), the back straight, the pelvis tilted forward until heel
/// and toes are level and lowered until the feet carry the weight; the arms hanging vertically
/// (shoulder flexion = the trunk's lean). Needs the foot contact spheres.
Eigen::VectorXd flatFootedSquat(const engine::AvatarSystem& avatar,
                                const engine::MultibodyTwin& twin, double k);

/// A still initial guess: posture q held for duration_s over `rows` rows, zero speeds and
/// accelerations, the torques that hold it (inverse dynamics; none on the global DOFs).
engine::Trajectory staticGuess(const engine::MultibodyTwin& twin,
                               const engine::AvatarSystem& avatar, const Eigen::VectorXd& q,
                               const std::vector<std::string>& free_dofs, double duration_s,
                               int rows);

/// How a guess moves from its first posture to its last: the blend w(s) in [0, 1] at the fraction
/// s of the motion and dw/ds.
enum class GuessBlend {
  SmoothStep,   ///< w = 3 s^2 - 2 s^3: from rest to rest
  Accelerating  ///< w = s^2: from rest, fastest at the end (a release)
};

/// A guess over `rows` rows of duration_s from posture `from` to `to` (DH order) by `blend`: q and
/// u of the free DOFs blended, the accelerations zero, the torques those that hold `from` still
/// (staticGuess).
engine::Trajectory blendedGuess(const engine::MultibodyTwin& twin,
                                const engine::AvatarSystem& avatar, const Eigen::VectorXd& from,
                                const Eigen::VectorXd& to,
                                const std::vector<std::string>& free_dofs, double duration_s,
                                int rows, GuessBlend blend = GuessBlend::SmoothStep);

/// Replays an event's solution in Simbody (solution_verification.h): the solution's torques as
/// feedforward and PD feedback at `feedback_hz` on the actuated DOFs, the pelvis not driven, the
/// held DOFs locked (one mobilizer per DOF when a compound joint has held and free DOFs), the
/// implicit CPodes integrator for the stiff floor contact of the light segments.
VerificationReport replayEventMotion(const engine::AvatarSystem& avatar,
                                     const engine::OcpProblem& problem,
                                     const engine::OcpSolution& solution, double feedback_hz = 5.0);

}  // namespace dhsim::studies
