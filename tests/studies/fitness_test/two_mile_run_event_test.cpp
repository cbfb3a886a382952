#include "studies/fitness_test/two_mile_run_event.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>

#include <cmath>
#include <filesystem>
#include <string>

#include "physiology/metabolic_equations.h"
#include "physiology/race_pace.h"

namespace dhsim::studies {
namespace {

/// One library on disk for the process, so that the predictions of a test share their gaits:
/// gaits at the same speed solved along different searches (from other neighbours) may reach
/// different local optima, and the library answers with the first.
GaitLibrary& library() {
  struct Folder {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("dhsim_two_mile_run_gaits_" + std::to_string(::getpid()));
    Folder() { std::filesystem::remove_all(path); }
    ~Folder() { std::filesystem::remove_all(path); }
  };
  static Folder folder;
  static GaitLibrary lib(folder.path.string());
  return lib;
}

/// The pace alone: neither the replay nor the fatigue check.
TwoMileRunOptions testOptions() {
  TwoMileRunOptions o;
  o.threads = 1;  // ctest runs two tests at once
  o.replay_strides = 0;
  o.check_fatigue = false;
  return o;
}

FitnessPerson man(double vo2max) {
  FitnessPerson p;
  p.body = models::presetBody(models::Sex::Male, 50);
  p.vo2max_ml_kg_min = vo2max;
  return p;
}

const RunningGait* gaitAt(const TwoMileRunPrediction& run, double speed) {
  for (const RunningGait& g : run.gaits)
    if (std::abs(g.gait.scenario.speed_m_s - speed) < 1e-9) return &g;
  return nullptr;
}

// Below the speeds the strength caps, the pace is where the predicted gaits' oxygen cost (linear
// between the two candidates around it) meets the uptake a race of that duration sustains; more
// VO2max runs faster; a core-temperature limit the run would pass slows it to within the limit,
// and humid heat ends it hotter. One test, so that its predictions share the gaits solved once.
TEST(TwoMileRun, PaceFromVo2maxAndTheCoreTemperatureLimit) {
  const TwoMileRunPrediction run = predictTwoMileRun(man(30.0), library(), testOptions());
  ASSERT_EQ(run.limiting_factor, "vo2max");
  EXPECT_NEAR(run.time_s, kTwoMiles_m / run.speed_m_s, 1e-9);
  // The two candidates around the pace: one within the sustainable uptake, one beyond it.
  const double step = TwoMileRunOptions().speed_step_m_s;
  const double v0 = std::floor(run.speed_m_s / step) * step;
  const RunningGait* lo = gaitAt(run, v0);
  const RunningGait* hi = gaitAt(run, v0 + step);
  ASSERT_TRUE(lo && hi) << run.speed_m_s;
  EXPECT_TRUE(lo->within_sustainable);
  EXPECT_FALSE(hi->within_sustainable);
  // The metabolic rate is linear between the candidates; its oxygen uptake follows the RER.
  const double rate_W =
      lo->gait.metabolic_rate_W +
      (hi->gait.metabolic_rate_W - lo->gait.metabolic_rate_W) * (run.speed_m_s - v0) / step;
  EXPECT_NEAR(rate_W, run.metabolic_rate_W, 1e-9 * rate_W);
  const double mass_kg = man(30.0).body.mass_kg;
  const double cost =
      1000.0 * physiology::oxygenUptakeForMetabolicRate_L_min(rate_W, 30.0 * mass_kg / 1000.0) /
      mass_kg;
  EXPECT_NEAR(cost, run.vo2_ml_kg_min, 1e-9 * cost);
  EXPECT_NEAR(cost, physiology::sustainableVo2maxFraction(run.time_s) * 30.0, 1e-6 * cost);
  // Every gait's oxygen cost lies within the published range of running economy: between
  // Daniels & Gilbert's trained runners and ACSM's running equation (10 % either side).
  for (const RunningGait& g : run.gaits) {
    const double v = g.gait.scenario.speed_m_s;
    EXPECT_GT(g.vo2_ml_kg_min, 0.9 * physiology::danielsRunningVo2_ml_kg_min(v)) << v;
    EXPECT_LT(g.vo2_ml_kg_min, 1.1 * physiology::acsmRunningVo2_ml_kg_min(60.0 * v, 0.0)) << v;
  }
  // The run was followed to the finish by the physiology.
  ASSERT_FALSE(run.physiology.empty());
  EXPECT_NEAR(run.physiology.back().t_s, run.time_s, 1e-6);
  EXPECT_GT(run.physiology.back().hr_bpm, 150.0);

  // A little more VO2max, the same two gaits: a faster pace.
  const TwoMileRunPrediction fitter = predictTwoMileRun(man(30.5), library(), testOptions());
  EXPECT_EQ(fitter.limiting_factor, "vo2max");
  EXPECT_GT(fitter.speed_m_s, run.speed_m_s);
  EXPECT_LT(fitter.time_s, run.time_s);

  auto peakCore = [](const TwoMileRunPrediction& r) {
    double peak = 0.0;
    for (const auto& s : r.physiology) peak = std::max(peak, s.core_temp_C);
    return peak;
  };
  TwoMileRunOptions limited = testOptions();
  limited.core_temp_limit_C = peakCore(run) - 0.05;
  const TwoMileRunPrediction cooler = predictTwoMileRun(man(30.0), library(), limited);
  ASSERT_EQ(cooler.limiting_factor, "core_temperature");
  EXPECT_LT(cooler.speed_m_s, run.speed_m_s);
  EXPECT_LE(peakCore(cooler), limited.core_temp_limit_C + 1e-6);
  TwoMileRunOptions hot = testOptions();
  hot.environment.air_temp_C = 35.0;
  hot.environment.relative_humidity_pct = 60.0;
  hot.core_temp_limit_C = 41.0;
  EXPECT_GT(peakCore(predictTwoMileRun(man(30.0), library(), hot)), peakCore(run));
}

// At 3 m/s the 50th-percentile man's gait runs: both feet leave the ground in every step. With a
// VO2max that would carry a faster pace, the speed is the fastest gait within strength. The gait
// at the pace is replayed in the forward simulator, and solved again at the strength fatigue
// leaves at the finish.
TEST(TwoMileRun, RunsWithAFlightPhaseIsReplayedAndItsFatigueChecked) {
  TwoMileRunOptions o = testOptions();
  o.replay_strides = 1;
  o.check_fatigue = true;
  const TwoMileRunPrediction run = predictTwoMileRun(man(45.0), library(), o);
  const RunningGait* at3 = gaitAt(run, 3.0);
  ASSERT_TRUE(at3);
  EXPECT_GT(at3->gait.flight_pct, 5.0);
  EXPECT_LT(at3->gait.stance_pct, 50.0);
  if (run.limiting_factor != "vo2max") {
    EXPECT_EQ(run.limiting_factor.rfind("strength_", 0), 0u) << run.limiting_factor;
    EXPECT_FALSE(run.unsolved.empty());
  }
  EXPECT_EQ(run.verification.strides_simulated, 1);
  EXPECT_GT(run.verification.simulated_s, 0.0);
  double least = 1.0;
  for (double c : run.residual_capacity) least = std::min(least, c);
  EXPECT_LT(least, 1.0);
  if (least < 0.95) {
    EXPECT_FALSE(run.fatigued_gait_status.empty());
    EXPECT_DOUBLE_EQ(run.fatigued_gait_speed_m_s, std::floor(run.speed_m_s / 0.25 + 1e-9) * 0.25);
    for (int g = 0; g < physiology::kNumJointGroups; ++g)
      EXPECT_LE(run.fatigued_capacity[g], run.residual_capacity[g] + 1e-9);
  }
}

}  // namespace
}  // namespace dhsim::studies
