// Posture prediction and zone differentiation of the seated 55-DOF avatar (50th-percentile male,
// the cab seat of studies/scenarios/cab.yaml): a two-target posture (left hand on the wheel, right
// fingertip on a panel button) from neutral and warm-started from the previous posture with the
// button moved by 1 cm, and a 10 x 10 x 10 zone differentiation on two worker processes. Goals:
// median under 50 ms cold, under 10 ms warm; under 60 s for the zone.

#include <benchmark/benchmark.h>

#include <memory>

#include "engine/posture_prediction.h"
#include "engine/ipopt_solver.h"
#include "models/joint_strength.h"
#include <Eigen/SVD>
#include <Simbody.h>
#include <cstdlib>
#include "models/avatar_scaling.h"
#include "studies/ergonomics_scenario.h"
#include "studies/zone_differentiation.h"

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
namespace {
void DiagEffort(benchmark::State& st) {
  const engine::AvatarSystem avatar(seatedModel());
  const models::AvatarModel& m = avatar.model();
  const models::JointStrength strength(m);
  engine::PostureProblem p;
  for (int k = 0; k < m.numDofs(); ++k) {
    const std::string& b = m.branches()[m.dof(k).branch].name;
    if (b == "global" || b == "leg_r" || b == "leg_l") p.locked_dofs[m.dof(k).name] = m.dof(k).neutral;
  }
  SimTK::State s0 = avatar.makeState();
  avatar.setQ(s0, m.neutralPosture());
  p.targets = {{"fingertip_r", avatar.pointPosition(s0, "shoulder_r") + Eigen::Vector3d(0.45, -0.1, -0.05)}};
  p.weights = {0.0, 0.0, 1.0, 0.0};
  std::vector<int> free;
  for (int k = 0; k < m.numDofs(); ++k) if (!p.locked_dofs.count(m.dof(k).name)) free.push_back(k);
  auto nlp = engine::makePostureNlp(avatar, &strength, p, engine::comfortableNeutral(m), false);
  engine::IpoptOptions o; o.max_iterations = 300; o.tolerance = 1e-8; o.constraint_tolerance = 1e-9;
  o.extra["nlp_scaling_method"] = "none";
  if (std::getenv("LM")) o.limited_memory_hessian = true;
  const engine::IpoptResult r = engine::solveWithIpopt(*nlp, o);
  std::fprintf(stderr, "%s %d f %g\n", r.status.c_str(), r.iterations, r.objective);
  Eigen::VectorXd q = m.neutralPosture();
  for (auto& [n, v] : p.locked_dofs) q[m.dofIndex(n)] = v;
  for (size_t i = 0; i < free.size(); ++i) q[free[i]] = r.x[i];
  avatar.setQ(s0, q);
  const Eigen::MatrixXd j = avatar.pointJacobian(s0, m.findPoint("fingertip_r"))(Eigen::all, free);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
  std::fprintf(stderr, "J singular values: %g %g %g\n", svd.singularValues()[0], svd.singularValues()[1], svd.singularValues()[2]);
  for (size_t i = 0; i < free.size(); ++i) {
    const auto& f = m.dof(free[i]);
    const double lo = q[free[i]] - f.lower, hi = f.upper - q[free[i]];
    if (std::min(lo, hi) < 1e-3) std::fprintf(stderr, "  at limit: %s (%g)\n", f.name.c_str(), q[free[i]]);
  }
  // gradient of the objective on the free DOFs
  Eigen::VectorXd g(free.size());
  nlp->objectiveGradient(r.x.data(), g.data());
  std::fprintf(stderr, "|grad f| %g, multipliers %g %g %g\n", g.norm(), r.constraint_multipliers[0], r.constraint_multipliers.size() > 1 ? r.constraint_multipliers[1] : 0.0, r.constraint_multipliers.size() > 2 ? r.constraint_multipliers[2] : 0.0);
  Eigen::VectorXd x = r.x;
  const double f0 = nlp->objective(x.data());
  for (size_t i = 0; i < free.size(); ++i) {
    double d2[4];
    const double hs[4] = {1e-2, 1e-3, 1e-4, 1e-5};
    for (int k = 0; k < 4; ++k) {
      Eigen::VectorXd xp = x, xm = x; xp[i] += hs[k]; xm[i] -= hs[k];
      d2[k] = (nlp->objective(xp.data()) - 2 * f0 + nlp->objective(xm.data())) / (hs[k] * hs[k]);
    }
    if (std::abs(d2[3]) > 10 * std::abs(d2[1]) + 1e-3 || std::abs(d2[2]) > 5 * std::abs(d2[1]) + 1e-3)
      std::fprintf(stderr, "  kink? %s: d2 %g %g %g %g\n", m.dof(free[i]).name.c_str(), d2[0], d2[1], d2[2], d2[3]);
  }
  for (auto _ : st) {}
}
BENCHMARK(DiagEffort)->Iterations(1);
}
