#pragma once
// The body a command's --sex, --percentile, --stature and --mass flags ask for.

#include <optional>
#include <string>

#include "models/body_dimensions.h"

namespace dhsim::studies {

/// The body the flags ask for in place of `given` (a scenario's body, or a command's default):
/// `given` when no flag is set; with --stature and --mass (together) that body, of --sex or of
/// given's sex; else the reference body of --percentile (5, 50 or 95; 50 when not set) for --sex
/// or given's sex. Throws std::invalid_argument naming the flags and the value.
models::BodyDimensions bodyFromFlags(const models::BodyDimensions& given,
                                     const std::optional<std::string>& sex,
                                     const std::optional<int>& percentile,
                                     const std::optional<double>& stature_m,
                                     const std::optional<double>& mass_kg);

}  // namespace dhsim::studies
