// Cost of the avatar's kinematics and dynamics queries, both Simbody conversions, 55 and 105 DOFs.
// Each iteration changes q (and u) first, so the timings include Simbody's realization.

#include <benchmark/benchmark.h>

#include <Simbody.h>

#include <memory>
#include <random>

#include "engine/multibody/avatar_system.h"
#include "models/avatar_scaling.h"

namespace {

using dhsim::engine::AvatarSystem;
using dhsim::engine::Conversion;

struct Fixture {
  std::unique_ptr<AvatarSystem> avatar;
  SimTK::State state;
  Eigen::VectorXd q, u, tau, udot;
};

/// A random posture within the joint limits (global DOFs within +-0.5 m / +-0.5 rad).
Fixture makeFixture(bool hands, Conversion conversion) {
  auto model = std::make_shared<const dhsim::models::AvatarModel>(dhsim::models::scaleAvatar(
      dhsim::models::loadAvatarDescription(dhsim::models::builtinAvatarPath(hands)),
      dhsim::models::presetBody(dhsim::models::Sex::Male, 50)));
  Fixture f;
  f.avatar = std::make_unique<AvatarSystem>(model, conversion);
  f.state = f.avatar->makeState();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = model->numDofs();
  f.q.resize(n);
  for (int k = 0; k < n; ++k) {
    const double lo = std::max(model->dof(k).lower, -0.5), hi = std::min(model->dof(k).upper, 0.5);
    f.q[k] = lo + (hi - lo) * unit(rng);
  }
  f.u = Eigen::VectorXd::NullaryExpr(n, [&] { return unit(rng) - 0.5; });
  f.tau = Eigen::VectorXd::NullaryExpr(n, [&] { return 10.0 * (unit(rng) - 0.5); });
  f.udot = Eigen::VectorXd::NullaryExpr(n, [&] { return unit(rng) - 0.5; });
  f.avatar->setQ(f.state, f.q);
  f.avatar->setU(f.state, f.u);
  return f;
}

/// Alternates q by a tiny amount so that every iteration invalidates the Position stage.
void changeQ(Fixture& f, int64_t i) {
  f.q[f.q.size() - 1] += (i % 2 == 0) ? 1e-6 : -1e-6;
  f.avatar->setQ(f.state, f.q);
}

void forwardKinematics(benchmark::State& bm, bool hands, Conversion c) {
  Fixture f = makeFixture(hands, c);
  const int np = static_cast<int>(f.avatar->model().points().size());
  int64_t i = 0;
  for (auto _ : bm) {
    changeQ(f, i++);
    for (int p = 0; p < np; ++p) benchmark::DoNotOptimize(f.avatar->pointPosition(f.state, p));
  }
  bm.counters["points"] = np;
}

void massMatrix(benchmark::State& bm, bool hands, Conversion c) {
  Fixture f = makeFixture(hands, c);
  for (auto _ : bm) benchmark::DoNotOptimize(f.avatar->massMatrix(f.state));
}

void inverseDynamics(benchmark::State& bm, bool hands, Conversion c) {
  Fixture f = makeFixture(hands, c);
  int64_t i = 0;
  for (auto _ : bm) {
    changeQ(f, i++);
    f.avatar->setU(f.state, f.u);
    benchmark::DoNotOptimize(f.avatar->inverseDynamics(f.state, f.udot));
  }
}

void forwardDynamics(benchmark::State& bm, bool hands, Conversion c) {
  Fixture f = makeFixture(hands, c);
  int64_t i = 0;
  for (auto _ : bm) {
    changeQ(f, i++);
    f.avatar->setU(f.state, f.u);
    benchmark::DoNotOptimize(f.avatar->forwardDynamics(f.state, f.tau));
  }
}

void pointJacobian(benchmark::State& bm, bool hands, Conversion c) {
  Fixture f = makeFixture(hands, c);
  const int point = f.avatar->model().findPoint("grip_r");
  for (auto _ : bm) benchmark::DoNotOptimize(f.avatar->pointJacobian(f.state, point));
}

#define DHSIM_BENCH_ALL(fn)                                                                       \
  BENCHMARK_CAPTURE(fn, dof55_merged, false, Conversion::Merged)->Unit(benchmark::kMicrosecond);  \
  BENCHMARK_CAPTURE(fn, dof55_per_dof, false, Conversion::PerDof)->Unit(benchmark::kMicrosecond); \
  BENCHMARK_CAPTURE(fn, dof105_merged, true, Conversion::Merged)->Unit(benchmark::kMicrosecond);  \
  BENCHMARK_CAPTURE(fn, dof105_per_dof, true, Conversion::PerDof)->Unit(benchmark::kMicrosecond)

DHSIM_BENCH_ALL(forwardKinematics);
DHSIM_BENCH_ALL(massMatrix);
DHSIM_BENCH_ALL(inverseDynamics);
DHSIM_BENCH_ALL(forwardDynamics);
DHSIM_BENCH_ALL(pointJacobian);

}  // namespace
