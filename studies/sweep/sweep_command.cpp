#include "studies/sweep/sweep_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <thread>

#include "studies/common/scenario_file.h"
#include "studies/report/result_report.h"
#include "studies/sweep/sweep_mpi.h"
#include "studies/sweep/sweep_plots.h"
#include "studies/sweep/sweep_runner.h"

namespace dhsim::studies {
namespace {

/// Runs one step of the set-up: -1 if it went through, else the exit code (2 for bad input: a
/// malformed sweep file or a refused folder; 1 for any other failure), the reason on `err`.
int setUpStep(std::ostream& err, const std::function<void()>& step) {
  try {
    step();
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
  return -1;
}

/// Reads the sweep file (or a built-in one by its name, studies/scenarios/NAME.yaml, as the other
/// commands take their scenarios) and makes `layout`; -1 or an exit code.
int readSweep(const SweepCommandOptions& options, SweepFile& sweep, SweepLayout& layout,
              std::ostream& err) {
  return setUpStep(err, [&] {
    const std::string builtin = builtinScenarioPath(options.sweep_file);
    std::error_code ec;
    sweep = readSweepFile(!builtin.empty() && !std::filesystem::exists(options.sweep_file, ec)
                              ? builtin
                              : options.sweep_file);
    layout.dir = options.out_dir;
    layout.executable = std::filesystem::read_symlink("/proc/self/exe").string();
    layout.case_reports = options.report;
  });
}

/// Makes the sweep folder; -1 (the cases to run in `todo`) or an exit code.
int prepare(const SweepCommandOptions& options, const SweepFile& sweep, const SweepLayout& layout,
            std::vector<size_t>& todo, std::ostream& err) {
  return setUpStep(err, [&] { todo = prepareSweepFolder(sweep, layout, options.resume); });
}

/// The progress line after each case: cases done, failures, time spent and left.
std::function<void(size_t, size_t)> progressLines(const SweepCommandOptions& options,
                                                  const SweepFile& sweep, size_t todo,
                                                  const std::string& workers, std::ostream& err) {
  const size_t total = sweep.cases.size(), skipped = total - todo;
  if (options.quiet) return {};
  err << "dhsim sweep: " << sweep.name << ": " << total << " cases of " << sweep.study;
  if (skipped > 0) err << " (" << skipped << " complete, resumed)";
  err << ", " << workers << "\n";
  const auto start = std::chrono::steady_clock::now();
  return [&err, total, skipped, start](size_t done, size_t failed) {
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
}

int writeTable(const SweepCommandOptions& options, const SweepFile& sweep,
               const SweepLayout& layout, const std::vector<SweepCaseResult>& results,
               std::ostream& out, std::ostream& err) {
  std::vector<std::string> plots, skipped;
  try {
    plots = writeSweepPlots(sweep, results, layout.dir, skipped);
    writeSweepTable(sweep, results, layout.dir, plots, skipped);
    if (options.report) writeResultReport(layout.dir);
  } catch (const std::exception& e) {
    err << "dhsim sweep: " << e.what() << "\n";
    return 1;
  }
  for (const std::string& s : skipped) err << "dhsim sweep: no plot of " << s << "\n";
  size_t failed = 0;
  for (const SweepCaseResult& r : results) failed += r.status != "ok";
  out << "sweep " << sweep.name << ": " << results.size() << " cases, " << failed << " failed; "
      << (std::filesystem::path(layout.dir) / "sweep.csv").string() << "\n";
  return 0;
}

int runOnMpi(const SweepCommandOptions& options, std::ostream& out, std::ostream& err) {
  const MpiSweepSession mpi;
  SweepFile sweep;
  SweepLayout layout;
  std::vector<size_t> todo;
  int code = -1;
  if (mpi.rank() == 0) {
    if (options.jobs) {
      err << "dhsim sweep: --jobs " << *options.jobs
          << ": not with mpirun, where each rank runs one case at a time (choose -np)\n";
      code = 2;
    }
    if (code < 0) code = readSweep(options, sweep, layout, err);
    if (code < 0) code = prepare(options, sweep, layout, todo, err);
  }
  code = mpi.broadcast(code);
  if (code >= 0) return code;
  if (mpi.rank() != 0 && readSweep(options, sweep, layout, err) >= 0) {
    err << "dhsim sweep: rank " << mpi.rank() << " cannot read the sweep that rank 0 read\n";
    return 1;
  }
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  layout.worker = "rank " + std::to_string(mpi.rank()) + " on " + host;
  const auto progress = mpi.rank() == 0
                            ? progressLines(options, sweep, todo.size(),
                                            std::to_string(mpi.size()) + " MPI ranks", err)
                            : std::function<void(size_t, size_t)>();
  std::vector<SweepCaseResult> results;
  try {
    results = mpi.run(sweep, layout, todo, progress);
  } catch (const std::exception& e) {
    err << "dhsim sweep: rank " << mpi.rank() << ": " << e.what() << "\n";
    return 1;
  }
  return mpi.rank() == 0 ? writeTable(options, sweep, layout, results, out, err) : 0;
}

}  // namespace

int runSweepCommand(const SweepCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (launchedByMpi()) return runOnMpi(options, out, err);
  if (options.jobs && *options.jobs < 1) {
    err << "dhsim sweep: --jobs " << *options.jobs << ": must be at least 1\n";
    return 2;
  }
  SweepFile sweep;
  SweepLayout layout;
  std::vector<size_t> todo;
  int code = readSweep(options, sweep, layout, err);
  if (code < 0) code = prepare(options, sweep, layout, todo, err);
  if (code >= 0) return code;
  const int jobs =
      options.jobs.value_or(std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  const auto progress =
      progressLines(options, sweep, todo.size(), std::to_string(jobs) + " at a time", err);
  std::vector<SweepCaseResult> results;
  try {
    results = runSweepLocally(sweep, layout, todo, jobs, progress);
  } catch (const std::exception& e) {
    err << "dhsim sweep: " << e.what() << "\n";
    return 1;
  }
  return writeTable(options, sweep, layout, results, out, err);
}

const models::FieldRanges& sweepFlagRanges() {
  static const models::FieldRanges ranges("dhsim sweep flags",
                                          {
                                              {"sweep --jobs", "1", 1, 1024, "cases run at once"},
                                          });
  return ranges;
}

Subcommand addSweepCommand(CLI::App& dhsim) {
  auto o = std::make_shared<SweepCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "sweep",
      "A study over the cases of a sweep file (avatars x equipment x conditions) on a pool of "
      "worker processes: sweep.csv and sweep.json, one row per case");
  command->add_option("--scenario", o->sweep_file, "sweep file (studies/sweep/sweep_file.h)")
      ->required();
  command->add_option("--out", o->out_dir, "sweep folder: cases/, sweep.csv, sweep.json")
      ->required();
  command->add_option("--jobs", o->jobs, "cases run at once (default: the cores)")
      ->check(documentedRange(sweepFlagRanges(), "sweep --jobs"));
  command->add_flag("--resume", o->resume, "run only the cases not yet complete in --out");
  addQuietFlag(command, o->quiet);
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runSweepCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
