#include "studies/sweep/sweep_mpi.h"

#include <mpi.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace dhsim::studies {
namespace {

/// Worker -> rank 0: the result of a case as JSON (empty: the first request for work).
constexpr int kResultTag = 1;
/// Rank 0 -> worker: the index of the next case, or -1 to stop.
constexpr int kAssignTag = 2;
// Debian's sequential MUMPS (libdmumps_seq, which Ipopt links and which comes before libmpi in
// the lookup order) exports do-nothing MPI_Init, MPI_Comm_rank, MPI_Finalize and MPI_Wtime: a
// call by those names lands in MUMPS, and Open MPI then refuses every other call as made before
// MPI_Init. The three are called by their profiling names, which only Open MPI defines.

/// How long an idle loop sleeps between looks for messages and finished processes, us.
constexpr useconds_t kPollInterval_us = 2000;

/// A worker's message: the case's index, its record and its headline numbers.
nlohmann::json toMessage(size_t index, const SweepCaseResult& r) {
  nlohmann::json j = sweepCaseRecordJson(r);
  j["index"] = index;
  j["metrics"] = r.metrics;
  return j;
}

void sendText(const std::string& text, int to) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, kResultTag, MPI_COMM_WORLD);
}

void assign(int index, int to) {
  MPI_Send(&index, 1, MPI_INT, to, kAssignTag, MPI_COMM_WORLD);
}

/// Waits for a message with `tag` from `from` by polling, so that the wait takes no core.
void waitFor(int from, int tag) {
  int flag = 0;
  while (true) {
    MPI_Iprobe(from, tag, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
    if (flag) return;
    ::usleep(kPollInterval_us);
  }
}

std::vector<SweepCaseResult> runWorker(const SweepFile& sweep, const SweepLayout& layout) {
  sendText("", 0);
  while (true) {
    waitFor(0, kAssignTag);
    int index = -1;
    MPI_Recv(&index, 1, MPI_INT, 0, kAssignTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return {};
    const SweepCaseResult r = runSweepCase(sweep, static_cast<size_t>(index), layout);
    sendText(toMessage(static_cast<size_t>(index), r).dump(), 0);
  }
}

}  // namespace

bool launchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

MpiSweepSession::MpiSweepSession() {
  PMPI_Init(nullptr, nullptr);
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSweepSession::~MpiSweepSession() {
  MPI_Request barrier;
  MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
  int done = 0;
  while (true) {
    MPI_Test(&barrier, &done, MPI_STATUS_IGNORE);
    if (done) break;
    ::usleep(kPollInterval_us);
  }
  PMPI_Finalize();
}

int MpiSweepSession::broadcast(int value) const {
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

std::vector<SweepCaseResult> MpiSweepSession::run(
    const SweepFile& sweep, const SweepLayout& layout, const std::vector<size_t>& todo,
    const std::function<void(size_t, size_t)>& progress) const {
  if (rank_ != 0) return runWorker(sweep, layout);

  SweepTally tally(sweep, layout, todo, progress);

  using Clock = std::chrono::steady_clock;
  size_t next = 0;
  long own_pid = -1;
  size_t own_case = 0;
  Clock::time_point own_start;
  int stopped = 0;
  while (stopped < size_ - 1 || own_pid >= 0 || next < todo.size()) {
    bool busy = false;
    if (own_pid < 0 && next < todo.size()) {
      own_case = todo[next++];
      own_start = Clock::now();
      own_pid = startSweepCase(sweep, own_case, layout);
      busy = true;
    }
    if (own_pid >= 0) {
      int status = 0;
      const pid_t pid = ::waitpid(static_cast<pid_t>(own_pid), &status, WNOHANG);
      if (pid == own_pid) {
        own_pid = -1;
        tally.finished(
            own_case,
            finishSweepCase(sweep, own_case, layout, status,
                            std::chrono::duration<double>(Clock::now() - own_start).count()));
        busy = true;
      } else if (pid < 0 && errno != EINTR) {
        throw std::runtime_error("waiting for case " + sweep.cases[own_case].id);
      }
    }
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      int length = 0;
      MPI_Get_count(&status, MPI_CHAR, &length);
      std::string text(static_cast<size_t>(length), '\0');
      MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      if (!text.empty()) {
        const nlohmann::json j = nlohmann::json::parse(text);
        SweepCaseResult r = sweepCaseFromRecordJson(j);
        r.metrics = j.at("metrics");
        tally.finished(j.at("index").get<size_t>(), std::move(r));
      }
      if (next < todo.size()) {
        assign(static_cast<int>(todo[next++]), status.MPI_SOURCE);
      } else {
        assign(-1, status.MPI_SOURCE);
        ++stopped;
      }
      busy = true;
    }
    if (!busy) ::usleep(kPollInterval_us);
  }
  return tally.take();
}

}  // namespace dhsim::studies
