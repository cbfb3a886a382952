#include "studies/ergonomics/zone_differentiation.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include "engine/multibody/avatar_system.h"
#include "engine/posture/posture_prediction.h"

namespace dhsim::studies {
namespace {

/// One grid point's result, as a worker sends it.
struct PointRecord {
  int index = 0;
  int reachable = 0;
  int failed = 0;
  double residual_m = 0.0;
  double values[4] = {NAN, NAN, NAN, NAN};
};

/// Where a block of rows sends each point's record.
using RecordSink = std::function<void(const PointRecord&)>;

/// Solves one worker's block of rows, sending one record per point to `emit`.
using BlockSolver = std::function<void(int worker, const RecordSink& emit)>;

double measureValue(const engine::PostureSolution& s, const std::string& measure) {
  if (measure == "discomfort") return s.discomfort;
  if (measure == "displacement") return s.joint_displacement;
  if (measure == "effort") return s.effort;
  return s.potential_energy_J;
}

/// Refuses an unknown point, a non-finite, empty or inverted box, a resolution below 1, more than
/// four or unknown measures, and fewer than one thread.
void checkGrid(const models::AvatarModel& model, const ZoneGrid& grid) {
  if (model.findPoint(grid.point) < 0)
    throw std::invalid_argument("reach.point = '" + grid.point + "': unknown point of avatar " +
                                model.source());
  if (!grid.lower_G_m.allFinite() || !grid.upper_G_m.allFinite())
    throw std::invalid_argument("reach: box corners must be finite");
  for (int a = 0; a < 3; ++a) {
    const int n = grid.resolution[a];
    if (n < 1)
      throw std::invalid_argument("reach.resolution[" + std::to_string(a) +
                                  "] = " + std::to_string(n) + ": must be at least 1");
    const double lo = grid.lower_G_m[a], hi = grid.upper_G_m[a];
    if (!(hi > lo) && !(n == 1 && hi == lo)) {
      throw std::invalid_argument(std::string("reach: empty or inverted box along ") + "xyz"[a] +
                                  ": lower " + std::to_string(lo) + ", upper " +
                                  std::to_string(hi));
    }
  }
  if (grid.measures.size() > 4) throw std::invalid_argument("reach.measures: at most four");
  for (const std::string& m : grid.measures)
    if (m != "discomfort" && m != "displacement" && m != "effort" && m != "potential")
      throw std::invalid_argument("reach.measures: unknown measure '" + m + "'");
  if (grid.threads < 1) throw std::invalid_argument("reach.threads must be at least 1");
}

/// The zone of `grid` before any posture is solved: its grid points (ground, m), nothing
/// reachable, residuals and measures NaN.
ZoneResult emptyZone(const ZoneGrid& grid) {
  ZoneResult z;
  for (int a = 0; a < 3; ++a) {
    z.resolution[a] = grid.resolution[a];
    z.spacing_m[a] = grid.resolution[a] > 1
                         ? (grid.upper_G_m[a] - grid.lower_G_m[a]) / (grid.resolution[a] - 1)
                         : 0.0;
  }
  z.lower_G_m = grid.lower_G_m;
  const int nx = z.resolution[0], ny = z.resolution[1], nz = z.resolution[2];
  const int total = nx * ny * nz;
  z.points_G_m.resize(total);
  for (int iz = 0; iz < nz; ++iz)
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix)
        z.points_G_m[z.index(ix, iy, iz)] =
            z.lower_G_m + Eigen::Vector3d(ix, iy, iz).cwiseProduct(z.spacing_m);
  z.reachable.assign(total, 0);
  z.residual_m.assign(total, NAN);
  z.measures = grid.measures;
  z.values.assign(z.measures.size(), std::vector<double>(total, NAN));
  return z;
}

/// Solves the rows [first, last) of `z` (row = iy + ny iz) with a target for `point` at each grid
/// point, back and forth, every point warm-started from the previous one that did not fail, on
/// its own AvatarSystem built from `model`.
void solveRows(const std::shared_ptr<const models::AvatarModel>& model,
               const engine::PostureProblem& base, const std::string& point, const ZoneResult& z,
               int first, int last, const RecordSink& emit) {
  const int nx = z.resolution[0], ny = z.resolution[1];
  const int n_measures = static_cast<int>(z.measures.size());
  const engine::AvatarSystem avatar(model);
  engine::PosturePredictor predictor(avatar);
  engine::PostureProblem problem = base;
  problem.targets.push_back({point, Eigen::Vector3d::Zero()});
  Eigen::VectorXd warm;
  for (int row = first; row < last; ++row) {
    const int iy = row % ny, iz = row / ny;
    const bool forward = ((row - first) % 2) == 0;
    for (int k = 0; k < nx; ++k) {
      const int ix = forward ? k : nx - 1 - k;
      PointRecord rec;
      rec.index = z.index(ix, iy, iz);
      problem.targets.back().position_G_m = z.points_G_m[rec.index];
      const engine::PostureSolution s = predictor.solve(problem, warm);
      rec.failed = s.status == engine::PostureStatus::Failed;
      rec.reachable = s.status == engine::PostureStatus::Reached;
      rec.residual_m = s.targets.back().residual_m;
      for (int m = 0; m < n_measures; ++m) rec.values[m] = measureValue(s, z.measures[m]);
      if (!rec.failed) warm = s.q;
      emit(rec);
    }
  }
}

/// Writes one point's record into `z`; a measure only where the point is reachable.
void storeRecord(const PointRecord& rec, ZoneResult& z) {
  z.reachable[rec.index] = rec.reachable;
  z.residual_m[rec.index] = rec.residual_m;
  z.failed += rec.failed;
  if (rec.reachable)
    for (size_t m = 0; m < z.measures.size(); ++m) z.values[m][rec.index] = rec.values[m];
}

/// Forks the process of `worker`, which solves its block and writes its records into a pipe, and
/// exits 0 (3: it threw, 4: a write failed). Returns the pipe's read end.
int forkWorker(int worker, const BlockSolver& solveBlock, std::vector<pid_t>& pids) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("differentiateZone: pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("differentiateZone: fork failed");
  if (pid == 0) {
    close(fd[0]);
    int code = 0;
    try {
      solveBlock(worker, [&](const PointRecord& rec) {
        if (write(fd[1], &rec, sizeof rec) != static_cast<ssize_t>(sizeof rec)) code = 4;
      });
    } catch (...) {
      code = 3;
    }
    close(fd[1]);
    _exit(code);
  }
  close(fd[1]);
  pids.push_back(pid);
  return fd[0];
}

/// Reads the workers' pipes until every one is closed, passing each whole record to `store` in
/// the order it arrives.
void readRecords(const std::vector<int>& fds, const RecordSink& store) {
  std::vector<pollfd> open;
  for (int fd : fds) open.push_back({fd, POLLIN, 0});
  std::vector<std::vector<char>> buffers(open.size());
  size_t remaining = open.size();
  while (remaining > 0) {
    if (poll(open.data(), open.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("differentiateZone: poll failed");
    }
    for (size_t w = 0; w < open.size(); ++w) {
      if (open[w].fd < 0 || !(open[w].revents & (POLLIN | POLLHUP))) continue;
      char chunk[4096];
      const ssize_t n = read(open[w].fd, chunk, sizeof chunk);
      if (n <= 0) {
        close(open[w].fd);
        open[w].fd = -1;
        --remaining;
        continue;
      }
      buffers[w].insert(buffers[w].end(), chunk, chunk + n);
      size_t used = 0;
      while (buffers[w].size() - used >= sizeof(PointRecord)) {
        PointRecord rec;
        std::memcpy(&rec, buffers[w].data() + used, sizeof rec);
        used += sizeof rec;
        store(rec);
      }
      buffers[w].erase(buffers[w].begin(), buffers[w].begin() + used);
    }
  }
}

/// Runs `workers` worker processes and passes their records to `store`. Returns true if every
/// worker exited with status 0.
bool solveInProcesses(int workers, const BlockSolver& solveBlock, const RecordSink& store) {
  std::vector<int> fds;
  std::vector<pid_t> pids;
  for (int w = 0; w < workers; ++w) fds.push_back(forkWorker(w, solveBlock, pids));
  readRecords(fds, store);
  bool ok = true;
  for (pid_t pid : pids) {
    int status = 0;
    waitpid(pid, &status, 0);
    ok = ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  return ok;
}

/// The count and bounding box (ground, m) of the reachable grid points.
void findEnvelope(ZoneResult& z) {
  z.envelope_lower_G_m = Eigen::Vector3d::Constant(NAN);
  z.envelope_upper_G_m = Eigen::Vector3d::Constant(NAN);
  for (size_t i = 0; i < z.points_G_m.size(); ++i) {
    if (!z.reachable[i]) continue;
    if (z.reachable_count++ == 0) {
      z.envelope_lower_G_m = z.envelope_upper_G_m = z.points_G_m[i];
    } else {
      z.envelope_lower_G_m = z.envelope_lower_G_m.cwiseMin(z.points_G_m[i]);
      z.envelope_upper_G_m = z.envelope_upper_G_m.cwiseMax(z.points_G_m[i]);
    }
  }
}

/// Each measure's maximum over the reachable points with a finite value, and its gray levels:
/// 255 value / maximum rounded (0 everywhere if the maximum is 0), kUnreachableGray elsewhere.
void gradeMeasures(ZoneResult& z) {
  const int total = static_cast<int>(z.points_G_m.size());
  z.max_value.assign(z.measures.size(), NAN);
  z.gray.assign(z.measures.size(), std::vector<int>(total, kUnreachableGray));
  for (size_t m = 0; m < z.measures.size(); ++m) {
    double max = 0.0;
    bool any = false;
    for (int i = 0; i < total; ++i) {
      if (z.reachable[i] && std::isfinite(z.values[m][i])) {
        max = std::max(max, z.values[m][i]);
        any = true;
      }
    }
    if (!any) continue;
    z.max_value[m] = max;
    for (int i = 0; i < total; ++i) {
      if (!z.reachable[i] || !std::isfinite(z.values[m][i])) continue;
      z.gray[m][i] = max > 0.0 ? static_cast<int>(std::lround(255.0 * z.values[m][i] / max)) : 0;
    }
  }
}

}  // namespace

ZoneResult differentiateZone(std::shared_ptr<const models::AvatarModel> model,
                             const engine::PostureProblem& base, const ZoneGrid& grid,
                             const std::function<void(int, int)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  checkGrid(*model, grid);
  ZoneResult z = emptyZone(grid);
  const int nx = z.resolution[0];
  const int total = static_cast<int>(z.points_G_m.size());

  // Rows (fixed y, z) are the unit of work; each worker takes a contiguous block of rows.
  // Ipopt's MUMPS is not thread-safe, so parallel workers are processes (fork), each sending one
  // record per point through a pipe.
  const int rows = z.resolution[1] * z.resolution[2];
  const int workers = std::max(1, std::min(grid.threads, rows));
  const BlockSolver solveBlock = [&](int worker, const RecordSink& emit) {
    solveRows(model, base, grid.point, z, rows * worker / workers, rows * (worker + 1) / workers,
              emit);
  };
  int done = 0;
  const RecordSink store = [&](const PointRecord& rec) {
    storeRecord(rec, z);
    ++done;
    if (progress && (done % nx == 0 || done == total)) progress(done, total);
  };
  if (workers == 1) {
    solveBlock(0, store);
  } else if (!solveInProcesses(workers, solveBlock, store) || done != total) {
    throw std::runtime_error("differentiateZone: a worker process failed (" + std::to_string(done) +
                             " of " + std::to_string(total) + " points done)");
  }

  findEnvelope(z);
  gradeMeasures(z);
  z.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return z;
}

}  // namespace dhsim::studies
