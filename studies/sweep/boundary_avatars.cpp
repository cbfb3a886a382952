#include "studies/sweep/boundary_avatars.h"

#include <cstdio>

namespace dhsim::studies {

const std::vector<double>& boundaryBodyMassIndices_kg_m2() {
  static const std::vector<double> bmi = {18.5, 25.0, 30.0};
  return bmi;
}

std::vector<SweepAvatar> boundaryAvatars() {
  std::vector<SweepAvatar> out;
  for (models::Sex sex : {models::Sex::Male, models::Sex::Female}) {
    for (int percentile : {5, 50, 95}) {
      const double stature_m = models::presetBody(sex, percentile).stature_m;
      for (double bmi : boundaryBodyMassIndices_kg_m2()) {
        SweepAvatar a;
        a.body = {sex, stature_m, bmi * stature_m * stature_m};
        char label[64];
        std::snprintf(label, sizeof label, "%s p%d BMI %.1f", models::toString(sex), percentile,
                      bmi);
        a.label = label;
        out.push_back(a);
      }
    }
  }
  return out;
}

}  // namespace dhsim::studies
