// CvodeIntegrator against analytic solutions, and CVODE coexisting with Simbody's CPodes (the
// old SUNDIALS bundled in libSimTKmath) in one process.

#include "physiology/cvode_integrator.h"

#include <Simbody.h>
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// Counts every global operator new in the process, to show that stepping does not allocate.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Out of line so that GCC does not pair an inlined free() with operator new and warn.
__attribute__((noinline)) void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
__attribute__((noinline)) void* operator new[](std::size_t size) {
  return ::operator new(size);
}
__attribute__((noinline)) void operator delete(void* p) noexcept {
  std::free(p);
}
__attribute__((noinline)) void operator delete[](void* p) noexcept {
  std::free(p);
}
__attribute__((noinline)) void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
__attribute__((noinline)) void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace dhsim::physiology {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity_m_s2 = 9.81;

/// y' = -k y.
class ExponentialDecay : public OdeSystem {
 public:
  explicit ExponentialDecay(double rate_1_s) : rate_1_s_(rate_1_s) {}
  int size() const override { return 1; }
  void derivatives(double t_s, const double* y, double* ydot) override {
    max_t_seen_s_ = std::max(max_t_seen_s_, t_s);
    ++calls_;
    ydot[0] = -rate_1_s_ * y[0];
  }
  double rate_1_s_;
  double max_t_seen_s_ = -std::numeric_limits<double>::infinity();
  long calls_ = 0;
};

/// x'' = -omega^2 x as y = [x (m), v (m/s)].
class HarmonicOscillator : public OdeSystem {
 public:
  explicit HarmonicOscillator(double omega_rad_s) : omega_rad_s_(omega_rad_s) {}
  int size() const override { return 2; }
  void derivatives(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -omega_rad_s_ * omega_rad_s_ * y[0];
  }
  double omega_rad_s_;
};

/// y' = -lambda (y - cos t): stiff for large lambda, smooth slow solution.
class StiffRelaxation : public OdeSystem {
 public:
  explicit StiffRelaxation(double lambda_1_s) : lambda_1_s_(lambda_1_s) {}
  int size() const override { return 1; }
  void derivatives(double t_s, const double* y, double* ydot) override {
    ydot[0] = -lambda_1_s_ * (y[0] - std::cos(t_s));
  }
  /// Exact solution for y(0) = y0.
  double exact(double t_s, double y0) const {
    const double l = lambda_1_s_;
    const double a = l * l / (l * l + 1.0);
    const double b = l / (l * l + 1.0);
    return a * std::cos(t_s) + b * std::sin(t_s) + (y0 - a) * std::exp(-l * t_s);
  }
  double lambda_1_s_;
};

/// A ball falling from rest, y = [height (m), vertical velocity (m/s)]. Event 0: height = 0;
/// event 1: velocity = -kEventSpeed_m_s.
class FallingBall : public OdeSystem {
 public:
  static constexpr double kEventSpeed_m_s = 5.0;
  int size() const override { return 2; }
  void derivatives(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -kGravity_m_s2;
  }
  int numEventFunctions() const override { return 2; }
  void eventFunctions(double, const double* y, double* g) override {
    g[0] = y[0];
    g[1] = y[1] + kEventSpeed_m_s;
  }
};

/// Simple pendulum theta'' = -(g / L) sin(theta), y = [theta (rad), theta' (rad/s)].
class PendulumOde : public OdeSystem {
 public:
  explicit PendulumOde(double length_m) : length_m_(length_m) {}
  int size() const override { return 2; }
  void derivatives(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -kGravity_m_s2 / length_m_ * std::sin(y[0]);
  }
  double length_m_;
};

class NanAfter : public OdeSystem {
 public:
  int size() const override { return 1; }
  void derivatives(double t_s, const double*, double* ydot) override {
    ydot[0] = t_s > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
  }
  std::string stateName(int i) const override { return i == 0 ? "tank_level_m" : ""; }
};

class Throwing : public OdeSystem {
 public:
  int size() const override { return 1; }
  void derivatives(double t_s, const double*, double* ydot) override {
    if (t_s > 0.25) throw std::domain_error("model left its domain");
    ydot[0] = 1.0;
  }
};

CvodeOptions tightOptions(bool stiff) {
  CvodeOptions options;
  options.stiff = stiff;
  options.relative_tolerance = 1e-10;
  options.absolute_tolerance = 1e-12;
  return options;
}

template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<no std::runtime_error thrown>";
}

class CvodeMethodTest : public ::testing::TestWithParam<bool> {};

TEST_P(CvodeMethodTest, ExponentialDecayMatchesAnalytic) {
  const double k = 2.0;
  const double y0 = 3.0;
  ExponentialDecay system(k);
  CvodeIntegrator integrator(system, tightOptions(GetParam()));
  integrator.initialize(0.0, {y0});
  for (double t = 0.25; t <= 5.0 + 1e-12; t += 0.25) {
    const IntegrationResult result = integrator.advanceTo(t);
    EXPECT_FALSE(result.event);
    EXPECT_EQ(result.event_index, -1);
    EXPECT_DOUBLE_EQ(result.t_s, t);
    EXPECT_DOUBLE_EQ(integrator.time(), t);
    const double exact = y0 * std::exp(-k * t);
    EXPECT_NEAR(integrator.state()[0], exact, 1e-7 * exact) << "t = " << t;
  }
  EXPECT_GT(integrator.numSteps(), 10);
  EXPECT_EQ(integrator.numRhsEvaluations(), system.calls_);
  EXPECT_GE(integrator.numRhsEvaluations(), integrator.numSteps());
}

TEST_P(CvodeMethodTest, DefaultTolerancesGiveAboutFourDigits) {
  ExponentialDecay system(1.0);
  CvodeOptions options;
  options.stiff = GetParam();
  CvodeIntegrator integrator(system, options);
  integrator.initialize(0.0, {1.0});
  integrator.advanceTo(3.0);
  EXPECT_NEAR(integrator.state()[0], std::exp(-3.0), 1e-4 * std::exp(-3.0));
}

TEST_P(CvodeMethodTest, HarmonicOscillatorMatchesAnalyticAndKeepsEnergy) {
  const double omega = 2.0 * kPi;  // period 1 s
  const double amplitude = 0.3;
  HarmonicOscillator system(omega);
  CvodeIntegrator integrator(system, tightOptions(GetParam()));
  integrator.initialize(0.0, {amplitude, 0.0});
  const double energy0 = 0.5 * omega * omega * amplitude * amplitude;
  for (int i = 1; i <= 100; ++i) {
    const double t = 0.1 * i;
    integrator.advanceTo(t);
    const double x = integrator.state()[0];
    const double v = integrator.state()[1];
    ASSERT_NEAR(x, amplitude * std::cos(omega * t), 1e-6 * amplitude) << "t = " << t;
    ASSERT_NEAR(v, -amplitude * omega * std::sin(omega * t), 1e-6 * amplitude * omega)
        << "t = " << t;
    const double energy = 0.5 * v * v + 0.5 * omega * omega * x * x;
    ASSERT_NEAR(energy / energy0, 1.0, 1e-6) << "t = " << t;
  }
}

TEST_P(CvodeMethodTest, NeverEvaluatesBeyondTheRequestedTime) {
  ExponentialDecay system(0.1);
  CvodeIntegrator integrator(system, tightOptions(GetParam()));
  integrator.initialize(0.0, {1.0});
  for (const double t : {0.1, 0.37, 1.0, 2.5}) {
    integrator.advanceTo(t);
    EXPECT_LE(system.max_t_seen_s_, t);
  }
}

TEST_P(CvodeMethodTest, SteppingDoesNotAllocate) {
  HarmonicOscillator system(3.0);
  CvodeIntegrator integrator(system, tightOptions(GetParam()));
  integrator.initialize(0.0, {1.0, 0.0});
  integrator.advanceTo(0.01);
  const long before = g_allocations.load();
  for (int i = 2; i <= 200; ++i) integrator.advanceTo(0.01 * i);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(integrator.numSteps(), 100);
}

TEST_P(CvodeMethodTest, ReinitializeRestartsFromNewState) {
  const double k = 0.5;
  ExponentialDecay system(k);
  CvodeIntegrator integrator(system, tightOptions(GetParam()));
  integrator.initialize(0.0, {1.0});
  integrator.advanceTo(2.0);
  integrator.initialize(10.0, {4.0});
  EXPECT_EQ(integrator.numSteps(), 0);
  EXPECT_EQ(integrator.numRhsEvaluations(), 0);
  EXPECT_DOUBLE_EQ(integrator.state()[0], 4.0);
  integrator.advanceTo(12.0);
  EXPECT_NEAR(integrator.state()[0], 4.0 * std::exp(-k * 2.0), 1e-8);
}

INSTANTIATE_TEST_SUITE_P(StiffAndNonStiff, CvodeMethodTest, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& param_info) {
                           return param_info.param ? std::string("BdfNewton")
                                                   : std::string("AdamsFixedPoint");
                         });

TEST(CvodeIntegratorTest, BdfNeedsFarFewerStepsOnAStiffProblem) {
  StiffRelaxation system(1e3);
  CvodeOptions options;
  options.relative_tolerance = 1e-8;
  options.absolute_tolerance = 1e-10;
  long steps[2] = {0, 0};
  for (const bool stiff : {true, false}) {
    options.stiff = stiff;
    CvodeIntegrator integrator(system, options);
    integrator.initialize(0.0, {0.0});
    integrator.advanceTo(5.0);
    EXPECT_NEAR(integrator.state()[0], system.exact(5.0, 0.0), 1e-6) << "stiff = " << stiff;
    steps[stiff ? 0 : 1] = integrator.numSteps();
  }
  EXPECT_LT(10 * steps[0], steps[1]) << "BDF " << steps[0] << " steps, Adams " << steps[1];
}

TEST(CvodeIntegratorTest, MovedIntegratorContinues) {
  ExponentialDecay system(1.0);
  CvodeIntegrator first(system, tightOptions(true));
  first.initialize(0.0, {1.0});
  first.advanceTo(1.0);
  CvodeIntegrator second = std::move(first);
  second.advanceTo(2.0);
  EXPECT_NEAR(second.state()[0], std::exp(-2.0), 1e-7 * std::exp(-2.0));
}

TEST(CvodeIntegratorTest, StopTimeBeyondTheTargetStepsAcrossItAndInterpolates) {
  ExponentialDecay decay(0.5);
  CvodeOptions options;
  options.relative_tolerance = 1e-10;
  options.absolute_tolerance = 1e-12;
  CvodeIntegrator integrator(decay, options);
  integrator.initialize(0.0, {1.0});
  int beyond = 0;
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.1 * k;
    const IntegrationResult r = integrator.advanceTo(t, 10.0);
    EXPECT_DOUBLE_EQ(r.t_s, t);
    EXPECT_NEAR(integrator.state()[0], std::exp(-0.5 * t), 1e-8) << t;
    if (decay.max_t_seen_s_ > t + 1e-9) ++beyond;
    EXPECT_LE(decay.max_t_seen_s_, 10.0);
  }
  // Steps reach past the targets: most targets are interpolated.
  EXPECT_GT(beyond, 50);
  // With the stop at the target (the one-argument form) the system is never evaluated beyond,
  // and every target ends a step.
  ExponentialDecay stopped(0.5);
  CvodeIntegrator exact(stopped, options);
  exact.initialize(0.0, {1.0});
  for (int k = 1; k <= 100; ++k) {
    exact.advanceTo(0.1 * k);
    EXPECT_LE(stopped.max_t_seen_s_, 0.1 * k);
  }
  EXPECT_NEAR(exact.state()[0], integrator.state()[0], 1e-8);
  EXPECT_LT(integrator.numSteps(), exact.numSteps());
  EXPECT_THROW(exact.advanceTo(2.0, 1.5), std::runtime_error);
}

TEST(CvodeIntegratorTest, MaxStepLimitsTheStepSize) {
  ExponentialDecay system(0.01);
  CvodeOptions options;
  options.max_step_s = 0.01;
  CvodeIntegrator integrator(system, options);
  integrator.initialize(0.0, {1.0});
  integrator.advanceTo(1.0);
  EXPECT_GE(integrator.numSteps(), 100);
}

TEST(CvodeIntegratorTest, StopsAtAnalyticEventTimes) {
  const double height_m = 10.0;
  FallingBall system;
  CvodeIntegrator integrator(system, tightOptions(true));
  integrator.initialize(0.0, {height_m, 0.0});

  const double t_speed = FallingBall::kEventSpeed_m_s / kGravity_m_s2;
  IntegrationResult result = integrator.advanceTo(5.0);
  ASSERT_TRUE(result.event);
  EXPECT_EQ(result.event_index, 1);
  EXPECT_NEAR(result.t_s, t_speed, 1e-8);
  EXPECT_DOUBLE_EQ(integrator.time(), result.t_s);
  EXPECT_NEAR(integrator.state()[1], -FallingBall::kEventSpeed_m_s, 1e-7);

  // A target inside the step CVODE already took past the event is interpolated.
  const double t_mid = t_speed + 0.1;
  result = integrator.advanceTo(t_mid);
  EXPECT_FALSE(result.event);
  EXPECT_DOUBLE_EQ(result.t_s, t_mid);
  EXPECT_NEAR(integrator.state()[0], height_m - 0.5 * kGravity_m_s2 * t_mid * t_mid, 1e-7);

  const double t_ground = std::sqrt(2.0 * height_m / kGravity_m_s2);
  result = integrator.advanceTo(5.0);
  ASSERT_TRUE(result.event);
  EXPECT_EQ(result.event_index, 0);
  EXPECT_NEAR(result.t_s, t_ground, 1e-8);
  EXPECT_NEAR(integrator.state()[0], 0.0, 1e-7);
  EXPECT_NEAR(integrator.state()[1], -kGravity_m_s2 * t_ground, 1e-7);

  result = integrator.advanceTo(5.0);
  EXPECT_FALSE(result.event);
  EXPECT_EQ(result.event_index, -1);
  EXPECT_DOUBLE_EQ(result.t_s, 5.0);
  EXPECT_NEAR(integrator.state()[0], height_m - 0.5 * kGravity_m_s2 * 25.0, 1e-6);
}

TEST(CvodeIntegratorTest, BadInputThrowsClearMessages) {
  HarmonicOscillator system(1.0);
  CvodeIntegrator integrator(system);

  std::string message = messageOf([&] { integrator.advanceTo(1.0); });
  EXPECT_NE(message.find("CvodeIntegrator::advanceTo"), std::string::npos) << message;
  EXPECT_NE(message.find("before initialize"), std::string::npos) << message;

  message = messageOf([&] { integrator.initialize(0.0, {1.0, 2.0, 3.0}); });
  EXPECT_NE(message.find("CvodeIntegrator::initialize"), std::string::npos) << message;
  EXPECT_NE(message.find("y0 has size 3"), std::string::npos) << message;
  EXPECT_NE(message.find("size() is 2"), std::string::npos) << message;

  message = messageOf([&] {
    integrator.initialize(0.0, {1.0, std::numeric_limits<double>::quiet_NaN()});
  });
  EXPECT_NE(message.find("CvodeIntegrator::initialize"), std::string::npos) << message;
  EXPECT_NE(message.find("y0[1] is not finite"), std::string::npos) << message;

  message = messageOf([&] {
    integrator.initialize(0.0, {std::numeric_limits<double>::infinity(), 0.0});
  });
  EXPECT_NE(message.find("y0[0] is not finite"), std::string::npos) << message;

  integrator.initialize(1.0, {1.0, 0.0});
  message = messageOf([&] { integrator.advanceTo(0.5); });
  EXPECT_NE(message.find("must be finite and >= time()"), std::string::npos) << message;
  message = messageOf([&] { integrator.advanceTo(std::nan("")); });
  EXPECT_NE(message.find("must be finite"), std::string::npos) << message;

  CvodeOptions options;
  options.relative_tolerance = -1.0;
  message = messageOf([&] { CvodeIntegrator bad(system, options); });
  EXPECT_NE(message.find("options.relative_tolerance"), std::string::npos) << message;
  options = CvodeOptions{};
  options.max_steps = 0;
  message = messageOf([&] { CvodeIntegrator bad(system, options); });
  EXPECT_NE(message.find("options.max_steps"), std::string::npos) << message;
}

TEST(CvodeIntegratorTest, CvodeFailureNamesTheFlag) {
  HarmonicOscillator system(10.0);
  CvodeOptions options;
  options.max_steps = 20;
  CvodeIntegrator integrator(system, options);
  integrator.initialize(0.0, {1.0, 0.0});
  const std::string message = messageOf([&] { integrator.advanceTo(100.0); });
  EXPECT_NE(message.find("CvodeIntegrator::advanceTo"), std::string::npos) << message;
  EXPECT_NE(message.find("CV_TOO_MUCH_WORK"), std::string::npos) << message;
  EXPECT_GT(integrator.time(), 0.0);
  EXPECT_LT(integrator.time(), 100.0);
}

TEST(CvodeIntegratorTest, NonFiniteDerivativeIsReported) {
  NanAfter system;
  CvodeIntegrator integrator(system);
  integrator.initialize(0.0, {0.0});
  const std::string message = messageOf([&] { integrator.advanceTo(1.0); });
  EXPECT_NE(message.find("CvodeIntegrator::advanceTo"), std::string::npos) << message;
  EXPECT_NE(message.find("CV_"), std::string::npos) << message;
  EXPECT_NE(message.find("non-finite ydot[0] (tank_level_m) at t = "), std::string::npos)
      << message;
  EXPECT_NEAR(integrator.time(), 0.5, 0.01);
}

TEST(CvodeIntegratorTest, ExceptionFromTheSystemPropagates) {
  Throwing system;
  CvodeIntegrator integrator(system);
  integrator.initialize(0.0, {0.0});
  EXPECT_THROW(integrator.advanceTo(1.0), std::domain_error);
}

// ---- CVODE and Simbody's CPodes in one process ---------------------------------------------

constexpr double kPendulumLength_m = 1.0;
constexpr double kPendulumMass_kg = 2.0;
constexpr double kPendulumAngle0_rad = 0.5;

struct PendulumRun {
  double angle_rad = 0.0;
  double rate_rad_s = 0.0;
  double energy_start_J = 0.0;
  double energy_end_J = 0.0;
  long steps = 0;
};

/// A point-mass pendulum on a Pin in Simbody, integrated with CPodesIntegrator for t_end_s.
PendulumRun runSimbodyPendulum(double t_end_s) {
  using namespace SimTK;
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  Force::Gravity gravity(forces, matter, -YAxis, kGravity_m_s2);
  Body::Rigid bob(MassProperties(kPendulumMass_kg, Vec3(0), UnitInertia(0)));
  MobilizedBody::Pin pendulum(matter.Ground(), Transform(), bob,
                              Transform(Vec3(0, kPendulumLength_m, 0)));
  State state = system.realizeTopology();
  pendulum.setOneQ(state, 0, kPendulumAngle0_rad);

  CPodesIntegrator integrator(system, CPodes::BDF, CPodes::Newton);
  integrator.setAccuracy(1e-10);
  TimeStepper stepper(system, integrator);
  stepper.initialize(state);
  PendulumRun run;
  system.realize(integrator.getState(), Stage::Dynamics);
  run.energy_start_J = system.calcEnergy(integrator.getState());
  stepper.stepTo(t_end_s);
  const State& end = integrator.getState();
  EXPECT_NEAR(end.getTime(), t_end_s, 1e-12);
  system.realize(end, Stage::Dynamics);
  run.energy_end_J = system.calcEnergy(end);
  run.angle_rad = pendulum.getOneQ(end, 0);
  run.rate_rad_s = pendulum.getOneU(end, 0);
  run.steps = integrator.getNumStepsTaken();
  return run;
}

PendulumRun runCvodePendulum(double t_end_s) {
  PendulumOde system(kPendulumLength_m);
  CvodeIntegrator integrator(system, tightOptions(true));
  integrator.initialize(0.0, {kPendulumAngle0_rad, 0.0});
  integrator.advanceTo(t_end_s);
  const auto energy = [](const std::vector<double>& y) {
    const double m = kPendulumMass_kg;
    const double l = kPendulumLength_m;
    return 0.5 * m * l * l * y[1] * y[1] - m * kGravity_m_s2 * l * std::cos(y[0]);
  };
  PendulumRun run;
  run.energy_start_J = energy({kPendulumAngle0_rad, 0.0});
  run.angle_rad = integrator.state()[0];
  run.rate_rad_s = integrator.state()[1];
  run.energy_end_J = energy(integrator.state());
  run.steps = integrator.numSteps();
  return run;
}

void expectSimbodyPendulumRight(const PendulumRun& simbody) {
  EXPECT_GT(simbody.steps, 10);
  EXPECT_NEAR((simbody.energy_end_J - simbody.energy_start_J) / std::abs(simbody.energy_start_J),
              0.0, 1e-6);
  // With L = 1 m the period is about 2.05 s, so at 1 s the bob is near the other extreme.
  EXPECT_LT(simbody.angle_rad, -0.45);
}

void expectCvodeDecayRight() {
  ExponentialDecay system(1.5);
  CvodeIntegrator integrator(system, tightOptions(true));
  integrator.initialize(0.0, {2.0});
  integrator.advanceTo(1.0);
  EXPECT_NEAR(integrator.state()[0], 2.0 * std::exp(-1.5), 1e-8);
}

void expectSamePendulum(const PendulumRun& simbody, const PendulumRun& cvode) {
  EXPECT_NEAR(cvode.angle_rad, simbody.angle_rad, 1e-6);
  EXPECT_NEAR(cvode.rate_rad_s, simbody.rate_rad_s, 1e-5);
  EXPECT_NEAR(cvode.energy_end_J / cvode.energy_start_J, 1.0, 1e-7);
  EXPECT_NEAR(cvode.energy_start_J, simbody.energy_start_J, 1e-12);
}

TEST(CoexistenceTest, CvodeThenSimbodyThenCvode) {
  expectCvodeDecayRight();
  const PendulumRun cvode = runCvodePendulum(1.0);
  const PendulumRun simbody = runSimbodyPendulum(1.0);
  expectSimbodyPendulumRight(simbody);
  expectSamePendulum(simbody, cvode);
  expectCvodeDecayRight();
}

TEST(CoexistenceTest, SimbodyThenCvodeThenSimbody) {
  const PendulumRun simbody = runSimbodyPendulum(1.0);
  expectSimbodyPendulumRight(simbody);
  const PendulumRun cvode = runCvodePendulum(1.0);
  expectSamePendulum(simbody, cvode);
  expectCvodeDecayRight();
  expectSimbodyPendulumRight(runSimbodyPendulum(1.0));
}

// The process sees SUNDIALS 6 nowhere: dhsim_cvode exports none of its CVODE symbols, and the
// old-SUNDIALS names resolve to libSimTKmath.
TEST(CoexistenceTest, NoSundialsSymbolLeaksFromDhsimCvode) {
  for (const char* name :
       {"CVodeCreate", "CVode", "SUNContext_Create", "SUNLinSol_Dense", "SUNDenseMatrix"}) {
    EXPECT_EQ(dlsym(RTLD_DEFAULT, name), nullptr) << name << " is visible in the process";
  }
  for (const char* name : {"N_VClone", "N_VMake_Serial", "N_VNew_Serial"}) {
    void* symbol = dlsym(RTLD_DEFAULT, name);
    ASSERT_NE(symbol, nullptr) << "expected libSimTKmath's bundled " << name;
    Dl_info info{};
    ASSERT_NE(dladdr(symbol, &info), 0);
    EXPECT_NE(std::string(info.dli_fname).find("SimTKmath"), std::string::npos)
        << name << " comes from " << info.dli_fname;
  }
}

}  // namespace
}  // namespace dhsim::physiology
