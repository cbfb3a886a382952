#include "studies/sweep_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "studies/sweep_runner.h"

namespace dhsim::studies {

int runSweepCommand(const SweepCommandOptions& options, std::ostream& out, std::ostream& err) {
  SweepFile sweep;
  SweepLayout layout;
  std::vector<size_t> todo;
  try {
    sweep = readSweepFile(options.sweep_file);
    if (options.jobs && *options.jobs < 1) {
      err << "dhsim sweep: --jobs " << *options.jobs << ": must be at least 1\n";
      return 2;
    }
    layout.dir = options.out_dir;
    layout.executable =
        options.executable.value_or(std::filesystem::read_symlink("/proc/self/exe").string());
    todo = prepareSweepFolder(sweep, layout, options.resume);
  } catch (const SweepFileError& e) {
    err << "dhsim sweep: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "dhsim sweep: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dhsim sweep: " << e.what() << "\n";
    return 1;
  }
  const int jobs =
      options.jobs.value_or(std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  const size_t total = sweep.cases.size(), skipped = total - todo.size();
  if (!options.quiet) {
    err << "dhsim sweep: " << sweep.name << ": " << total << " cases of " << sweep.study;
    if (skipped > 0) err << " (" << skipped << " complete, resumed)";
    err << ", " << jobs << " at a time\n";
  }
  const auto start = std::chrono::steady_clock::now();
  auto progress = [&](size_t done, size_t failed) {
    if (options.quiet) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const size_t run = done - skipped, left = total - done;
    char line[160];
    std::snprintf(line, sizeof line, "sweep: %zu/%zu cases done, %zu failed, %.0f s", done, total,
                  failed, elapsed);
    err << line;
    if (run > 0 && left > 0) {
      std::snprintf(line, sizeof line, ", about %.0f s left", elapsed / run * left);
      err << line;
    }
    err << "\n";
  };
  std::vector<SweepCaseResult> results;
  try {
    results = runSweepLocally(sweep, layout, todo, jobs, progress);
    writeSweepTable(sweep, results, layout.dir);
  } catch (const std::exception& e) {
    err << "dhsim sweep: " << e.what() << "\n";
    return 1;
  }
  size_t failed = 0;
  for (const SweepCaseResult& r : results) failed += r.status != "ok";
  out << "sweep " << sweep.name << ": " << total << " cases, " << failed << " failed; "
      << (std::filesystem::path(layout.dir) / "sweep.csv").string() << "\n";
  return 0;
}

}  // namespace dhsim::studies
