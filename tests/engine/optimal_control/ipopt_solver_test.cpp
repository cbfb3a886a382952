// The Ipopt adapter on problems with known answers.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "engine/optimal_control/ipopt_solver.h"

namespace dhsim::engine {
namespace {

/// Hock & Schittkowski problem 71: min x1 x4 (x1 + x2 + x3) + x3 s.t. x1 x2 x3 x4 >= 25,
/// x1^2 + x2^2 + x3^2 + x4^2 = 40, 1 <= x <= 5; from (1, 5, 5, 1). Known optimum
/// f* = 17.0140173 at (1, 4.7429996, 3.8211500, 1.3794083).
class Hs071 : public NlpProblem {
 public:
  explicit Hs071(double sum_of_squares = 40.0) : sum_of_squares_(sum_of_squares) {}
  int numVariables() const override { return 4; }
  int numConstraints() const override { return 2; }
  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override {
    xl.setConstant(1.0);
    xu.setConstant(5.0);
    gl << 25.0, sum_of_squares_;
    gu << INFINITY, sum_of_squares_;
  }
  void initialGuess(Eigen::VectorXd& x) const override { x << 1.0, 5.0, 5.0, 1.0; }
  double objective(const double* x) override { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; }
  void objectiveGradient(const double* x, double* g) override {
    g[0] = x[3] * (2 * x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1.0;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
  }
  void constraints(const double* x, double* g) override {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  }
  void jacobianPattern(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = {0, 0, 0, 0, 1, 1, 1, 1};
    cols = {0, 1, 2, 3, 0, 1, 2, 3};
  }
  void jacobianValues(const double* x, double* v) override {
    v[0] = x[1] * x[2] * x[3];
    v[1] = x[0] * x[2] * x[3];
    v[2] = x[0] * x[1] * x[3];
    v[3] = x[0] * x[1] * x[2];
    for (int i = 0; i < 4; ++i) v[4 + i] = 2 * x[i];
  }

 private:
  double sum_of_squares_;
};

TEST(IpoptSolver, SolvesHs071ToItsKnownOptimum) {
  Hs071 problem;
  const IpoptResult r = solveWithIpopt(problem);
  ASSERT_TRUE(r.success) << r.status;
  EXPECT_EQ(r.status, "Solve_Succeeded");
  EXPECT_NEAR(r.objective, 17.0140173, 1e-6);
  const double expected[] = {1.0, 4.7429996, 3.8211500, 1.3794083};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], expected[i], 1e-5) << i;
  // Ipopt relaxes bounds by bound_relax_factor (1e-8 relative): g >= 25 holds to 25 x 1e-8.
  EXPECT_LT(r.constraint_violation, 25 * 1.01e-8);
  EXPECT_GT(r.iterations, 3);
  EXPECT_EQ(r.constraint_multipliers.size(), 2);
  // Without the relaxation (an option passed through by name) the bounds hold to tolerance.
  IpoptOptions exact;
  exact.extra = {{"bound_relax_factor", "0"}};
  const IpoptResult e = solveWithIpopt(problem, exact);
  ASSERT_TRUE(e.success) << e.status;
  EXPECT_LT(e.constraint_violation, 1e-8);
}

TEST(IpoptSolver, InfeasibleProblemIsReportedAsFailed) {
  Hs071 problem(200.0);  // x^2 sums to at most 100 inside the bounds
  const IpoptResult r = solveWithIpopt(problem);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.status, "Solve_Succeeded");
  EXPECT_GT(r.constraint_violation, 1.0);
}

// Only Ipopt's local-infeasibility verdict counts as infeasible: a restoration phase that fails, a
// limit or numerical trouble says nothing about the problem. Ipopt gives the verdict on a problem
// that is infeasible.
TEST(IpoptSolver, OnlyTheLocalInfeasibilityVerdictCountsAsInfeasible) {
  for (const char* status : {"Restoration_Failed", "Maximum_Iterations_Exceeded",
                             "Maximum_WallTime_Exceeded", "Error_In_Step_Computation",
                             "Search_Direction_Becomes_Too_Small", "Invalid_Number_Detected"})
    EXPECT_FALSE(isInfeasibleStatus(status)) << status;
  Hs071 problem(200.0);
  const IpoptResult verdict = solveWithIpopt(problem);
  EXPECT_EQ(verdict.status, "Infeasible_Problem_Detected");
  EXPECT_TRUE(isInfeasibleStatus(verdict.status));
  EXPECT_GT(verdict.optimality_error, 0.0);
  Hs071 feasible;
  const IpoptResult solved = solveWithIpopt(feasible);
  ASSERT_TRUE(solved.success);
  EXPECT_LE(solved.optimality_error, IpoptOptions{}.tolerance);
}

TEST(IpoptSolver, IgnoresAnIpoptOptFileInTheWorkingDirectory) {
  const auto dir = std::filesystem::temp_directory_path() / "dhsim_ipopt_opt";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 1\n";
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  Hs071 problem;
  const IpoptResult r = solveWithIpopt(problem);
  std::filesystem::current_path(cwd);
  EXPECT_TRUE(r.success) << r.status;
}

TEST(IpoptSolver, ProgressCallbackSeesEveryIterationAndCanStop) {
  Hs071 problem;
  IpoptOptions o;
  int calls = 0;
  o.progress = [&](int, double, double) { return ++calls < 3; };
  const IpoptResult r = solveWithIpopt(problem, o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, "User_Requested_Stop");
  EXPECT_EQ(calls, 3);
  IpoptOptions few;
  few.max_iterations = 2;
  EXPECT_EQ(solveWithIpopt(problem, few).status, "Maximum_Iterations_Exceeded");
  IpoptOptions bad;
  bad.extra = {{"no_such_option", "1"}};
  EXPECT_THROW(solveWithIpopt(problem, bad), std::invalid_argument);
}

/// HS071 whose second constraint turns to NaN (or throws) from its evaluation number `first_bad`
/// (0: the first) on, or at that evaluation only: a model that breaks part-way through a solve.
class BrokenHs071 : public Hs071 {
 public:
  enum class Fault { Nan, Throw };
  BrokenHs071(Fault fault, int first_bad, bool once = false)
      : fault_(fault), first_bad_(first_bad), once_(once) {}
  void constraints(const double* x, double* g) override {
    Hs071::constraints(x, g);
    const int evaluation = evaluations_++;
    if (evaluation < first_bad_ || (once_ && evaluation > first_bad_)) return;
    if (fault_ == Fault::Throw) throw std::runtime_error("the model diverged");
    g[1] = std::nan("");
  }
  std::string constraintName(int j) const override {
    return j == 1 ? "the sum of squares" : "the product";
  }

 private:
  Fault fault_;
  int first_bad_;
  bool once_;
  int evaluations_ = 0;
};

TEST(IpoptSolver, ANanFromACallbackIsCaughtAndNamedAtItsSource) {
  // The solve cannot start and says where the NaN came from.
  BrokenHs071 always(BrokenHs071::Fault::Nan, 0);
  const IpoptResult r = solveWithIpopt(always);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.invalid_number,
            "NlpProblem::constraints returned nan for the sum of squares at iteration 0");
}

TEST(IpoptSolver, IpoptBacksOffFromAPointWhereACallbackReturnedNan) {
  // One NaN part-way: Ipopt shortens the step and still converges to HS071's solution; the NaN is
  // recorded with its iteration.
  BrokenHs071 once(BrokenHs071::Fault::Nan, 4, true);
  const IpoptResult r = solveWithIpopt(once);
  ASSERT_TRUE(r.success) << r.status;
  EXPECT_NEAR(r.objective, 17.0140173, 1e-6);
  EXPECT_EQ(r.invalid_number.rfind("NlpProblem::constraints returned nan for the sum of squares "
                                   "at iteration ",
                                   0),
            0u)
      << r.invalid_number;
  EXPECT_EQ(r.invalid_number.find("at iteration 0"), std::string::npos) << r.invalid_number;
}

TEST(IpoptSolver, AnExceptionFromACallbackStopsTheSolveWithItsMessage) {
  for (int first_bad : {0, 4}) {
    // At the start, and part-way through a solve that would otherwise recover from one bad point.
    BrokenHs071 problem(BrokenHs071::Fault::Throw, first_bad, true);
    IpoptResult r;
    EXPECT_NO_THROW(r = solveWithIpopt(problem));
    EXPECT_FALSE(r.success) << first_bad;
    EXPECT_EQ(r.callback_error, "NlpProblem::constraints threw: the model diverged");
    if (first_bad > 0) {
      EXPECT_EQ(r.status, "User_Requested_Stop");
      EXPECT_GT(r.iterations, 0);
    }
  }
}

/// HS071 whose constraints take 50 ms of wall-clock time and no CPU time: a model waiting on
/// another thread or process.
class SlowHs071 : public Hs071 {
 public:
  void constraints(const double* x, double* g) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    Hs071::constraints(x, g);
  }
};

TEST(IpoptSolver, TheTimeLimitIsWallClockTime) {
  SlowHs071 problem;
  IpoptOptions o;
  o.max_wall_s = 0.2;
  const IpoptResult r = solveWithIpopt(problem, o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, "Maximum_WallTime_Exceeded");
  EXPECT_LT(r.wall_s, 0.6);  // stopped at the first iteration past the limit
  // Without the limit the same solve succeeds, later.
  const IpoptResult full = solveWithIpopt(problem);
  EXPECT_TRUE(full.success) << full.status;
  EXPECT_GT(full.wall_s, 0.2);
}

}  // namespace
}  // namespace dhsim::engine
