#pragma once
// A direct-collocation transcription: where its collocation points lie in each mesh interval, the
// kinematic defects tying neighbouring points together, and the quadrature of integral goals. In
// both schemes here the defects are linear in the points' q, u, udot (and tau) with constant
// coefficients, the same for every DOF; the dynamics (implicit, at every point) are the
// collocation's own.

#include <memory>
#include <string>
#include <vector>

namespace dhsim::engine {

enum class PointQuantity { Q, U, UDot, Tau };

/// One term of a linear defect: coefficient x (quantity of a point, for the DOF the row is for).
struct DefectTerm {
  int point = 0;  ///< point index, relative to the interval's first point
  PointQuantity quantity = PointQuantity::Q;
  double coefficient = 0.0;
};

class Transcription {
 public:
  virtual ~Transcription() = default;
  virtual std::string name() const = 0;
  /// Points per interval, the interval's end point excluded (trapezoidal 1, Hermite–Simpson 2).
  virtual int pointsPerInterval() const = 0;
  /// Time of each point of an interval of length h (s), relative to its start (size
  /// pointsPerInterval()).
  virtual std::vector<double> pointOffsets(double h_s) const = 0;
  /// The defect rows of one interval of length h, for one DOF; point indices run over
  /// 0..pointsPerInterval() (the last is the next interval's first point).
  virtual std::vector<std::vector<DefectTerm>> defects(double h_s) const = 0;
  /// Quadrature weights (s) of the points 0..pointsPerInterval() for integrating over the interval.
  virtual std::vector<double> quadratureWeights(double h_s) const = 0;
};

/// "trapezoidal" or "hermite-simpson"; throws std::invalid_argument for anything else. With
/// `interpolate_torque_midpoints`, Hermite–Simpson also ties each midpoint's torque to the mean of
/// its interval's end points' (OcpProblem::interpolate_torque_midpoints).
std::unique_ptr<Transcription> makeTranscription(const std::string& name,
                                                 bool interpolate_torque_midpoints);

}  // namespace dhsim::engine
