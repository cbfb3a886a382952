// The lever pull (studies/scenarios/lever.yaml, 50th-percentile male, 30 free DOFs) with 50
// Hermite-Simpson intervals from the default guess: time to solution, iterations, and where the
// time goes (our function and Jacobian callbacks vs Ipopt's own work, mostly its linear algebra);
// the cost of one node's evaluation at 30 and 55 free DOFs, and of one node's block of the Hessian
// of the Lagrangian at 55. DHSIM_BENCH_LEVER_INTERVALS and
// DHSIM_BENCH_MAX_ITERATIONS change the mesh and the iteration limit of the solve (for profiling);
// DHSIM_BENCH_EXACT_HESSIAN=1 gives Ipopt the Hessian of the Lagrangian instead of its
// limited-memory approximation.

#include <benchmark/benchmark.h>

#include <Simbody.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "benchmarks/timed_nlp.h"
#include "engine/optimal_control/collocation.h"
#include "engine/optimal_control/ipopt_solver.h"
#include "studies/lever/lever_results.h"
#include "studies/lever/lever_scenario.h"

namespace {

using dhsim::bench::TimedNlp;

dhsim::studies::LeverSetup leverSetup(int intervals) {
  dhsim::studies::LeverScenario sc = dhsim::studies::loadLeverScenario("lever");
  sc.intervals = intervals;
  dhsim::studies::LeverSetup setup = dhsim::studies::buildLever(sc, 50);
  dhsim::studies::applyLeverGuess(setup);
  return setup;
}

void LeverPullHermiteSimpson(benchmark::State& bm) {
  dhsim::studies::LeverSetup setup = leverSetup(static_cast<int>(bm.range(0)));
  const dhsim::studies::LeverScenario sc = dhsim::studies::loadLeverScenario("lever");
  dhsim::engine::CollocationOptions options = dhsim::studies::leverSolverOptions(sc);
  if (const char* limit = std::getenv("DHSIM_BENCH_MAX_ITERATIONS"))
    options.ipopt.max_iterations = std::atoi(limit);
  if (const char* n = std::getenv("DHSIM_BENCH_LEVER_INTERVALS")) setup = leverSetup(std::atoi(n));
  if (const char* exact = std::getenv("DHSIM_BENCH_EXACT_HESSIAN"))
    options.exact_hessian = std::string(exact) == "1";
  for (auto _ : bm) {
    auto nlp = dhsim::engine::makeCollocationNlp(*setup.avatar, setup.problem, options);
    TimedNlp timed(*nlp);
    const dhsim::engine::IpoptResult r = dhsim::engine::solveWithIpopt(timed, options.ipopt);
    const double ours = timed.callbacks_s();
    dhsim::bench::reportSolve(bm, timed, r, *nlp);
    bm.counters["constraints_s"] = timed.constraints_s;
    bm.counters["jacobian_s"] = timed.jacobian_s;
    bm.counters["jacobian_calls"] = timed.jacobian_calls;
    bm.counters["hessian_s"] = timed.hessian_s;
    std::fprintf(stderr,
                 "lever %d intervals: %s after %d iterations in %.2f s; callbacks %.2f s "
                 "(constraints %.2f s in %d calls, Jacobian %.2f s in %d calls, Hessian %.2f s, "
                 "objective %.3f s), Ipopt's own %.2f s\n",
                 setup.problem.intervals, r.status.c_str(), r.iterations, r.wall_s, ours,
                 timed.constraints_s, timed.constraint_calls, timed.jacobian_s,
                 timed.jacobian_calls, timed.hessian_s, timed.objective_s, r.wall_s - ours);
    if (!r.success) bm.SkipWithError(r.status.c_str());
  }
}
BENCHMARK(LeverPullHermiteSimpson)->Arg(50)->Unit(benchmark::kSecond)->Iterations(1);

/// One evaluation of the constraints and of their Jacobian at the default guess, per collocation
/// node, with the lever's 30 free DOFs or with all 55 (the pelvis, legs and neck freed too).
void LeverNodeEvaluation(benchmark::State& bm) {
  const int dofs = static_cast<int>(bm.range(0));
  dhsim::studies::LeverSetup setup = leverSetup(50);
  if (dofs == 55) {
    const dhsim::models::AvatarModel& model = setup.avatar->model();
    setup.problem.free_dofs.clear();
    for (int k = 0; k < model.numDofs(); ++k)
      setup.problem.free_dofs.push_back(model.frames()[model.dofFrame(k)].name);
    setup.problem.initial_u.clear();
    setup.problem.final_u.clear();
  }
  auto nlp = dhsim::engine::makeCollocationNlp(*setup.avatar, setup.problem, {});
  Eigen::VectorXd x(nlp->numVariables()), g(nlp->numConstraints());
  nlp->initialGuess(x);
  std::vector<int> rows, cols;
  nlp->jacobianPattern(rows, cols);
  std::vector<double> values(rows.size());
  const int nodes = 2 * setup.problem.intervals + 1;
  for (auto _ : bm) {
    nlp->constraints(x.data(), g.data());
    nlp->jacobianValues(x.data(), values.data());
    benchmark::DoNotOptimize(values.data());
  }
  bm.counters["us_per_node"] = benchmark::Counter(
      1e-6 * nodes, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  bm.counters["jacobian_nonzeros"] = static_cast<double>(rows.size());
}
BENCHMARK(LeverNodeEvaluation)->Arg(30)->Arg(55)->Unit(benchmark::kMillisecond);

/// The Hessian of the Lagrangian per collocation point with all 55 DOFs free (the lever's seated
/// avatar, one Hermite-Simpson interval: three points), multipliers 0.1.
void LagrangianHessian(benchmark::State& bm) {
  dhsim::studies::LeverSetup setup = leverSetup(1);
  const dhsim::models::AvatarModel& model = setup.avatar->model();
  setup.problem.free_dofs.clear();
  for (int k = 0; k < model.numDofs(); ++k)
    setup.problem.free_dofs.push_back(model.frames()[model.dofFrame(k)].name);
  setup.problem.initial_u.clear();
  setup.problem.final_u.clear();
  dhsim::engine::CollocationOptions options;
  options.exact_hessian = true;
  auto nlp = dhsim::engine::makeCollocationNlp(*setup.avatar, setup.problem, options);
  Eigen::VectorXd x(nlp->numVariables());
  nlp->initialGuess(x);
  const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(nlp->numConstraints(), 0.1);
  std::vector<int> rows, cols;
  nlp->hessianPattern(rows, cols);
  std::vector<double> values(rows.size());
  const int points = 2 * setup.problem.intervals + 1;
  for (auto _ : bm) {
    nlp->hessianValues(x.data(), 1.0, lambda.data(), values.data());
    benchmark::DoNotOptimize(values.data());
  }
  bm.counters["ms_per_point"] = benchmark::Counter(
      1e-3 * points, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(LagrangianHessian)->Name("LagrangianHessian/dof55")->Unit(benchmark::kMillisecond);

}  // namespace
