#pragma once
// The double value of a scalar, for the branches of code templated on the scalar type (which side
// of a joint stop, which velocity law). Other scalar types (the twin's dual numbers) provide their
// own overload, found by argument-dependent lookup.

namespace dhsim::models {

inline double scalarValue(double x) {
  return x;
}

}  // namespace dhsim::models
