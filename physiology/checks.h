#pragma once
// Always-on input checks shared by the physiology inputs: each throws std::invalid_argument with a
// message naming the function, the field and the bad value.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "physiology/scenario_ranges.h"

namespace dhsim::physiology::detail {

/// Requires `value` within the documented range of `range_field` of the physiology scenario
/// format (scenario_ranges.h); the message names `field`.
inline void checkField(const std::string& where, const std::string& field, double value,
                       const std::string& range_field) {
  const std::string violation = physiologyScenarioRanges().violation(range_field, value);
  if (!violation.empty()) throw std::invalid_argument(where + ": " + field + " " + violation);
}

[[noreturn]] inline void failField(const std::string& where, const std::string& field, double value,
                                   const std::string& what) {
  std::ostringstream msg;
  msg << where << ": " << field << " = " << value << ": " << what;
  throw std::invalid_argument(msg.str());
}

/// Requires lo <= value <= hi (and finite).
inline void checkRange(const std::string& where, const std::string& field, double value, double lo,
                       double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream range;
    range << "must lie in [" << lo << ", " << hi << "]";
    failField(where, field, value, range.str());
  }
}

/// checkRange with the field name built only on failure (for per-sample checks in long schedules).
template <class FieldName>
inline void checkRangeLazy(const std::string& where, const FieldName& field, double value,
                           double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) checkRange(where, field(), value, lo, hi);
}

/// Requires a finite value > 0.
inline void checkPositive(const std::string& where, const std::string& field, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) failField(where, field, value, "must be positive");
}

}  // namespace dhsim::physiology::detail
