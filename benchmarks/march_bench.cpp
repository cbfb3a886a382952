// The march study's cost: the built-in hot-march (4 h at 1.34 m/s with 30 kg in 32 C) with a warm
// gait library (every gait it walks already solved: goal < 5 s, moonshot < 1 s) and with an empty
// one (the gait solves and their time reported as counters).

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "studies/gait/gait_library.h"
#include "studies/march/march_scenario.h"
#include "studies/march/march_study.h"

namespace {

using namespace dhsim::studies;

std::string cacheFolder(const char* name) {
  return (std::filesystem::temp_directory_path() /
          ("dhsim_march_bench_" + std::to_string(::getpid())) / name)
      .string();
}

void report(benchmark::State& bm, const MarchResult& r) {
  bm.counters["gait_solves"] = r.gait_solves;
  bm.counters["cache_hits"] = r.cache_hits;
  bm.counters["gait_solve_s"] = r.gait_solve_s;
  bm.counters["physiology_steps"] = static_cast<double>(r.physiology_steps);
  bm.counters["distance_km"] = r.end_distance_m / 1000.0;
  if (!r.completed) bm.SkipWithError(("the march ended early: " + r.end_reason).c_str());
}

void MarchStudyWarmCache(benchmark::State& bm, const char* scenario) {
  const MarchScenario sc = loadMarchScenario(scenario);
  const std::string folder = cacheFolder(scenario);
  {
    GaitLibrary fill(folder);
    simulateMarch(sc, fill);  // every gait of the march into the library
  }
  MarchResult r;
  for (auto _ : bm) {
    GaitLibrary library(folder);
    r = simulateMarch(sc, library);
  }
  report(bm, r);
  std::filesystem::remove_all(folder);
}

void MarchStudyEmptyCache(benchmark::State& bm, const char* scenario) {
  const MarchScenario sc = loadMarchScenario(scenario);
  MarchResult r;
  int run = 0;
  for (auto _ : bm) {
    const std::string folder = cacheFolder((std::string(scenario) + std::to_string(run++)).c_str());
    GaitLibrary library(folder);
    r = simulateMarch(sc, library);
    std::filesystem::remove_all(folder);
  }
  report(bm, r);
}

}  // namespace

BENCHMARK_CAPTURE(MarchStudyWarmCache, hot - march, "hot-march")
    ->Unit(benchmark::kSecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(MarchStudyEmptyCache, hot - march, "hot-march")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(MarchStudyEmptyCache, road - march, "road-march")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
