#pragma once
// Human performance measures on joint angles (methods.md, posture prediction): joint displacement
// from neutral and Marler's musculoskeletal discomfort. Shared by posture prediction and by the
// collocation goals. Angles in rad (m for prismatic DOFs); every function also returns its first
// and second derivatives with respect to q so that optimizers get exact gradients and Hessians.

#include <string>

namespace dhsim::engine {

/// A joint's range and its comfortable neutral value (rad or m), lower < upper.
struct JointRange {
  double lower = 0.0;
  double upper = 0.0;
  double neutral = 0.0;
};

/// Marler's overall scale G of the discomfort function (methods.md).
constexpr double kDiscomfortScale = 1e6;

/// One DOF's joint-displacement term w (q - q_N)^2, rad^2; `derivative` and `second_derivative`
/// (if given) get d/dq and d^2/dq^2.
double jointDisplacementTerm(double q, double q_neutral, double weight, double* derivative,
                             double* second_derivative = nullptr);

/// One DOF's discomfort term (1/G) [gamma dq^2 + G QU + G QL], dq = (q - q_N)/(q_U - q_L), with the
/// limit penalties QU, QL = (0.5 sin(5 r + 1.571) + 0.5)^100 of the normalized distance r to each
/// limit. Dimensionless. Marler's text gives the penalty as varying between 0 and 1 and negligible
/// until a joint is within 10% of its range from a limit; the "+ 1" inside the power printed with
/// it would give 1.5^100 = 4e17 at the limit and 31 at 30% of the range, so dhsim uses "+ 0.5",
/// the form with the published properties.
double discomfortTerm(double q, const JointRange& range, double gamma, double* derivative,
                      double* second_derivative = nullptr);

/// The published discomfort weight gamma of a DOF by its name: 1e4 for the spine, 1e8 for the
/// clavicles, 1 elsewhere (people move distal joints first).
double discomfortWeight(const std::string& dof_name);

}  // namespace dhsim::engine
