#pragma once
// A system of first-order ODEs y' = f(t, y) with optional event functions g(t, y), as seen by an
// integrator. Free of SUNDIALS types so that any model can implement it.

/// Marks the symbols exported by the shared library dhsim_cvode (built with hidden visibility so
/// that its private copy of SUNDIALS never meets the one bundled in libSimTKmath).
#ifndef DHSIM_CVODE_API
#define DHSIM_CVODE_API __attribute__((visibility("default")))
#endif

#include <string>

namespace dhsim::physiology {

class DHSIM_CVODE_API OdeSystem {
 public:
  virtual ~OdeSystem();

  /// Number of states, constant over the system's lifetime.
  virtual int size() const = 0;
  /// Writes ydot = dy/dt (units of y per second) at time t_s (s) and state y, both arrays of
  /// size(). Called from inside the integrator's callback, so it should not allocate, and must
  /// be deterministic in (t_s, y). An exception it throws propagates out of advanceTo(); a
  /// non-finite ydot makes CVODE retry with smaller steps and, failing that, advanceTo() throw.
  virtual void derivatives(double t_s, const double* y, double* ydot) = 0;

  /// Number of event functions g_i(t, y); an event is a sign change of one of them.
  virtual int numEventFunctions() const { return 0; }
  /// Writes g (array of numEventFunctions()) at time t_s (s) and state y.
  virtual void eventFunctions(double /*t_s*/, const double* /*y*/, double* /*g*/) {}

  /// What state i is, for messages ("core_temp_C"); empty: its index alone names it.
  virtual std::string stateName(int /*i*/) const { return {}; }
};

}  // namespace dhsim::physiology
