// The fitness test's cost: every event dhsim predicts for the 50th-percentile man with an empty
// gait library (goal < 30 minutes for the whole test, moonshot < 5 minutes), each event's wall
// time and share as counters.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>

#include "studies/fitness_test/fitness_test_command.h"
#include "studies/gait/gait_library.h"
#include "studies/fitness_test/plank_event.h"
#include "studies/fitness_test/two_mile_run_event.h"

namespace {

using namespace dhsim::studies;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void FitnessTestAllEvents(benchmark::State& bm) {
  const FitnessPerson person;  // the 50th-percentile man, 25 years
  std::map<std::string, double> event_s;
  int run = 0;
  for (auto _ : bm) {
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() /
        ("dhsim_fitness_bench_" + std::to_string(::getpid()) + "_" + std::to_string(run++));
    GaitLibrary library(folder.string());
    for (const std::string& event : predictedFitnessEvents()) {
      const auto start = std::chrono::steady_clock::now();
      if (event == "plank") {
        if (!predictPlank(person).solution.success) bm.SkipWithError("the plank was not solved");
      } else if (event == "two_mile_run") {
        predictTwoMileRun(person, library);
      } else {
        bm.SkipWithError(("no benchmark for " + event).c_str());
      }
      event_s[event] = secondsSince(start);
    }
    std::filesystem::remove_all(folder);
  }
  double total = 0.0;
  for (const auto& [event, s] : event_s) total += s;
  for (const auto& [event, s] : event_s) {
    bm.counters[event + "_s"] = s;
    bm.counters[event + "_share"] = s / total;
  }
}

}  // namespace

BENCHMARK(FitnessTestAllEvents)
    ->Name("FitnessTest/all-events")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
