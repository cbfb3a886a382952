#pragma once
// Solved gaits kept on disk, so that a study asking again for the same walking condition (person,
// speed, grade, terrain, load, strength, mesh, solver) reuses the solution instead of solving
// again, and a new condition starts from a solved neighbour.
//
// One folder per condition, named by the digest of its key: gaitSolutionKey() and the gait it was
// warm-started from (none, or the digest of that solution). key.txt (the key in full:
// a digest collision is detected, not trusted), solution.csv (the collocation solution, SI units,
// bit-exact when read back) and entry.json (the solve's status, iterations and time, and the
// digests of key.txt and solution.csv). An entry is written to a temporary folder and renamed into
// place; one whose files are missing, unreadable or do not match their digests is reported and
// solved again, never used.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/optimal_control/ocp_problem.h"
#include "studies/gait/gait_scenario.h"

namespace dhsim::studies {

/// A strength scale for a gait of the library: a residual capacity (fraction of fresh strength)
/// rounded down to a multiple of `step`, within [step, 1], and to 1e-9 (0.85, not
/// 0.8500000000000001), so that the same strengths recur (after rests, on the next march, in the
/// next run) and their gaits are reused.
double quantizedStrengthScale(double capacity, double step);

/// A gait from the library.
struct LibraryGait {
  engine::OcpSolution solution;  ///< as the solve returned it (wall_s: of that solve)
  bool cache_hit = false;
  /// Solved from a neighbouring gait instead of the built-in guess (a stored gait: when it was
  /// solved).
  bool warm_started = false;
  /// Why a stored entry was not used ("" when none was found or it was used).
  std::string rejected_entry;
};

class GaitLibrary {
 public:
  /// Keeps entries in `folder` (created when needed); an empty folder keeps them in memory only.
  explicit GaitLibrary(std::string folder);

  /// The gait of `sc`: the stored one when the library holds a sound entry for its key; else
  /// solved — from `warm_start` (a solution of the same model and DOFs at a neighbouring condition,
  /// its forward motion rescaled to the new speed, with the scenario's own options: the small
  /// barrier of warmStartOptions, made for a start at a simpler problem's solution, took the hot
  /// march's first fatigued gait (strength 0.85/0.95/0.90) past 1,500 iterations where the plain
  /// options solved it in 1.3 s) when given, from the
  /// scenario's own guess otherwise or when the neighbour's start failed in any way (Ipopt's
  /// infeasibility verdict included: only the built-in guess's verdict stands) — and stored when
  /// the solve succeeded. `on_stage` is told what
  /// is solved ("gait", "arms-held guess", ...). A failed solve is returned (success false) and not
  /// stored. Throws ScenarioError for a scenario buildGait refuses.
  LibraryGait gait(const GaitScenario& sc, const engine::OcpSolution* warm_start = nullptr,
                   const std::function<void(const std::string& stage)>& on_stage = {});

  /// The stored solution of `sc` solved from `warm_start` (as gait() was given it), or none;
  /// `problem` (when given) is told why a stored entry cannot be used ("" when there is none or
  /// it is sound). Does not count as a hit.
  std::optional<engine::OcpSolution> stored(const GaitScenario& sc,
                                            const engine::OcpSolution* warm_start = nullptr,
                                            std::string* problem = nullptr) const;

  const std::string& folder() const { return folder_; }
  int hits() const { return hits_; }
  int solves() const { return solves_; }

  /// $XDG_CACHE_HOME/dhsim/gaits, else $HOME/.cache/dhsim/gaits, else "" (memory only).
  static std::string defaultFolder();

 private:
  std::string folder_;
  int hits_ = 0;
  int solves_ = 0;
};

}  // namespace dhsim::studies
