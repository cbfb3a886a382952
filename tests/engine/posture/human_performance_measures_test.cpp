#include "engine/posture/human_performance_measures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dhsim::engine {
namespace {

const JointRange kElbow{0.0, 2.6, 1.0};
/// The penalty's value at a limit with the published phase 1.571 (sin(1.571) = 1 - 2e-8).
const double kPenaltyAtLimit = std::pow(0.5 * std::sin(1.571) + 0.5, 100);

TEST(HumanPerformanceMeasures, DisplacementIsZeroAtNeutralAndQuadraticAway) {
  double derivative = 1.0;
  EXPECT_EQ(jointDisplacementTerm(0.3, 0.3, 2.0, &derivative), 0.0);
  EXPECT_EQ(derivative, 0.0);
  EXPECT_DOUBLE_EQ(jointDisplacementTerm(0.8, 0.3, 2.0, &derivative), 2.0 * 0.25);
  EXPECT_DOUBLE_EQ(derivative, 2.0 * 2.0 * 0.5);
}

TEST(HumanPerformanceMeasures, LimitPenaltyIsOneAtALimitAndNegligibleBeyondTenPercent) {
  const double gamma = 1.0;
  // At either limit the penalty term is G x 1 / G = 1 (plus the tiny quadratic part).
  const double span = kElbow.upper - kElbow.lower;
  const double at_upper = discomfortTerm(kElbow.upper, kElbow, gamma, nullptr);
  const double quadratic_upper =
      std::pow((kElbow.upper - kElbow.neutral) / span, 2) / kDiscomfortScale;
  EXPECT_NEAR(at_upper - quadratic_upper, kPenaltyAtLimit, 1e-12);
  EXPECT_NEAR(kPenaltyAtLimit, 1.0, 2e-6);
  const double at_lower = discomfortTerm(kElbow.lower, kElbow, gamma, nullptr);
  const double quadratic_lower = std::pow(kElbow.neutral / span, 2) / kDiscomfortScale;
  EXPECT_NEAR(at_lower - quadratic_lower, kPenaltyAtLimit, 1e-12);
  // 10% of the range from a limit: (0.5 sin(0.5 + 1.571) + 0.5)^100 = 1.8e-3.
  const double ten_percent = discomfortTerm(kElbow.upper - 0.1 * span, kElbow, gamma, nullptr);
  EXPECT_NEAR(ten_percent, std::pow(0.5 * std::sin(2.071) + 0.5, 100), 1e-6);
  EXPECT_LT(ten_percent, 2e-3);
  // Mid-range the penalties vanish against the quadratic term.
  const double mid = 1.3;
  const double quadratic_mid = std::pow((mid - kElbow.neutral) / span, 2) / kDiscomfortScale;
  EXPECT_NEAR(discomfortTerm(mid, kElbow, gamma, nullptr), quadratic_mid, 1e-15);
}

// With the neutral value more than 30% of the range from both limits.
TEST(HumanPerformanceMeasures, NeutralIsTheMostComfortable) {
  const double at_neutral = discomfortTerm(kElbow.neutral, kElbow, 1e4, nullptr);
  for (double q = kElbow.lower; q <= kElbow.upper; q += 0.01) {
    EXPECT_GE(discomfortTerm(q, kElbow, 1e4, nullptr), at_neutral) << "q = " << q;
  }
}

TEST(HumanPerformanceMeasures, DiscomfortDerivativeMatchesCentralDifferences) {
  for (double q : {0.02, 0.2, 0.3, 1.0, 1.7, 2.4, 2.58}) {
    double derivative = 0.0;
    discomfortTerm(q, kElbow, 1e8, &derivative);
    const double h = 1e-7;
    const double numeric = (discomfortTerm(q + h, kElbow, 1e8, nullptr) -
                            discomfortTerm(q - h, kElbow, 1e8, nullptr)) /
                           (2.0 * h);
    EXPECT_NEAR(derivative, numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << "q = " << q;
  }
}

TEST(HumanPerformanceMeasures, SecondDerivativesMatchDifferencesOfTheFirst) {
  for (double q : {0.02, 0.2, 0.3, 1.0, 1.7, 2.4, 2.58}) {
    const double h = 1e-6;
    double second = 0.0, plus = 0.0, minus = 0.0, unused = 0.0;
    discomfortTerm(q, kElbow, 1e8, &unused, &second);
    discomfortTerm(q + h, kElbow, 1e8, &plus);
    discomfortTerm(q - h, kElbow, 1e8, &minus);
    const double numeric = (plus - minus) / (2.0 * h);
    EXPECT_NEAR(second, numeric, 1e-5 * std::max(1.0, std::abs(numeric))) << "q = " << q;
    jointDisplacementTerm(q, kElbow.neutral, 3.0, &unused, &second);
    jointDisplacementTerm(q + h, kElbow.neutral, 3.0, &plus);
    jointDisplacementTerm(q - h, kElbow.neutral, 3.0, &minus);
    EXPECT_NEAR(second, (plus - minus) / (2.0 * h), 1e-6) << "q = " << q;
  }
}

TEST(HumanPerformanceMeasures, PublishedWeightsMoveDistalJointsFirst) {
  EXPECT_EQ(discomfortWeight("spine2_flexion"), 1e4);
  EXPECT_EQ(discomfortWeight("clavicle_elevation_r"), 1e8);
  EXPECT_EQ(discomfortWeight("elbow_flexion_r"), 1.0);
}

TEST(HumanPerformanceMeasures, EmptyRangeIsRejected) {
  EXPECT_THROW(discomfortTerm(0.0, JointRange{1.0, 1.0, 1.0}, 1.0, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace dhsim::engine
