#pragma once
// The differentiable twin of an AvatarSystem: the same frames, masses, equipment, gravity, passive
// joints, contact spheres and external loads, laid out as a chain of one-axis DH joints (each DOF
// turns about, or slides along, the z axis of its row's parent frame) for algorithms written once
// and templated on the scalar (twin_algorithms.h): double for values, fixed-size dual numbers for
// exact derivatives. Simbody's merged tree and this chain are parametrized by the same DH
// coordinates with qdot = u, so their dynamics are the same; the tests hold every number of the
// twin to Simbody's.
//
// Ground frame G as in AvatarSystem: x forward, y left, z up. Built once per AvatarSystem; it
// keeps no reference to it.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"

namespace dhsim::engine {

/// One DH row of the twin: X_PF(q) = J(q) X_PF0, J a rotation about (revolute) or a translation
/// along (prismatic) the parent frame's z axis by the joint variable.
struct TwinFrame {
  int parent = -1;  ///< frame index; -1: ground
  int dof = -1;     ///< joint variable; -1: a fixed row
  bool prismatic = false;
  Eigen::Matrix3d R_PF0 = Eigen::Matrix3d::Identity();  ///< the row's rotation at q = 0
  Eigen::Vector3d p_PF0_m = Eigen::Vector3d::Zero();    ///< its translation at q = 0, parent axes
  /// Segments and equipment moving with the frame.
  double mass_kg = 0.0;
  Eigen::Vector3d first_moment_F_kg_m = Eigen::Vector3d::Zero();  ///< mass x CoM, frame axes
  Eigen::Matrix3d inertia_F_kg_m2 = Eigen::Matrix3d::Zero();      ///< about the frame origin
};

/// Simbody's SmoothSphereHalfSpaceForce parameters: ContactOptions plus the smoothing constants
/// the force element keeps at their defaults (cf = 1e-5, bd = 300, bv = 50).
struct TwinContactParameters {
  double stiffness_N_m2 = 0.0;
  double dissipation_s_m = 0.0;
  double static_friction = 0.0;
  double dynamic_friction = 0.0;
  double viscous_friction_s_m = 0.0;
  double transition_velocity_m_s = 0.0;
  double cf = 1e-5;
  double bd = 300.0;
  double bv = 50.0;
};

/// A force and moment at a named point, ground axes.
struct TwinPointLoad {
  int point = -1;
  Eigen::Vector3d force_G_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_G_Nm = Eigen::Vector3d::Zero();
};

class MultibodyTwin {
 public:
  explicit MultibodyTwin(const AvatarSystem& avatar);

  const models::AvatarModel& model() const { return *model_; }
  int numDofs() const { return model_->numDofs(); }
  int numFrames() const { return static_cast<int>(frames_.size()); }
  const std::vector<TwinFrame>& frames() const { return frames_; }
  /// Frame index of each DOF's row.
  const std::vector<int>& dofFrames() const { return dof_frames_; }
  /// Per frame, the DOFs on the path from the ground to it, root first (its own DOF last).
  std::vector<std::vector<int>> dofPaths() const;
  const std::vector<PassiveJoint>& passiveJoints() const { return passive_; }
  const std::vector<ContactSphereInfo>& contactSpheres() const { return spheres_; }
  const TwinContactParameters& contactParameters() const { return contact_; }
  /// Gravity in ground, m/s^2 (zero without gravity); the algorithms give the ground the opposite
  /// acceleration instead.
  const Eigen::Vector3d& gravity_G_m_s2() const { return gravity_; }
  /// The AvatarSystem's external loads (setExternalLoads) evaluated at time t_s.
  std::vector<TwinPointLoad> externalLoadsAt(double t_s) const;
  /// The same into `loads` (no allocation once it has held them).
  void externalLoadsAt(double t_s, std::vector<TwinPointLoad>& loads) const;
  bool hasExternalLoads() const { return !external_loads_.empty(); }
  /// The AvatarSystem's strength model (its per-DOF scales as they are at each call), if the
  /// actuators are strength-limited.
  bool hasStrength() const { return strength_ != nullptr; }
  const models::JointStrength& strength() const;
  /// Dynamic strength of one DOF at q (rad or m) and u (rad/s or m/s), N m, and its exact partial
  /// derivatives (dual numbers over JointStrength::limitsAt).
  struct StrengthLimits {
    double tau_min = 0.0, tau_max = 0.0;
    double dmin_dq = 0.0, dmin_du = 0.0, dmax_dq = 0.0, dmax_du = 0.0;
  };
  StrengthLimits strengthLimits(int dof, double q, double u) const;
  /// Second derivatives of the same by (q, u) (2 x 2; q first), exact within the branch of the
  /// strength curves that (q, u) lies in (nested dual numbers): at a kink of the curves, such as
  /// the change of velocity law at u = 0, the branch of u >= 0.
  struct StrengthCurvature {
    Eigen::Matrix2d tau_min = Eigen::Matrix2d::Zero(), tau_max = Eigen::Matrix2d::Zero();
  };
  StrengthCurvature strengthCurvature(int dof, double q, double u) const;

  // -- double-precision queries (allocating; the hot paths use twin_algorithms.h) ---------------
  /// Position of a named point in ground at posture q (DH order), m.
  Eigen::Vector3d pointPosition(const Eigen::VectorXd& q, int point) const;
  /// d p_G / d q (3 x numDofs) of a named point.
  Eigen::MatrixXd pointJacobian(const Eigen::VectorXd& q, int point) const;
  /// tau = M(q) udot + C(q, u) - gravity - passive - contact - loads, DH order (N m or N).
  Eigen::VectorXd inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                  const Eigen::VectorXd& udot,
                                  const std::vector<TwinPointLoad>& loads = {}) const;
  /// Ground reaction per contact group in the order of AvatarSystem::contactLoads: force on the
  /// body and its moment about the ground origin, ground axes.
  std::vector<ContactLoad> contactLoads(const Eigen::VectorXd& q, const Eigen::VectorXd& u) const;

 private:
  std::shared_ptr<const models::AvatarModel> model_;
  std::vector<TwinFrame> frames_;
  std::vector<int> dof_frames_;
  std::vector<PassiveJoint> passive_;
  std::vector<ContactSphereInfo> spheres_;
  std::vector<std::string> contact_groups_;
  TwinContactParameters contact_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d::Zero();
  std::vector<ExternalLoad> external_loads_;
  const models::JointStrength* strength_ = nullptr;
  std::vector<int> external_load_points_;
};

}  // namespace dhsim::engine
