// Joint strength limits: Anderson et al. 2007 surfaces on the DH joints (peaks, velocity factor,
// direction mapping), generic curves on every other actuated DOF of both built-in avatars, sex and
// body scaling, strength scales, analytic derivatives and bad strength files. Expectations come
// from Anderson's Table 3 as printed in the reference (copied below), not from the implementation.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <new>
#include <random>
#include <sstream>

#include "models/avatar_scaling.h"
#include "models/joint_strength.h"

// Counts heap allocations while enabled, to check that limits() allocates nothing. (GCC flags the
// replaced operators' malloc/free pairing as a mismatch it cannot see through.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
bool g_count_allocations = false;
long g_allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (g_count_allocations) ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace dhsim::models {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;

/// Anderson 2007 Table 3, young men, and the young women's C1 (strength-and-contact.md).
struct TableRow {
  const char* name;
  double c1, c2, c3, c4, c5, c6, c1_women;
};
const TableRow kTable[] = {
    {"hip_extension", .161, .958, .932, 1.578, 3.19, .242, .181},
    {"hip_flexion", .113, .738, -.214, 2.095, 4.267, .218, .127},
    {"knee_extension", .163, 1.258, 1.133, 1.517, 3.952, .095, .159},
    {"knee_flexion", .087, .869, .522, 2.008, 5.233, .304, .080},
    {"ankle_plantarflexion", .095, 1.391, .408, .987, 3.558, .295, .104},
    {"ankle_dorsiflexion", .033, 1.510, -.187, .699, 1.940, .828, .027},
};

/// Where each row acts in dhsim: the DOF (angle = Anderson's angle) and the side of the limit.
struct Placement {
  const char* row;
  const char* dof;
  bool positive;           ///< tau_max (true) or tau_min (false)
  double printed_peak_Nm;  ///< the reference's value for the 50th-percentile male
};
const Placement kPlacements[] = {
    {"hip_extension", "hip_flexion_r", false, 207},
    {"hip_flexion", "hip_flexion_r", true, 145},
    {"knee_extension", "knee_flexion_r", false, 210},
    {"knee_flexion", "knee_flexion_r", true, 112},
    {"ankle_plantarflexion", "ankle_dorsiflexion_r", false, 122},
    {"ankle_dorsiflexion", "ankle_dorsiflexion_r", true, 42},
};

const TableRow& row(const std::string& name) {
  for (const TableRow& r : kTable) {
    if (name == r.name) return r;
  }
  throw std::invalid_argument(name);
}

/// The published velocity factor, written out independently of the library.
double publishedVelocityFactor(double w, const TableRow& r) {
  const double c4 = r.c4, c5 = r.c5, c6 = r.c6;
  if (w >= 0) return (2 * c4 * c5 + w * (c5 - 3 * c4)) / (2 * c4 * c5 + w * (2 * c5 - 4 * c4));
  return (1 - c6 * w) * (2 * c4 * c5 - w * (c5 - 3 * c4)) / (2 * c4 * c5 - w * (2 * c5 - 4 * c4));
}

/// The documented eccentric guard, by brute force: the published factor up to its first maximum
/// over lengthening speed, held there. Returns the factor at omega < 0.
double heldEccentricFactor(double omega, const TableRow& r) {
  double best = 1.0;
  const double step = 1e-5;
  for (double w = step; w < -omega; w += step) {
    const double f = publishedVelocityFactor(-w, r);
    if (f < best) return best;
    best = f;
  }
  return publishedVelocityFactor(omega, r);
}

double mgh(const BodyDimensions& b) {
  return b.mass_kg * kG * b.stature_m;
}

AvatarModel avatar(bool hands, const BodyDimensions& body) {
  return scaleAvatar(loadAvatarDescription(builtinAvatarPath(hands)), body);
}

/// Capacity in the row's own direction (>= 0) read from the DOF's limit.
double capacity(const JointStrength& s, const Placement& p, const AvatarModel& m, double q,
                double omega) {
  const int k = m.dofIndex(p.dof);
  // positive direction: omega = +u; negative direction: omega = -u.
  return p.positive ? s.maxTorque(k, q, omega) : -s.minTorque(k, q, -omega);
}

TEST(JointStrength, AndersonTableIsTheReferenceTable) {
  ASSERT_EQ(anderson2007Rows().size(), std::size(kTable));
  for (const TableRow& t : kTable) {
    const AndersonRow& r = anderson2007Row(t.name);
    EXPECT_EQ(r.c1, t.c1) << t.name;
    EXPECT_EQ(r.c2, t.c2) << t.name;
    EXPECT_EQ(r.c3_rad, t.c3) << t.name;
    EXPECT_EQ(r.c4_rad_s, t.c4) << t.name;
    EXPECT_EQ(r.c5_rad_s, t.c5) << t.name;
    EXPECT_EQ(r.c6_s_rad, t.c6) << t.name;
    EXPECT_EQ(r.c1_female, t.c1_women) << t.name;
  }
  EXPECT_THROW(anderson2007Row("elbow_flexion"), std::invalid_argument);
  // Passive terms are available (not part of the limits): hip extension row at 0.3 rad.
  EXPECT_NEAR(andersonPassiveExpression(anderson2007Row("hip_extension"), 0.3),
              -1.21 * std::exp(-6.351 * 0.3) + .476 * std::exp(5.91 * 0.3), 1e-12);
}

TEST(JointStrength, AndersonPeaksOnTheDhJoints) {
  const BodyDimensions body = presetBody(Sex::Male, 50);
  const AvatarModel m = avatar(false, body);
  const JointStrength s(m);
  EXPECT_NEAR(s.bodyWeightTimesStature_Nm(), 76.5 * kG * 1.715, 1e-9);
  EXPECT_NEAR(s.bodyWeightTimesStature_Nm(), 1287, 0.5);
  for (const Placement& p : kPlacements) {
    const TableRow& r = row(p.row);
    const double peak = r.c1 * mgh(body);
    EXPECT_NEAR(capacity(s, p, m, r.c3, 0.0), peak, 1e-9 * peak) << p.row;
    EXPECT_NEAR(capacity(s, p, m, r.c3, 0.0), p.printed_peak_Nm, 0.6) << p.row;
    for (double dq : {-0.2, -0.05, 0.05, 0.2}) {
      EXPECT_LT(capacity(s, p, m, r.c3 + dq, 0.0), peak) << p.row << " dq " << dq;
      EXPECT_NEAR(capacity(s, p, m, r.c3 + dq, 0.0), peak * std::cos(r.c2 * dq), 1e-9 * peak)
          << p.row;
    }
    // The other side of the limit is another row: it does not peak here with this value.
    const int k = m.dofIndex(p.dof);
    const double other = p.positive ? -s.minTorque(k, r.c3, 0.0) : s.maxTorque(k, r.c3, 0.0);
    EXPECT_GT(std::abs(other - peak), 1.0) << p.row;
  }
  // Physical reading of the mapping: knee extensors strongest in flexion, not near full extension.
  const int knee = m.dofIndex("knee_flexion_r");
  EXPECT_LT(s.minTorque(knee, 65 * kPi / 180, 0), 2.0 * s.minTorque(knee, 10 * kPi / 180, 0));
  const int ankle = m.dofIndex("ankle_dorsiflexion_r");
  EXPECT_LT(s.minTorque(ankle, 15 * kPi / 180, 0), s.minTorque(ankle, -30 * kPi / 180, 0));
}

TEST(JointStrength, AngleFloorKeepsCapacityAtTheEndsOfTheRange) {
  const BodyDimensions body = presetBody(Sex::Male, 50);
  const AvatarModel m = avatar(false, body);
  const JointStrength s(m);
  // Hip flexion at 120 deg: Anderson's cosine is negative; the floor leaves 20% of the peak.
  const TableRow& r = row("hip_flexion");
  const double q = 120 * kPi / 180;
  ASSERT_LT(std::cos(r.c2 * (q - r.c3)), 0.0);
  EXPECT_NEAR(s.maxTorque(m.dofIndex("hip_flexion_r"), q, 0.0), 0.2 * r.c1 * mgh(body), 1e-9);
  // ...and far from the peak the floor holds rather than the cosine rising again.
  EXPECT_NEAR(s.maxTorque(m.dofIndex("hip_flexion_r"), r.c3 + 4.0 / r.c2, 0.0),
              0.2 * r.c1 * mgh(body), 1e-9);
}

TEST(JointStrength, VelocityFactorPublishedValues) {
  for (const TableRow& r : kTable) {
    EXPECT_NEAR(andersonVelocityFactor(r.c4, r.c4, r.c5, r.c6), 0.75, 1e-12) << r.name;
    EXPECT_NEAR(andersonVelocityFactor(r.c5, r.c4, r.c5, r.c6), 0.5, 1e-12) << r.name;
    EXPECT_DOUBLE_EQ(andersonVelocityFactor(0.0, r.c4, r.c5, r.c6), 1.0);
    for (double w : {-3.0, -1.0, -0.2, 0.7, 2.5}) {
      EXPECT_NEAR(andersonVelocityFactor(w, r.c4, r.c5, r.c6), publishedVelocityFactor(w, r),
                  1e-14);
    }
  }
}

TEST(JointStrength, VelocityFactorOnTheLimits) {
  const BodyDimensions body = presetBody(Sex::Male, 50);
  const AvatarModel m = avatar(false, body);
  const JointStrength s(m);
  for (const Placement& p : kPlacements) {
    const TableRow& r = row(p.row);
    const double iso = r.c1 * mgh(body);
    // Concentric: 75% at C4, 50% at C5.
    EXPECT_NEAR(capacity(s, p, m, r.c3, r.c4), 0.75 * iso, 1e-9 * iso) << p.row;
    EXPECT_NEAR(capacity(s, p, m, r.c3, r.c5), 0.5 * iso, 1e-9 * iso) << p.row;
    // Eccentric: the published factor, held at its first maximum.
    for (double omega : {-0.3, -1.0, -2.0, -4.0, -8.0, -20.0}) {
      EXPECT_NEAR(capacity(s, p, m, r.c3, omega), heldEccentricFactor(omega, r) * iso, 1e-6 * iso)
          << p.row << " omega " << omega;
      EXPECT_GE(capacity(s, p, m, r.c3, omega), iso * (1 - 1e-12)) << p.row;
    }
  }
  // Eccentric above isometric where the published formula rises at first (C6 larger than the
  // concentric slope (C5 - C4)/(2 C4 C5)): hip extension and flexion, knee flexion, dorsiflexion.
  for (const char* name : {"hip_extension", "hip_flexion", "knee_flexion", "ankle_dorsiflexion"}) {
    const TableRow& r = row(name);
    ASSERT_GT(r.c6, (r.c5 - r.c4) / (2 * r.c4 * r.c5)) << name;
    for (const Placement& p : kPlacements) {
      if (std::string(p.row) != name) continue;
      const double iso = r.c1 * mgh(body);
      EXPECT_GT(capacity(s, p, m, r.c3, -0.5), 1.01 * iso) << name;
      EXPECT_NEAR(capacity(s, p, m, r.c3, -0.5), publishedVelocityFactor(-0.5, r) * iso,
                  1e-9 * iso);
      EXPECT_GT(capacity(s, p, m, r.c3, -10.0), 1.01 * iso) << name;
    }
  }
  // Knee extension and plantarflexion: the published formula falls from omega = 0, so eccentric
  // strength is held at the isometric value.
  for (const char* name : {"knee_extension", "ankle_plantarflexion"}) {
    const TableRow& r = row(name);
    EXPECT_LT(publishedVelocityFactor(-0.5, r), 1.0) << name;
    for (const Placement& p : kPlacements) {
      if (std::string(p.row) == name) {
        EXPECT_NEAR(capacity(s, p, m, r.c3, -0.5), r.c1 * mgh(body), 1e-9) << name;
      }
    }
  }
  // Hip extension: the published concentric factor crosses zero at 2 C4 C5/(3 C4 - C5) = 6.52
  // rad/s; beyond it the capacity is zero, not negative.
  const TableRow& he = row("hip_extension");
  const double zero = 2 * he.c4 * he.c5 / (3 * he.c4 - he.c5);
  EXPECT_NEAR(zero, 6.52, 0.01);
  EXPECT_LT(publishedVelocityFactor(zero + 1, he), 0.0);
  EXPECT_EQ(capacity(s, kPlacements[0], m, he.c3, zero + 1), 0.0);
  EXPECT_GT(capacity(s, kPlacements[0], m, he.c3, zero - 0.1), 0.0);
}

TEST(JointStrength, ConcentricDirectionMapping) {
  const AvatarModel m = avatar(false, presetBody(Sex::Male, 50));
  const JointStrength s(m);
  const int hip = m.dofIndex("hip_flexion_r");
  const double q = 0.5;
  // Moving into flexion (u > 0): flexion is concentric (weaker), extension eccentric (stronger).
  EXPECT_LT(s.maxTorque(hip, q, 1.0), s.maxTorque(hip, q, 0.0));
  EXPECT_LT(s.minTorque(hip, q, 1.0), s.minTorque(hip, q, 0.0));  // more negative
  // Moving into extension (u < 0): the reverse.
  EXPECT_GT(s.maxTorque(hip, q, -1.0), s.maxTorque(hip, q, 0.0));
  EXPECT_GT(s.minTorque(hip, q, -1.0), s.minTorque(hip, q, 0.0));
  // Exact values: flexion capacity at u = 1 is the concentric factor of the hip flexion row, and
  // extension capacity the eccentric factor of the hip extension row at omega = -1.
  const TableRow& hf = row("hip_flexion");
  const TableRow& he = row("hip_extension");
  const double g = mgh(presetBody(Sex::Male, 50));
  EXPECT_NEAR(s.maxTorque(hip, q, 1.0),
              hf.c1 * g * std::cos(hf.c2 * (q - hf.c3)) * publishedVelocityFactor(1.0, hf), 1e-9);
  EXPECT_NEAR(s.minTorque(hip, q, 1.0),
              -he.c1 * g * std::cos(he.c2 * (q - he.c3)) * publishedVelocityFactor(-1.0, he), 1e-9);
  // Knee and ankle: moving in the positive sense lowers the positive capacity.
  for (const char* dof : {"knee_flexion_r", "ankle_dorsiflexion_r"}) {
    const int k = m.dofIndex(dof);
    EXPECT_LT(s.maxTorque(k, 0.2, 2.0), s.maxTorque(k, 0.2, 0.0)) << dof;
    // Capacity in the negative sense: lower when moving that way, not lower when moving the other.
    EXPECT_LT(-s.minTorque(k, 0.2, -2.0), -0.99 * s.minTorque(k, 0.2, 0.0)) << dof;
    EXPECT_GE(-s.minTorque(k, 0.2, 2.0), -s.minTorque(k, 0.2, 0.0) * (1 - 1e-12)) << dof;
  }
}

TEST(JointStrength, LeftAndRightAreIdentical) {
  const AvatarModel m = avatar(true, presetBody(Sex::Female, 50));
  const JointStrength s(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int pairs = 0;
  for (int k = 0; k < m.numDofs(); ++k) {
    const std::string name = m.dof(k).name;
    if (name.size() < 2 || name.substr(name.size() - 2) != "_r") continue;
    const int l = m.dofIndex(name.substr(0, name.size() - 2) + "_l");
    ++pairs;
    for (int i = 0; i < 20; ++i) {
      const double q = m.dof(k).lower + unit(rng) * (m.dof(k).upper - m.dof(k).lower);
      const double u = -5 + 10 * unit(rng);
      EXPECT_EQ(s.maxTorque(k, q, u), s.maxTorque(l, q, u)) << name;
      EXPECT_EQ(s.minTorque(k, q, u), s.minTorque(l, q, u)) << name;
    }
  }
  EXPECT_EQ(pairs, 7 + 9 + 25);
}

TEST(JointStrength, WomenAreWeaker) {
  // Same body, other sex: Anderson rows by the women's C1, generic curves by 0.62.
  const BodyDimensions man{Sex::Male, 1.70, 70.0}, woman{Sex::Female, 1.70, 70.0};
  const AvatarModel mm = avatar(false, man), mw = avatar(false, woman);
  const JointStrength sm(mm), sw(mw);
  for (const Placement& p : kPlacements) {
    const TableRow& r = row(p.row);
    EXPECT_NEAR(capacity(sw, p, mw, r.c3, 0.0) / capacity(sm, p, mm, r.c3, 0.0), r.c1_women / r.c1,
                1e-12)
        << p.row;
  }
  const int elbow = mm.dofIndex("elbow_flexion_r");
  EXPECT_NEAR(sw.maxTorque(elbow, 1.4, 0.3) / sm.maxTorque(elbow, 1.4, 0.3), 0.62, 1e-12);
  // The reference women (ANSUR II 50th percentile) are weaker than the 50th-percentile man in
  // every direction of every actuated DOF, Anderson rows included.
  const AvatarModel m50 = avatar(true, presetBody(Sex::Male, 50));
  const AvatarModel f50 = avatar(true, presetBody(Sex::Female, 50));
  const JointStrength s50(m50), t50(f50);
  for (int k = 0; k < m50.numDofs(); ++k) {
    if (!s50.isActuated(k)) continue;
    EXPECT_LT(t50.maxTorque(k, 0.1, 0.0), s50.maxTorque(k, 0.1, 0.0)) << m50.dof(k).name;
    EXPECT_GT(t50.minTorque(k, 0.1, 0.0), s50.minTorque(k, 0.1, 0.0)) << m50.dof(k).name;
  }
}

TEST(JointStrength, GenericPeaksScaleWithBodyWeightTimesStature) {
  const BodyDimensions p50 = presetBody(Sex::Male, 50), p95 = presetBody(Sex::Male, 95);
  const AvatarModel m50 = avatar(false, p50), m95 = avatar(false, p95);
  const JointStrength s50(m50), s95(m95);
  // elbow_flexion_* positive: 70 N m at 80 deg for the reference man (the strength file).
  const int k = m50.dofIndex("elbow_flexion_r");
  EXPECT_NEAR(s50.maxTorque(k, 80 * kPi / 180, 0.0), 70.0, 1e-9);
  EXPECT_NEAR(s95.maxTorque(k, 80 * kPi / 180, 0.0), 70.0 * mgh(p95) / mgh(p50), 1e-9);
  // Anderson rows scale the same way.
  const TableRow& r = row("knee_extension");
  const int knee = m95.dofIndex("knee_flexion_l");
  EXPECT_NEAR(-s95.minTorque(knee, r.c3, 0.0), r.c1 * mgh(p95), 1e-9);
}

TEST(JointStrength, GenericVelocityShapeIsTheMeanOfAndersonsRows) {
  const AvatarModel m = avatar(false, presetBody(Sex::Male, 50));
  const JointStrength s(m);
  double c4 = 0, c5 = 0, c6 = 0;
  for (const TableRow& r : kTable) {
    c4 += r.c4 / 6;
    c5 += r.c5 / 6;
    c6 += r.c6 / 6;
  }
  const StrengthCurve& c = s.positiveCurve(m.dofIndex("shoulder_flexion_r"));
  EXPECT_NEAR(c.c4_rad_s(), c4, 1e-4);
  EXPECT_NEAR(c.c5_rad_s(), c5, 1e-4);
  EXPECT_NEAR(c.c6_s_rad(), c6, 1e-4);
  EXPECT_NEAR(c.velocityFactor(c.c4_rad_s()), 0.75, 1e-12);
  EXPECT_NEAR(c.velocityFactor(c.c5_rad_s()), 0.5, 1e-12);
  EXPECT_GT(c.velocityFactor(-1.0), 1.0);
}

TEST(JointStrength, EveryActuatedDofOfBothModelsHasStrength) {
  for (bool hands : {false, true}) {
    for (Sex sex : {Sex::Male, Sex::Female}) {
      const AvatarModel m = avatar(hands, presetBody(sex, 5));
      const JointStrength s(m);
      ASSERT_EQ(s.numDofs(), m.numDofs());
      int actuated = 0;
      std::mt19937 rng(hands ? 11 : 3);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      for (int k = 0; k < m.numDofs(); ++k) {
        const bool global = m.branches()[m.dof(k).branch].name == "global";
        EXPECT_EQ(s.isActuated(k), !global) << m.dof(k).name;
        if (global) {
          EXPECT_EQ(s.maxTorque(k, 0.3, 1.0), 0.0);
          EXPECT_EQ(s.minTorque(k, 0.3, 1.0), 0.0);
          continue;
        }
        ++actuated;
        for (int i = 0; i < 200; ++i) {
          const double q = m.dof(k).lower + unit(rng) * (m.dof(k).upper - m.dof(k).lower);
          const double u = -5 + 10 * unit(rng);
          EXPECT_GT(s.maxTorque(k, q, u), 0.0) << m.dof(k).name << " q " << q << " u " << u;
          EXPECT_LT(s.minTorque(k, q, u), 0.0) << m.dof(k).name << " q " << q << " u " << u;
        }
      }
      EXPECT_EQ(actuated, hands ? 99 : 49);
    }
  }
}

TEST(JointStrength, GenericCosinesStayPositiveOverTheRange) {
  const AvatarModel m = avatar(true, presetBody(Sex::Male, 50));
  const JointStrength s(m);
  for (int k = 0; k < m.numDofs(); ++k) {
    if (!s.isActuated(k)) continue;
    for (const StrengthCurve* c : {&s.positiveCurve(k), &s.negativeCurve(k)}) {
      if (c->label().rfind("anderson", 0) == 0) continue;
      const double reach = std::max(std::abs(m.dof(k).lower - c->peakAngle_rad()),
                                    std::abs(m.dof(k).upper - c->peakAngle_rad()));
      EXPECT_LT(c->width() * reach, kPi / 2) << m.dof(k).name << " " << c->label();
    }
  }
}

TEST(JointStrength, LimitsVectorMatchesPerDofAndDoesNotAllocate) {
  const AvatarModel m = avatar(true, presetBody(Sex::Male, 50));
  const JointStrength s(m);
  const int n = m.numDofs();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q(n), u(n);
  for (int k = 0; k < n; ++k) {
    const double lo = std::max(m.dof(k).lower, -1.0), hi = std::min(m.dof(k).upper, 1.0);
    q[k] = lo + unit(rng) * (hi - lo);
    u[k] = -5 + 10 * unit(rng);
  }
  Eigen::VectorXd lo(n), hi(n), a(n), b(n), c(n), d(n);
  g_allocations = 0;
  g_count_allocations = true;
  s.limits(q, u, lo, hi);
  s.limitDerivatives(q, u, a, b, c, d);
  g_count_allocations = false;
  EXPECT_EQ(g_allocations, 0);
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(lo[k], s.minTorque(k, q[k], u[k]));
    EXPECT_EQ(hi[k], s.maxTorque(k, q[k], u[k]));
    double dq = 0, du = 0;
    s.maxTorqueDerivatives(k, q[k], u[k], dq, du);
    EXPECT_EQ(c[k], dq);
    EXPECT_EQ(d[k], du);
  }
  Eigen::VectorXd empty_lo, empty_hi;
  s.limits(q, u, empty_lo, empty_hi);
  EXPECT_EQ(empty_lo.size(), n);
  EXPECT_THROW(s.limits(q.head(3), u, lo, hi), std::invalid_argument);
}

TEST(JointStrength, ScaleMultipliesBothLimits) {
  const AvatarModel m = avatar(false, presetBody(Sex::Male, 50));
  JointStrength s(m);
  const int k = m.dofIndex("shoulder_abduction_l");
  const double hi = s.maxTorque(k, 0.4, -0.7), lo = s.minTorque(k, 0.4, -0.7);
  EXPECT_EQ(s.scale(k), 1.0);
  s.setScale(k, 0.8);
  EXPECT_DOUBLE_EQ(s.maxTorque(k, 0.4, -0.7), 0.8 * hi);
  EXPECT_DOUBLE_EQ(s.minTorque(k, 0.4, -0.7), 0.8 * lo);
  double dq = 0, du = 0, dq1 = 0, du1 = 0;
  s.maxTorqueDerivatives(k, 0.4, -0.7, dq, du);
  s.setScale(k, 1.0);
  s.maxTorqueDerivatives(k, 0.4, -0.7, dq1, du1);
  EXPECT_DOUBLE_EQ(dq, 0.8 * dq1);
  EXPECT_DOUBLE_EQ(du, 0.8 * du1);
  const int other = m.dofIndex("knee_flexion_r");
  const double knee = s.maxTorque(other, 0.5, 0.0);
  s.setScaleAll(0.5);
  EXPECT_DOUBLE_EQ(s.maxTorque(other, 0.5, 0.0), 0.5 * knee);
  EXPECT_DOUBLE_EQ(s.maxTorque(k, 0.4, -0.7), 0.5 * hi);
  s.setScale(k, 0.0);
  EXPECT_EQ(s.maxTorque(k, 0.4, -0.7), 0.0);
  for (double bad :
       {-0.1, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    try {
      s.setScale(k, bad);
      ADD_FAILURE() << "scale " << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("shoulder_abduction_l"), std::string::npos) << what;
      std::ostringstream value;
      value << bad;
      EXPECT_NE(what.find(value.str()), std::string::npos) << what;
    }
    EXPECT_THROW(s.setScaleAll(bad), std::invalid_argument);
  }
  EXPECT_EQ(s.scale(k), 0.0);
  EXPECT_THROW(s.setScale(m.numDofs(), 1.0), std::out_of_range);
}

TEST(JointStrength, DerivativesMatchFiniteDifferences) {
  for (bool hands : {false, true}) {
    const AvatarModel m = avatar(hands, presetBody(Sex::Female, 95));
    JointStrength s(m);
    s.setScaleAll(0.9);
    std::mt19937 rng(hands ? 17 : 19);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double h = 1e-6;
    int checked = 0, skipped = 0;
    for (int k = 0; k < m.numDofs(); ++k) {
      if (!s.isActuated(k)) continue;
      for (int i = 0; i < 40; ++i) {
        const double q = m.dof(k).lower + unit(rng) * (m.dof(k).upper - m.dof(k).lower);
        const double u = -5 + 10 * unit(rng);
        for (bool upper : {true, false}) {
          auto f = [&](double qq, double uu) {
            return upper ? s.maxTorque(k, qq, uu) : s.minTorque(k, qq, uu);
          };
          double dq = 0, du = 0;
          if (upper) {
            s.maxTorqueDerivatives(k, q, u, dq, du);
          } else {
            s.minTorqueDerivatives(k, q, u, dq, du);
          }
          const double value = std::abs(f(q, u));
          for (int which = 0; which < 2; ++which) {
            auto at = [&](double t) { return which == 0 ? f(q + t, u) : f(q, u + t); };
            const double analytic = which == 0 ? dq : du;
            const double fwd = (at(h) - at(0)) / h, bwd = (at(0) - at(-h)) / h;
            const double central = (at(h) - at(-h)) / (2 * h);
            // A kink between -h and +h (the floor's edge, u = 0, a clipped speed): skip.
            if (std::abs(fwd - bwd) > 1e-4 * (value + std::abs(fwd) + std::abs(bwd))) {
              ++skipped;
              continue;
            }
            ++checked;
            EXPECT_NEAR(analytic, central, 1e-6 * (std::abs(central) + value) + 1e-9)
                << m.dof(k).name << (upper ? " max" : " min") << (which == 0 ? " d/dq" : " d/du")
                << " q " << q << " u " << u;
          }
        }
      }
    }
    EXPECT_GT(checked, 50 * skipped) << "skipped " << skipped;
  }
  // The derivative is not trivially zero: hip flexion at 0.4 rad, 1 rad/s.
  const AvatarModel m = avatar(false, presetBody(Sex::Male, 50));
  const JointStrength s(m);
  double dq = 0, du = 0;
  s.maxTorqueDerivatives(m.dofIndex("hip_flexion_r"), 0.4, 1.0, dq, du);
  EXPECT_LT(dq, -1.0);
  EXPECT_LT(du, -1.0);
}

// --- bad strength files ---------------------------------------------------------------------

std::string tempPath(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "dhsim_joint_strength_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

/// Index of the entry whose (first) match is `pattern` in the built-in file.
size_t entryIndex(const YAML::Node& root, const std::string& pattern) {
  const YAML::Node dofs = root["dofs"];
  for (size_t i = 0; i < dofs.size(); ++i) {
    const YAML::Node match = dofs[i]["match"];
    const std::string first =
        match.IsSequence() ? match[0].as<std::string>() : match.as<std::string>();
    if (first == pattern) return i;
  }
  throw std::invalid_argument("no entry " + pattern);
}

/// The built-in strength file edited by `edit`, saved under `name`.
std::string edited(const std::string& name, const std::function<void(YAML::Node&)>& edit) {
  YAML::Node root = YAML::LoadFile(builtinJointStrengthPath());
  edit(root);
  const std::string path = tempPath(name);
  std::ofstream(path) << YAML::Dump(root) << "\n";
  return path;
}

std::string errorOf(const std::string& path, bool hands = false) {
  try {
    JointStrength s(avatar(hands, presetBody(Sex::Male, 50)), path);
  } catch (const JointStrengthFileError& e) {
    return e.what();
  }
  return "";
}

void expectMentions(const std::string& message, std::initializer_list<std::string> parts) {
  EXPECT_FALSE(message.empty()) << "no error";
  for (const std::string& p : parts) EXPECT_NE(message.find(p), std::string::npos) << message;
}

TEST(JointStrengthFile, BuiltinFileLoadsUnchangedThroughTheEditor) {
  EXPECT_EQ(errorOf(edited("same.yaml", [](YAML::Node&) {})), "");
  EXPECT_EQ(errorOf(edited("same.yaml", [](YAML::Node&) {}), true), "");
}

TEST(JointStrengthFile, UnknownAndersonRow) {
  const std::string path = edited("row.yaml", [](YAML::Node& root) {
    root["dofs"][entryIndex(root, "knee_flexion_*")]["negative"]["anderson"] = "knee_extensoin";
  });
  expectMentions(errorOf(path), {path, "dofs[", "knee_flexion_*", "negative.anderson",
                                 "'knee_extensoin'", "knee_extension"});
}

TEST(JointStrengthFile, NegativePeak) {
  const std::string path = edited("peak.yaml", [](YAML::Node& root) {
    root["dofs"][entryIndex(root, "elbow_flexion_*")]["positive"]["generic"]["peak_Nm"] = -70;
  });
  expectMentions(errorOf(path), {path, "elbow_flexion_*", "positive.generic.peak_Nm", "-70"});
}

TEST(JointStrengthFile, PatternMatchingNothing) {
  const std::string path = edited("pattern.yaml", [](YAML::Node& root) {
    root["dofs"][entryIndex(root, "hip_rotation_*")]["match"] = "hip_rotaton_*";
  });
  expectMentions(errorOf(path), {path, "hip_rotaton_*", "matches no actuated DOF"});
  // Finger entries are optional for the 55-DOF model, but not once that is taken away.
  const std::string fingers = edited("fingers.yaml", [](YAML::Node& root) {
    root["dofs"][entryIndex(root, "thumb_ip_flexion_*")]["optional"] = false;
  });
  EXPECT_EQ(errorOf(fingers, true), "");
  expectMentions(errorOf(fingers, false), {fingers, "thumb_ip_flexion_*", "matches no"});
}

TEST(JointStrengthFile, MissingDof) {
  const std::string path = edited("missing.yaml", [](YAML::Node& root) {
    const size_t skip = entryIndex(root, "subtalar_inversion_*");
    YAML::Node kept(YAML::NodeType::Sequence);
    for (size_t i = 0; i < root["dofs"].size(); ++i) {
      if (i != skip) kept.push_back(root["dofs"][i]);
    }
    root["dofs"] = kept;
  });
  expectMentions(errorOf(path), {path, "subtalar_inversion_r", "no strength entry"});
  // A finger DOF without an entry in the 105-DOF model.
  const std::string hand = edited("hand.yaml", [](YAML::Node& root) {
    root["dofs"][entryIndex(root, "little_dip_flexion_*")]["match"] = "little_dip_flexion_r";
  });
  expectMentions(errorOf(hand, true), {hand, "little_dip_flexion_l", "no strength entry"});
}

TEST(JointStrengthFile, AmbiguousAndOverridingEntries) {
  const std::string twice = edited("twice.yaml", [](YAML::Node& root) {
    YAML::Node extra = YAML::Clone(root["dofs"][entryIndex(root, "hip_rotation_*")]);
    extra["match"] = "hip_rot*_r";
    root["dofs"].push_back(extra);
  });
  expectMentions(errorOf(twice), {twice, "hip_rot*_r", "hip_rotation_*", "hip_rotation_r"});
  // An exact name overrides a pattern.
  const std::string exact = edited("exact.yaml", [](YAML::Node& root) {
    YAML::Node extra = YAML::Clone(root["dofs"][entryIndex(root, "elbow_flexion_*")]);
    extra["match"] = "elbow_flexion_l";
    extra["positive"]["generic"]["peak_Nm"] = 35;
    root["dofs"].push_back(extra);
  });
  const AvatarModel m = avatar(false, presetBody(Sex::Male, 50));
  const JointStrength s(m, exact);
  EXPECT_NEAR(s.maxTorque(m.dofIndex("elbow_flexion_l"), 80 * kPi / 180, 0), 35.0, 1e-9);
  EXPECT_NEAR(s.maxTorque(m.dofIndex("elbow_flexion_r"), 80 * kPi / 180, 0), 70.0, 1e-9);
}

TEST(JointStrengthFile, MalformedEntries) {
  const std::string missing = edited("noneg.yaml", [](YAML::Node& root) {
    root["dofs"][entryIndex(root, "wrist_flexion_*")].remove("negative");
  });
  expectMentions(errorOf(missing), {missing, "wrist_flexion_*", "negative", "missing field"});
  const std::string misspelt = edited("misspelt.yaml", [](YAML::Node& root) {
    root["dofs"][entryIndex(root, "wrist_flexion_*")]["positive"]["generic"]["peak_nm"] = 3;
  });
  expectMentions(errorOf(misspelt), {misspelt, "peak_nm", "unknown field"});
  const std::string both = edited("both.yaml", [](YAML::Node& root) {
    root["dofs"][entryIndex(root, "knee_flexion_*")]["positive"]["generic"]["peak_Nm"] = 3;
  });
  expectMentions(errorOf(both), {both, "knee_flexion_*", "exactly one"});
  const std::string nosource = edited("nosource.yaml", [](YAML::Node& root) {
    root["dofs"][entryIndex(root, "wrist_flexion_*")]["positive"]["generic"].remove("source");
  });
  expectMentions(errorOf(nosource), {nosource, "source", "missing field"});
  const std::string width = edited("width.yaml", [](YAML::Node& root) {
    root["dofs"][entryIndex(root, "wrist_flexion_*")]["positive"]["generic"]["width"] = "wide";
  });
  expectMentions(errorOf(width), {width, "width", "'wide' is not a number"});
  const std::string floor =
      edited("floor.yaml", [](YAML::Node& root) { root["angle_floor"] = 1.5; });
  expectMentions(errorOf(floor), {floor, "angle_floor", "1.5"});
  const std::string velocity = edited("velocity.yaml", [](YAML::Node& root) {
    root["generic_velocity"]["c5"] = 1.0;  // below C4
  });
  expectMentions(errorOf(velocity), {velocity, "generic_velocity", "C5 (rad/s) = 1:", "1.4807"});
  const std::string absent = tempPath("does_not_exist.yaml");
  expectMentions(errorOf(absent), {absent, "cannot be read"});
}

}  // namespace
}  // namespace dhsim::models
