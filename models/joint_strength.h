#pragma once
// Dynamic joint strength: the active torque limits tau_min(q, u) <= tau <= tau_max(q, u) of every
// actuated (non-global) DOF, from the Anderson, Madigan & Nussbaum (2007) torque-angle-velocity
// surfaces for hip, knee and ankle and a generic surface of the same form for the other joints.
//
// Each direction of a DOF has a capacity curve (N m, >= 0)
//   T(theta, omega) = T0 * a(theta) * v(omega)
//   a(theta) = max(cos(C2 (theta - C3)), floor)   (the floor also beyond |C2 (theta - C3)| >= pi/2)
//   v(omega) = Anderson's velocity factor, omega > 0 concentric (moving in the torque's direction)
// For a DOF at angle q (rad) and speed u (rad/s):
//   tau_max(q, u) = +s T_pos(q, +u) >= 0      torque in the DOF's positive sense (flexion for
//   tau_min(q, u) = -s T_neg(q, -u) <= 0      hip_flexion_r), and in its negative sense
// with s the DOF's strength scale. Passive joint moments are not part of these limits.
//
// The curves are assigned to DOFs by a YAML strength file (models/data/joint_strength.yaml, whose
// header documents the format, the sources and the guards on Anderson's extrapolation).

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/avatar_model.h"
#include "models/scalar_value.h"

namespace dhsim::models {

/// A malformed strength file or one that does not fit the model. what() names the file, the entry
/// and the value.
class JointStrengthFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Standard gravity used in Anderson's normalization m g h, m/s^2.
constexpr double kStandardGravity_m_s2 = 9.80665;

/// One exertion of Anderson et al. 2007 (J Biomech 40:3105), Table 3, young adults (18-25 y).
/// Anderson's angle conventions: hip flexion positive (0 = standing), knee flexion positive
/// (0 = full extension), ankle dorsiflexion positive (0 = neutral); omega > 0 is concentric.
struct AndersonRow {
  const char* name;       ///< hip_extension, hip_flexion, knee_extension, knee_flexion,
                          ///< ankle_plantarflexion, ankle_dorsiflexion
  double c1;              ///< peak isometric torque of young men / (m g h)
  double c2;              ///< angular frequency of the cosine, 1/rad
  double c3_rad;          ///< angle of the peak
  double c4_rad_s;        ///< concentric speed at 75% of isometric
  double c5_rad_s;        ///< concentric speed at 50% of isometric
  double c6_s_rad;        ///< eccentric term
  double b1, k1, b2, k2;  ///< passive terms B1 exp(k1 theta) + B2 exp(k2 theta) as tabulated
  double c1_female;       ///< peak isometric torque of young women / (m g h)
};

/// The six rows, in the order above.
const std::vector<AndersonRow>& anderson2007Rows();
/// Row by name; throws std::invalid_argument for an unknown name.
const AndersonRow& anderson2007Row(const std::string& name);

/// Anderson's velocity factor exactly as published, without the guards the limits apply:
///   omega >= 0: (2 C4 C5 + omega (C5 - 3 C4)) / (2 C4 C5 + omega (2 C5 - 4 C4))
///   omega <  0: (1 - C6 omega) (2 C4 C5 - omega (C5 - 3 C4)) / (2 C4 C5 - omega (2 C5 - 4 C4))
/// omega in rad/s, > 0 concentric. Equals 0.75 at C4 and 0.5 at C5.
double andersonVelocityFactor(double omega_rad_s, double c4_rad_s, double c5_rad_s,
                              double c6_s_rad);

/// Anderson's passive expression B1 exp(k1 theta) + B2 exp(k2 theta) for `row` at theta (rad), in
/// the table's units and sign. Not part of the actuator limits; the tabulated magnitudes (a few
/// units near neutral) suggest N m rather than a fraction of m g h, which has not been checked
/// against the paper.
double andersonPassiveExpression(const AndersonRow& row, double theta_rad);

/// Capacity of one direction of one DOF: T(theta, omega) = peak_Nm a(theta) v(omega), N m >= 0.
class StrengthCurve {
 public:
  StrengthCurve() = default;
  /// peak_Nm > 0 for this body; width (C2) > 0, 1/rad; angle_floor in (0, 1]; 0 < c4 < c5;
  /// c6 >= 0. Throws std::invalid_argument (message naming the parameter and value) otherwise, or
  /// when the eccentric branch grows without bound (c5 >= 3 c4 while it rises at omega = 0).
  StrengthCurve(std::string label, double peak_Nm, double peak_angle_rad, double width,
                double angle_floor, double c4_rad_s, double c5_rad_s, double c6_s_rad);

  /// "anderson <row>" or "generic", for messages and reports.
  const std::string& label() const { return label_; }
  double peak_Nm() const { return peak_Nm_; }
  double peakAngle_rad() const { return peak_angle_rad_; }
  double width() const { return width_; }
  double angleFloor() const { return angle_floor_; }
  double c4_rad_s() const { return c4_; }
  double c5_rad_s() const { return c5_; }
  double c6_s_rad() const { return c6_; }
  /// Concentric speed beyond which v = 0 (where Anderson's factor crosses zero), rad/s; +inf if
  /// it never does.
  double maxConcentricSpeed_rad_s() const { return concentric_zero_; }
  /// Lengthening speed (rad/s, >= 0) beyond which the eccentric factor is held, and its value.
  double eccentricHoldSpeed_rad_s() const { return eccentric_hold_speed_; }
  double eccentricHoldFactor() const { return eccentric_hold_factor_; }

  /// a(theta) in [floor, 1], for any scalar type T (double, or dual numbers for derivatives).
  template <class T>
  T angleFactorAt(const T& theta_rad) const;
  /// v(omega) >= 0: Anderson's factor concentric, 0 beyond maxConcentricSpeed; eccentric,
  /// Anderson's factor up to the lengthening speed where it peaks, held at that peak beyond.
  template <class T>
  T velocityFactorAt(const T& omega_rad_s) const;
  /// T(theta, omega) = peak a(theta) v(omega), N m.
  template <class T>
  T capacityAt(const T& theta_rad, const T& omega_rad_s) const {
    return T(peak_Nm_) * angleFactorAt(theta_rad) * velocityFactorAt(omega_rad_s);
  }

  /// a(theta); its analytic derivative *d_dtheta (1/rad) if non-null.
  double angleFactor(double theta_rad, double* d_dtheta = nullptr) const;
  /// v(omega); its analytic derivative *d_domega (s/rad) if non-null.
  double velocityFactor(double omega_rad_s, double* d_domega = nullptr) const;
  /// T(theta, omega), N m; analytic partial derivatives (N m/rad, N m s/rad) if non-null.
  double capacity(double theta_rad, double omega_rad_s, double* d_dtheta = nullptr,
                  double* d_domega = nullptr) const;

 private:
  std::string label_;
  double peak_Nm_ = 0.0, peak_angle_rad_ = 0.0, width_ = 1.0, angle_floor_ = 1.0;
  double c4_ = 1.0, c5_ = 2.0, c6_ = 0.0;
  double cutoff_ = 0.0;                 ///< |C2 (theta - C3)| at which the cosine meets the floor
  double a_ = 0.0, b_ = 0.0, d_ = 0.0;  ///< 2 C4 C5, C5 - 3 C4, 2 C5 - 4 C4
  double concentric_zero_ = 0.0, eccentric_hold_speed_ = 0.0, eccentric_hold_factor_ = 1.0;
};

template <class T>
T StrengthCurve::angleFactorAt(const T& theta_rad) const {
  using std::cos;
  const T x = T(width_) * (theta_rad - T(peak_angle_rad_));
  if (std::abs(scalarValue(x)) >= cutoff_) return T(angle_floor_);
  return cos(x);
}

template <class T>
T StrengthCurve::velocityFactorAt(const T& omega_rad_s) const {
  const double omega = scalarValue(omega_rad_s);
  if (omega >= 0.0) {
    if (omega >= concentric_zero_) return T(0.0);
    return (T(a_) + T(b_) * omega_rad_s) / (T(a_) + T(d_) * omega_rad_s);
  }
  const T w = -omega_rad_s;
  if (-omega >= eccentric_hold_speed_) return T(eccentric_hold_factor_);
  return (T(1.0) + T(c6_) * w) * (T(a_) + T(b_) * w) / (T(a_) + T(d_) * w);
}

/// Path of the built-in strength file (models/data/joint_strength.yaml).
std::string builtinJointStrengthPath();

/// Strength limits of every DOF of one avatar. Immutable curves, mutable per-DOF scale; the const
/// methods allocate nothing and may run concurrently.
class JointStrength {
 public:
  /// Assigns a curve per direction to every non-global DOF of `model` from `strength_file`,
  /// scaled to the model's body (sex, mass, stature). Throws JointStrengthFileError naming the
  /// file, the entry and the value (bad field, unknown Anderson row, negative peak, a pattern
  /// that matches no DOF, a DOF matched twice or not at all).
  explicit JointStrength(const AvatarModel& model,
                         const std::string& strength_file = builtinJointStrengthPath());

  const std::string& source() const { return source_; }
  /// m g h of the body (N m), Anderson's normalization.
  double bodyWeightTimesStature_Nm() const { return mgh_; }

  /// All DOFs of the model, global ones included (they have no strength).
  int numDofs() const { return static_cast<int>(dofs_.size()); }
  const std::string& dofName(int dof) const;
  /// False for the DOFs of branch "global".
  bool isActuated(int dof) const;
  /// Curve of the positive / negative direction; throws std::invalid_argument for a global DOF.
  const StrengthCurve& positiveCurve(int dof) const;
  const StrengthCurve& negativeCurve(int dof) const;

  /// tau_min(q, u) <= 0 and tau_max(q, u) >= 0 (N m) of one DOF at joint angle q (rad) and
  /// speed u (rad/s), for any scalar type T; 0 for global DOFs. No bounds check on `dof`.
  template <class T>
  void limitsAt(int dof, const T& q, const T& u, T& tau_min, T& tau_max) const {
    const Dof& d = dofs_[dof];
    if (!d.actuated) {
      tau_min = tau_max = T(0.0);
      return;
    }
    tau_max = T(d.scale) * d.positive.capacityAt(q, u);
    tau_min = T(-d.scale) * d.negative.capacityAt(q, T(-u));
  }

  /// tau_max(q, u) >= 0 (N m) at joint angle q (rad) and speed u (rad/s); 0 for global DOFs.
  double maxTorque(int dof, double q, double u) const;
  /// tau_min(q, u) <= 0 (N m); 0 for global DOFs.
  double minTorque(int dof, double q, double u) const;
  /// d tau_max/dq (N m/rad) and d tau_max/du (N m s/rad). At the curves' kinks (u = 0, the angle
  /// floor's edge, the speeds where v is clipped or held) these are one-sided.
  void maxTorqueDerivatives(int dof, double q, double u, double& d_dq, double& d_du) const;
  void minTorqueDerivatives(int dof, double q, double u, double& d_dq, double& d_du) const;

  /// Limits of all DOFs (dim numDofs each; q in rad, u in rad/s, limits in N m; 0 for global
  /// DOFs). No allocation when the outputs already have the right size.
  void limits(const Eigen::VectorXd& q, const Eigen::VectorXd& u, Eigen::VectorXd& tau_min,
              Eigen::VectorXd& tau_max) const;
  /// The limits' partial derivatives. Each limit depends on its own DOF only, so these are the
  /// diagonals of the Jacobians d tau/dq and d tau/du (dim numDofs each).
  void limitDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                        Eigen::VectorXd& dmin_dq, Eigen::VectorXd& dmin_du,
                        Eigen::VectorXd& dmax_dq, Eigen::VectorXd& dmax_du) const;

  /// Strength scale of a DOF (1 initially), multiplying both directions: percentiles, age,
  /// fatigue. Must be finite and >= 0, else std::invalid_argument naming the DOF and the value.
  void setScale(int dof, double scale);
  double scale(int dof) const;
  void setScaleAll(double scale);

 private:
  struct Dof {
    std::string name;
    bool actuated = false;
    StrengthCurve positive, negative;
    double scale = 1.0;
  };
  const Dof& at(int dof, const char* function) const;

  std::string source_;
  double mgh_ = 0.0;
  std::vector<Dof> dofs_;
};

}  // namespace dhsim::models
