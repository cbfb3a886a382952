#pragma once
// A sweep's cases spread over MPI ranks (`mpirun -np N dhsim sweep ...`), across the cores of one
// machine or many: every rank runs one case at a time as its own process (sweep_runner.h), rank 0
// among them; a rank that finishes asks rank 0 for the next case, so fast ranks take more; rank 0
// gathers the results and writes the table. The sweep folder must be one path on every machine
// (a shared file system): each case writes its own folder under it.

#include <functional>
#include <vector>

#include "studies/sweep/sweep_runner.h"

namespace dhsim::studies {

/// True when this process was started by an MPI launcher (Open MPI's or MPICH's environment).
bool launchedByMpi();

/// MPI for the life of one sweep: MPI_Init on construction, MPI_Finalize on destruction (after a
/// barrier that waits without spinning, so that an idle rank leaves its core to the cases).
class MpiSweepSession {
 public:
  MpiSweepSession();
  ~MpiSweepSession();
  MpiSweepSession(const MpiSweepSession&) = delete;
  MpiSweepSession& operator=(const MpiSweepSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Rank 0's `value` on every rank.
  int broadcast(int value) const;

  /// Runs the cases `todo` (rank 0's list; ignored elsewhere) over every rank; call on every
  /// rank. Returns, on rank 0, every case's result in the sweep's order (the complete ones from
  /// their records), `progress(done, failed)` called after each; empty on the other ranks.
  std::vector<SweepCaseResult> run(const SweepFile& sweep, const SweepLayout& layout,
                                   const std::vector<size_t>& todo,
                                   const std::function<void(size_t, size_t)>& progress) const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace dhsim::studies
