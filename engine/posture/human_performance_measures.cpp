#include "engine/posture/human_performance_measures.h"

#include <cmath>
#include <stdexcept>

namespace dhsim::engine {
namespace {

constexpr double kLimitPhase = 1.571;
constexpr double kLimitFrequency = 5.0;
constexpr int kLimitExponent = 100;

/// (0.5 sin(5 r + 1.571) + 0.5)^100 and its first and second derivatives with respect to r: 1 at
/// the limit (r = 0), 0.002 at r = 0.1, below 1e-19 beyond r = 0.3.
double limitPenalty(double r, double& derivative, double& second_derivative) {
  const double phase = kLimitFrequency * r + kLimitPhase;
  const double base = 0.5 * std::sin(phase) + 0.5;
  const double d_base = 0.5 * kLimitFrequency * std::cos(phase);
  const double dd_base = -0.5 * kLimitFrequency * kLimitFrequency * std::sin(phase);
  const double power_2 = std::pow(base, kLimitExponent - 2);  // base^98
  derivative = kLimitExponent * power_2 * base * d_base;
  second_derivative =
      kLimitExponent * power_2 * ((kLimitExponent - 1) * d_base * d_base + base * dd_base);
  return power_2 * base * base;
}

}  // namespace

double jointDisplacementTerm(double q, double q_neutral, double weight, double* derivative,
                             double* second_derivative) {
  const double dq = q - q_neutral;
  if (derivative) *derivative = 2.0 * weight * dq;
  if (second_derivative) *second_derivative = 2.0 * weight;
  return weight * dq * dq;
}

double discomfortTerm(double q, const JointRange& range, double gamma, double* derivative,
                      double* second_derivative) {
  const double span = range.upper - range.lower;
  if (!(span > 0.0)) {
    throw std::invalid_argument("discomfortTerm: joint range [" + std::to_string(range.lower) +
                                ", " + std::to_string(range.upper) + "] is empty");
  }
  const double dq = (q - range.neutral) / span;
  double d_upper = 0.0, d_lower = 0.0, dd_upper = 0.0, dd_lower = 0.0;
  const double upper_penalty = limitPenalty((range.upper - q) / span, d_upper, dd_upper);
  const double lower_penalty = limitPenalty((q - range.lower) / span, d_lower, dd_lower);
  if (derivative) {
    *derivative = 2.0 * gamma * dq / (span * kDiscomfortScale) + (d_lower - d_upper) / span;
  }
  if (second_derivative) {
    *second_derivative = (2.0 * gamma / kDiscomfortScale + dd_lower + dd_upper) / (span * span);
  }
  return gamma * dq * dq / kDiscomfortScale + upper_penalty + lower_penalty;
}

double discomfortWeight(const std::string& dof_name) {
  if (dof_name.rfind("spine", 0) == 0) return 1e4;
  if (dof_name.rfind("clavicle", 0) == 0) return 1e8;
  return 1.0;
}

}  // namespace dhsim::engine
