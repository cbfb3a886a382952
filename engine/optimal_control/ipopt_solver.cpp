#include "engine/optimal_control/ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <IpoptConfig.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dhsim::engine {
namespace {

/// Ipopt's "infinite" bound.
constexpr double kIpoptInfinity = 1e19;

double toIpoptBound(double v) {
  return std::clamp(v, -kIpoptInfinity, kIpoptInfinity);
}

std::string statusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    default:
      return "Internal_Error";
  }
}

/// Ipopt's view of an NlpProblem.
class TnlpAdapter : public Ipopt::TNLP {
 public:
  TnlpAdapter(NlpProblem& problem, const IpoptOptions& options, IpoptResult& result)
      : problem_(problem), options_(options), result_(result) {
    n_ = problem.numVariables();
    m_ = problem.numConstraints();
    problem.jacobianPattern(rows_, cols_);
    checkPattern(rows_, cols_, m_, "Jacobian");
    exact_hessian_ = problem.hasHessian() && !options.limited_memory_hessian;
    if (exact_hessian_) {
      problem.hessianPattern(hess_rows_, hess_cols_);
      checkPattern(hess_rows_, hess_cols_, n_, "Hessian");
      for (size_t k = 0; k < hess_rows_.size(); ++k) {
        if (hess_rows_[k] < hess_cols_[k])
          throw std::invalid_argument("NlpProblem: Hessian pattern entry " + std::to_string(k) +
                                      " lies above the diagonal");
      }
    }
    xl_.resize(n_);
    xu_.resize(n_);
    gl_.resize(m_);
    gu_.resize(m_);
    problem.bounds(xl_, xu_, gl_, gu_);
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = n_;
    m = m_;
    nnz_jac = static_cast<Ipopt::Index>(rows_.size());
    nnz_h = static_cast<Ipopt::Index>(hess_rows_.size());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (int i = 0; i < n_; ++i) {
      x_l[i] = toIpoptBound(xl_[i]);
      x_u[i] = toIpoptBound(xu_[i]);
    }
    for (int j = 0; j < m_; ++j) {
      g_l[j] = toIpoptBound(gl_[j]);
      g_u[j] = toIpoptBound(gu_[j]);
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) {
      Eigen::VectorXd guess(n_);
      problem_.initialGuess(guess);
      std::copy(guess.data(), guess.data() + n_, x);
    }
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    return evaluated(
        "NlpProblem::objective", &f, 1, [&] { f = problem_.objective(x); },
        [](int) { return std::string("f"); });
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    return evaluated(
        "NlpProblem::objectiveGradient", grad, n_, [&] { problem_.objectiveGradient(x, grad); },
        [this](int i) { return "the derivative by " + problem_.variableName(i); });
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    return evaluated(
        "NlpProblem::constraints", g, m_, [&] { problem_.constraints(x, g); },
        [this](int j) { return problem_.constraintName(j); });
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(rows_.begin(), rows_.end(), i_row);
      std::copy(cols_.begin(), cols_.end(), j_col);
      return true;
    }
    return evaluated(
        "NlpProblem::jacobianValues", values, static_cast<int>(rows_.size()),
        [&] { problem_.jacobianValues(x, values); },
        [this](int k) {
          return "d " + problem_.constraintName(rows_[k]) + " / d " +
                 problem_.variableName(cols_[k]);
        });
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* i_row,
              Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(hess_rows_.begin(), hess_rows_.end(), i_row);
      std::copy(hess_cols_.begin(), hess_cols_.end(), j_col);
      return true;
    }
    return evaluated(
        "NlpProblem::hessianValues", values, static_cast<int>(hess_rows_.size()),
        [&] { problem_.hessianValues(x, obj_factor, lambda, values); },
        [this](int k) {
          return "the second derivative by " + problem_.variableName(hess_rows_[k]) + " and " +
                 problem_.variableName(hess_cols_[k]);
        });
  }

  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index,
                              Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index,
                              Ipopt::Number* g_scaling) override {
    double f = 1.0;
    Eigen::VectorXd sx(n_), sg(m_);
    use_x_scaling = use_g_scaling = problem_.scaling(f, sx, sg);
    obj_scaling = f;
    if (use_x_scaling) {
      std::copy(sx.data(), sx.data() + n_, x_scaling);
      std::copy(sg.data(), sg.data() + m_, g_scaling);
    }
    return true;
  }

  bool usesProblemHessian() const { return exact_hessian_; }
  bool wallTimeExceeded() const { return wall_time_exceeded_; }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter,
                             Ipopt::Number obj_value, Ipopt::Number inf_pr, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities* quantities) override {
    result_.iterations = iter;
    // The optimality error of the original problem (not of the restoration phase's), at each
    // iterate: at the end, that of the last one. (In finalize_solution Ipopt's quantities are not
    // valid after every kind of stop.)
    if (mode == Ipopt::RegularMode && quantities != nullptr)
      result_.optimality_error = quantities->curr_nlp_error();
    if (!result_.callback_error.empty()) return false;
    if (options_.max_wall_s > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() >
            options_.max_wall_s) {
      wall_time_exceeded_ = true;
      return false;
    }
    return !options_.progress || options_.progress(iter, obj_value, inf_pr);
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result_.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    result_.constraint_multipliers = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    result_.objective = obj_value;
    double violation = 0.0;
    for (int j = 0; j < m; ++j) violation = std::max({violation, gl_[j] - g[j], g[j] - gu_[j]});
    result_.constraint_violation = violation;
  }

 private:
  /// Runs `evaluate`, which fills the `count` entries of `values`. An exception it throws, or its
  /// first non-finite entry (named by `describe(index)`), is kept in the result, and false is
  /// returned: Ipopt then backs off from the point (a non-finite value) or stops (an exception).
  template <class Evaluate, class Describe>
  bool evaluated(const char* name, const double* values, int count, const Evaluate& evaluate,
                 const Describe& describe) {
    try {
      evaluate();
    } catch (const std::exception& e) {
      if (result_.callback_error.empty())
        result_.callback_error = std::string(name) + " threw: " + e.what();
      return false;
    }
    for (int k = 0; k < count; ++k) {
      if (std::isfinite(values[k])) continue;
      if (result_.invalid_number.empty()) {
        result_.invalid_number =
            std::string(name) + " returned " + (std::isnan(values[k]) ? "nan" : "an infinity") +
            " for " + describe(k) + " at iteration " + std::to_string(result_.iterations);
      }
      return false;
    }
    return true;
  }

  void checkPattern(const std::vector<int>& rows, const std::vector<int>& cols, int num_rows,
                    const char* what) const {
    if (rows.size() != cols.size())
      throw std::invalid_argument(std::string("NlpProblem: ") + what + " pattern sizes differ");
    for (size_t k = 0; k < rows.size(); ++k) {
      if (rows[k] < 0 || rows[k] >= num_rows || cols[k] < 0 || cols[k] >= n_) {
        throw std::invalid_argument(std::string("NlpProblem: ") + what + " pattern entry " +
                                    std::to_string(k) + " outside the " + std::to_string(num_rows) +
                                    " x " + std::to_string(n_) + " matrix");
      }
    }
  }

  NlpProblem& problem_;
  const IpoptOptions& options_;
  IpoptResult& result_;
  int n_ = 0, m_ = 0;
  bool exact_hessian_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool wall_time_exceeded_ = false;
  std::vector<int> rows_, cols_, hess_rows_, hess_cols_;
  Eigen::VectorXd xl_, xu_, gl_, gu_;
};

}  // namespace

std::string ipoptVersion() { return IPOPT_VERSION; }

bool isInfeasibleStatus(const std::string& status) {
  return status == "Infeasible_Problem_Detected";
}

IpoptResult solveWithIpopt(NlpProblem& problem, const IpoptOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  IpoptResult result;
  Ipopt::SmartPtr<TnlpAdapter> adapter = new TnlpAdapter(problem, o, result);
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = Ipopt::GetRawPtr(adapter);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", o.print_level);
  app->Options()->SetStringValue("sb", "yes");          // no banner
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {  // "": never read ./ipopt.opt
    throw std::runtime_error("solveWithIpopt: Ipopt failed to initialize");
  }
  auto set = [&](const std::string& name, const std::string& value) {
    bool ok = false;
    char* end = nullptr;
    const long as_int = std::strtol(value.c_str(), &end, 10);
    if (end && *end == '\0' && !value.empty()) {
      ok = app->Options()->SetIntegerValue(name, static_cast<Ipopt::Index>(as_int)) ||
           app->Options()->SetNumericValue(name, static_cast<double>(as_int));
    } else {
      const double as_num = std::strtod(value.c_str(), &end);
      ok = (end && *end == '\0' && !value.empty()) ? app->Options()->SetNumericValue(name, as_num)
                                                   : app->Options()->SetStringValue(name, value);
    }
    if (!ok)
      throw std::invalid_argument("Ipopt option " + name + " = '" + value + "' is not valid");
  };
  set("linear_solver", "mumps");
  set("max_iter", std::to_string(o.max_iterations));
  app->Options()->SetNumericValue("tol", o.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", o.constraint_tolerance);
  if (adapter->usesProblemHessian()) {
    set("hessian_approximation", "exact");
  } else {
    set("hessian_approximation", "limited-memory");
    set("limited_memory_max_history", std::to_string(o.limited_memory_history));
  }
  {
    double f = 1.0;
    Eigen::VectorXd sx(problem.numVariables()), sg(problem.numConstraints());
    if (problem.scaling(f, sx, sg)) set("nlp_scaling_method", "user-scaling");
  }
  set("mumps_mem_percent", std::to_string(o.mumps_mem_percent));
  set("mumps_pivot_order", std::to_string(o.mumps_pivot_order));
  for (const auto& [name, value] : o.extra) set(name, value);

  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  // Ipopt 3.11 limits CPU time only (which counts every worker thread); the wall clock is checked
  // at each iteration instead.
  result.status = adapter->wallTimeExceeded() ? "Maximum_WallTime_Exceeded" : statusName(status);
  result.success =
      (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) &&
      result.callback_error.empty();
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
    result.iterations = stats->IterationCount();
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace dhsim::engine
