#pragma once
// Spatial vectors in ground axes about the ground origin (Featherstone's Plucker coordinates):
// a motion [w; v_O] (angular velocity, velocity of the body point at the origin) and a force
// [n_O; f] (moment about the origin, force); 6x6 spatial inertias map motions to momenta.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dhsim::engine {

using SpatialVector = Eigen::Matrix<double, 6, 1>;
using SpatialMatrix = Eigen::Matrix<double, 6, 6>;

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

}  // namespace dhsim::engine
