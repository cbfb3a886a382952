// Predictive walking (studies/scenarios/walk.yaml and loaded-walk.yaml: the 50th-percentile male
// at 1.34 m/s, 46 free DOFs, 10 Hermite-Simpson intervals over half a stride) from the built-in
// guess: time to solution, iterations, and where the time goes (our callbacks vs Ipopt's own
// work). DHSIM_BENCH_GAIT_MODEL=sagittal solves the reduced model instead, and
// DHSIM_BENCH_GAIT_INTERVALS changes the mesh (how the solve time grows with DOFs and intervals).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "benchmarks/timed_nlp.h"
#include "engine/optimal_control/collocation.h"
#include "engine/optimal_control/ipopt_solver.h"
#include "studies/gait/gait_problem.h"

namespace {

void GaitSolve(benchmark::State& bm, const std::string& scenario) {
  dhsim::studies::GaitScenario sc = dhsim::studies::loadGaitScenario(scenario);
  if (const char* model = std::getenv("DHSIM_BENCH_GAIT_MODEL")) sc.model = model;
  if (const char* n = std::getenv("DHSIM_BENCH_GAIT_INTERVALS")) sc.intervals = std::atoi(n);
  dhsim::studies::GaitSetup setup = dhsim::studies::buildGait(sc);
  const dhsim::engine::CollocationOptions options = dhsim::studies::gaitSolverOptions(sc);
  for (auto _ : bm) {
    const dhsim::studies::GaitSolve guess = dhsim::studies::prepareGaitGuess(setup, options);
    bm.counters["guess_s"] = guess.guess_s;
    bm.counters["guess_iterations"] = guess.guess_iterations;
    auto nlp = dhsim::engine::makeCollocationNlp(*setup.avatar, setup.problem, options);
    dhsim::bench::TimedNlp timed(*nlp);
    const dhsim::engine::IpoptResult r = dhsim::engine::solveWithIpopt(
        timed, dhsim::studies::gaitStageOptions(guess, options).ipopt);
    const double ours = timed.callbacks_s();
    dhsim::bench::reportSolve(bm, timed, r, *nlp);
    bm.counters["cost_of_transport"] = r.objective;
    bm.counters["free_dofs"] = static_cast<double>(setup.problem.free_dofs.size());
    bm.counters["intervals"] = sc.intervals;
    std::fprintf(stderr,
                 "gait %s (%s, %zu free DOFs, %d intervals): %s after %d iterations in %.1f s; "
                 "callbacks %.1f s (constraints %.1f, Jacobian %.1f, objective %.1f), Ipopt's "
                 "own %.1f s; goal %.4f; guess %s (%d iterations, %.1f s)\n",
                 scenario.c_str(), sc.model.c_str(), setup.problem.free_dofs.size(), sc.intervals,
                 r.status.c_str(), r.iterations, r.wall_s, ours, timed.constraints_s,
                 timed.jacobian_s, timed.objective_s, r.wall_s - ours, r.objective,
                 guess.guess.c_str(), guess.guess_iterations, guess.guess_s);
    if (!r.success) bm.SkipWithError(r.status.c_str());
  }
}
BENCHMARK_CAPTURE(GaitSolve, walk, std::string("walk"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(GaitSolve, loaded - walk, std::string("loaded-walk"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
