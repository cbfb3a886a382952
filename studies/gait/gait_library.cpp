#include "studies/gait/gait_library.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "engine/optimal_control/collocation.h"
#include "engine/optimal_control/ipopt_solver.h"
#include "engine/simulation/trajectory_io.h"
#include "studies/common/content_hash.h"
#include "studies/gait/gait_problem.h"

namespace dhsim::studies {
namespace {

namespace fs = std::filesystem;

/// A solve from a neighbouring gait that has not converged after this many iterations is given up
/// for the scenario's own guess: on the march's sagittal gaits warm starts took 128-435
/// iterations, and one that did not converge ran to the 6000-iteration limit (two minutes).
constexpr int kWarmStartMaxIterations = 1500;

/// The stored entry of `key` in `dir`, or why it cannot be used.
struct StoredEntry {
  bool found = false;
  std::string problem;  ///< "" when sound
  engine::OcpSolution solution;
  bool warm_started = false;
};

StoredEntry readEntry(const fs::path& dir, const std::string& key) {
  StoredEntry e;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return e;
  e.found = true;
  try {
    const std::string entry_text = fileBytes((dir / "entry.json").string());
    if (entry_text.empty()) throw std::runtime_error("entry.json is missing or empty");
    const nlohmann::json j = nlohmann::json::parse(entry_text);
    const std::string stored_key = fileBytes((dir / "key.txt").string());
    if (contentHash(stored_key) != j.at("key_digest").get<std::string>())
      throw std::runtime_error("key.txt does not match its digest");
    if (stored_key != key) throw std::runtime_error("key.txt holds another condition");
    const std::string csv = fileBytes((dir / "solution.csv").string());
    if (contentHash(csv) != j.at("solution_digest").get<std::string>())
      throw std::runtime_error("solution.csv does not match its digest");
    engine::OcpSolution& s = e.solution;
    s.trajectory = engine::readCsv((dir / "solution.csv").string());
    s.success = true;
    s.status = j.at("ipopt_status").get<std::string>();
    s.iterations = j.at("iterations").get<int>();
    s.objective = j.at("objective").get<double>();
    s.max_constraint_violation = j.at("max_constraint_violation").get<double>();
    s.wall_s = j.at("solve_time_s").get<double>();
    e.warm_started = j.at("warm_started").get<bool>();
    s.duration_s = j.at("duration_s").get<double>();
    for (const auto& [name, value] : j.at("goals").items()) s.goals[name] = value.get<double>();
    if (s.trajectory.numRows() < 2 || !(s.duration_s > 0.0))
      throw std::runtime_error("solution.csv holds no motion");
  } catch (const std::exception& ex) {
    e.problem = dir.string() + ": " + ex.what();
  }
  return e;
}

void writeEntry(const fs::path& dir, const std::string& key, const engine::OcpSolution& s,
                bool warm_started) {
  static std::atomic<int> counter{0};
  const fs::path tmp =
      dir.parent_path() / (".tmp-" + dir.filename().string() + "-" + std::to_string(::getpid()) +
                           "-" + std::to_string(counter++));
  fs::create_directories(tmp);
  const fs::path csv = tmp / "solution.csv";
  engine::writeCsv(s.trajectory, csv.string());
  {
    std::ofstream out(tmp / "key.txt", std::ios::binary);
    out << key;
    if (!out) throw std::runtime_error("cannot write " + (tmp / "key.txt").string());
  }
  nlohmann::json j;
  j["key_digest"] = contentHash(key);
  j["solution_digest"] = contentHash(fileBytes(csv.string()));
  j["ipopt_status"] = s.status;
  j["iterations"] = s.iterations;
  j["objective"] = s.objective;
  j["max_constraint_violation"] = s.max_constraint_violation;
  j["solve_time_s"] = s.wall_s;
  j["warm_started"] = warm_started;
  j["duration_s"] = s.duration_s;
  j["goals"] = s.goals;
  {
    std::ofstream out(tmp / "entry.json", std::ios::binary);
    out << j.dump(1) << "\n";
    if (!out) throw std::runtime_error("cannot write " + (tmp / "entry.json").string());
  }
  std::error_code ec;
  fs::remove_all(dir, ec);  // a rejected entry
  fs::rename(tmp, dir, ec);
  if (ec) {
    fs::remove_all(tmp, ec);
    // Another process stored the same condition first: keep its entry.
    if (!fs::exists(dir)) throw std::runtime_error("cannot store the gait in " + dir.string());
  }
}

/// A neighbouring gait as the guess of `setup`: its columns carried over at the same fractions of
/// the stride, the forward position, speed and acceleration of the pelvis scaled to the new speed.
engine::Trajectory neighbourGuess(const GaitSetup& setup, const engine::OcpSolution& neighbour) {
  engine::Trajectory motion = neighbour.trajectory;
  const int tx = motion.findColumn("q/pelvis_tx");
  if (tx >= 0 && motion.numRows() > 1 && neighbour.duration_s > 0.0) {
    const int last = motion.numRows() - 1;
    const double speed = (motion.value(last, tx) - motion.value(0, tx)) / neighbour.duration_s;
    if (speed > 0.0) {
      const double ratio = setup.scenario.speed_m_s / speed;
      engine::Trajectory scaled(motion.columns());
      for (int r = 0; r <= last; ++r) {
        Eigen::VectorXd row = motion.row(r);
        for (const char* c : {"q/pelvis_tx", "u/pelvis_tx", "udot/pelvis_tx"}) {
          const int k = motion.findColumn(c);
          if (k >= 0) row[k] *= ratio;
        }
        scaled.append(motion.time_s()[r], row);
      }
      motion = scaled;
    }
  }
  return carriedOverGuess(setup.problem.initial_guess, motion);
}

bool usableWarmStart(const engine::OcpSolution* warm_start) {
  return warm_start && warm_start->success && !warm_start->trajectory.columns().empty();
}

/// The key of the entry of `sc` solved from `warm_start`: gaitSolutionKey() and the digest of the
/// neighbour's solution bit for bit (columns, times, values and duration), so that a gait solved
/// from one neighbour is never taken for one solved from another or from the built-in guess.
std::string entryKey(const GaitScenario& sc, const engine::OcpSolution* warm_start) {
  std::string key = gaitSolutionKey(sc);
  if (!usableWarmStart(warm_start)) return key + "warm_start: none\n";
  const engine::Trajectory& t = warm_start->trajectory;
  std::string bytes;
  auto put = [&bytes](double v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); };
  for (const std::string& column : t.columns()) bytes += column + "\n";
  put(warm_start->duration_s);
  for (int r = 0; r < t.numRows(); ++r) {
    put(t.time_s()[r]);
    const Eigen::VectorXd row = t.row(r);
    for (int c = 0; c < row.size(); ++c) put(row[c]);
  }
  return key + "warm_start: " + contentHash(bytes) + "\n";
}

}  // namespace

double quantizedStrengthScale(double capacity, double step) {
  const double scale = std::floor(capacity / step + 1e-9) * step;
  return std::clamp(std::round(scale * 1e9) / 1e9, step, 1.0);
}

GaitLibrary::GaitLibrary(std::string folder) : folder_(std::move(folder)) {}

std::string GaitLibrary::defaultFolder() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return (fs::path(xdg) / "dhsim" / "gaits").string();
  if (const char* home = std::getenv("HOME"); home && *home)
    return (fs::path(home) / ".cache" / "dhsim" / "gaits").string();
  return "";
}

std::optional<engine::OcpSolution> GaitLibrary::stored(const GaitScenario& sc,
                                                       const engine::OcpSolution* warm_start,
                                                       std::string* problem) const {
  if (problem) problem->clear();
  if (folder_.empty()) return std::nullopt;
  const std::string key = entryKey(sc, warm_start);
  StoredEntry entry = readEntry(fs::path(folder_) / contentHash(key), key);
  if (problem) *problem = entry.problem;
  if (!entry.found || !entry.problem.empty()) return std::nullopt;
  return std::move(entry.solution);
}

LibraryGait GaitLibrary::gait(const GaitScenario& sc, const engine::OcpSolution* warm_start,
                              const std::function<void(const std::string&)>& on_stage) {
  const std::string key = entryKey(sc, warm_start);
  const fs::path dir = folder_.empty() ? fs::path() : fs::path(folder_) / contentHash(key);
  LibraryGait out;
  if (!folder_.empty()) {
    StoredEntry stored = readEntry(dir, key);
    if (stored.found && stored.problem.empty()) {
      ++hits_;
      out.solution = std::move(stored.solution);
      out.cache_hit = true;
      out.warm_started = stored.warm_started;
      return out;
    }
    out.rejected_entry = stored.problem;
  }

  GaitSetup setup = buildGait(sc);
  const engine::CollocationOptions options = gaitSolverOptions(sc);
  ++solves_;
  if (usableWarmStart(warm_start)) {
    setup.problem.initial_guess = neighbourGuess(setup, *warm_start);
    setup.problem.duration_s = std::clamp(warm_start->duration_s, setup.problem.min_duration_s,
                                          setup.problem.max_duration_s);
    if (on_stage) on_stage("gait (from a neighbouring gait)");
    engine::CollocationOptions warm = options;  // not warmStartOptions: see the header
    warm.ipopt.max_iterations = std::min(warm.ipopt.max_iterations, kWarmStartMaxIterations);
    out.solution = engine::solveCollocation(*setup.avatar, setup.problem, warm);
    out.warm_started = true;
  }
  if (!out.solution.success) {
    // No neighbour, or its start failed (whatever Ipopt said: a verdict of infeasibility from a
    // neighbour's start is a verdict on that start only): the scenario's own guess.
    GaitSetup fresh = buildGait(sc);
    const double warm_s = out.solution.wall_s;
    const GaitSolve solve = solveGait(fresh, options, on_stage);
    out.solution = solve.solution;
    out.solution.wall_s += warm_s + solve.guess_s;
    out.warm_started = false;
  }
  if (out.solution.success && !folder_.empty()) {
    fs::create_directories(folder_);
    writeEntry(dir, key, out.solution, out.warm_started);
  }
  return out;
}

}  // namespace dhsim::studies
