#include "engine/multibody/inverse_dynamics_derivatives.h"

#include <algorithm>
#include <stdexcept>

#include "engine/multibody/dual.h"

namespace dhsim::engine {
namespace {

using ContactDual = Dual<9>;  // by the sphere's centre, angular velocity and centre velocity

}  // namespace

InverseDynamicsDerivatives::InverseDynamicsDerivatives(const MultibodyTwin& twin)
    : twin_(twin), positions_(twin) {
  const int nf = twin.numFrames(), n = twin.numDofs();
  const std::vector<TwinFrame>& frames = twin.frames();
  path_ = twin.dofPaths();
  descendants_.resize(n);
  for (int f = 0; f < nf; ++f) {
    if (frames[f].dof < 0) continue;
    const std::vector<int>& path = path_[f];
    for (size_t a = 0; a + 1 < path.size(); ++a) descendants_[path[a]].push_back(frames[f].dof);
  }
  axis_.resize(n);
  axis_inertia_.resize(n);
  axis_bias_.resize(n);
  axis_momentum_.resize(n);
  for (auto* v : {&velocity_, &acceleration_, &momentum_, &inertial_force_, &external_})
    v->resize(nf);
  inertia_.resize(nf);
  bias_.resize(nf);
  frame_wrench_.assign(nf, SpatialVector::Zero());
  frame_wrench_by_q_.resize(nf);
  frame_wrench_by_u_.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const auto length = static_cast<Eigen::Index>(path_[f].size());
    frame_wrench_by_q_[f].setZero(6, length);
    frame_wrench_by_u_[f].setZero(6, length);
  }
  is_touched_.assign(nf, 0);
  touched_.reserve(nf);
  tau_.resize(n);
  tau_q_.resize(n, n);
  tau_u_.resize(n, n);
  mass_.resize(n, n);
}

void InverseDynamicsDerivatives::touch(int frame) {
  if (is_touched_[frame]) return;
  is_touched_[frame] = 1;
  touched_.push_back(frame);
}

void InverseDynamicsDerivatives::addExternalForceDerivatives(
    int frame, const SpatialVector& phi, const Eigen::Matrix<double, 6, Eigen::Dynamic>& phi_by_q,
    const Eigen::Matrix<double, 6, Eigen::Dynamic>& phi_by_u) {
  const std::vector<int>& path = path_[frame];
  const int length = static_cast<int>(path.size());
  for (int a = 0; a < length; ++a) {
    const int k = path[a];
    const SpatialVector turned = crossForce(axis_[k], phi);
    for (int c = 0; c < length; ++c) {
      const int i = path[c];
      // Below k the axis S_i turns with q_k too.
      tau_q_(i, k) -=
          c >= a ? axis_[i].dot(phi_by_q.col(a) - turned) : axis_[i].dot(phi_by_q.col(a));
      tau_u_(i, k) -= axis_[i].dot(phi_by_u.col(a));
    }
  }
}

void InverseDynamicsDerivatives::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                         const Eigen::VectorXd& udot,
                                         const std::vector<TwinPointLoad>& loads) {
  const int n = twin_.numDofs();
  if (q.size() != n || u.size() != n || udot.size() != n)
    throw std::invalid_argument(
        "InverseDynamicsDerivatives::compute: q, u and udot need numDofs entries");
  twinPositions(twin_, q.data(), positions_);
  const SpatialVector a_ground = spatialVector(Eigen::Vector3d::Zero(), -twin_.gravity_G_m_s2());
  computeMotionAndInertia(u, udot, a_ground);
  clearDerivatives();
  addContactWrenches();
  addPointLoadWrenches(loads);
  for (int j : touched_) {
    external_[j] = frame_wrench_[j];
    addExternalForceDerivatives(j, frame_wrench_[j], frame_wrench_by_q_[j], frame_wrench_by_u_[j]);
  }
  accumulateSubtrees();
  addRigidBodyDerivatives(a_ground);
  addPassiveJoints(q, u);
}

void InverseDynamicsDerivatives::computeMotionAndInertia(const Eigen::VectorXd& u,
                                                         const Eigen::VectorXd& udot,
                                                         const SpatialVector& a_ground) {
  const int nf = twin_.numFrames();
  const std::vector<TwinFrame>& frames = twin_.frames();
  for (int f = 0; f < nf; ++f) {
    const TwinFrame& row = frames[f];
    const int parent = row.parent;
    SpatialVector v = parent >= 0 ? velocity_[parent] : SpatialVector::Zero();
    SpatialVector a = parent >= 0 ? acceleration_[parent] : a_ground;
    if (row.dof >= 0) {
      const Eigen::Vector3d z =
          parent >= 0 ? Eigen::Vector3d(positions_.R_GF[parent].col(2)) : Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d origin =
          parent >= 0 ? positions_.p_GF_m[parent] : Eigen::Vector3d::Zero();
      const SpatialVector s = jointAxis(row.prismatic, z, origin);
      axis_[row.dof] = s;
      v += s * u[row.dof];
      a += s * udot[row.dof] + crossMotion(v, s) * u[row.dof];
    }
    velocity_[f] = v;
    acceleration_[f] = a;
    external_[f].setZero();
    if (row.mass_kg == 0.0) {
      inertia_[f].setZero();
      bias_[f].setZero();
      momentum_[f].setZero();
      inertial_force_[f].setZero();
      continue;
    }
    Eigen::Vector3d h_ground;
    Eigen::Matrix3d inertia_O;
    setGroundInertia(h_ground, inertia_O, row.mass_kg, row.first_moment_F_kg_m,
                     row.inertia_F_kg_m2, positions_.R_GF[f], positions_.p_GF_m[f]);
    const SpatialMatrix I = spatialInertia(row.mass_kg, h_ground, inertia_O);
    inertia_[f] = I;
    momentum_[f] = I * v;
    inertial_force_[f] = I * a + crossForce(v, momentum_[f]);
    setBiasMatrix(bias_[f], v, row.mass_kg, h_ground, inertia_O);
  }
}

void InverseDynamicsDerivatives::clearDerivatives() {
  tau_q_.setZero();
  tau_u_.setZero();
  mass_.setZero();
  for (int j : touched_) {
    frame_wrench_[j].setZero();
    frame_wrench_by_q_[j].setZero();
    frame_wrench_by_u_[j].setZero();
    is_touched_[j] = 0;
  }
  touched_.clear();
}

void InverseDynamicsDerivatives::addContactWrenches() {
  const std::vector<TwinFrame>& frames = twin_.frames();
  for (const ContactSphereInfo& s : twin_.contactSpheres()) {
    const int j = s.frame;
    const SpatialVector& v_j = velocity_[j];
    const Eigen::Vector3d p = positions_.R_GF[j] * s.centre_F_m + positions_.p_GF_m[j];
    const Eigen::Vector3d w = v_j.head<3>(), v_centre = pointVelocity(v_j, p);
    TwinVec3<ContactDual> p_d, w_d, v_d, force, point;
    for (int c = 0; c < 3; ++c) {
      p_d[c] = ContactDual::variable(p[c], c);
      w_d[c] = ContactDual::variable(w[c], 3 + c);
      v_d[c] = ContactDual::variable(v_centre[c], 6 + c);
    }
    twinContactForce(twin_.contactParameters(), s.radius_m, p_d, w_d, v_d, force, point);
    const TwinVec3<ContactDual> moment = point.cross(force);
    SpatialVector phi;
    Eigen::Matrix<double, 6, 9> g;
    for (int r = 0; r < 3; ++r) {
      phi[r] = moment[r].v;
      phi[3 + r] = force[r].v;
      for (int c = 0; c < 9; ++c) {
        g(r, c) = moment[r].d[c];
        g(3 + r, c) = force[r].d[c];
      }
    }
    const std::vector<int>& path = path_[j];
    touch(j);
    frame_wrench_[j] += phi;
    for (size_t a = 0; a < path.size(); ++a) {
      const int k = path[a];
      const SpatialVector& s_k = axis_[k];
      const int parent = frames[twin_.dofFrames()[k]].parent;
      const SpatialVector v_rel = v_j - (parent >= 0 ? velocity_[parent] : SpatialVector::Zero());
      const SpatialVector turn = crossMotion(s_k, v_rel);  // d v_j / d q_k
      const Eigen::Vector3d dp = pointVelocity(s_k, p);
      const Eigen::Vector3d dv = turn.head<3>().cross(p) + w.cross(dp) + turn.tail<3>();
      frame_wrench_by_q_[j].col(a) +=
          g.leftCols<3>() * dp + g.middleCols<3>(3) * turn.head<3>() + g.rightCols<3>() * dv;
      frame_wrench_by_u_[j].col(a) += g.middleCols<3>(3) * s_k.head<3>() + g.rightCols<3>() * dp;
    }
  }
}

void InverseDynamicsDerivatives::addPointLoadWrenches(const std::vector<TwinPointLoad>& loads) {
  const models::AvatarModel& m = twin_.model();
  for (const TwinPointLoad& load : loads) {
    const models::Point& point = m.points()[load.point];
    const int j = point.frame;
    const Eigen::Vector3d x = positions_.R_GF[j] * point.position_m + positions_.p_GF_m[j];
    touch(j);
    frame_wrench_[j] += spatialVector(x.cross(load.force_G_N) + load.moment_G_Nm, load.force_G_N);
    const std::vector<int>& path = path_[j];
    for (size_t a = 0; a < path.size(); ++a) {
      frame_wrench_by_q_[j].col(a).head<3>() +=
          pointVelocity(axis_[path[a]], x).cross(load.force_G_N);
    }
  }
}

void InverseDynamicsDerivatives::accumulateSubtrees() {
  const int n = twin_.numDofs(), nf = twin_.numFrames();
  const std::vector<TwinFrame>& frames = twin_.frames();
  for (int f = nf - 1; f >= 0; --f) {
    const TwinFrame& row = frames[f];
    if (row.dof >= 0) tau_[row.dof] = axis_[row.dof].dot(inertial_force_[f] - external_[f]);
    const int parent = row.parent;
    if (parent < 0) continue;
    inertia_[parent] += inertia_[f];
    bias_[parent] += bias_[f];
    momentum_[parent] += momentum_[f];
    inertial_force_[parent] += inertial_force_[f];
    external_[parent] += external_[f];
  }
  for (int k = 0; k < n; ++k) {
    const int f = twin_.dofFrames()[k];
    axis_inertia_[k] = inertia_[f] * axis_[k];
    axis_bias_[k] = bias_[f].transpose() * axis_[k];
    axis_momentum_[k] = crossForce(axis_[k], momentum_[f]);
  }
}

void InverseDynamicsDerivatives::addRigidBodyDerivatives(const SpatialVector& a_ground) {
  const int n = twin_.numDofs();
  const std::vector<TwinFrame>& frames = twin_.frames();
  for (int k = 0; k < n; ++k) {
    const int f = twin_.dofFrames()[k];
    const int parent = frames[f].parent;
    const SpatialVector v_p = parent >= 0 ? velocity_[parent] : SpatialVector::Zero();
    const SpatialVector a_p = parent >= 0 ? acceleration_[parent] : a_ground;
    const SpatialVector& s = axis_[k];
    const SpatialVector w = crossMotion(s, v_p);
    const SpatialVector e = crossMotion(s, a_p) - crossMotion(w, v_p);
    const SpatialVector by_q = crossForce(s, inertial_force_[f]) -
                               (inertia_[f] * e + crossForce(w, momentum_[f]) + bias_[f] * w);
    const SpatialVector by_u = bias_[f] * s - 2.0 * (inertia_[f] * w) + crossForce(s, momentum_[f]);
    for (int i : path_[f]) {
      tau_q_(i, k) += axis_[i].dot(by_q);
      tau_u_(i, k) += axis_[i].dot(by_u);
      mass_(i, k) = axis_[i].dot(axis_inertia_[k]);
    }
    for (int i : descendants_[k]) {
      // S_i . (a x* h_i) = -a . (S_i x* h_i) for a motion a.
      const SpatialVector bias = axis_bias_[i] - axis_momentum_[i];
      tau_q_(i, k) -= axis_inertia_[i].dot(e) + bias.dot(w);
      tau_u_(i, k) += bias.dot(s) - 2.0 * axis_inertia_[i].dot(w);
      mass_(i, k) = axis_inertia_[i].dot(s);
    }
  }
}

void InverseDynamicsDerivatives::addPassiveJoints(const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& u) {
  for (const PassiveJoint& p : twin_.passiveJoints()) {
    const Dual<2> moment =
        twinPassiveMoment(p, Dual<2>::variable(q[p.dof], 0), Dual<2>::variable(u[p.dof], 1));
    tau_[p.dof] -= moment.v;
    tau_q_(p.dof, p.dof) -= moment.d[0];
    tau_u_(p.dof, p.dof) -= moment.d[1];
  }
}

}  // namespace dhsim::engine
