#include "studies/common/body_flags.h"

#include <stdexcept>

namespace dhsim::studies {

models::BodyDimensions bodyFromFlags(const models::BodyDimensions& given,
                                     const std::optional<std::string>& sex,
                                     const std::optional<int>& percentile,
                                     const std::optional<double>& stature_m,
                                     const std::optional<double>& mass_kg) {
  if (!sex && !percentile && !stature_m && !mass_kg) return given;
  if (bool(stature_m) != bool(mass_kg))
    throw std::invalid_argument("--stature and --mass go together");
  if (percentile && stature_m)
    throw std::invalid_argument("--percentile conflicts with --stature and --mass");
  const models::Sex s = sex ? models::parseSex(*sex, "--sex") : given.sex;
  if (stature_m) {
    const models::BodyDimensions body{s, *stature_m, *mass_kg};
    models::validateBodyDimensions(body);
    return body;
  }
  const int pct = percentile.value_or(50);
  if (pct != 5 && pct != 50 && pct != 95)
    throw std::invalid_argument("--percentile " + std::to_string(pct) + ": expected 5, 50 or 95");
  return models::presetBody(s, pct);
}

}  // namespace dhsim::studies
