#pragma once
// The built-in boundary-case avatars of population sweeps: the smallest, the middle and the largest
// bodies of both sexes, each lean, average and heavy for its height.
//
// Stature: the 5th, 50th and 95th percentiles of models::presetBody (men: the ISO 3411 seated-
// operator references of the Santos vehicle work; women: ANSUR II, Gordon et al. 2014). Body mass:
// the body-mass index BMI = mass / stature^2 at the World Health Organization's cut points (WHO
// Technical Report Series 894, 2000): 18.5 kg/m^2 (the lower bound of the normal range), 25 (the
// lower bound of overweight) and 30 (of obesity). 2 sexes x 3 statures x 3 BMIs = 18 avatars.

#include <optional>
#include <string>
#include <vector>

#include "models/body_dimensions.h"

namespace dhsim::studies {

/// One avatar of a sweep: a sex with a reference percentile, or with its own stature and mass.
struct SweepAvatar {
  models::BodyDimensions body;
  std::optional<int> percentile;  ///< set for a reference body (then body is presetBody's)
  std::string label;              ///< "male p5 BMI 18.5", "female p50", "male 1.80 m 90.0 kg"
};

/// The WHO body-mass-index cut points of the boundary set, kg/m^2.
const std::vector<double>& boundaryBodyMassIndices_kg_m2();

/// The 18 boundary-case avatars, men first, by stature percentile, then BMI.
std::vector<SweepAvatar> boundaryAvatars();

}  // namespace dhsim::studies
