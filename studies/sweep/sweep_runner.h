#pragma once
// Runs the cases of a sweep, each as its own `dhsim <study>` process (Ipopt with MUMPS is not safe
// in two threads of one process), and gathers their results into the sweep's table.
//
// The sweep folder DIR:
//   .dhsim-sweep          marks the folder as a sweep's
//   sweep.yaml            the sweep file as run
//   scenarios/ID.yaml     each case's scenario
//   cases/ID/             each case's result folder (written atomically by the study)
//   logs/ID.log           each case's standard output and error
//   records/ID.json       each finished case: status, reason, exit code, wall time, worker
//   plots/*.png           the sweep file's plots
//   sweep.csv, sweep.json the table: one row per case (its axes' values, status, reason and the
//                         study's headline numbers); sweep.json also holds each case's wall time
//                         and worker
// A case is complete when its record exists and its scenario is the one the sweep file now makes;
// --resume runs only the others. A failed case is a row with its reason, never a stopped sweep.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/sweep/sweep_file.h"

namespace dhsim::studies {

struct SweepCaseResult {
  std::string id;
  std::string status;  ///< "ok" or "failed"
  std::string reason;  ///< why it failed: the study's message, or how the process ended
  int exit_code = 0;   ///< the study's exit code; 128 + N when killed by signal N
  double wall_s = 0.0;
  std::string worker;      ///< SweepLayout::worker of the process that ran it
  nlohmann::json metrics;  ///< column -> value
};

/// Where the cases go and how a case process is started.
struct SweepLayout {
  std::string dir;         ///< the sweep folder
  std::string executable;  ///< the dhsim binary that runs each case (with --quiet where it has it)
  std::string worker = "local";  ///< who runs the cases, for the records ("rank 1 on host")
  bool case_reports = true;      ///< each case writes its report.html (else --no-report)
};

/// Makes DIR a sweep folder for `sweep`: refuses (std::invalid_argument) a file or a non-empty
/// folder that is not a sweep folder; without `resume` removes an earlier sweep's cases; writes
/// sweep.yaml and every case's scenario. Returns the cases still to run (all, without `resume`).
std::vector<size_t> prepareSweepFolder(const SweepFile& sweep, const SweepLayout& layout,
                                       bool resume);

/// Starts case `index` as a child process; returns its pid. Throws std::runtime_error if the
/// process cannot be started.
long startSweepCase(const SweepFile& sweep, size_t index, const SweepLayout& layout);

/// The result of case `index` whose process ended with wait status `wait_status` after `wall_s`:
/// its record written, its headline numbers read from its summary.json.
SweepCaseResult finishSweepCase(const SweepFile& sweep, size_t index, const SweepLayout& layout,
                                int wait_status, double wall_s);

/// Runs case `index` and waits for it.
SweepCaseResult runSweepCase(const SweepFile& sweep, size_t index, const SweepLayout& layout);

/// The recorded result of a complete case.
SweepCaseResult readSweepCaseRecord(const SweepFile& sweep, size_t index,
                                    const SweepLayout& layout);

/// A case's ending as JSON (id, status, reason, exit_code, wall_s, worker; records/ID.json) and
/// back (throwing nlohmann::json::exception for a malformed one; its metrics left empty).
nlohmann::json sweepCaseRecordJson(const SweepCaseResult& result);
SweepCaseResult sweepCaseFromRecordJson(const nlohmann::json& record);

/// A sweep's results in its order as its cases end: the cases not to run read from their
/// records at the start, the others stored as they finish, with the counts of the cases done and
/// failed reported after each.
class SweepTally {
 public:
  SweepTally(const SweepFile& sweep, const SweepLayout& layout, const std::vector<size_t>& todo,
             std::function<void(size_t, size_t)> progress);
  /// Stores the result of case `index` and calls progress(done, failed).
  void finished(size_t index, SweepCaseResult result);
  std::vector<SweepCaseResult> take() { return std::move(results_); }

 private:
  std::vector<SweepCaseResult> results_;
  size_t done_ = 0, failed_ = 0;
  std::function<void(size_t, size_t)> progress_;
};

/// Runs the cases `todo` on up to `jobs` processes at once; `progress(done, failed)` after each.
/// Returns every case's result in the sweep's order (the complete ones from their records).
std::vector<SweepCaseResult> runSweepLocally(const SweepFile& sweep, const SweepLayout& layout,
                                             const std::vector<size_t>& todo, int jobs,
                                             const std::function<void(size_t, size_t)>& progress);

/// Writes sweep.csv and sweep.json (each atomically); sweep.json lists `plots` (the files written,
/// relative to `dir`) and `plots_skipped` (those not drawn, with the reason).
void writeSweepTable(const SweepFile& sweep, const std::vector<SweepCaseResult>& results,
                     const std::string& dir, const std::vector<std::string>& plots = {},
                     const std::vector<std::string>& plots_skipped = {});

}  // namespace dhsim::studies
