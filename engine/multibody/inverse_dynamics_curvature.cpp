#include "engine/multibody/inverse_dynamics_curvature.h"

#include <algorithm>
#include <stdexcept>

#include "engine/multibody/dual.h"

namespace dhsim::engine {

InverseDynamicsCurvature::InverseDynamicsCurvature(const MultibodyTwin& twin)
    : twin_(twin), positions_(twin) {
  const int nf = twin.numFrames(), n = twin.numDofs();
  const std::vector<TwinFrame>& frames = twin.frames();
  path_ = twin.dofPaths();
  size_t longest = 0;
  for (const std::vector<int>& path : path_) longest = std::max(longest, path.size());
  parent_frame_.resize(n);
  for (int k = 0; k < n; ++k) parent_frame_[k] = frames[twin.dofFrames()[k]].parent;
  a_ground_ = spatialVector(Eigen::Vector3d::Zero(), -twin.gravity_G_m_s2());
  for (auto* v : {&velocity_, &acceleration_, &psi_, &momentum_, &force_, &psi_momentum_, &g_})
    v->resize(nf);
  for (auto* m : {&inertia_, &bias_, &psi_bias_}) m->resize(nf);
  for (auto* v : {&axis_, &w_, &rho_, &e_, &a1_, &a2_, &a3_, &ns_, &c1_, &d1_, &d2_, &is_, &zr_})
    v->resize(n);
  body_gradient_.assign(nf, BodyXi::Zero());
  body_hessian_.assign(nf, BodyXiMatrix::Zero());
  point_moment_.assign(nf, Eigen::Matrix3d::Zero());
  is_touched_.assign(nf, 0);
  touched_.reserve(nf);
  xi_by_q_.resize(longest);
  t_.resize(longest);
  h_xi_by_q_.resize(longest);
  h_vv_s_.resize(longest);
  hessian_.resize(2 * n, 2 * n);
  mass_lambda_by_q_.resize(n, n);
  gradient_.resize(2 * n);
  mass_lambda_.resize(n);
}

void InverseDynamicsCurvature::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                       const Eigen::VectorXd& udot, const Eigen::VectorXd& lambda,
                                       const std::vector<TwinPointLoad>& loads) {
  const int n = twin_.numDofs();
  if (q.size() != n || u.size() != n || udot.size() != n || lambda.size() != n)
    throw std::invalid_argument(
        "InverseDynamicsCurvature::compute: q, u, udot and lambda need numDofs entries");
  twinPositions(twin_, q.data(), positions_);
  hessian_.setZero();
  mass_lambda_by_q_.setZero();
  computeBodiesAndComposites(u, udot, lambda);
  addRigidBodyCurvature();
  addContactCurvature();
  addPointLoadCurvature(loads);
  for (int frame : touched_) addExternalCurvature(frame);
  touched_.clear();
  addPassiveCurvature(q, u, lambda);
}

void InverseDynamicsCurvature::computeBodiesAndComposites(const Eigen::VectorXd& u,
                                                          const Eigen::VectorXd& udot,
                                                          const Eigen::VectorXd& lambda) {
  const int nf = twin_.numFrames();
  const std::vector<TwinFrame>& frames = twin_.frames();
  for (int f = 0; f < nf; ++f) {
    const TwinFrame& row = frames[f];
    const int parent = row.parent;
    SpatialVector v = parent >= 0 ? velocity_[parent] : SpatialVector::Zero();
    SpatialVector a = parent >= 0 ? acceleration_[parent] : a_ground_;
    SpatialVector psi = parent >= 0 ? psi_[parent] : SpatialVector::Zero();
    if (row.dof >= 0) {
      const Eigen::Vector3d z =
          parent >= 0 ? Eigen::Vector3d(positions_.R_GF[parent].col(2)) : Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d origin =
          parent >= 0 ? positions_.p_GF_m[parent] : Eigen::Vector3d::Zero();
      const SpatialVector s = jointAxis(row.prismatic, z, origin);
      axis_[row.dof] = s;
      v += s * u[row.dof];
      a += s * udot[row.dof] + crossMotion(v, s) * u[row.dof];
      psi += s * lambda[row.dof];
    }
    velocity_[f] = v;
    acceleration_[f] = a;
    psi_[f] = psi;
    if (row.mass_kg == 0.0) {
      inertia_[f].setZero();
      bias_[f].setZero();
      psi_bias_[f].setZero();
      momentum_[f].setZero();
      force_[f].setZero();
      psi_momentum_[f].setZero();
      g_[f].setZero();
      continue;
    }
    Eigen::Vector3d h_ground;
    Eigen::Matrix3d inertia_O;
    setGroundInertia(h_ground, inertia_O, row.mass_kg, row.first_moment_F_kg_m,
                     row.inertia_F_kg_m2, positions_.R_GF[f], positions_.p_GF_m[f]);
    const SpatialMatrix I = spatialInertia(row.mass_kg, h_ground, inertia_O);
    inertia_[f] = I;
    const SpatialVector h = I * v, y = I * psi;
    momentum_[f] = h;
    force_[f] = I * a + crossForce(v, h);
    psi_momentum_[f] = y;
    g_[f] = crossForce(psi, h) + I * crossMotion(v, psi) - crossForce(v, y);
    setBiasMatrix(bias_[f], v, row.mass_kg, h_ground, inertia_O);
    setBiasMatrix(psi_bias_[f], psi, row.mass_kg, h_ground, inertia_O);
  }
  for (int f = nf - 1; f >= 0; --f) {
    const int parent = frames[f].parent;
    if (parent < 0) continue;
    inertia_[parent] += inertia_[f];
    bias_[parent] += bias_[f];
    psi_bias_[parent] += psi_bias_[f];
    momentum_[parent] += momentum_[f];
    force_[parent] += force_[f];
    psi_momentum_[parent] += psi_momentum_[f];
    g_[parent] += g_[f];
  }
}

void InverseDynamicsCurvature::addRigidBodyCurvature() {
  const int n = twin_.numDofs();
  for (int k = 0; k < n; ++k) {
    const int f = twin_.dofFrames()[k], parent = parent_frame_[k];
    const SpatialVector v_p = parent >= 0 ? velocity_[parent] : SpatialVector::Zero();
    const SpatialVector a_p = parent >= 0 ? acceleration_[parent] : a_ground_;
    const SpatialVector psi_p = parent >= 0 ? psi_[parent] : SpatialVector::Zero();
    const SpatialVector& s = axis_[k];
    const SpatialVector w = crossMotion(s, v_p), rho = crossMotion(s, psi_p);
    const SpatialVector e = crossMotion(s, a_p) - crossMotion(w, v_p);
    w_[k] = w;
    rho_[k] = rho;
    e_[k] = e;
    const SpatialMatrix& Ic = inertia_[f];
    const SpatialMatrix& Bc = bias_[f];
    const SpatialMatrix& Bp = psi_bias_[f];
    const SpatialVector& h = momentum_[f];
    const SpatialVector& F = force_[f];
    const SpatialVector& Y = psi_momentum_[f];
    const SpatialVector& G = g_[f];
    const SpatialVector z = crossForce(s, Y);
    const SpatialVector ic_rho = Ic * rho, bc_rho = Bc * rho, bp_w = Bp * w;
    const SpatialVector n_w = bp_w - crossForce(w, Y);
    const SpatialVector s_g = crossForce(s, G);
    a1_[k] = Ic * e + Bc * w + crossForce(w, h) - crossForce(s, F);
    a2_[k] = ic_rho - z;
    a3_[k] = bc_rho - crossForce(rho, h) - n_w + s_g;
    ns_[k] = Bp * s - z;
    c1_[k] = 2.0 * (Ic * w) - Bc * s - crossForce(s, h);
    d1_[k] = -bc_rho + crossForce(rho, h) + crossForce(v_p, z) - crossForce(s, crossForce(v_p, Y)) -
             s_g + bp_w;
    d2_[k] = 2.0 * a2_[k];
    is_[k] = Ic * s;
    zr_[k] = -a2_[k];
    gradient_[k] = -rho.dot(F) - e.dot(Y) + w.dot(G);
    gradient_[n + k] = -s.dot(G) - 2.0 * w.dot(Y);
    mass_lambda_[k] = s.dot(Y);
  }
  for (int k = 0; k < n; ++k) {
    for (int j : path_[twin_.dofFrames()[k]]) {
      const SpatialVector &rho = rho_[j], &w = w_[j], &s = axis_[j];
      const double qq = rho.dot(a1_[k]) + e_[j].dot(a2_[k]) + w.dot(a3_[k]);
      const double uu = -s.dot(ns_[k]);
      const double qu = rho.dot(c1_[k]) + w.dot(ns_[k]);
      hessian_(j, k) = qq;
      hessian_(k, j) = qq;
      hessian_(n + j, n + k) = uu;
      hessian_(n + k, n + j) = uu;
      hessian_(j, n + k) = qu;
      hessian_(n + k, j) = qu;
      mass_lambda_by_q_(k, j) = -rho.dot(is_[k]);
      if (j == k) continue;
      const double qu_below = s.dot(d1_[k]) + w.dot(d2_[k]);  // q of k, u of j above it
      hessian_(k, n + j) = qu_below;
      hessian_(n + j, k) = qu_below;
      mass_lambda_by_q_(j, k) = s.dot(zr_[k]);
    }
  }
}

void InverseDynamicsCurvature::addExternalTerm(int frame, const Eigen::Vector3d& x, const Xi& g,
                                               const XiMatrix& h) {
  if (!is_touched_[frame]) {
    is_touched_[frame] = 1;
    touched_.push_back(frame);
  }
  // The point's motion along q_k is A S_k, A = [-[x]x, 1]: xi = T xi_body, T = diag(A, 1, 1).
  Eigen::Matrix<double, 3, 6> A;
  A << -crossMatrix(x), Eigen::Matrix3d::Identity();
  BodyXi& gb = body_gradient_[frame];
  gb.head<3>() += x.cross(g.head<3>());
  gb.segment<3>(3) += g.head<3>();
  gb.tail<12>() += g.tail<12>();
  BodyXiMatrix& hb = body_hessian_[frame];
  const Eigen::Matrix<double, 3, 12> h_x_rest = h.topRightCorner<3, 12>();
  const Eigen::Matrix<double, 6, 12> a_h = A.transpose().lazyProduct(h_x_rest);
  const Eigen::Matrix<double, 3, 6> h_a = h.topLeftCorner<3, 3>().lazyProduct(A);
  hb.topLeftCorner<6, 6>() += A.transpose().lazyProduct(h_a);
  hb.topRightCorner<6, 12>() += a_h;
  hb.bottomLeftCorner<12, 6>() += a_h.transpose();
  hb.bottomRightCorner<12, 12>() += h.bottomRightCorner<12, 12>();
  point_moment_[frame] += x * g.head<3>().transpose();
}

void InverseDynamicsCurvature::addExternalCurvature(int frame) {
  const int n = twin_.numDofs();
  const std::vector<int>& path = path_[frame];
  const int length = static_cast<int>(path.size());
  const SpatialVector& v = velocity_[frame];
  const SpatialVector& psi = psi_[frame];
  const BodyXi& g = body_gradient_[frame];
  const BodyXiMatrix& h = body_hessian_[frame];
  // The points' own curvature g_x . (w_i x (S_k at x)) = S_i^T Q S_k for i on the path to k:
  // Q = [[-tr(P) 1 + P, -[sum g_x]x], [0, 0]], P = sum x g_x^T.
  const Eigen::Matrix3d& P = point_moment_[frame];
  const Eigen::Matrix3d q_ww_t = P.transpose() - P.trace() * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d g_x = g.segment<3>(3);
  for (int a = 0; a < length; ++a) {
    const int k = path[a];
    const SpatialVector& s = axis_[k];
    BodyXi& j = xi_by_q_[a];
    j.head<6>() = s;
    j.segment<6>(6) = crossMotion(s, v) - w_[k];
    j.segment<6>(12) = crossMotion(s, psi) - rho_[k];
    h_xi_by_q_[a] = h.lazyProduct(j);
    // g . (d J_c / d q_k) = r . J_c: the motions turn with S_k, the points as above.
    BodyXi r;
    r.head<3>() = q_ww_t * s.head<3>();
    r.segment<3>(3) = g_x.cross(s.head<3>());
    r.segment<6>(6) = -crossForce(s, g.segment<6>(6));
    r.segment<6>(12) = -crossForce(s, g.segment<6>(12));
    t_[a] = h_xi_by_q_[a] + r;
    h_vv_s_[a] = h.block<6, 6>(6, 6).lazyProduct(s);
    gradient_[k] += g.dot(j);
    gradient_[n + k] += g.segment<6>(6).dot(s);
  }
  for (int c = 0; c < length; ++c) {
    const int k = path[c];
    const SpatialVector& s_k = axis_[k];
    for (int a = 0; a < length; ++a) {
      const int j = path[a];
      // q of j, u of k; for j above k, K_k turns with q_j too.
      const double qu = s_k.dot(a < c ? t_[a].segment<6>(6) : h_xi_by_q_[a].segment<6>(6));
      hessian_(j, n + k) += qu;
      hessian_(n + k, j) += qu;
      if (a > c) continue;
      const double qq = t_[a].dot(xi_by_q_[c]);
      const double uu = axis_[j].dot(h_vv_s_[c]);
      hessian_(j, k) += qq;
      hessian_(n + j, n + k) += uu;
      if (a == c) continue;
      hessian_(k, j) += qq;
      hessian_(n + k, n + j) += uu;
    }
  }
  body_gradient_[frame].setZero();
  body_hessian_[frame].setZero();
  point_moment_[frame].setZero();
  is_touched_[frame] = 0;
}

void InverseDynamicsCurvature::addContactCurvature() {
  using D1 = Dual<4>;
  using D2 = Dual<4, D1>;  // by the centre's height and the contact point's velocity
  const Eigen::Matrix3d D = Eigen::Vector3d(1.0, 1.0, 0.5).asDiagonal();
  for (const ContactSphereInfo& sphere : twin_.contactSpheres()) {
    const int j = sphere.frame;
    const SpatialVector& v = velocity_[j];
    const SpatialVector& psi = psi_[j];
    const Eigen::Vector3d p = positions_.R_GF[j] * sphere.centre_F_m + positions_.p_GF_m[j];
    // The contact point x = D p + (0, 0, -r / 2), midway through the indentation, and the
    // velocities of the body and the virtual velocity there.
    const Eigen::Vector3d x(p.x(), p.y(), 0.5 * (p.z() - sphere.radius_m));
    const Eigen::Vector3d v_x = pointVelocity(v, x), psi_x = pointVelocity(psi, x);
    TwinVec3<D2> centre, w, v_centre, force, point;
    centre << D2(p.x()), D2(p.y()), D2::variable(D1::variable(p.z(), 0), 0);
    w.setConstant(D2(0.0));
    for (int c = 0; c < 3; ++c) v_centre[c] = D2::variable(D1::variable(v_x[c], 1 + c), 1 + c);
    twinContactForce(twin_.contactParameters(), sphere.radius_m, centre, w, v_centre, force, point);
    // e = -f(eta) . psi_x with eta = (p_z, v_x); f's value, gradient and Hessians by eta.
    Eigen::Vector3d f;
    Eigen::Matrix<double, 3, 4> f_eta;
    Eigen::Matrix4d h_eta = Eigen::Matrix4d::Zero();  // -sum_r psi_x,r d2 f_r / d eta2
    for (int r = 0; r < 3; ++r) {
      f[r] = force[r].v.v;
      for (int m = 0; m < 4; ++m) {
        f_eta(r, m) = force[r].d[m].v;
        for (int c = 0; c < 4; ++c) h_eta(m, c) -= psi_x[r] * force[r].d[m].d[c];
      }
    }
    // Intermediates z = (p_z, v_x, psi_x) as functions of xi = (p, v, psi): their Jacobian and
    // e's gradient and Hessian by z.
    Eigen::Matrix<double, 7, 15> z_xi = Eigen::Matrix<double, 7, 15>::Zero();
    z_xi(0, 2) = 1.0;
    z_xi.block<3, 3>(1, 0) = crossMatrix(v.head<3>()) * D;
    z_xi.block<3, 3>(1, 3) = -crossMatrix(x);
    z_xi.block<3, 3>(1, 6).setIdentity();
    z_xi.block<3, 3>(4, 0) = crossMatrix(psi.head<3>()) * D;
    z_xi.block<3, 3>(4, 9) = -crossMatrix(x);
    z_xi.block<3, 3>(4, 12).setIdentity();
    Eigen::Matrix<double, 7, 1> e_z;
    e_z.head<4>() = -f_eta.transpose() * psi_x;
    e_z.tail<3>() = -f;
    Eigen::Matrix<double, 7, 7> h_z = Eigen::Matrix<double, 7, 7>::Zero();
    h_z.topLeftCorner<4, 4>() = h_eta;
    h_z.block<4, 3>(0, 4) = -f_eta.transpose();
    h_z.block<3, 4>(4, 0) = -f_eta;
    const Xi g = z_xi.transpose().lazyProduct(e_z);
    const Eigen::Matrix<double, 7, 15> hz_zxi = h_z.lazyProduct(z_xi);
    XiMatrix h = z_xi.transpose().lazyProduct(hz_zxi);
    // The z's own curvature: v_x and psi_x are bilinear in (angular velocity, p).
    const Eigen::Matrix3d by_v = -crossMatrix(e_z.segment<3>(1)) * D;
    const Eigen::Matrix3d by_psi = -crossMatrix(e_z.tail<3>()) * D;
    h.block<3, 3>(3, 0) += by_v;
    h.block<3, 3>(0, 3) += by_v.transpose();
    h.block<3, 3>(9, 0) += by_psi;
    h.block<3, 3>(0, 9) += by_psi.transpose();
    addExternalTerm(j, p, g, h);
  }
}

void InverseDynamicsCurvature::addPointLoadCurvature(const std::vector<TwinPointLoad>& loads) {
  const models::AvatarModel& m = twin_.model();
  for (const TwinPointLoad& load : loads) {
    const models::Point& point = m.points()[load.point];
    const int j = point.frame;
    const Eigen::Vector3d x = positions_.R_GF[j] * point.position_m + positions_.p_GF_m[j];
    const Eigen::Vector3d& F = load.force_G_N;
    const Eigen::Vector3d psi_w = psi_[j].head<3>();
    // e = -(F . (psi_w x x + psi_O) + psi_w . moment).
    Xi g = Xi::Zero();
    g.head<3>() = psi_w.cross(F);
    g.segment<3>(9) = -x.cross(F) - load.moment_G_Nm;
    g.segment<3>(12) = -F;
    XiMatrix h = XiMatrix::Zero();
    h.block<3, 3>(0, 9) = -crossMatrix(F);
    h.block<3, 3>(9, 0) = crossMatrix(F);
    addExternalTerm(j, x, g, h);
  }
}

void InverseDynamicsCurvature::addPassiveCurvature(const Eigen::VectorXd& q,
                                                   const Eigen::VectorXd& u,
                                                   const Eigen::VectorXd& lambda) {
  using D1 = Dual<2>;
  using D2 = Dual<2, D1>;
  const int n = twin_.numDofs();
  for (const PassiveJoint& p : twin_.passiveJoints()) {
    const int k = p.dof;
    const double l = lambda[k];
    if (l == 0.0) continue;
    const D2 moment = twinPassiveMoment(p, D2::variable(D1::variable(q[k], 0), 0),
                                        D2::variable(D1::variable(u[k], 1), 1));
    gradient_[k] -= l * moment.d[0].v;
    gradient_[n + k] -= l * moment.d[1].v;
    hessian_(k, k) -= l * moment.d[0].d[0];
    hessian_(n + k, n + k) -= l * moment.d[1].d[1];
    hessian_(k, n + k) -= l * moment.d[0].d[1];
    hessian_(n + k, k) -= l * moment.d[1].d[0];
  }
}

}  // namespace dhsim::engine
