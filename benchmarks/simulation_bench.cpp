// Quiet standing under PostureHold with foot contact: real-time factor per integrator, 55 and
// 105 DOFs, and the split of one force evaluation into its parts.

#include <benchmark/benchmark.h>

#include <Simbody.h>

#include "controllers/posture_hold.h"
#include "engine/multibody/avatar_system.h"
#include "engine/simulation/simulator.h"
#include "models/avatar_scaling.h"

namespace {

using dhsim::engine::AvatarSystem;
using dhsim::engine::IntegratorKind;

std::unique_ptr<AvatarSystem> standingAvatar(bool hands, bool contact = true,
                                             bool actuators = true) {
  auto model = std::make_shared<const dhsim::models::AvatarModel>(dhsim::models::scaleAvatar(
      dhsim::models::loadAvatarDescription(dhsim::models::builtinAvatarPath(hands)),
      dhsim::models::presetBody(dhsim::models::Sex::Male, 50)));
  dhsim::engine::AvatarSystemOptions o;
  o.actuators = actuators;
  o.passive.enabled = true;
  o.contact.feet = contact;
  auto avatar = std::make_unique<AvatarSystem>(model, dhsim::engine::Conversion::Merged, o);
  if (actuators) avatar->setController(std::make_shared<dhsim::controllers::PostureHold>(*avatar));
  return avatar;
}

/// Simulates 1 s of quiet standing (after 0.5 s of settling); reports simulated s per wall s.
void quietStanding(benchmark::State& bm, bool hands, IntegratorKind kind, double accuracy_or_step) {
  auto avatar = standingAvatar(hands);
  SimTK::State settled = avatar->makeState();
  {
    dhsim::engine::SimulationOptions warm;
    warm.duration_s = 0.5;
    const auto r = dhsim::engine::simulate(*avatar, settled, warm);
    const Eigen::VectorXd last = r.states.row(r.states.numRows() - 1);
    avatar->setQ(settled, last.head(avatar->numDofs()));
    avatar->setU(settled, last.segment(avatar->numDofs(), avatar->numDofs()));
  }
  dhsim::engine::SimulationOptions o;
  o.integrator = kind;
  o.duration_s = 1.0;
  o.report_interval_s = 0.05;
  if (kind == IntegratorKind::SemiExplicitEuler)
    o.fixed_step_s = accuracy_or_step;
  else
    o.accuracy = accuracy_or_step;
  double simulated = 0.0, wall = 0.0;
  long steps = 0;
  for (auto _ : bm) {
    try {
      const auto r = dhsim::engine::simulate(*avatar, settled, o);
      simulated += r.simulated_s;
      wall += r.wall_s;
      steps += r.steps;
      if (r.end_reason != "duration") bm.SkipWithError(r.end_reason.c_str());
    } catch (const std::exception& e) {
      bm.SkipWithError(e.what());
      return;
    }
  }
  bm.counters["real_time_factor"] = simulated / wall;
  bm.counters["steps_per_s"] = static_cast<double>(steps) / simulated;
  bm.counters["dof"] = avatar->numDofs();
}

BENCHMARK_CAPTURE(quietStanding, dof55_rkm_accuracy_1em3, false, IntegratorKind::RungeKuttaMerson,
                  1e-3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(quietStanding, dof55_rkm_accuracy_1em2, false, IntegratorKind::RungeKuttaMerson,
                  1e-2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(quietStanding, dof55_cpodes_accuracy_1em3, false, IntegratorKind::CPodes, 1e-3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(quietStanding, dof55_cpodes_accuracy_1em2, false, IntegratorKind::CPodes, 1e-2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(quietStanding, dof55_euler_step_100us, false, IntegratorKind::SemiExplicitEuler,
                  1e-4)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(quietStanding, dof105_cpodes_accuracy_1em3, true, IntegratorKind::CPodes, 1e-3)
    ->Unit(benchmark::kMillisecond);

/// One realization to Acceleration (the integrator's unit of work) with a part of the forces.
void forceEvaluation(benchmark::State& bm, bool contact, bool actuators) {
  auto avatar = standingAvatar(false, contact, actuators);
  SimTK::State state = avatar->makeState();
  Eigen::VectorXd q = avatar->model().neutralPosture();
  int64_t i = 0;
  for (auto _ : bm) {
    q[6] += (i++ % 2 == 0) ? 1e-6 : -1e-6;
    avatar->setQ(state, q);
    avatar->system().realize(state, SimTK::Stage::Acceleration);
  }
}

BENCHMARK_CAPTURE(forceEvaluation, gravity_passive, false, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(forceEvaluation, plus_contact, true, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(forceEvaluation, plus_contact_actuators, true, true)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
