#pragma once
// The documented physical range of every numeric input dhsim reads: each field of each file format
// and each command-line flag. Readers check every number against its format's table as they read
// it, before any work or allocation that depends on it; `dhsim ranges --markdown` prints the
// tables (docs/input-ranges.md is that output, kept equal to it by a test).

#include <string>
#include <vector>

namespace dhsim::models {

/// One numeric field and its range, both ends inclusive.
struct FieldRange {
  /// The field's path as the format's documentation writes it: "simulation.duration",
  /// "equipment[].mass" (every element of a list), "initial.posture.*" (every key of a mapping),
  /// "--intervals" for a flag.
  std::string field;
  std::string unit;  ///< "s", "kg", "deg", "1" for a pure number
  double min = 0.0;
  double max = 0.0;
  std::string meaning;
  /// +-infinity (written .inf / -.inf) is accepted too: an open joint limit.
  bool infinite_allowed = false;
};

/// The ranges of one input format.
class FieldRanges {
 public:
  FieldRanges(std::string format, std::vector<FieldRange> ranges);

  const std::string& format() const { return format_; }
  const std::vector<FieldRange>& ranges() const { return ranges_; }

  /// The range of a field as a reader names it in messages ("equipment[2].mass",
  /// "branches[0] (leg_r).rows[3] (knee_flexion_r).lower", "initial.posture.knee_flexion_r"):
  /// list indices and parenthesized names are dropped, "*" matches one key, and an element of a
  /// list ("loads[0].time[2]") has the range of the list ("loads[].time"). Throws
  /// std::logic_error when the format documents no range for it: every number a reader accepts
  /// must have one.
  const FieldRange& of(const std::string& field) const;

  /// "" when `value` lies in the range of `field`, else the complaint, e.g.
  /// "= 1e-09: must lie in [0.0001, 10] s (time between reported states)".
  std::string violation(const std::string& field, double value) const;

  /// The table as Markdown: a heading with the format's name, then field | unit | min | max |
  /// meaning.
  std::string markdown() const;

 private:
  std::string format_;
  std::vector<FieldRange> ranges_;
};

/// "= value: must lie in [min, max] unit (meaning)" for a value outside `range`, "" inside.
std::string rangeViolation(const FieldRange& range, double value);

/// A field path with list indices and parenthesized names dropped:
/// "branches[0] (leg_r).rows[3] (knee).lower" -> "branches[].rows[].lower".
std::string fieldPattern(const std::string& field);

/// Shortest text of a number that reads back as the same double: integers below 1e5 in full
/// ("86400"), others as printf's %g ("1e-09", "0.25", "2.592e+06"), "inf", "nan".
std::string numberText(double value);

/// A number with `decimals` digits after the point, as printf's %.*f ("1.34", "396").
std::string fixedText(double value, int decimals);

}  // namespace dhsim::models
