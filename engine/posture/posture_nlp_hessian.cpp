#include "engine/posture/posture_nlp.h"

#include <algorithm>
#include <cmath>

#include "engine/posture/human_performance_measures.h"
#include "engine/posture/obstacle_box_norm.h"
#include "models/joint_strength.h"

namespace dhsim::engine {

void PostureNlp::hessianPattern(std::vector<int>& rows, std::vector<int>& columns) const {
  rows.clear();
  columns.clear();
  for (int i = 0; i < numVariables(); ++i) {
    for (int j = 0; j <= i; ++j) {
      rows.push_back(i);
      columns.push_back(j);
    }
  }
}

void PostureNlp::hessianValues(const double* x, double sigma, const double* lambda,
                               double* values) {
  update(x);
  const int nf = numVariables();
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(nf, nf);
  if (closest_) {
    for (int i = 0; i < nf; ++i) {
      if (r_.gamma[r_.free[i]] != 0.0) h(i, i) += 2.0 * sigma * kClosestRegularization;
    }
    for (const auto& t : r_.targets) {
      const Eigen::Vector3d e = avatar_.pointPosition(state_, t.point) - t.position;
      const Eigen::MatrixXd j = freeColumns(avatar_.pointJacobian(state_, t.point));
      h += 2.0 * sigma * j.transpose() * j;
      addPointCurvature(t.point, 2.0 * sigma * e, h);
    }
  } else {
    addMeasureHessian(sigma * r_.objective_scale, h);
  }
  int row = 0;
  if (!closest_) {
    for (const auto& t : r_.targets) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c)
        if (t.moves[c]) f[c] = lambda[row++];
      addPointCurvature(t.point, f, h);
    }
  }
  for (const auto& d : r_.directions) addDirectionCurvature(d, lambda[row++], h);
  for (int p : r_.floors) addPointCurvature(p, Eigen::Vector3d(0.0, 0.0, lambda[row++]), h);
  for (const auto& b : r_.boxes) {
    const double l = lambda[row++];
    const Eigen::Vector3d p = avatar_.pointPosition(state_, b.point);
    Eigen::Vector3d dp;
    boxNorm(p, b, &dp);
    const Eigen::MatrixXd j = freeColumns(avatar_.pointJacobian(state_, b.point));
    h += l * j.transpose() * boxNormHessian(p, b) * j;
    addPointCurvature(b.point, l * dp, h);
  }
  size_t v = 0;
  for (int i = 0; i < nf; ++i) {
    for (int j = 0; j <= i; ++j) values[v++] = h(i, j) / (r_.scale[i] * r_.scale[j]);
  }
}

std::vector<int> PostureNlp::movers(int point) const {
  const models::AvatarModel& m = avatar_.model();
  const int frame = m.points()[point].frame;
  std::vector<int> out;
  for (int i = 0; i < numVariables(); ++i) {
    if (m.isAncestorOrSelf(m.dofFrame(r_.free[i]), frame)) out.push_back(i);
  }
  return out;
}

void PostureNlp::addPointCurvature(int point, const Eigen::Vector3d& f, Eigen::MatrixXd& h) const {
  if (f.isZero(0.0)) return;
  h += avatar_.pointPositionCurvature(state_, point, f)(r_.free, r_.free);
}

void PostureNlp::addDirectionCurvature(const ResolvedPostureProblem::Direction& d, double l,
                                       Eigen::MatrixXd& h) const {
  if (l == 0.0) return;
  const Eigen::Vector3d a_G = axisG(d);
  const Eigen::MatrixXd w = avatar_.pointAngularJacobian(state_, d.point);
  const std::vector<int> dofs = movers(d.point);
  for (int a : dofs) {
    for (int b : dofs) {
      if (!before(a, b)) continue;
      const Eigen::Vector3d wa = w.col(r_.free[a]), wb = w.col(r_.free[b]);
      const double value = l * d.direction_G.dot(wa.cross(wb.cross(a_G)));
      h(a, b) += value;
      if (a != b) h(b, a) += value;
    }
  }
}

void PostureNlp::addMeasureHessian(double factor, Eigen::MatrixXd& h) {
  const models::AvatarModel& m = avatar_.model();
  const MeasureWeights& w = r_.weights;
  for (int i = 0; i < numVariables(); ++i) {
    const int k = r_.free[i];
    if (r_.gamma[k] == 0.0) continue;
    const models::DhFrame& f = m.dof(k);
    double d = 0.0, dd_disp = 0.0, dd_disc = 0.0;
    jointDisplacementTerm(q_[k], r_.neutral[k], 1.0, &d, &dd_disp);
    discomfortTerm(q_[k], {f.lower, f.upper, r_.neutral[k]}, r_.gamma[k], &d, &dd_disc);
    h(i, i) += factor * (w.displacement * dd_disp + w.discomfort * dd_disc);
  }
  if (!needGravity()) return;
  gravityDerivatives();
  if (w.potential > 0.0) {
    const Eigen::MatrixXd dg = gravity_jacobian_(r_.free, Eigen::all);
    h += factor * w.potential * 0.5 * (dg + dg.transpose());
  }
  if (w.effort > 0.0) h += factor * w.effort * effortHessian();
}

Eigen::MatrixXd PostureNlp::gravityJacobianAt(const Eigen::VectorXd& q) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  derivatives_.compute(q, zero, zero);
  return derivatives_.tauByQ()(r_.free, r_.free);
}

Eigen::MatrixXd PostureNlp::effortHessian() {
  gravityDerivatives();
  const int nf = numVariables();
  Eigen::MatrixXd h = ratio_jacobian_.transpose() * ratio_jacobian_;
  const Eigen::VectorXd& tau = tau_;  // gravity torques at q_ (update())
  Eigen::VectorXd w = Eigen::VectorXd::Zero(q_.size());
  std::vector<int> free_index(q_.size(), -1);
  for (int i = 0; i < nf; ++i) free_index[r_.free[i]] = i;
  for (size_t a = 0; a < r_.actuated.size(); ++a) {
    const int k = r_.actuated[a], i = free_index[k];
    const double q0 = q_[k], step = 1e-5 * std::max(1.0, std::abs(q0));
    const double s0 = 1.0 / torqueStrength(*strength_, k, q0, tau[k]);
    const double s_plus = 1.0 / torqueStrength(*strength_, k, q0 + step, tau[k]);
    const double s_minus = 1.0 / torqueStrength(*strength_, k, q0 - step, tau[k]);
    const double ds = (s_plus - s_minus) / (2.0 * step);
    const double dds = (s_plus - 2.0 * s0 + s_minus) / (step * step);
    const double r = ratios_[a];
    w[k] = r * s0;
    // r (s' (e_k grad tau_k^T + grad tau_k e_k^T) + tau_k s'' e_k e_k^T), grad tau_k = row k of
    // dG/dq over the free DOFs.
    const Eigen::RowVectorXd grad_tau = gravity_jacobian_.row(k);
    h.row(i) += r * ds * grad_tau;
    h.col(i) += r * ds * grad_tau.transpose();
    h(i, i) += r * tau[k] * dds;
  }
  const double w_max = w.cwiseAbs().maxCoeff();
  if (w_max > 0.0) {
    const double epsilon = 1e-4 / w_max;
    const Eigen::MatrixXd d3 =
        (gravityJacobianAt(q_ + epsilon * w) - gravityJacobianAt(q_ - epsilon * w)) /
        (2.0 * epsilon);
    h += 0.5 * (d3 + d3.transpose());
  }
  return 2.0 * h;
}

void PostureNlp::gravityDerivatives() {
  if (gravity_derivatives_valid_) return;
  const int nf = numVariables();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q_.size());
  derivatives_.compute(q_, zero, zero);
  gravity_jacobian_ = derivatives_.tauByQ()(Eigen::all, r_.free);
  if (r_.weights.effort > 0.0) {
    const Eigen::VectorXd& tau = derivatives_.tau();
    ratio_jacobian_.resize(r_.actuated.size(), nf);
    for (size_t a = 0; a < r_.actuated.size(); ++a) {
      const int k = r_.actuated[a];
      const double q0 = q_[k], step = 1e-5 * std::max(1.0, std::abs(q0));
      const double s0 = 1.0 / torqueStrength(*strength_, k, q0, tau[k]);
      const double ds = (1.0 / torqueStrength(*strength_, k, q0 + step, tau[k]) -
                         1.0 / torqueStrength(*strength_, k, q0 - step, tau[k])) /
                        (2.0 * step);
      ratio_jacobian_.row(a) = s0 * gravity_jacobian_.row(k);
      for (int i = 0; i < nf; ++i) {
        if (r_.free[i] == k) ratio_jacobian_(a, i) += tau[k] * ds;
      }
    }
  }
  gravity_derivatives_valid_ = true;
}

}  // namespace dhsim::engine
