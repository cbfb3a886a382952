// Dynamics of the Simbody conversion against the textbook DH Lagrangian
// (tests/engine/dh_reference), and the reference itself against hand-derived closed forms and
// finite differences.

#include <Simbody.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "models/avatar_scaling.h"
#include "tests/engine/builtin_avatars.h"
#include "tests/engine/multibody/dh_reference.h"

namespace dhsim::test {
namespace {

using engine::AvatarSystem;
using engine::Conversion;
using models::AvatarModel;
using models::JointType;

constexpr double kDeg = M_PI / 180.0;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Eigen::VectorXd uniformVector(std::mt19937_64& rng, int n, double half_width) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(rng, -half_width, half_width);
  return v;
}

std::vector<engine::PointForce> toEngine(const std::vector<RefPointForce>& loads) {
  std::vector<engine::PointForce> out;
  for (const auto& l : loads) out.push_back({l.point, l.force_G_N});
  return out;
}

/// A generic symmetric positive-definite inertia about the CoM with the given zz entry, kg m^2.
Eigen::Matrix3d genericInertia(double izz) {
  Eigen::Matrix3d i;
  // clang-format off
  i << 0.031, -0.004, 0.002,
       -0.004, 0.027, -0.003,
       0.002, -0.003, izz;
  // clang-format on
  return i;
}

models::DhFrame row(const std::string& name, JointType type, int parent, int dof, double theta,
                    double d, double a, double alpha) {
  models::DhFrame f;
  f.name = name;
  f.type = type;
  f.parent = parent;
  f.branch = 0;
  f.dof = dof;
  f.theta_rad = theta;
  f.d_m = d;
  f.a_m = a;
  f.alpha_rad = alpha;
  if (type != JointType::Fixed) {
    f.lower = -M_PI;
    f.upper = M_PI;
  }
  return f;
}

models::Segment segment(const std::string& name, int frame, double mass, Eigen::Vector3d com,
                        Eigen::Matrix3d inertia) {
  models::Segment s;
  s.name = name;
  s.frame = frame;
  s.mass_kg = mass;
  s.com_m = com;
  s.inertia_kg_m2 = inertia;
  return s;
}

models::Branch branchOf(int num_frames, int num_dofs) {
  models::Branch b;
  b.name = "chain";
  b.parent_frame = -1;
  for (int i = 0; i < num_frames; ++i) b.frames.push_back(i);
  b.numDofs = num_dofs;
  return b;
}

const models::BodyDimensions kTinyBody{models::Sex::Male, 1.7, 70.0};

/// Pendulum: a fixed row turns z horizontal (ground -y), then one revolute row with theta offset
/// -90 deg, so q = 0 hangs straight down. Link length l_m to the frame origin, CoM lc_m from the
/// axis (plus an offset along the axis, which must not matter), point "bob" at the frame origin.
struct Pendulum {
  double mass_kg = 2.3, l_m = 0.7, lc_m = 0.45, izz_kg_m2 = 0.041;
  std::shared_ptr<const AvatarModel> model() const {
    std::vector<models::DhFrame> frames{
        row("base", JointType::Fixed, -1, -1, 0.0, 0.0, 0.0, 90 * kDeg),
        row("swing", JointType::Revolute, 0, 0, -90 * kDeg, 0.0, l_m, 0.0)};
    std::vector<models::Segment> segs{segment(
        "link", 1, mass_kg, Eigen::Vector3d(lc_m - l_m, 0.0, 0.03), genericInertia(izz_kg_m2))};
    std::vector<models::Point> points{{"bob", 1, Eigen::Vector3d::Zero()}};
    return std::make_shared<const AvatarModel>("pendulum", kTinyBody, frames, segs, points,
                                               std::vector<models::Branch>{branchOf(2, 1)});
  }
  /// tau = (Izz + m lc^2) qdd + m g lc sin q - l (Fx cos q + Fz sin q), bob at (l sin q, 0, -l cos
  /// q).
  double tau(double q, double qdd, const Eigen::Vector3d& f) const {
    return (izz_kg_m2 + mass_kg * lc_m * lc_m) * qdd +
           mass_kg * kGravity_m_s2 * lc_m * std::sin(q) -
           l_m * (f.x() * std::cos(q) + f.z() * std::sin(q));
  }
};

/// Vertical slider: one prismatic row on the ground (axis +z). tau = m (qdd + g) - Fz.
struct Slider {
  double mass_kg = 4.1;
  std::shared_ptr<const AvatarModel> model() const {
    std::vector<models::DhFrame> frames{
        row("lift", JointType::Prismatic, -1, 0, 30 * kDeg, 0.2, 0.1, 40 * kDeg)};
    std::vector<models::Segment> segs{
        segment("block", 0, mass_kg, Eigen::Vector3d(0.1, -0.2, 0.05), genericInertia(0.02))};
    std::vector<models::Point> points{{"top", 0, Eigen::Vector3d(0.05, 0.0, 0.1)}};
    return std::make_shared<const AvatarModel>("slider", kTinyBody, frames, segs, points,
                                               std::vector<models::Branch>{branchOf(1, 1)});
  }
  double tau(double qdd, const Eigen::Vector3d& f) const {
    return mass_kg * (qdd + kGravity_m_s2) - f.z();
  }
};

/// Planar double pendulum in the ground x-z plane (axes along -y), q1 absolute from hanging down,
/// q2 relative; the textbook closed form (e.g. Spong, Hutchinson and Vidyasagar, Sec. 7.4).
struct DoublePendulum {
  double m1 = 3.0, l1 = 0.6, lc1 = 0.25, i1 = 0.05;
  double m2 = 1.7, l2 = 0.5, lc2 = 0.3, i2 = 0.021;
  std::shared_ptr<const AvatarModel> model() const {
    std::vector<models::DhFrame> frames{
        row("base", JointType::Fixed, -1, -1, 0.0, 0.0, 0.0, 90 * kDeg),
        row("shoulder", JointType::Revolute, 0, 0, -90 * kDeg, 0.0, l1, 0.0),
        row("elbow", JointType::Revolute, 1, 1, 0.0, 0.0, l2, 0.0)};
    std::vector<models::Segment> segs{
        segment("upper", 1, m1, Eigen::Vector3d(lc1 - l1, 0.0, -0.02), genericInertia(i1)),
        segment("lower", 2, m2, Eigen::Vector3d(lc2 - l2, 0.0, 0.04), genericInertia(i2))};
    std::vector<models::Point> points{{"tip", 2, Eigen::Vector3d::Zero()}};
    return std::make_shared<const AvatarModel>("double_pendulum", kTinyBody, frames, segs, points,
                                               std::vector<models::Branch>{branchOf(3, 2)});
  }
  Eigen::Matrix2d mass(const Eigen::Vector2d& q) const {
    const double c2 = std::cos(q[1]);
    Eigen::Matrix2d m;
    m(0, 0) = i1 + i2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    m(0, 1) = m(1, 0) = i2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    m(1, 1) = i2 + m2 * lc2 * lc2;
    return m;
  }
  Eigen::Vector2d velocity(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
    const double h = m2 * l1 * lc2 * std::sin(q[1]);
    return {-h * (2 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0]};
  }
  Eigen::Vector2d gravity(const Eigen::Vector2d& q) const {
    const double g = kGravity_m_s2, s12 = std::sin(q[0] + q[1]);
    return {(m1 * lc1 + m2 * l1) * g * std::sin(q[0]) + m2 * lc2 * g * s12, m2 * lc2 * g * s12};
  }
  /// Tip at (l1 sin q1 + l2 sin q12, 0, -l1 cos q1 - l2 cos q12).
  Eigen::Matrix<double, 3, 2> tipJacobian(const Eigen::Vector2d& q) const {
    const double q12 = q[0] + q[1];
    Eigen::Matrix<double, 3, 2> j;
    // clang-format off
    j << l1 * std::cos(q[0]) + l2 * std::cos(q12), l2 * std::cos(q12),
         0.0, 0.0,
         l1 * std::sin(q[0]) + l2 * std::sin(q12), l2 * std::sin(q12);
    // clang-format on
    return j;
  }
  Eigen::Vector2d tau(const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                      const Eigen::Vector2d& qdd, const Eigen::Vector3d& f) const {
    return mass(q) * qdd + velocity(q, qd) + gravity(q) - tipJacobian(q).transpose() * f;
  }
};

Eigen::Vector3d randomForce(std::mt19937_64& rng, double half_width_N) {
  return Eigen::Vector3d(uniform(rng, -half_width_N, half_width_N),
                         uniform(rng, -half_width_N, half_width_N),
                         uniform(rng, -half_width_N, half_width_N));
}

// -- the reference against closed forms ----------------------------------------------------------

TEST(DhReferenceClosedForm, PseudoInertiaFromParallelAxisEqualsFirstAndSecondMoments) {
  const double m = 1.9;
  const Eigen::Vector3d c(0.12, -0.07, 0.31);
  const Eigen::Matrix3d i_c = genericInertia(0.011);
  const Matrix4 j = pseudoInertia(m, c, i_c);
  // Sigma_O = Sigma_C + m c c^T, Sigma_C = tr(I_C)/2 E - I_C: the other road to the same matrix.
  const Eigen::Matrix3d sigma =
      0.5 * i_c.trace() * Eigen::Matrix3d::Identity() - i_c + m * c * c.transpose();
  EXPECT_LE((j.topLeftCorner<3, 3>() - sigma).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((j.topRightCorner<3, 1>() - m * c).norm(), 1e-15);
  EXPECT_LE((j.bottomLeftCorner<1, 3>().transpose() - m * c).norm(), 1e-15);
  EXPECT_EQ(j(3, 3), m);
  // A point mass at c: Sigma = m c c^T exactly.
  const Matrix4 point = pseudoInertia(m, c, Eigen::Matrix3d::Zero());
  EXPECT_LE((point.topLeftCorner<3, 3>() - m * c * c.transpose()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(DhReferenceClosedForm, PendulumMatchesHandDerivation) {
  const Pendulum pend;
  const DhReference ref(*pend.model());
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, uniform(rng, -M_PI, M_PI));
    const Eigen::VectorXd qd = Eigen::VectorXd::Constant(1, uniform(rng, -5, 5));
    const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(1, uniform(rng, -20, 20));
    const Eigen::Vector3d f = randomForce(rng, 30.0);
    const double expected = pend.tau(q[0], qdd[0], f);
    const double got = ref.inverseDynamics(q, qd, qdd, {{0, f}}, {})[0];
    worst = std::max(worst, std::abs(got - expected) / std::max(1.0, std::abs(expected)));
    const DhPoses p = ref.poses(q);
    EXPECT_NEAR(ref.massMatrix(p)(0, 0), pend.izz_kg_m2 + pend.mass_kg * pend.lc_m * pend.lc_m,
                1e-14);
    EXPECT_NEAR(ref.velocityTerm(p, qd)[0], 0.0, 1e-13);
    const Eigen::Vector3d bob(pend.l_m * std::sin(q[0]), 0.0, -pend.l_m * std::cos(q[0]));
    EXPECT_LE((ref.pointPosition(p, 0) - bob).norm(), 1e-15);
  }
  std::printf("[measure] pendulum reference vs closed form: max rel tau error %.2e\n", worst);
  EXPECT_LE(worst, 1e-13);
}

TEST(DhReferenceClosedForm, SliderMatchesHandDerivation) {
  const Slider slider;
  const DhReference ref(*slider.model());
  std::mt19937_64 rng(12);
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, uniform(rng, -1, 1));
    const Eigen::VectorXd qd = Eigen::VectorXd::Constant(1, uniform(rng, -2, 2));
    const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(1, uniform(rng, -20, 20));
    const Eigen::Vector3d f = randomForce(rng, 30.0);
    EXPECT_NEAR(ref.inverseDynamics(q, qd, qdd, {{0, f}}, {})[0], slider.tau(qdd[0], f), 1e-12);
  }
}

TEST(DhReferenceClosedForm, DoublePendulumMatchesTextbook) {
  const DoublePendulum dp;
  const DhReference ref(*dp.model());
  std::mt19937_64 rng(13);
  double worst_m = 0, worst_v = 0, worst_g = 0, worst_tau = 0;
  for (int s = 0; s < 50; ++s) {
    const Eigen::Vector2d q(uniform(rng, -M_PI, M_PI), uniform(rng, -M_PI, M_PI));
    const Eigen::Vector2d qd(uniform(rng, -5, 5), uniform(rng, -5, 5));
    const Eigen::Vector2d qdd(uniform(rng, -20, 20), uniform(rng, -20, 20));
    const Eigen::Vector3d f = randomForce(rng, 30.0);
    const DhPoses p = ref.poses(q);
    worst_m = std::max(worst_m, (ref.massMatrix(p) - dp.mass(q)).cwiseAbs().maxCoeff());
    worst_v = std::max(worst_v, (ref.velocityTerm(p, qd) - dp.velocity(q, qd)).norm());
    worst_g = std::max(worst_g, (ref.gravityTerm(p) - dp.gravity(q)).norm());
    const Eigen::Vector2d expected = dp.tau(q, qd, qdd, f);
    const Eigen::VectorXd got = ref.inverseDynamics(q, qd, qdd, {{0, f}}, {});
    worst_tau = std::max(worst_tau, (got - expected).norm() / expected.norm());
    EXPECT_LE((ref.pointJacobian(p, 0) - dp.tipJacobian(q)).cwiseAbs().maxCoeff(), 1e-15);
  }
  std::printf(
      "[measure] double pendulum reference vs textbook: M %.2e kg m^2, V %.2e N m, "
      "G %.2e N m, tau rel %.2e\n",
      worst_m, worst_v, worst_g, worst_tau);
  EXPECT_LE(worst_m, 1e-14);
  EXPECT_LE(worst_v, 1e-12);
  EXPECT_LE(worst_g, 1e-13);
  EXPECT_LE(worst_tau, 1e-13);
}

// -- tiny models through the Simbody conversion ---------------------------------------------------

class TinyModelTest : public ::testing::TestWithParam<Conversion> {};

TEST_P(TinyModelTest, PendulumMatchesHandDerivation) {
  const Pendulum pend;
  const AvatarSystem sys(pend.model(), GetParam());
  SimTK::State state = sys.makeState();
  std::mt19937_64 rng(21);
  double worst = 0.0, worst_fd = 0.0;
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, uniform(rng, -M_PI, M_PI));
    const Eigen::VectorXd qd = Eigen::VectorXd::Constant(1, uniform(rng, -5, 5));
    const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(1, uniform(rng, -20, 20));
    const Eigen::Vector3d f = randomForce(rng, 30.0);
    sys.setQ(state, q);
    sys.setU(state, qd);
    const double expected = pend.tau(q[0], qdd[0], f);
    const double got = sys.inverseDynamics(state, qdd, {{0, f}})[0];
    worst = std::max(worst, std::abs(got - expected) / std::max(1.0, std::abs(expected)));
    EXPECT_NEAR(sys.massMatrix(state)(0, 0), pend.izz_kg_m2 + pend.mass_kg * pend.lc_m * pend.lc_m,
                1e-14);
    const Eigen::VectorXd acc =
        sys.forwardDynamics(state, Eigen::VectorXd::Constant(1, expected), {{0, f}});
    worst_fd = std::max(worst_fd, std::abs(acc[0] - qdd[0]) / std::max(1.0, std::abs(qdd[0])));
  }
  std::printf("[measure] pendulum %s vs closed form: ID rel %.2e, FD rel %.2e\n",
              engine::toString(GetParam()), worst, worst_fd);
  EXPECT_LE(worst, 1e-13);
  EXPECT_LE(worst_fd, 1e-13);
}

TEST_P(TinyModelTest, SliderMatchesHandDerivation) {
  const Slider slider;
  const AvatarSystem sys(slider.model(), GetParam());
  SimTK::State state = sys.makeState();
  std::mt19937_64 rng(22);
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, uniform(rng, -1, 1));
    const Eigen::VectorXd qd = Eigen::VectorXd::Constant(1, uniform(rng, -2, 2));
    const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(1, uniform(rng, -20, 20));
    const Eigen::Vector3d f = randomForce(rng, 30.0);
    sys.setQ(state, q);
    sys.setU(state, qd);
    EXPECT_NEAR(sys.inverseDynamics(state, qdd, {{0, f}})[0], slider.tau(qdd[0], f), 1e-12);
  }
}

TEST_P(TinyModelTest, DoublePendulumMatchesTextbook) {
  const DoublePendulum dp;
  const AvatarSystem sys(dp.model(), GetParam());
  SimTK::State state = sys.makeState();
  std::mt19937_64 rng(23);
  double worst_tau = 0.0, worst_m = 0.0;
  for (int s = 0; s < 50; ++s) {
    const Eigen::Vector2d q(uniform(rng, -M_PI, M_PI), uniform(rng, -M_PI, M_PI));
    const Eigen::Vector2d qd(uniform(rng, -5, 5), uniform(rng, -5, 5));
    const Eigen::Vector2d qdd(uniform(rng, -20, 20), uniform(rng, -20, 20));
    const Eigen::Vector3d f = randomForce(rng, 30.0);
    sys.setQ(state, q);
    sys.setU(state, qd);
    const Eigen::Vector2d expected = dp.tau(q, qd, qdd, f);
    worst_tau = std::max(
        worst_tau, (sys.inverseDynamics(state, qdd, {{0, f}}) - expected).norm() / expected.norm());
    worst_m = std::max(worst_m, (sys.massMatrix(state) - dp.mass(q)).cwiseAbs().maxCoeff());
  }
  std::printf("[measure] double pendulum %s vs textbook: tau rel %.2e, M %.2e kg m^2\n",
              engine::toString(GetParam()), worst_tau, worst_m);
  EXPECT_LE(worst_tau, 1e-13);
  EXPECT_LE(worst_m, 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Conversions, TinyModelTest,
                         ::testing::Values(Conversion::PerDof, Conversion::Merged),
                         [](const ::testing::TestParamInfo<Conversion>& param_info) {
                           return std::string(param_info.param == Conversion::PerDof ? "PerDof"
                                                                                     : "Merged");
                         });

// -- the built-in avatars
// ---------------------------------------------------------------------------

/// The right-hand point loads act on: "grip_r", else "palm_r".
int handPoint(const AvatarModel& model) {
  for (const char* name : {"grip_r", "palm_r"}) {
    const int p = model.findPoint(name);
    if (p >= 0) return p;
  }
  ADD_FAILURE() << model.source() << " has neither grip_r nor palm_r";
  return 0;
}

class AvatarDynamicsTest : public ::testing::TestWithParam<AvatarCase> {
 protected:
  const AvatarSystem& system() const {
    return builtinSystem(GetParam().with_hands, GetParam().conversion);
  }
  /// Samples per test: the reference costs about 1 ms (55 DOFs) to 2.5 ms (105 DOFs) per sample.
  int numSamples() const { return 50; }
  std::string label() const { return caseName({GetParam(), 0}); }
};

/// Relative to a norm, guarding an all-zero reference.
double relative(double error, double scale) {
  return error / std::max(scale, 1e-300);
}

TEST_P(AvatarDynamicsTest, InverseDynamicsMatchesLagrangian) {
  const AvatarSystem& sys = system();
  const AvatarModel& model = sys.model();
  const DhReference ref(model);
  const int n = model.numDofs();
  const int hand = handPoint(model);
  SimTK::State state = sys.makeState();
  std::mt19937_64 rng(GetParam().with_hands ? 105 : 55);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  double worst_tau = 0, worst_m = 0, worst_g = 0, worst_v = 0, worst_ext = 0;
  double ref_seconds = 0, engine_seconds = 0;
  for (int s = 0; s < numSamples(); ++s) {
    const Eigen::VectorXd q = randomPosture(model, rng);
    const Eigen::VectorXd qd = uniformVector(rng, n, 2.0);
    const Eigen::VectorXd qdd = uniformVector(rng, n, 10.0);
    const std::vector<RefPointForce> loads{{hand, randomForce(rng, 100.0)}};
    const std::vector<engine::PointForce> engine_loads = toEngine(loads);

    auto t0 = std::chrono::steady_clock::now();
    const DhPoses p = ref.poses(q);
    const Eigen::MatrixXd m_ref = ref.massMatrix(p);
    const Eigen::VectorXd v_ref = ref.velocityTerm(p, qd);
    const Eigen::VectorXd g_ref = ref.gravityTerm(p);
    const Eigen::VectorXd ext_ref = ref.externalTerm(p, loads);
    const Eigen::VectorXd tau_ref = m_ref * qdd + v_ref + g_ref + ext_ref;
    ref_seconds += secondsSince(t0);

    t0 = std::chrono::steady_clock::now();
    sys.setQ(state, q);
    sys.setU(state, zero);
    const Eigen::MatrixXd m_sim = sys.massMatrix(state);
    const Eigen::VectorXd g_sim = sys.inverseDynamics(state, zero);
    const Eigen::VectorXd ext_sim = sys.inverseDynamics(state, zero, engine_loads) - g_sim;
    sys.setU(state, qd);
    const Eigen::VectorXd v_sim = sys.inverseDynamics(state, zero) - g_sim;
    const Eigen::VectorXd tau_sim = sys.inverseDynamics(state, qdd, engine_loads);
    engine_seconds += secondsSince(t0);

    worst_tau = std::max(worst_tau, relative((tau_sim - tau_ref).norm(), tau_ref.norm()));
    worst_m = std::max(worst_m, relative((m_sim - m_ref).norm(), m_ref.norm()));
    worst_g = std::max(worst_g, relative((g_sim - g_ref).norm(), g_ref.norm()));
    worst_v = std::max(worst_v, relative((v_sim - v_ref).norm(), v_ref.norm()));
    worst_ext = std::max(worst_ext, relative((ext_sim - ext_ref).norm(), ext_ref.norm()));
    if ((tau_sim - tau_ref).norm() > 1e-12 * tau_ref.norm()) {
      Eigen::Index k;
      (tau_sim - tau_ref).cwiseAbs().maxCoeff(&k);
      ADD_FAILURE() << label() << " sample " << s << ": worst DOF " << model.dof(int(k)).name
                    << " tau_sim " << tau_sim[k] << " tau_ref " << tau_ref[k] << " (M "
                    << (m_sim - m_ref).row(k).norm() << ", V " << v_sim[k] - v_ref[k] << ", G "
                    << g_sim[k] - g_ref[k] << ", ext " << ext_sim[k] - ext_ref[k] << ")";
    }
  }
  std::printf(
      "[measure] %s inverse dynamics vs DH Lagrangian over %d samples: tau %.2e, M %.2e, "
      "V %.2e, G %.2e, J^T F %.2e (relative 2-norms); reference %.3f s, engine %.4f s\n",
      label().c_str(), numSamples(), worst_tau, worst_m, worst_v, worst_g, worst_ext, ref_seconds,
      engine_seconds);
  EXPECT_LE(worst_tau, 1e-12);
  EXPECT_LE(worst_m, 1e-12);
  EXPECT_LE(worst_v, 1e-12);
  EXPECT_LE(worst_g, 1e-12);
  EXPECT_LE(worst_ext, 1e-12);
}

/// Forward dynamics away from the DH coordinates' own singularities (spherical stacks within 10 deg
/// of lock, where M loses rank and udot is not unique), then inverse dynamics returns the torques;
/// udot also agrees with the reference's M^-1 (tau - V - G + J^T F).
TEST_P(AvatarDynamicsTest, ForwardThenInverseReturnsTorques) {
  const AvatarSystem& sys = system();
  const AvatarModel& model = sys.model();
  const DhReference ref(model);
  const int n = model.numDofs();
  const int hand = handPoint(model);
  SimTK::State state = sys.makeState();
  std::mt19937_64 rng(GetParam().with_hands ? 1105 : 1055);
  double worst_round = 0, worst_acc = 0, worst_residual = 0, worst_kappa = 0;
  int rejected = 0, samples = 0;
  double engine_seconds = 0;
  while (samples < numSamples()) {
    const Eigen::VectorXd q = randomPosture(model, rng);
    const DhPoses p = ref.poses(q);
    if (ref.sphericalLockMargin(p) < 10 * kDeg) {
      ++rejected;
      continue;
    }
    ++samples;
    const Eigen::VectorXd qd = uniformVector(rng, n, 2.0);
    const Eigen::VectorXd tau = uniformVector(rng, n, 50.0);
    const std::vector<RefPointForce> loads{{hand, randomForce(rng, 100.0)}};
    const auto t0 = std::chrono::steady_clock::now();
    sys.setQ(state, q);
    sys.setU(state, qd);
    const Eigen::VectorXd acc = sys.forwardDynamics(state, tau, toEngine(loads));
    const Eigen::VectorXd back = sys.inverseDynamics(state, acc, toEngine(loads));
    engine_seconds += secondsSince(t0);
    worst_round = std::max(worst_round, (back - tau).norm() / tau.norm());
    const Eigen::MatrixXd m_ref = ref.massMatrix(p);
    const Eigen::VectorXd acc_ref = ref.forwardDynamics(q, qd, tau, loads, {});
    worst_acc = std::max(worst_acc, (acc - acc_ref).norm() / acc_ref.norm());
    worst_residual = std::max(worst_residual, (m_ref * (acc - acc_ref)).norm() / tau.norm());
    const Eigen::VectorXd eig = m_ref.selfadjointView<Eigen::Lower>().eigenvalues();
    worst_kappa = std::max(worst_kappa, eig.maxCoeff() / eig.minCoeff());
  }
  std::printf(
      "[measure] %s forward->inverse over %d samples (%d postures rejected within 10 deg of "
      "a spherical lock; cond(M) up to %.1e): round trip %.2e; udot vs reference %.2e rel, "
      "M (udot - udot_ref) %.2e rel to tau; engine %.4f s\n",
      label().c_str(), samples, rejected, worst_kappa, worst_round, worst_acc, worst_residual,
      engine_seconds);
  EXPECT_LE(worst_round, 1e-11);
  EXPECT_LE(worst_residual, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Builtin, AvatarDynamicsTest,
                         ::testing::Values(AvatarCase{false, Conversion::PerDof},
                                           AvatarCase{false, Conversion::Merged},
                                           AvatarCase{true, Conversion::PerDof},
                                           AvatarCase{true, Conversion::Merged}),
                         caseName);

// -- the reference's own consistency on the avatar
// --------------------------------------------------

/// Three revolute rows meeting in one point with massless frames between (a spherical stack,
/// theta of the middle row 90 deg, so its axes 1 and 3 align at q2 = +-90 deg), a link on the
/// third.
std::shared_ptr<const AvatarModel> sphericalStackModel(bool mass_on_middle) {
  std::vector<models::DhFrame> frames{
      row("base", JointType::Fixed, -1, -1, 0.0, 1.0, 0.0, 0.3),
      row("first", JointType::Revolute, 0, 0, 0.0, 0.0, 0.0, 90 * kDeg),
      row("second", JointType::Revolute, 1, 1, 90 * kDeg, 0.0, 0.0, 90 * kDeg),
      row("third", JointType::Revolute, 2, 2, 0.0, 0.0, 0.4, 0.0)};
  std::vector<models::Segment> segs{
      segment("link", 3, 2.0, Eigen::Vector3d(-0.2, 0.0, 0.01), genericInertia(0.03))};
  if (mass_on_middle) {
    segs.push_back(segment("lump", 2, 0.5, Eigen::Vector3d(0.0, 0.05, 0.0), genericInertia(0.01)));
  }
  return std::make_shared<const AvatarModel>("spherical_stack", kTinyBody, frames, segs,
                                             std::vector<models::Point>{},
                                             std::vector<models::Branch>{branchOf(4, 3)});
}

double minEigenvalue(const Eigen::MatrixXd& m) {
  return m.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff();
}

/// The lock detector finds the stack, its margin is the angle to lock, and at lock M is singular
/// both in the reference and in Simbody (a property of the DH coordinates, not of the conversion);
/// mass on the middle frame breaks the degeneracy and the detector ignores that stack.
TEST(DhReferenceClosedForm, SphericalStackLocksWhereMassMatrixIsSingular) {
  const auto model = sphericalStackModel(false);
  const DhReference ref(*model);
  ASSERT_EQ(ref.sphericalStacks().size(), 1u);
  EXPECT_EQ(ref.sphericalStacks()[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_TRUE(DhReference(*sphericalStackModel(true)).sphericalStacks().empty());
  const Eigen::Vector3d q_free(0.4, 0.0, -0.7), q_near(0.4, M_PI / 2 - 0.01, -0.7);
  const Eigen::Vector3d q_lock(0.4, M_PI / 2, -0.7);
  EXPECT_NEAR(ref.sphericalLockMargin(ref.poses(q_free)), M_PI / 2, 1e-12);
  EXPECT_NEAR(ref.sphericalLockMargin(ref.poses(q_near)), 0.01, 1e-9);
  const double m_scale = ref.massMatrix(ref.poses(q_free)).norm();
  EXPECT_GT(minEigenvalue(ref.massMatrix(ref.poses(q_free))), 1e-3 * m_scale);
  EXPECT_LT(std::abs(minEigenvalue(ref.massMatrix(ref.poses(q_lock)))), 1e-14 * m_scale);
  for (Conversion c : {Conversion::PerDof, Conversion::Merged}) {
    const AvatarSystem sys(model, c);
    SimTK::State state = sys.makeState();
    sys.setQ(state, q_lock);
    EXPECT_LT(std::abs(minEigenvalue(sys.massMatrix(state))), 1e-14 * m_scale)
        << engine::toString(c);
  }
}

class DhReferenceConsistencyTest : public ::testing::TestWithParam<bool> {};

/// V from the stored h_ikm equals the per-frame contraction; M is symmetric positive definite.
TEST_P(DhReferenceConsistencyTest, VelocityCoefficientsAgreeWithVelocityTerm) {
  const AvatarModel& model = *builtinAvatar(GetParam());
  const DhReference ref(model);
  std::mt19937_64 rng(GetParam() ? 7 : 5);
  const Eigen::VectorXd q = randomPosture(model, rng);
  const Eigen::VectorXd qd = uniformVector(rng, model.numDofs(), 2.0);
  const DhPoses p = ref.poses(q);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Eigen::MatrixXd> h = ref.velocityCoefficients(p);
  const double h_seconds = secondsSince(t0);
  Eigen::VectorXd v_h(model.numDofs());
  for (int i = 0; i < model.numDofs(); ++i) v_h[i] = qd.dot(h[i] * qd);
  const Eigen::VectorXd v = ref.velocityTerm(p, qd);
  const double err = (v_h - v).norm() / v.norm();
  const Eigen::MatrixXd m = ref.massMatrix(p);
  std::printf("[measure] %d DOFs: h_ikm (%.3f s) vs contracted V %.2e rel\n", model.numDofs(),
              h_seconds, err);
  EXPECT_LE(err, 1e-13);
  EXPECT_LE((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-14 * m.cwiseAbs().maxCoeff());
  EXPECT_EQ(m.ldlt().info(), Eigen::Success);
  EXPECT_GT(m.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), 0.0);
}

/// V_i = sum_{k,m} (dM_ik/dq_m - 1/2 dM_km/dq_i) qd_k qd_m (Christoffel form) and G = dP/dq, with
/// the derivatives of M(q) and of the potential P(q) = m_total g z_com by central differences.
TEST_P(DhReferenceConsistencyTest, VelocityAndGravityTermsMatchFiniteDifferences) {
  const AvatarModel& model = *builtinAvatar(GetParam());
  const DhReference ref(model);
  const int n = model.numDofs();
  std::mt19937_64 rng(GetParam() ? 17 : 15);
  const Eigen::VectorXd q = randomPosture(model, rng);
  const Eigen::VectorXd qd = uniformVector(rng, n, 2.0);
  const double h = 1e-6;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Eigen::MatrixXd> dm(n);  // dM/dq_m
  Eigen::VectorXd dp(n);
  auto potential = [&](const DhPoses& p) {
    return ref.totalMass_kg() * kGravity_m_s2 * ref.centerOfMass(p).z();
  };
  for (int m = 0; m < n; ++m) {
    Eigen::VectorXd qp = q, qm = q;
    qp[m] += h;
    qm[m] -= h;
    const DhPoses pp = ref.poses(qp), pm = ref.poses(qm);
    dm[m] = (ref.massMatrix(pp) - ref.massMatrix(pm)) / (2 * h);
    dp[m] = (potential(pp) - potential(pm)) / (2 * h);
  }
  Eigen::VectorXd v_fd = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd mdot = Eigen::MatrixXd::Zero(n, n);
  for (int m = 0; m < n; ++m) mdot += dm[m] * qd[m];
  for (int i = 0; i < n; ++i) v_fd[i] = mdot.row(i).dot(qd) - 0.5 * qd.dot(dm[i] * qd);
  const double fd_seconds = secondsSince(t0);
  const DhPoses p = ref.poses(q);
  const double err_v = (ref.velocityTerm(p, qd) - v_fd).norm() / v_fd.norm();
  const double err_g = (ref.gravityTerm(p) - dp).norm() / dp.norm();
  std::printf(
      "[measure] %d DOFs: V vs Christoffel finite differences %.2e rel, G vs dP/dq %.2e rel "
      "(%.2f s)\n",
      n, err_v, err_g, fd_seconds);
  EXPECT_LE(err_v, 1e-7);
  EXPECT_LE(err_g, 1e-7);
}

/// Simulations start at the neutral posture, so M must be regular there (cond(M) below 1e12; the
/// finger phalanges alone make it about 4e8). Names the DOFs of the null direction otherwise.
TEST_P(DhReferenceConsistencyTest, MassMatrixRegularAtNeutralPosture) {
  const AvatarModel& model = *builtinAvatar(GetParam());
  const DhReference ref(model);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(
      ref.massMatrix(ref.poses(model.neutralPosture())));
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double kappa = lambda[lambda.size() - 1] / lambda[0];
  std::string null_dofs;
  for (int k = 0; k < model.numDofs(); ++k) {
    if (std::abs(eig.eigenvectors()(k, 0)) > 0.1) {
      null_dofs += " " + model.dof(k).name + " (" + std::to_string(eig.eigenvectors()(k, 0)) + ")";
    }
  }
  std::printf(
      "[measure] %d DOFs at the neutral posture: M eigenvalues %.2e .. %.2e, cond %.1e; "
      "weakest direction:%s\n",
      model.numDofs(), lambda[0], lambda[lambda.size() - 1], kappa, null_dofs.c_str());
  EXPECT_GT(lambda[0], 0.0) << "weakest direction:" << null_dofs;
  EXPECT_LT(kappa, 1e12) << "weakest direction:" << null_dofs;
}

INSTANTIATE_TEST_SUITE_P(Builtin, DhReferenceConsistencyTest, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& param_info) {
                           return std::string(param_info.param ? "Dof105" : "Dof55");
                         });

}  // namespace
}  // namespace dhsim::test
