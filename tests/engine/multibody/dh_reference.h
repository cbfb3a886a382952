#pragma once
// Textbook Denavit-Hartenberg kinematics and Lagrangian dynamics (the Santos / Uicker 4x4 form) of
// an AvatarModel, written independently of Simbody and of dhsim::engine, so the engine's Simbody
// conversion can be checked against it. Units: SI (m, kg, rad, s, N, N m); all vectors in the
// ground frame G unless named otherwise; gravity (0, 0, -9.80665) m/s^2.
//
// Joint variable k lives in frame f_k = dofFrame(k); its axis is z of f_k's parent ("frame k-1").
// clang-format off
//   T_i   = [c th, -c al s th,  s al s th, a c th;  s th, c al c th, -s al c th, a s th;
//            0,     s al,       c al,      d;       0,    0,          0,         1]
//   A_i   = A_parent(i) T_i,  A_ground = identity
//   dA_j/dq_k        = U_k A_j,  U_k = A_{k-1} Q_k A_{k-1}^-1,  if f_k is frame j or an ancestor
//   d2A_j/dq_k dq_m  = U_k U_m A_j,  k the DOF nearer the ground
//   M_ik  = sum_j Tr(dA_j/dq_k I_j (dA_j/dq_i)^T)
//   V_i   = sum_{k,m} h_ikm qd_k qd_m,  h_ikm = sum_j Tr(d2A_j/dq_k dq_m I_j (dA_j/dq_i)^T)
//   G_i   = -sum_s m_s g^T (dA_f(s)/dq_i) r_s   (r_s: homogeneous CoM of segment s in its frame)
//   tau   = M qdd + V + G + K (q - q_N) - sum_p J_p^T F_p
// clang-format on
// with I_j the 4x4 pseudo-inertia of all segments on frame j, about its origin, in its axes.

#include <Eigen/Core>
#include <array>
#include <random>
#include <vector>

#include "models/avatar_model.h"

namespace dhsim::test {

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

/// Standard gravity, m/s^2, along -z of ground.
constexpr double kGravity_m_s2 = 9.80665;

/// A force at a model point, N, in ground (mirrors engine::PointForce without depending on it).
struct RefPointForce {
  int point = -1;
  Eigen::Vector3d force_G_N = Eigen::Vector3d::Zero();
};

/// The DH matrix T(theta, d, a, alpha) above; angles in rad, lengths in m.
Matrix4 dhMatrix(double theta_rad, double d_m, double a_m, double alpha_rad);

/// Inverse of a rigid homogeneous transform [R p; 0 1] -> [R^T -R^T p; 0 1].
Matrix4 rigidInverse(const Matrix4& transform);

/// 4x4 pseudo-inertia J = integral of r r^T dm about the frame origin, r = (x, y, z, 1) in frame
/// axes, of a body of mass m (kg) with CoM c (m) and inertia tensor about the CoM (kg m^2):
/// [[Sigma, m c], [m c^T, m]] with Sigma = tr(I_O)/2 E - I_O and I_O = I_C + m (|c|^2 E - c c^T).
Matrix4 pseudoInertia(double mass_kg, const Eigen::Vector3d& com_m,
                      const Eigen::Matrix3d& inertia_com_kg_m2);

/// Poses of every frame for one q, the cache the derivative queries work on.
struct DhPoses {
  std::vector<Matrix4> frame;  ///< A_i: pose of frame i in ground
  std::vector<Matrix4> twist;  ///< U_k = A_{k-1} Q_k A_{k-1}^-1, per DOF
};

/// A posture (dim numDofs) drawn uniformly within each DOF's limits, intersected with
/// [-pi, pi] rad (revolute) or [-1, 1] m (prismatic) when they overlap it; DOFs without finite
/// ordered limits use those ranges whole.
Eigen::VectorXd randomPosture(const models::AvatarModel& model, std::mt19937_64& rng);

class DhReference {
 public:
  /// Copies what it needs from `model` (frames, segments, points); the model need not outlive it.
  explicit DhReference(const models::AvatarModel& model);

  int numDofs() const { return num_dofs_; }
  int numFrames() const { return static_cast<int>(frames_.size()); }
  double totalMass_kg() const;

  /// T_i(q_i) of frame i; q (dim numDofs) in rad or m.
  Matrix4 localTransform(int frame, const Eigen::VectorXd& q) const;
  DhPoses poses(const Eigen::VectorXd& q) const;

  /// True if DOF k moves frame j (f_k is j or an ancestor of j).
  bool dofMovesFrame(int dof, int frame) const;
  /// DOFs that move frame j, ordered from the ground outward.
  const std::vector<int>& dofPath(int frame) const { return dof_path_[frame]; }

  /// dA_j/dq_k (zero if DOF k does not move frame j).
  Matrix4 frameDerivative(const DhPoses& poses, int frame, int dof) const;
  /// d2A_j/dq_k dq_m (zero unless both DOFs move frame j).
  Matrix4 frameSecondDerivative(const DhPoses& poses, int frame, int dof_k, int dof_m) const;

  /// Unit axis in ground of DOF k's joint (z of frame k-1).
  Eigen::Vector3d jointAxis(const DhPoses& poses, int dof) const;

  /// Smallest angle (rad) between the first and last axes of any three consecutive revolute DOFs
  /// whose axes meet in one point and whose frames up to the third carry no mass and no branch (a
  /// spherical stack: pelvis, hip, spine, shoulder). At 0 two DOFs move the same way: the DH
  /// coordinates are singular there and M loses rank. pi/2 if the model has no such stack.
  double sphericalLockMargin(const DhPoses& poses) const;
  /// The stacks sphericalLockMargin checks: DOF triples, nearest the ground first.
  const std::vector<std::array<int, 3>>& sphericalStacks() const { return spherical_stacks_; }

  /// Ground position of a model point, m.
  Eigen::Vector3d pointPosition(const DhPoses& poses, int point) const;
  /// d p_G / dq (3 x numDofs) of a model point, from dA/dq.
  Eigen::MatrixXd pointJacobian(const DhPoses& poses, int point) const;
  /// Whole-body CoM in ground, m.
  Eigen::Vector3d centerOfMass(const DhPoses& poses) const;
  /// Pseudo-inertia of frame j (sum over its segments), kg m^2 / kg m / kg.
  const Matrix4& framePseudoInertia(int frame) const { return pseudo_inertia_[frame]; }

  /// M(q), numDofs x numDofs.
  Eigen::MatrixXd massMatrix(const DhPoses& poses) const;
  /// h[i](k, m) = h_ikm, each numDofs x numDofs (numDofs^3 storage).
  std::vector<Eigen::MatrixXd> velocityCoefficients(const DhPoses& poses) const;
  /// V(q, qd) = sum_{k,m} h_ikm qd_k qd_m, summed per frame without storing h.
  Eigen::VectorXd velocityTerm(const DhPoses& poses, const Eigen::VectorXd& qd) const;
  /// G(q), N m or N per DOF.
  Eigen::VectorXd gravityTerm(const DhPoses& poses) const;
  /// -sum_p J_p^T F_p, N m or N per DOF.
  Eigen::VectorXd externalTerm(const DhPoses& poses, const std::vector<RefPointForce>& loads) const;
  /// K (q - q_N) from each DOF's stiffness and neutral value.
  Eigen::VectorXd stiffnessTerm(const Eigen::VectorXd& q) const;

  /// Options for which generalized forces count (the engine may or may not model joint stiffness).
  struct Terms {
    bool velocity = true;
    bool gravity = true;
    bool stiffness = false;
  };

  /// tau = M qdd + V + G [+ K (q - q_N)] - sum J^T F.
  Eigen::VectorXd inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& qdd,
                                  const std::vector<RefPointForce>& loads, Terms terms) const;
  /// qdd = M^-1 (tau - V - G [- K (q - q_N)] + sum J^T F), by LDL^T of M.
  Eigen::VectorXd forwardDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& tau,
                                  const std::vector<RefPointForce>& loads, Terms terms) const;

 private:
  struct Frame {
    models::JointType type = models::JointType::Fixed;
    int parent = -1;
    int dof = -1;
    double theta_rad = 0.0, d_m = 0.0, a_m = 0.0, alpha_rad = 0.0;
  };
  struct Mass {
    int frame = -1;
    double mass_kg = 0.0;
    Vector4 com_h = Vector4::UnitW();  ///< homogeneous CoM in the frame, m
  };
  struct Station {
    int frame = -1;
    Vector4 position_h = Vector4::UnitW();
  };

  void findSphericalStacks();
  /// dA_j/dq_k for every DOF on frame j's path, in dofPath order.
  std::vector<Matrix4> pathDerivatives(const DhPoses& poses, int frame) const;

  int num_dofs_ = 0;
  std::vector<Frame> frames_;
  std::vector<int> dof_frame_;
  std::vector<Mass> masses_;
  std::vector<Station> points_;
  std::vector<Matrix4> pseudo_inertia_;
  std::vector<bool> frame_has_mass_;
  std::vector<std::vector<int>> dof_path_;
  std::vector<std::vector<bool>> dof_moves_frame_;  ///< [frame][dof]
  Eigen::VectorXd stiffness_, neutral_;
  std::vector<std::array<int, 3>> spherical_stacks_;
};

}  // namespace dhsim::test
