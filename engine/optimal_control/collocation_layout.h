#pragma once
// Where the collocation keeps its variables: q, u, udot and tau of the free DOFs at every
// collocation point (4 nf per point, in that order), then the duration T when the final time is
// free; and the points' times and quadrature weights.

#include <vector>

namespace dhsim::engine {

struct CollocationLayout {
  static constexpr int kQ = 0, kU = 1, kUDot = 2, kTau = 3;

  int num_free = 0;  ///< free DOFs, nf
  int num_points = 0;
  bool free_time = false;
  double fixed_duration_s = 0.0;    ///< T when the final time is fixed
  std::vector<double> fraction;     ///< time of each point / duration
  std::vector<double> unit_weight;  ///< quadrature weight of each point for a unit duration

  /// Index of variable `kind` (kQ, kU, kUDot, kTau) of free DOF `dof` at point `point`.
  int var(int point, int kind, int dof) const { return (point * 4 + kind) * num_free + dof; }
  int timeVariable() const { return num_points * 4 * num_free; }
  int numVariables() const { return timeVariable() + (free_time ? 1 : 0); }
  double duration_s(const double* x) const {
    return free_time ? x[timeVariable()] : fixed_duration_s;
  }
  /// Quadrature weight of point p for duration T_s, s.
  double weight(int p, double T_s) const { return T_s * unit_weight[p]; }
  /// Time between point p and point p + 1 for duration T_s, s.
  double step_s(int p, double T_s) const { return T_s * (fraction[p + 1] - fraction[p]); }
};

}  // namespace dhsim::engine
