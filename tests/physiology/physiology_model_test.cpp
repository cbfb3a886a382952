// The physiology right-hand side at a chosen state: heat acclimatization, dehydration and the
// interpolated demand, each against the relation it is meant to follow.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include <cmath>

#include "physiology/physiology_model.h"

namespace dhsim::physiology {
namespace {

Person person(bool acclimatized) {
  Person p;
  p.vo2max_ml_kg_min = 45.0;
  p.resting_hr_bpm = 60.0;
  p.heat_acclimatized = acclimatized;
  return p;
}

Environment hot() {
  Environment e;
  e.air_temp_C = 35.0;
  e.relative_humidity_pct = 30.0;
  e.wind_m_s = 1.0;
  return e;
}

DemandSample rate(double rate_W) {
  DemandSample d;
  d.kind = DemandKind::MetabolicRate;
  d.metabolic_rate_W = rate_W;
  return d;
}

/// A working state: VO2 near 1.5 L/min, core 37.8 C, skin 35 C.
std::array<double, kNumStates> workingState(const PhysiologyModel& model) {
  std::array<double, kNumStates> y = model.initialState();
  y[kVo2_L_min] = 1.5;
  y[kHeartRate_bpm] = 120.0;
  y[kCoreTemp_C] = 37.8;
  y[kSkinTemp_C] = 35.0;
  return y;
}

/// Every state has a name for messages (a NaN in the right-hand side is reported by it), each
/// name once.
TEST(PhysiologyModel, EveryStateIsNamedOnce) {
  const PhysiologyModel model(person(false), PhysiologyOptions{});
  std::set<std::string> names;
  for (int i = 0; i < model.size(); ++i) {
    EXPECT_FALSE(model.stateName(i).empty()) << i;
    names.insert(model.stateName(i));
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(model.size()));
  EXPECT_EQ(model.stateName(kCoreTemp_C), "core_temp_C");
  EXPECT_EQ(model.stateName(kFatigueStart + 2 * static_cast<int>(JointGroup::Knee) + 1),
            "fatigue_fatigued_knee");
  EXPECT_EQ(model.stateName(model.size()), "");
}

TEST(HeatAcclimatization, LowersTheSetPointAndTheStartingCoreTemperature) {
  const PhysiologyOptions o;
  const PhysiologyModel plain(person(false), o);
  const PhysiologyModel acclimatized(person(true), o);
  EXPECT_DOUBLE_EQ(plain.coreSetPoint_C(), 36.8);  // Gagge et al. 1986
  EXPECT_DOUBLE_EQ(acclimatized.coreSetPoint_C(), 36.8 + o.acclimatized_set_point_shift_C);
  EXPECT_LT(o.acclimatized_set_point_shift_C, 0.0);
  EXPECT_DOUBLE_EQ(plain.initialState()[kCoreTemp_C], 36.8);
  EXPECT_DOUBLE_EQ(acclimatized.initialState()[kCoreTemp_C], acclimatized.coreSetPoint_C());
  // A measured start temperature is kept.
  Person measured = person(true);
  measured.start_core_temp_C = 37.0;
  EXPECT_DOUBLE_EQ(PhysiologyModel(measured, o).initialState()[kCoreTemp_C], 37.0);
}

TEST(HeatAcclimatization, SkinVasodilationStartsAtALowerCoreTemperature) {
  const PhysiologyOptions o;
  PhysiologyModel plain(person(false), o);
  PhysiologyModel acclimatized(person(true), o);
  plain.setInputs(rate(300.0), Environment{});
  acclimatized.setInputs(rate(300.0), Environment{});
  std::array<double, kNumStates> y = plain.initialState();
  y[kSkinTemp_C] = 33.7;
  // Between the two set points only the acclimatized person vasodilates: Gagge's
  // 6.3 + 120 (Tc - set point) L m^-2 h^-1 (Gagge et al. 1986).
  y[kCoreTemp_C] = 36.7;
  EXPECT_DOUBLE_EQ(plain.evaluate(0.0, y.data(), nullptr).skin_blood_flow_L_m2_h, 6.3);
  EXPECT_NEAR(acclimatized.evaluate(0.0, y.data(), nullptr).skin_blood_flow_L_m2_h,
              6.3 + 120.0 * (36.7 - acclimatized.coreSetPoint_C()), 1e-9);
}

TEST(HeatAcclimatization, SweatsMoreAndHasSmallerHeartRateDriftsAtTheSameState) {
  PhysiologyOptions o;
  Person a = person(true);
  Person p = person(false);
  // The same reference temperature, so that the drifts compare at one strain.
  a.start_core_temp_C = 36.8;
  p.start_core_temp_C = 36.8;
  a.start_water_deficit_L = p.start_water_deficit_L = 0.7;  // 1 % of 70 kg
  PhysiologyModel plain(p, o);
  PhysiologyModel acclimatized(a, o);
  plain.setInputs(rate(500.0), hot());
  acclimatized.setInputs(rate(500.0), hot());
  const auto y = workingState(plain);
  const PhysiologyRates rp = plain.evaluate(0.0, y.data(), nullptr);
  const PhysiologyRates ra = acclimatized.evaluate(0.0, y.data(), nullptr);
  ASSERT_GT(rp.e_req_W_m2, 0.0);
  // The sweat fit binds here (more than the evaporation needs): Mitchell et al. 1976, +30 %.
  EXPECT_NEAR(ra.sweat_L_s / rp.sweat_L_s, 1.3, 1e-12);
  // Heart rate target: Swain term equal; drifts 3 bpm/% x 1 % + 10 bpm/C x 1 C, halved.
  const double drift_bpm = 3.0 * 1.0 + 10.0 * (37.8 - 36.8);
  EXPECT_NEAR(rp.hr_target_bpm - ra.hr_target_bpm, 0.5 * drift_bpm, 1e-9);  // halved
  EXPECT_GT(rp.hr_target_bpm, ra.hr_target_bpm);
}

TEST(HeartRate, DriftsWithCoreTemperatureAndDehydration) {
  PhysiologyOptions o;
  PhysiologyModel model(person(false), o);
  model.setInputs(rate(500.0), Environment{});
  auto y = workingState(model);
  y[kCoreTemp_C] = 36.8;
  const double base_bpm = model.evaluate(0.0, y.data(), nullptr).hr_target_bpm;
  y[kCoreTemp_C] = 37.8;
  const double warm_bpm = model.evaluate(0.0, y.data(), nullptr).hr_target_bpm;
  EXPECT_NEAR(warm_bpm - base_bpm, o.hr_per_core_rise_bpm_C * 1.0, 1e-9);
  y[kSweat_L] = 0.7;  // 1 % of body mass
  EXPECT_NEAR(model.evaluate(0.0, y.data(), nullptr).hr_target_bpm - warm_bpm, 3.0, 1e-9);
}

TEST(Dehydration, RaisesTheVasodilationThreshold) {
  PhysiologyOptions o;
  Person dry = person(false);
  dry.start_water_deficit_L = 1.4;  // 2 % of 70 kg
  PhysiologyModel model(dry, o);
  model.setInputs(rate(300.0), Environment{});
  std::array<double, kNumStates> y = model.initialState();
  y[kSkinTemp_C] = 33.7;
  y[kCoreTemp_C] = 37.2;
  // Threshold 36.8 + 0.15 C/% x 2 % = 37.1 C: the flow is Gagge's at 0.1 C above threshold.
  EXPECT_NEAR(model.evaluate(0.0, y.data(), nullptr).skin_blood_flow_L_m2_h,
              6.3 + 120.0 * (37.2 - (36.8 + 0.15 * 2.0)), 1e-9);
  o.threshold_per_mass_loss_C_pct = 0.0;
  PhysiologyModel off(dry, o);
  off.setInputs(rate(300.0), Environment{});
  EXPECT_NEAR(off.evaluate(0.0, y.data(), nullptr).skin_blood_flow_L_m2_h,
              6.3 + 120.0 * (37.2 - 36.8), 1e-9);
}

TEST(InputSegments, InterpolateLinearlyAndClampToTheirSpan) {
  PhysiologyModel model(person(false), PhysiologyOptions{});
  DemandSample a = rate(200.0);
  a.target_load[static_cast<int>(JointGroup::Elbow)] = 0.2;
  DemandSample b = rate(600.0);
  b.target_load[static_cast<int>(JointGroup::Elbow)] = 0.6;
  InputSegment segments[2];
  segments[0] = {0.0, 1.0, model.inputsFor(a, Environment{}), model.inputsFor(b, Environment{})};
  segments[1] = {1.0, 3.0, model.inputsFor(b, Environment{}), model.inputsFor(b, Environment{})};
  model.setInputSegments(segments, 2);
  EXPECT_DOUBLE_EQ(model.inputsAt(0.25).demand_W, 300.0);
  EXPECT_DOUBLE_EQ(model.inputsAt(0.25).target_load[static_cast<int>(JointGroup::Elbow)], 0.3);
  EXPECT_DOUBLE_EQ(model.inputsAt(2.0).demand_W, 600.0);
  EXPECT_DOUBLE_EQ(model.inputsAt(0.75).demand_W, 500.0);  // looking back from the later segment
  EXPECT_DOUBLE_EQ(model.inputsAt(-5.0).demand_W, 200.0);
  EXPECT_DOUBLE_EQ(model.inputsAt(9.0).demand_W, 600.0);
  // The right-hand side sees the interpolated demand: the demanded energy rate, kJ/s.
  std::array<double, kNumStates> y = model.initialState();
  std::array<double, kNumStates> ydot{};
  model.derivatives(0.5, y.data(), ydot.data());
  EXPECT_NEAR(ydot[kDemandEnergy_kJ], 0.4, 1e-12);
  EXPECT_THROW(model.setInputSegments(segments, 0), std::invalid_argument);
}

}  // namespace
}  // namespace dhsim::physiology
