#include "studies/common/body_flags.h"

#include <stdexcept>

namespace dhsim::studies {

models::BodyDimensions bodyFromFlags(const models::BodyDimensions& given, const BodyFlags& flags) {
  if (!flags.any()) return given;
  if (bool(flags.stature_m) != bool(flags.mass_kg))
    throw std::invalid_argument("--stature and --mass go together (got only " +
                                std::string(flags.stature_m ? "--stature" : "--mass") + ")");
  if (flags.percentile && flags.stature_m)
    throw std::invalid_argument("--percentile conflicts with --stature and --mass");
  const models::Sex s = flags.sex ? models::parseSex(*flags.sex, "--sex") : given.sex;
  if (flags.stature_m) {
    const models::BodyDimensions body{s, *flags.stature_m, *flags.mass_kg};
    models::validateBodyDimensions(body);
    return body;
  }
  const int pct = flags.percentile.value_or(50);
  if (pct != 5 && pct != 50 && pct != 95)
    throw std::invalid_argument("--percentile " + std::to_string(pct) + ": expected 5, 50 or 95");
  return models::presetBody(s, pct);
}

std::vector<models::FieldRange> withBodyFlagRanges(const std::string& command,
                                                   std::vector<models::FieldRange> rows) {
  std::vector<models::FieldRange> out = {
      {command + " --percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
      {command + " --stature", "m", 1.0, 2.3, "stature (with --mass)"},
      {command + " --mass", "kg", 20.0, 250.0, "body mass (with --stature)"},
  };
  out.insert(out.end(), rows.begin(), rows.end());
  return out;
}

}  // namespace dhsim::studies
