#include "engine/optimal_control/hermite_simpson_transcription.h"

#include <stdexcept>

#include "engine/optimal_control/trapezoidal_transcription.h"

namespace dhsim::engine {

std::vector<std::vector<DefectTerm>> HermiteSimpsonTranscription::defects(double h) const {
  using P = PointQuantity;
  std::vector<std::vector<DefectTerm>> rows = {
      {{1, P::Q, 1.0}, {0, P::Q, -0.5}, {2, P::Q, -0.5}, {0, P::U, -h / 8}, {2, P::U, h / 8}},
      {{1, P::U, 1.0}, {0, P::U, -0.5}, {2, P::U, -0.5}, {0, P::UDot, -h / 8}, {2, P::UDot, h / 8}},
      {{2, P::Q, 1.0},
       {0, P::Q, -1.0},
       {0, P::U, -h / 6},
       {1, P::U, -4 * h / 6},
       {2, P::U, -h / 6}},
      {{2, P::U, 1.0},
       {0, P::U, -1.0},
       {0, P::UDot, -h / 6},
       {1, P::UDot, -4 * h / 6},
       {2, P::UDot, -h / 6}},
  };
  if (interpolate_torque_midpoints_)
    rows.push_back({{1, P::Tau, 1.0}, {0, P::Tau, -0.5}, {2, P::Tau, -0.5}});
  return rows;
}

std::unique_ptr<Transcription> makeTranscription(const std::string& name,
                                                 bool interpolate_torque_midpoints) {
  if (name == "trapezoidal") return std::make_unique<TrapezoidalTranscription>();
  if (name == "hermite-simpson")
    return std::make_unique<HermiteSimpsonTranscription>(interpolate_torque_midpoints);
  throw std::invalid_argument("transcription = '" + name +
                              "': expected trapezoidal or hermite-simpson");
}

}  // namespace dhsim::engine
