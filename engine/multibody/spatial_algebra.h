#pragma once
// Spatial vectors in ground axes about the ground origin (Featherstone's Plucker coordinates):
// a motion [w; v_O] (angular velocity, velocity of the body point at the origin) and a force
// [n_O; f] (moment about the origin, force); 6x6 spatial inertias map motions to momenta.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dhsim::engine {

using SpatialVector = Eigen::Matrix<double, 6, 1>;
using SpatialMatrix = Eigen::Matrix<double, 6, 6>;

/// [top; bottom].
inline SpatialVector spatialVector(const Eigen::Vector3d& top, const Eigen::Vector3d& bottom) {
  SpatialVector s;
  s << top, bottom;
  return s;
}

/// The spatial axis of a joint whose axis z (unit, ground axes) passes through `origin` (m):
/// [0; z] for a prismatic joint, [z; origin x z] for a revolute one.
inline SpatialVector jointAxis(bool prismatic, const Eigen::Vector3d& z,
                               const Eigen::Vector3d& origin) {
  return prismatic ? spatialVector(Eigen::Vector3d::Zero(), z) : spatialVector(z, origin.cross(z));
}

inline Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

/// a x b of two motions.
inline SpatialVector crossMotion(const SpatialVector& a, const SpatialVector& b) {
  SpatialVector out;
  out.head<3>() = a.head<3>().cross(b.head<3>());
  out.tail<3>() = a.head<3>().cross(b.tail<3>()) + a.tail<3>().cross(b.head<3>());
  return out;
}

/// a x* f of a motion and a force.
inline SpatialVector crossForce(const SpatialVector& a, const SpatialVector& f) {
  SpatialVector out;
  out.head<3>() = a.head<3>().cross(f.head<3>()) + a.tail<3>().cross(f.tail<3>());
  out.tail<3>() = a.head<3>().cross(f.tail<3>());
  return out;
}

/// The velocity of the ground point x (m) under motion a: w x x + v_O.
inline Eigen::Vector3d pointVelocity(const SpatialVector& a, const Eigen::Vector3d& x) {
  return a.head<3>().cross(x) + a.tail<3>();
}

/// The rotational inertia about a frame's origin of a body of mass m whose centre of mass is at c
/// (m) with inertia I_c about it (frame axes): I_c + m (|c|^2 1 - c c^T).
inline Eigen::Matrix3d inertiaAboutOrigin(double mass_kg, const Eigen::Vector3d& com_m,
                                          const Eigen::Matrix3d& inertia_com_kg_m2) {
  return inertia_com_kg_m2 +
         mass_kg * (com_m.squaredNorm() * Eigen::Matrix3d::Identity() - com_m * com_m.transpose());
}

/// The spatial inertia about the ground origin of a body of mass m with first moment H = m c
/// (c its centre of mass, m) and rotational inertia about the origin I_O (ground axes).
inline SpatialMatrix spatialInertia(double mass_kg, const Eigen::Vector3d& first_moment_kg_m,
                                    const Eigen::Matrix3d& inertia_O_kg_m2) {
  SpatialMatrix m;
  const Eigen::Matrix3d h = crossMatrix(first_moment_kg_m);
  m.topLeftCorner<3, 3>() = inertia_O_kg_m2;
  m.topRightCorner<3, 3>() = h;
  m.bottomLeftCorner<3, 3>() = -h;
  m.bottomRightCorner<3, 3>() = mass_kg * Eigen::Matrix3d::Identity();
  return m;
}

/// A body's first moment h = m (p + R c) (kg m) and rotational inertia I_O about the ground
/// origin (ground axes, kg m^2), from its frame's rotation R and origin p (m) and its mass m,
/// first moment m c (kg m) and inertia about the frame origin (frame axes, kg m^2).
inline void setGroundInertia(Eigen::Vector3d& h, Eigen::Matrix3d& inertia_O, double mass_kg,
                             const Eigen::Vector3d& first_moment_F_kg_m,
                             const Eigen::Matrix3d& inertia_F_kg_m2, const Eigen::Matrix3d& R,
                             const Eigen::Vector3d& p) {
  const Eigen::Vector3d h_frame = R * first_moment_F_kg_m;
  h = mass_kg * p + h_frame;
  const Eigen::Matrix3d cross_frame = crossMatrix(h_frame), cross_ground = crossMatrix(h);
  inertia_O = R * inertia_F_kg_m2 * R.transpose() +
              (cross_frame * cross_frame - cross_ground * cross_ground) / mass_kg;
}

/// (v x*) I - I (v x) of a body of mass m with first moment h and inertia I_O about the ground
/// origin (ground axes), written into B, by 3x3 blocks: with W = [w]x, V = [v_O]x, H = [h]x and
/// A = I_O, [[W A - A W - (V H + H V), K], [-K, 0]], K = [w x h + m v_O]x, and A W = -(W A)^T.
inline void setBiasMatrix(SpatialMatrix& B, const SpatialVector& v, double mass_kg,
                          const Eigen::Vector3d& h, const Eigen::Matrix3d& inertia_O) {
  const Eigen::Vector3d w = v.head<3>(), v_O = v.tail<3>();
  const Eigen::Matrix3d WA = crossMatrix(w) * inertia_O;
  const Eigen::Matrix3d K = crossMatrix(w.cross(h) + mass_kg * v_O);
  B.topLeftCorner<3, 3>() = WA + WA.transpose() - h * v_O.transpose() - v_O * h.transpose() +
                            2.0 * v_O.dot(h) * Eigen::Matrix3d::Identity();
  B.topRightCorner<3, 3>() = K;
  B.bottomLeftCorner<3, 3>() = -K;
  B.bottomRightCorner<3, 3>().setZero();
}

}  // namespace dhsim::engine
