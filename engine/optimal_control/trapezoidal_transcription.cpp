#include "engine/optimal_control/trapezoidal_transcription.h"

namespace dhsim::engine {

std::vector<std::vector<DefectTerm>> TrapezoidalTranscription::defects(double h) const {
  using P = PointQuantity;
  return {
      {{1, P::Q, 1.0}, {0, P::Q, -1.0}, {0, P::U, -0.5 * h}, {1, P::U, -0.5 * h}},
      {{1, P::U, 1.0}, {0, P::U, -1.0}, {0, P::UDot, -0.5 * h}, {1, P::UDot, -0.5 * h}},
  };
}

}  // namespace dhsim::engine
