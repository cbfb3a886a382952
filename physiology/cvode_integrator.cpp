#include "physiology/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

static_assert(std::is_same_v<sunrealtype, double>,
              "dhsim needs SUNDIALS built in double precision");

namespace dhsim::physiology {

OdeSystem::~OdeSystem() = default;

namespace {

constexpr const char* kClass = "CvodeIntegrator";

std::string cvodeFlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string result = name != nullptr ? name : "unknown CVODE flag";
  std::free(name);
  return result;
}

/// Throws std::runtime_error "CvodeIntegrator::<method>: <parts...>".
template <class... Parts>
[[noreturn]] void throwError(const char* method, const Parts&... parts) {
  std::ostringstream what;
  what << kClass << "::" << method << ": ";
  (what << ... << parts);
  throw std::runtime_error(what.str());
}

}  // namespace

struct __attribute__((visibility("hidden"))) CvodeIntegrator::Impl {
  Impl(OdeSystem& system, const CvodeOptions& options) : system_(system), options_(options) {}
  ~Impl() { release(); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void release() {
    if (cvode_memory_ != nullptr) CVodeFree(&cvode_memory_);
    if (nonlinear_solver_ != nullptr) SUNNonlinSolFree(nonlinear_solver_);
    if (linear_solver_ != nullptr) SUNLinSolFree(linear_solver_);
    if (jacobian_ != nullptr) SUNMatDestroy(jacobian_);
    if (y_ != nullptr) N_VDestroy(y_);
    if (context_ != nullptr) SUNContext_Free(&context_);
    cvode_memory_ = nullptr;
    nonlinear_solver_ = nullptr;
    linear_solver_ = nullptr;
    jacobian_ = nullptr;
    y_ = nullptr;
    context_ = nullptr;
    size_ = 0;
    num_events_ = 0;
    initialized_ = false;
  }

  /// Throws naming `method`, the CVODE `call`, its flag and CVODE's own message when flag < 0.
  void check(int flag, const char* method, const char* call) const {
    if (flag >= 0) return;
    throwError(method, call, " failed with ", cvodeFlagName(flag), " (", flag, ")",
               cvode_message_.empty() ? "" : ": ", cvode_message_);
  }

  /// Builds the CVODE memory, vector and solvers for `size` states and `num_events` event
  /// functions, starting from state_ at t0_s.
  void create(int size, int num_events, double t0_s) {
    const char* method = "initialize";
    release();
    if (SUNContext_Create(nullptr, &context_) != 0 || context_ == nullptr) {
      throwError(method, "SUNContext_Create failed");
    }
    y_ = N_VMake_Serial(size, state_.data(), context_);
    if (y_ == nullptr) throwError(method, "N_VMake_Serial failed");
    cvode_memory_ = CVodeCreate(options_.stiff ? CV_BDF : CV_ADAMS, context_);
    if (cvode_memory_ == nullptr) throwError(method, "CVodeCreate failed");
    check(CVodeSetErrHandlerFn(cvode_memory_, &Impl::onCvodeError, this), method,
          "CVodeSetErrHandlerFn");
    check(CVodeInit(cvode_memory_, &Impl::rhs, t0_s, y_), method, "CVodeInit");
    check(CVodeSetUserData(cvode_memory_, this), method, "CVodeSetUserData");
    check(
        CVodeSStolerances(cvode_memory_, options_.relative_tolerance, options_.absolute_tolerance),
        method, "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(cvode_memory_, options_.max_steps), method, "CVodeSetMaxNumSteps");
    if (options_.max_step_s > 0.0) {
      check(CVodeSetMaxStep(cvode_memory_, options_.max_step_s), method, "CVodeSetMaxStep");
    }
    if (options_.stiff) {
      jacobian_ = SUNDenseMatrix(size, size, context_);
      if (jacobian_ == nullptr) throwError(method, "SUNDenseMatrix failed");
      linear_solver_ = SUNLinSol_Dense(y_, jacobian_, context_);
      if (linear_solver_ == nullptr) throwError(method, "SUNLinSol_Dense failed");
      check(CVodeSetLinearSolver(cvode_memory_, linear_solver_, jacobian_), method,
            "CVodeSetLinearSolver");
    } else {
      nonlinear_solver_ = SUNNonlinSol_FixedPoint(y_, 0, context_);
      if (nonlinear_solver_ == nullptr) throwError(method, "SUNNonlinSol_FixedPoint failed");
      check(CVodeSetNonlinearSolver(cvode_memory_, nonlinear_solver_), method,
            "CVodeSetNonlinearSolver");
    }
    if (num_events > 0) {
      check(CVodeRootInit(cvode_memory_, num_events, &Impl::roots), method, "CVodeRootInit");
    }
    roots_found_ = std::vector<int>(static_cast<std::size_t>(num_events), 0);
    size_ = size;
    num_events_ = num_events;
  }

  void clearCallbackRecord() {
    callback_error_ = nullptr;
    cvode_message_.clear();
    non_finite_index_ = -1;
  }

  static int rhs(sunrealtype t_s, N_Vector y, N_Vector ydot, void* user_data) {
    auto& impl = *static_cast<Impl*>(user_data);
    ++impl.rhs_evaluations_;
    double* ydot_data = N_VGetArrayPointer(ydot);
    try {
      impl.system_.derivatives(t_s, N_VGetArrayPointer(y), ydot_data);
    } catch (...) {
      impl.callback_error_ = std::current_exception();
      return -1;
    }
    for (int i = 0; i < impl.size_; ++i) {
      if (!std::isfinite(ydot_data[i])) {
        impl.non_finite_index_ = i;
        impl.non_finite_t_s_ = t_s;
        return 1;  // recoverable: CVODE retries with a smaller step
      }
    }
    return 0;
  }

  static int roots(sunrealtype t_s, N_Vector y, sunrealtype* g, void* user_data) {
    auto& impl = *static_cast<Impl*>(user_data);
    try {
      impl.system_.eventFunctions(t_s, N_VGetArrayPointer(y), g);
    } catch (...) {
      impl.callback_error_ = std::current_exception();
      return -1;
    }
    return 0;
  }

  static void onCvodeError(int error_code, const char* module, const char* function, char* message,
                           void* user_data) {
    if (error_code == CV_WARNING) {
      std::fprintf(stderr, "%s: %s warning in %s: %s\n", kClass, module, function, message);
      return;
    }
    try {
      static_cast<Impl*>(user_data)->cvode_message_ = std::string(function) + ": " + message;
    } catch (...) {
    }
  }

  OdeSystem& system_;
  CvodeOptions options_;
  SUNContext context_ = nullptr;
  void* cvode_memory_ = nullptr;
  /// Wraps state_'s storage, so CVODE writes its output straight into state_.
  N_Vector y_ = nullptr;
  SUNMatrix jacobian_ = nullptr;
  SUNLinearSolver linear_solver_ = nullptr;
  SUNNonlinearSolver nonlinear_solver_ = nullptr;
  int size_ = 0;
  int num_events_ = 0;
  bool initialized_ = false;
  double t_s_ = 0.0;
  std::vector<double> state_;
  std::vector<int> roots_found_;
  long rhs_evaluations_ = 0;
  std::exception_ptr callback_error_;
  std::string cvode_message_;
  int non_finite_index_ = -1;
  double non_finite_t_s_ = 0.0;
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, CvodeOptions options) {
  const char* method = "CvodeIntegrator";
  auto requireTolerance = [&](double value, const char* field) {
    if (!std::isfinite(value) || value < 0.0) {
      throwError(method, "options.", field, " must be finite and >= 0, got ", value);
    }
  };
  requireTolerance(options.relative_tolerance, "relative_tolerance");
  requireTolerance(options.absolute_tolerance, "absolute_tolerance");
  if (options.relative_tolerance == 0.0 && options.absolute_tolerance == 0.0) {
    throwError(method, "options.relative_tolerance and options.absolute_tolerance are both 0");
  }
  if (!std::isfinite(options.max_step_s) || options.max_step_s < 0.0) {
    throwError(method, "options.max_step_s must be finite and >= 0 (0 = unlimited), got ",
               options.max_step_s);
  }
  if (options.max_steps < 1) {
    throwError(method, "options.max_steps must be >= 1, got ", options.max_steps);
  }
  impl_ = std::make_unique<Impl>(system, options);
}

CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

void CvodeIntegrator::initialize(double t0_s, const std::vector<double>& y0) {
  const char* method = "initialize";
  if (!impl_) throwError(method, "called on a moved-from integrator");
  Impl& impl = *impl_;
  impl.initialized_ = false;
  const int size = impl.system_.size();
  const int num_events = impl.system_.numEventFunctions();
  if (size < 1) throwError(method, "OdeSystem::size() must be >= 1, got ", size);
  if (num_events < 0) {
    throwError(method, "OdeSystem::numEventFunctions() must be >= 0, got ", num_events);
  }
  if (y0.size() != static_cast<std::size_t>(size)) {
    throwError(method, "y0 has size ", y0.size(), " but OdeSystem::size() is ", size);
  }
  if (!std::isfinite(t0_s)) throwError(method, "t0_s = ", t0_s, " s is not finite");
  for (std::size_t i = 0; i < y0.size(); ++i) {
    if (!std::isfinite(y0[i])) throwError(method, "y0[", i, "] is not finite (", y0[i], ")");
  }

  impl.clearCallbackRecord();
  if (impl.cvode_memory_ != nullptr && impl.size_ == size && impl.num_events_ == num_events) {
    std::copy(y0.begin(), y0.end(), impl.state_.begin());
    impl.check(CVodeReInit(impl.cvode_memory_, t0_s, impl.y_), method, "CVodeReInit");
  } else {
    impl.state_ = y0;
    impl.create(size, num_events, t0_s);
  }
  impl.t_s_ = t0_s;
  impl.rhs_evaluations_ = 0;
  impl.initialized_ = true;
}

IntegrationResult CvodeIntegrator::advanceTo(double t_s) {
  return advanceTo(t_s, t_s);
}

IntegrationResult CvodeIntegrator::advanceTo(double t_s, double stop_s) {
  const char* method = "advanceTo";
  if (!impl_ || !impl_->initialized_) throwError(method, "called before initialize()");
  Impl& impl = *impl_;
  if (!std::isfinite(t_s) || t_s < impl.t_s_) {
    throwError(method, "t_s = ", t_s, " s must be finite and >= time() = ", impl.t_s_, " s");
  }
  if (!std::isfinite(stop_s) || stop_s < t_s) {
    throwError(method, "stop_s = ", stop_s, " s must be finite and >= t_s = ", t_s, " s");
  }
  IntegrationResult result;
  result.t_s = impl.t_s_;
  if (t_s == impl.t_s_) return result;

  impl.clearCallbackRecord();
  sunrealtype t_internal_s = impl.t_s_;
  impl.check(CVodeGetCurrentTime(impl.cvode_memory_, &t_internal_s), method, "CVodeGetCurrentTime");
  // After an event CVODE may already hold a step beyond the event; a target inside that step is
  // interpolated, and a stop time behind the internal time would be rejected.
  if (t_s > t_internal_s) {
    impl.check(CVodeSetStopTime(impl.cvode_memory_, stop_s), method, "CVodeSetStopTime");
  }

  sunrealtype t_reached_s = impl.t_s_;
  const int flag = CVode(impl.cvode_memory_, t_s, impl.y_, &t_reached_s, CV_NORMAL);
  impl.t_s_ = t_reached_s;
  if (impl.callback_error_) std::rethrow_exception(impl.callback_error_);
  if (flag < 0) {
    std::ostringstream cause;
    if (!impl.cvode_message_.empty()) cause << ": " << impl.cvode_message_;
    if (impl.non_finite_index_ >= 0) {
      const std::string name = impl.system_.stateName(impl.non_finite_index_);
      cause << " (OdeSystem::derivatives returned a non-finite ydot[" << impl.non_finite_index_
            << "]" << (name.empty() ? "" : " (" + name + ")") << " at t = " << impl.non_finite_t_s_
            << " s)";
    }
    throwError(method, "CVode failed with ", cvodeFlagName(flag), " (", flag,
               ") at t = ", t_reached_s, " s on the way to ", t_s, " s", cause.str());
  }

  if (flag == CV_ROOT_RETURN) {
    impl.check(CVodeGetRootInfo(impl.cvode_memory_, impl.roots_found_.data()), method,
               "CVodeGetRootInfo");
    result.event = true;
    for (int i = 0; i < impl.num_events_; ++i) {
      if (impl.roots_found_[static_cast<std::size_t>(i)] != 0) {
        result.event_index = i;
        break;
      }
    }
    result.t_s = t_reached_s;
  } else {
    impl.t_s_ = t_s;
    result.t_s = t_s;
  }
  return result;
}

const std::vector<double>& CvodeIntegrator::state() const {
  if (!impl_) throwError("state", "called on a moved-from integrator");
  return impl_->state_;
}

double CvodeIntegrator::time() const {
  if (!impl_) throwError("time", "called on a moved-from integrator");
  return impl_->t_s_;
}

long CvodeIntegrator::numSteps() const {
  if (!impl_ || !impl_->initialized_) return 0;
  long steps = 0;
  impl_->check(CVodeGetNumSteps(impl_->cvode_memory_, &steps), "numSteps", "CVodeGetNumSteps");
  return steps;
}

long CvodeIntegrator::numRhsEvaluations() const {
  return impl_ ? impl_->rhs_evaluations_ : 0;
}

}  // namespace dhsim::physiology
