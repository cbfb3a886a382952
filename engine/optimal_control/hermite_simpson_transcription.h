#pragma once

#include "engine/optimal_control/transcription.h"

namespace dhsim::engine {

/// Hermite–Simpson, separated form: a midpoint m with its own variables, Hermite interpolation
///   q_m = (q0 + q1)/2 + h/8 (u0 - u1),   u_m = (u0 + u1)/2 + h/8 (udot0 - udot1),
/// and Simpson quadrature
///   q1 - q0 = h/6 (u0 + 4 u_m + u1),     u1 - u0 = h/6 (udot0 + 4 udot_m + udot1).
/// Fourth order. Points: 0 start, 1 midpoint, 2 end. Optionally tau_m = (tau0 + tau1)/2 as well
/// (OpenSim Moco's interpolated control midpoints), so that the torques cannot alternate between
/// the quadrature's light end points and heavy midpoints.
class HermiteSimpsonTranscription : public Transcription {
 public:
  explicit HermiteSimpsonTranscription(bool interpolate_torque_midpoints)
      : interpolate_torque_midpoints_(interpolate_torque_midpoints) {}
  std::string name() const override { return "hermite-simpson"; }
  int pointsPerInterval() const override { return 2; }
  std::vector<double> pointOffsets(double h) const override { return {0.0, 0.5 * h}; }
  std::vector<std::vector<DefectTerm>> defects(double h) const override;
  std::vector<double> quadratureWeights(double h) const override {
    return {h / 6, 4 * h / 6, h / 6};
  }

 private:
  bool interpolate_torque_midpoints_;
};

}  // namespace dhsim::engine
