#pragma once
// The body a command's --sex, --percentile, --stature and --mass flags ask for.

#include <optional>
#include <string>
#include <vector>

#include "models/body_dimensions.h"
#include "models/field_range.h"

namespace dhsim::studies {

/// The body flags of a command as given on the command line (absent: not given).
struct BodyFlags {
  std::optional<std::string> sex;  ///< "male" | "female"
  std::optional<int> percentile;   ///< 5 | 50 | 95
  std::optional<double> stature_m;
  std::optional<double> mass_kg;  ///< with stature_m, instead of a percentile

  bool any() const { return sex || percentile || stature_m || mass_kg; }
};

/// The body the flags ask for in place of `given` (a scenario's body, or a command's default):
/// `given` when no flag is set; with --stature and --mass (together) that body, of --sex or of
/// given's sex; else the reference body of --percentile (5, 50 or 95; 50 when not set) for --sex
/// or given's sex. Throws std::invalid_argument naming the flags and the value.
models::BodyDimensions bodyFromFlags(const models::BodyDimensions& given, const BodyFlags& flags);

/// The documented ranges of `command`'s --percentile, --stature and --mass ("gait --mass"), then
/// `rows`: the rows of the command's flag table.
std::vector<models::FieldRange> withBodyFlagRanges(const std::string& command,
                                                   std::vector<models::FieldRange> rows = {});

}  // namespace dhsim::studies
