#pragma once
// The Ipopt adapter: the only place dhsim touches Ipopt's C++ interface (no Ipopt type leaves
// ipopt_solver.cpp). MUMPS; the problem's own Hessian of the Lagrangian when it supplies one, else
// the limited-memory quasi-Newton approximation; an `ipopt.opt` file in the working directory is
// ignored, so runs do not depend on where they start.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <map>
#include <string>

#include "engine/optimal_control/nlp_problem.h"

namespace dhsim::engine {

struct IpoptOptions {
  int max_iterations = 3000;
  double tolerance = 1e-8;             ///< Ipopt tol
  double constraint_tolerance = 1e-8;  ///< Ipopt constr_viol_tol
  /// Wall-clock limit of the solve, checked at every iteration (status
  /// "Maximum_WallTime_Exceeded"); 0: none.
  double max_wall_s = 0.0;
  int print_level = 0;  ///< Ipopt's own output (0: silent)
  /// Approximate the Hessian by limited-memory quasi-Newton updates even when the problem supplies
  /// its own (always so when it does not).
  bool limited_memory_hessian = false;
  /// Pairs kept by the limited-memory Hessian. Measured both ways: on the small two-link-arm
  /// collocation tests 50 pairs cut the iterations 3-6 fold (178 -> 31), on the 30-DOF lever pull
  /// and on posture prediction they cost more than they save (lever, 6 intervals: 441 iterations
  /// and 124 s against 251 and 26 s; seated posture: 118 iterations at 7.8 ms against 80 at
  /// 1.9 ms), so the default stays Ipopt's 6.
  int limited_memory_history = 6;
  /// MUMPS workspace beyond its estimate, % (Ipopt's default 1000 allocates and zero-fills ten
  /// times the estimate at every factorization; Ipopt enlarges it and refactors when MUMPS runs
  /// short). Measured on the 30-DOF, 101-point collocation KKT: 0.45 -> 0.32 s per iteration.
  int mumps_mem_percent = 30;
  /// MUMPS fill-reducing ordering (ICNTL(7)): 3 = SCOTCH, on one thread
  /// (reproducible_linear_algebra.h). Debian's MUMPS has no METIS (5 falls back to SCOTCH).
  /// Measured on the lever pull's first 40 iterations (30 DOFs, 20 Hermite–Simpson intervals,
  /// exact Hessian): PORD (4) 8.4 s, SCOTCH 11.0 s, AMF (2) 16.6 s, AMD (0) 25.6 s. PORD is not
  /// used: on the posture problem (a small dense Hessian) it stops the process ("no valid number
  /// of stages in multisector").
  int mumps_pivot_order = 3;
  /// Further Ipopt options by name (numbers, integers or strings as text), e.g.
  /// {"mu_strategy", "adaptive"}.
  std::map<std::string, std::string> extra;
  /// Called every iteration with (iteration, objective, primal infeasibility); return false to
  /// stop.
  std::function<bool(int, double, double)> progress;
};

struct IpoptResult {
  /// Solved to tolerance ("Solve_Succeeded"; also "Solved_To_Acceptable_Level", which a problem
  /// gets only when its options set an acceptable level).
  bool success = false;
  std::string status;  ///< Ipopt's status, e.g. "Solve_Succeeded", "Infeasible_Problem_Detected"
  int iterations = 0;
  double objective = 0.0;
  double constraint_violation = 0.0;  ///< max |g - clamp(g, g_L, g_U)| at x, the problem's units
  /// Ipopt's optimality error on the scaled problem (the largest of its scaled dual
  /// infeasibility, constraint violation and complementarity: what `tol` bounds) at the last
  /// iterate outside the restoration phase; NaN when the solve stopped before a first iterate.
  double optimality_error = std::numeric_limits<double>::quiet_NaN();
  double wall_s = 0.0;
  Eigen::VectorXd x;  ///< the last iterate (check `success`)
  Eigen::VectorXd constraint_multipliers;
  /// The first non-finite number a callback of the problem returned, named at its source (e.g.
  /// "NlpProblem::constraints returned nan for constraint 12 at iteration 3"); empty if none.
  /// Ipopt backs off from such a point; the solve fails only if it cannot.
  std::string invalid_number;
  /// An exception a callback threw (the solve then stops), with its message; empty if none.
  std::string callback_error;
};

/// Whether an Ipopt status is its local-infeasibility verdict ("Infeasible_Problem_Detected": the
/// iterates converged to a point that minimizes the constraint violation without meeting it), as
/// opposed to a solve cut short or failed numerically ("Restoration_Failed" included: the
/// restoration phase could not make progress, which says nothing about feasibility).
bool isInfeasibleStatus(const std::string& status);

/// The version of the Ipopt dhsim was built with ("3.11.9").
std::string ipoptVersion();

/// Solves `problem`. Never throws for a failed solve: it says so in the result (a non-finite
/// number or an exception from a callback included: see invalid_number, callback_error). Throws
/// std::invalid_argument for an unknown option or inconsistent problem dimensions.
IpoptResult solveWithIpopt(NlpProblem& problem, const IpoptOptions& options = {});

}  // namespace dhsim::engine
