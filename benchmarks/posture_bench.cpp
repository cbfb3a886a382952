// Posture prediction and zone differentiation of the seated 55-DOF avatar (50th-percentile male,
// the cab seat of studies/scenarios/cab.yaml): a two-target posture (left hand on the wheel, right
// fingertip on a panel button) from neutral and warm-started from the previous posture with the
// button moved by 1 cm, and a 10 x 10 x 10 zone differentiation on two worker processes. Goals:
// median under 50 ms cold, under 10 ms warm; under 60 s for the zone.

#include <benchmark/benchmark.h>

#include <memory>

#include "engine/posture/posture_prediction.h"
#include "models/avatar_scaling.h"
#include "studies/ergonomics/ergonomics_scenario.h"
#include "studies/ergonomics/zone_differentiation.h"

namespace {

using namespace dhsim;

std::shared_ptr<const models::AvatarModel> seatedModel() {
  static auto model = std::make_shared<const models::AvatarModel>(
      models::scaleAvatar(models::loadAvatarDescription(models::builtinAvatarPath(false)),
                          models::presetBody(models::Sex::Male, 50)));
  return model;
}

engine::PostureProblem seatedProblem() {
  return studies::operatorProblem(*seatedModel(), true, studies::SeatSpec{}, {});
}

engine::PostureProblem twoTargets() {
  engine::PostureProblem p = seatedProblem();
  p.targets = {{"grip_l", Eigen::Vector3d(0.50, 0.225, 0.90)},
               {"fingertip_r", Eigen::Vector3d(0.55, -0.35, 0.85)}};
  return p;
}

void BM_PostureTwoTargetsCold(benchmark::State& st) {
  const engine::AvatarSystem avatar(seatedModel());
  engine::PosturePredictor predictor(avatar);
  const engine::PostureProblem p = twoTargets();
  int iterations = 0;
  for (auto _ : st) {
    const engine::PostureSolution s = predictor.solve(p);
    if (s.status != engine::PostureStatus::Reached) st.SkipWithError("not reached");
    iterations = s.iterations;
  }
  st.counters["iterations"] = iterations;
}
BENCHMARK(BM_PostureTwoTargetsCold)->Unit(benchmark::kMillisecond);

void BM_PostureTwoTargetsWarm(benchmark::State& st) {
  const engine::AvatarSystem avatar(seatedModel());
  engine::PosturePredictor predictor(avatar);
  engine::PostureProblem p = twoTargets();
  Eigen::VectorXd warm = predictor.solve(p).q;
  int n = 0, iterations = 0;
  for (auto _ : st) {
    p.targets[1].position_G_m.y() = -0.35 + ((n++ % 2) ? 0.01 : 0.0);  // the button moves 1 cm
    const engine::PostureSolution s = predictor.solve(p, warm);
    if (s.status != engine::PostureStatus::Reached) st.SkipWithError("not reached");
    warm = s.q;
    iterations = s.iterations;
  }
  st.counters["iterations"] = iterations;
}
BENCHMARK(BM_PostureTwoTargetsWarm)->Unit(benchmark::kMillisecond);

void BM_ZoneDifferentiation10x10x10(benchmark::State& st) {
  studies::ZoneGrid grid;
  grid.point = "fingertip_r";
  grid.lower_G_m = Eigen::Vector3d(0.2, -0.8, 0.6);
  grid.upper_G_m = Eigen::Vector3d(1.1, 0.1, 1.5);
  grid.resolution[0] = grid.resolution[1] = grid.resolution[2] = 10;
  grid.threads = 2;
  int reachable = 0;
  for (auto _ : st)
    reachable = studies::differentiateZone(seatedModel(), seatedProblem(), grid).reachable_count;
  st.counters["reachable"] = reachable;
}
BENCHMARK(BM_ZoneDifferentiation10x10x10)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
