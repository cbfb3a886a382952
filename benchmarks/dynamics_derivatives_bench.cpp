// The differentiable twin's cost (issue table names): inverse dynamics alone, tau with
// d tau / d q, d tau / d u and M from a new state, and the Hessian of lambda^T ID by (q, u) with
// d(M^T lambda) / d q (multipliers 0.1), for the 55-DOF avatar with twelve foot spheres
// (the lowest 4 mm into the floor) and passive joints; Simbody's inverse dynamics of the same
// state for scale.

#include <benchmark/benchmark.h>

#include <Simbody.h>

#include <memory>
#include <random>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/dual_inverse_dynamics_derivatives.h"
#include "engine/multibody/inverse_dynamics_curvature.h"
#include "engine/multibody/inverse_dynamics_derivatives.h"
#include "engine/multibody/multibody_twin.h"
#include "models/avatar_scaling.h"

namespace {

using namespace dhsim;

struct TwinFixture {
  std::unique_ptr<engine::AvatarSystem> avatar;
  std::unique_ptr<engine::MultibodyTwin> twin;
  Eigen::VectorXd q, u, udot;
};

TwinFixture makeTwinFixture() {
  auto model = std::make_shared<const models::AvatarModel>(
      models::scaleAvatar(models::loadAvatarDescription(models::builtinAvatarPath(false)),
                          models::presetBody(models::Sex::Male, 50)));
  engine::AvatarSystemOptions o;
  o.contact.feet = true;
  o.passive.enabled = true;
  TwinFixture f;
  f.avatar = std::make_unique<engine::AvatarSystem>(model, engine::Conversion::Merged, o);
  f.twin = std::make_unique<engine::MultibodyTwin>(*f.avatar);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = model->numDofs();
  f.q = model->neutralPosture();
  for (int k = 0; k < n; ++k) {
    if (f.avatar->isGlobalDof(k)) continue;
    const models::DhFrame& d = model->dof(k);
    const double lo = std::max(d.lower, d.neutral - 0.3), hi = std::min(d.upper, d.neutral + 0.3);
    f.q[k] = lo + (hi - lo) * unit(rng);
  }
  double lowest = INFINITY;
  for (const engine::ContactSphereInfo& s : f.twin->contactSpheres())
    lowest = std::min(lowest, (model->framePose(f.q, s.frame) * s.centre_F_m).z() - s.radius_m);
  f.q[model->dofIndex("pelvis_tz")] -= lowest + 0.004;
  f.u = Eigen::VectorXd::NullaryExpr(n, [&] { return unit(rng) - 0.5; });
  f.udot = Eigen::VectorXd::NullaryExpr(n, [&] { return 4.0 * (unit(rng) - 0.5); });
  return f;
}

void BM_TwinInverseDynamics(benchmark::State& bm) {
  TwinFixture f = makeTwinFixture();
  engine::TwinWorkspace<double> ws(*f.twin);
  Eigen::VectorXd tau(f.q.size());
  const std::vector<engine::TwinPointLoad> none;
  int64_t i = 0;
  for (auto _ : bm) {
    f.q[0] += (i++ % 2 == 0) ? 1e-6 : -1e-6;
    engine::twinInverseDynamics(*f.twin, f.q.data(), f.u.data(), f.udot.data(), none, ws,
                                tau.data());
    benchmark::DoNotOptimize(tau.data());
  }
}
BENCHMARK(BM_TwinInverseDynamics)->Name("TwinInverseDynamics/dof55")->Unit(benchmark::kMicrosecond);

void BM_SimbodyInverseDynamicsWithContact(benchmark::State& bm) {
  TwinFixture f = makeTwinFixture();
  SimTK::State state = f.avatar->makeState();
  int64_t i = 0;
  for (auto _ : bm) {
    f.q[0] += (i++ % 2 == 0) ? 1e-6 : -1e-6;
    f.avatar->setQ(state, f.q);
    f.avatar->setU(state, f.u);
    benchmark::DoNotOptimize(f.avatar->inverseDynamics(state, f.udot));
  }
}
BENCHMARK(BM_SimbodyInverseDynamicsWithContact)
    ->Name("SimbodyInverseDynamicsWithContact/dof55")
    ->Unit(benchmark::kMicrosecond);

void BM_DynamicsDerivatives(benchmark::State& bm) {
  TwinFixture f = makeTwinFixture();
  engine::InverseDynamicsDerivatives derivatives(*f.twin);
  int64_t i = 0;
  for (auto _ : bm) {
    f.q[0] += (i++ % 2 == 0) ? 1e-6 : -1e-6;
    derivatives.compute(f.q, f.u, f.udot);
    benchmark::DoNotOptimize(derivatives.tauByQ().data());
  }
}
BENCHMARK(BM_DynamicsDerivatives)->Name("DynamicsDerivatives/dof55")->Unit(benchmark::kMicrosecond);

void BM_DualDynamicsDerivatives(benchmark::State& bm) {
  TwinFixture f = makeTwinFixture();
  engine::DualInverseDynamicsDerivatives derivatives(*f.twin);
  int64_t i = 0;
  for (auto _ : bm) {
    f.q[0] += (i++ % 2 == 0) ? 1e-6 : -1e-6;
    derivatives.compute(f.q, f.u, f.udot);
    benchmark::DoNotOptimize(derivatives.tauByQ().data());
  }
}
BENCHMARK(BM_DualDynamicsDerivatives)
    ->Name("DualDynamicsDerivatives/dof55")
    ->Unit(benchmark::kMicrosecond);

void BM_DynamicsCurvature(benchmark::State& bm) {
  TwinFixture f = makeTwinFixture();
  engine::InverseDynamicsCurvature curvature(*f.twin);
  const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(f.q.size(), 0.1);
  int64_t i = 0;
  for (auto _ : bm) {
    f.q[0] += (i++ % 2 == 0) ? 1e-6 : -1e-6;
    curvature.compute(f.q, f.u, f.udot, lambda);
    benchmark::DoNotOptimize(curvature.hessian().data());
  }
}
BENCHMARK(BM_DynamicsCurvature)->Name("DynamicsCurvature/dof55")->Unit(benchmark::kMicrosecond);

}  // namespace
