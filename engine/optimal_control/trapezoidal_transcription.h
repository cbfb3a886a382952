#pragma once

#include "engine/optimal_control/transcription.h"

namespace dhsim::engine {

/// Trapezoidal rule: q1 - q0 = h/2 (u0 + u1), u1 - u0 = h/2 (udot0 + udot1). Second order.
class TrapezoidalTranscription : public Transcription {
 public:
  std::string name() const override { return "trapezoidal"; }
  int pointsPerInterval() const override { return 1; }
  std::vector<double> pointOffsets(double) const override { return {0.0}; }
  std::vector<std::vector<DefectTerm>> defects(double h) const override;
  std::vector<double> quadratureWeights(double h) const override { return {0.5 * h, 0.5 * h}; }
};

}  // namespace dhsim::engine
