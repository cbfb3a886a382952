#include "engine/optimal_control/collocation_nlp.h"

#include <algorithm>
#include <cmath>

#include "engine/multibody/twin_algorithms.h"

namespace dhsim::engine {

void CollocationNlp::hessianPattern(std::vector<int>& rows, std::vector<int>& cols) const {
  rows.clear();
  cols.clear();
  auto add = [&](int r, int c) {
    rows.push_back(r);
    cols.push_back(c);
  };
  for (int p = 0; p < points_; ++p) {
    auto qu = [&](int a) { return a < nf_ ? var(p, kQ, a) : var(p, kU, a - nf_); };
    for (int a = 0; a < 2 * nf_; ++a)
      for (int b = 0; b <= a; ++b) add(qu(a), qu(b));
    for (int j = 0; j < nf_; ++j)
      for (int i = 0; i < nf_; ++i) add(var(p, kUDot, j), var(p, kQ, i));
    for (int i = 0; i < nf_; ++i) add(var(p, kTau, i), var(p, kU, i));
    for (int i = 0; i < nf_; ++i) add(var(p, kTau, i), var(p, kTau, i));
  }
  if (neighbour_goal_) {
    for (int p = 0; p + 1 < points_; ++p)
      for (int i = 0; i < nf_; ++i) add(var(p + 1, kTau, i), var(p, kTau, i));
  }
  if (free_time_) {
    for (int j = 0; j <= timeVariable(); ++j) add(timeVariable(), j);
  }
}

void CollocationNlp::hessianValues(const double* x, double sigma, const double* lambda, double* v) {
  const double T = duration(x);
  const int block = hessianBlockSize();
  forEachPoint([&](int p, Workspace& w) {
    w.hessian.setZero();
    dynamicsCurvature(w, x, p, T, lambda + static_cast<size_t>(p) * nf_);
    WorkspaceKinematics kinematics(*this, w, x);
    for (const auto& goal : goals_) {
      if (goal->weight() != 0.0) goal->addPointHessian(x, p, sigma, kinematics.at(p), w.hessian);
    }
    kinematicCurvature(w, kinematics.at(p), p, T, lambda);
    strengthCurvature(w, x, p, lambda);
    double* out = v + static_cast<size_t>(p) * block;
    for (int a = 0; a < 2 * nf_; ++a)
      for (int b = 0; b <= a; ++b) *out++ = w.hessian.qu(a, b);
    for (int j = 0; j < nf_; ++j)
      for (int i = 0; i < nf_; ++i) *out++ = w.hessian.udot_q(j, i);
    for (int i = 0; i < nf_; ++i) *out++ = w.hessian.tau_u[i];
    for (int i = 0; i < nf_; ++i) *out++ = w.hessian.tau_tau[i];
  });
  if (neighbour_goal_) {
    double* out = v + static_cast<size_t>(points_) * block;
    for (int p = 0; p + 1 < points_; ++p)
      for (int i = 0; i < nf_; ++i)
        *out++ = neighbour_goal_->neighbourTorqueHessian(x, p, i, sigma);
  }
  if (free_time_) {
    const size_t offset = static_cast<size_t>(points_) * block +
                          (neighbour_goal_ ? static_cast<size_t>(points_ - 1) * nf_ : 0);
    durationCurvature(x, sigma, lambda, v + offset);
  }
}

void CollocationNlp::lagrangianGradient(const double* x, double sigma, const double* lambda,
                                        double* out) {
  objectiveGradient(x, out);
  for (int j = 0; j < numVariables(); ++j) out[j] *= sigma;
  if (free_time_) out[timeVariable()] = 0.0;
  jacobian_scratch_.resize(pattern_rows_.size());
  jacobianValues(x, jacobian_scratch_.data());
  for (size_t k = 0; k < pattern_rows_.size(); ++k)
    out[pattern_cols_[k]] += lambda[pattern_rows_[k]] * jacobian_scratch_[k];
}

void CollocationNlp::durationCurvature(const double* x, double sigma, const double* lambda,
                                       double* out) {
  const int n = numVariables(), t = timeVariable();
  const double T = duration(x), step = 1e-4 * (1.0 + T);
  std::vector<double>& xt = x_duration_;
  xt.assign(x, x + n);
  std::vector<double> plus(n), minus(n);
  xt[t] = T + step;
  lagrangianGradient(xt.data(), sigma, lambda, plus.data());
  const double f_plus = objective(xt.data());
  xt[t] = T - step;
  lagrangianGradient(xt.data(), sigma, lambda, minus.data());
  const double f_minus = objective(xt.data());
  for (int j = 0; j < n; ++j) out[j] = (plus[j] - minus[j]) / (2.0 * step);
  out[t] += sigma * (f_plus - 2.0 * objective(x) + f_minus) / (step * step);
}

double CollocationNlp::weightedResidual(Workspace& w, const double* x, int p,
                                        const double* lambda) const {
  residual(w, x, p, w.plus.data());
  double s = 0.0;
  for (int i = 0; i < nf_; ++i) s += lambda[i] * w.plus[i];
  return s;
}

Eigen::VectorXd CollocationNlp::massTimes(Workspace& w, const double* lambda) const {
  const Eigen::MatrixXd m = avatar_.massMatrix(w.state);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(nf_);
  for (int j = 0; j < nf_; ++j)
    for (int r = 0; r < nf_; ++r) out[j] += m(free_[j], free_[r]) * lambda[r];
  return out;
}

void CollocationNlp::dynamicsCurvature(Workspace& w, const double* x, int p, double T,
                                       const double* lambda) {
  if (std::all_of(lambda, lambda + nf_, [](double l) { return l == 0.0; })) return;
  if (w.curvature) {
    exactCurvature(w, x, p, T, lambda);
    return;
  }
  loadPoint(w, x, p, T);
  const int n2 = 2 * nf_;
  std::vector<double> h(n2);
  for (int a = 0; a < n2; ++a) {
    const double value = a < nf_ ? w.q_full[free_[a]] : w.u_full[free_[a - nf_]];
    h[a] = 1e-5 * (1.0 + std::abs(value));
  }
  auto setQ = [&] { avatar_.setQ(w.state, w.q_full); };
  const double phi0 = weightedResidual(w, x, p, lambda);
  const Eigen::VectorXd m0 = massTimes(w, lambda);
  std::vector<double> phi1(n2);  // phi(x + h_a e_a)
  Eigen::MatrixXd phi2(n2, n2);  // phi(x + h_a e_a + h_b e_b), b <= a
  // u perturbations at the base q.
  for (int j = 0; j < nf_; ++j) {
    double& uj = w.u_full[free_[j]];
    const double uj0 = uj;
    uj = uj0 + h[nf_ + j];
    phi1[nf_ + j] = weightedResidual(w, x, p, lambda);
    for (int k = 0; k < j; ++k) {
      double& uk = w.u_full[free_[k]];
      const double uk0 = uk;
      uk = uk0 + h[nf_ + k];
      phi2(nf_ + j, nf_ + k) = weightedResidual(w, x, p, lambda);
      uk = uk0;
    }
    uj = uj0 + 2.0 * h[nf_ + j];
    phi2(nf_ + j, nf_ + j) = weightedResidual(w, x, p, lambda);
    uj = uj0;
  }
  // q perturbations, with the u perturbations at each.
  for (int i = 0; i < nf_; ++i) {
    double& qi = w.q_full[free_[i]];
    const double qi0 = qi;
    qi = qi0 + h[i];
    setQ();
    phi1[i] = weightedResidual(w, x, p, lambda);
    const Eigen::VectorXd m1 = massTimes(w, lambda);
    for (int j = 0; j < nf_; ++j) w.hessian.udot_q(j, i) = (m1[j] - m0[j]) / h[i];
    for (int j = 0; j < nf_; ++j) {
      double& uj = w.u_full[free_[j]];
      const double uj0 = uj;
      uj = uj0 + h[nf_ + j];
      phi2(nf_ + j, i) = weightedResidual(w, x, p, lambda);
      uj = uj0;
    }
    for (int k = 0; k < i; ++k) {
      double& qk = w.q_full[free_[k]];
      const double qk0 = qk;
      qk = qk0 + h[k];
      setQ();
      phi2(i, k) = weightedResidual(w, x, p, lambda);
      qk = qk0;
    }
    qi = qi0 + 2.0 * h[i];
    setQ();
    phi2(i, i) = weightedResidual(w, x, p, lambda);
    qi = qi0;
  }
  setQ();
  for (int a = 0; a < n2; ++a) {
    for (int b = 0; b <= a; ++b) {
      const double value = a == b ? (phi2(a, a) - 2.0 * phi1[a] + phi0) / (h[a] * h[a])
                                  : (phi2(a, b) - phi1[a] - phi1[b] + phi0) / (h[a] * h[b]);
      w.hessian.qu(a, b) += value;
      if (a != b) w.hessian.qu(b, a) += value;
    }
  }
}

void CollocationNlp::exactCurvature(Workspace& w, const double* x, int p, double T,
                                    const double* lambda) const {
  loadVariables(w, x, p, T);
  twin_.externalLoadsAt(w.t_s, w.loads);
  for (int i = 0; i < nf_; ++i) w.lambda_full[free_[i]] = lambda[i];
  w.curvature->compute(w.q_full, w.u_full, w.udot_full, w.lambda_full, w.loads);
  const Eigen::MatrixXd& h = w.curvature->hessian();
  const Eigen::MatrixXd& m = w.curvature->massTimesLambdaByQ();
  const int n = twin_.numDofs();
  auto full = [&](int a) { return a < nf_ ? free_[a] : n + free_[a - nf_]; };
  for (int b = 0; b < 2 * nf_; ++b) {
    const int column = full(b);
    for (int a = 0; a < 2 * nf_; ++a) w.hessian.qu(a, b) += h(full(a), column);
  }
  for (int i = 0; i < nf_; ++i)
    for (int j = 0; j < nf_; ++j) w.hessian.udot_q(j, i) += m(free_[j], free_[i]);
}

void CollocationNlp::kinematicCurvature(Workspace& w, PointKinematics& k, int p, double T,
                                        const double* lambda) {
  Eigen::Block<Eigen::MatrixXd> h_q = w.hessian.qu.topLeftCorner(nf_, nf_);
  for (size_t c = 0; c < targets_.size(); ++c) {
    const Target& t = targets_[c];
    if (t.collocation_point != p) continue;
    const int row = target_rows_[c];
    if (lambda[row] == 0.0 &&
        (t.tolerance > 0.0 || (lambda[row + 1] == 0.0 && lambda[row + 2] == 0.0)))
      continue;
    if (t.tolerance > 0.0) {  // |e|^2 / tol^2: Gauss-Newton J^T J and the curvature along e
      const Eigen::Vector3d e = k.position(t.point) - targetPosition(t, layout_.fraction[p] * T);
      const double s = 2.0 * lambda[row] / (t.tolerance * t.tolerance);
      const Eigen::MatrixXd j = k.jacobian(t.point);
      h_q += k.curvature(t.point, s * e) + s * j.transpose() * j;
    } else {
      h_q += k.curvature(t.point, Eigen::Vector3d(lambda[row], lambda[row + 1], lambda[row + 2]));
    }
  }
  for (size_t c = 0; c < bounds_.size(); ++c) {
    const Bound& b = bounds_[c];
    const double l = lambda[first_bound_row_ + static_cast<int>(c)];
    if (b.collocation_point != p || l == 0.0) continue;
    h_q += k.curvature(b.point, l * Eigen::Vector3d::Unit(b.axis));
  }
}

void CollocationNlp::strengthCurvature(Workspace& w, const double* x, int p,
                                       const double* lambda) const {
  const int ns = static_cast<int>(strength_dofs_.size());
  for (int s = 0; s < ns; ++s) {
    const int i = strength_dofs_[s];
    const int row = first_strength_row_ + 2 * (p * ns + s);
    const double l_max = lambda[row], l_min = lambda[row + 1];
    if (l_max == 0.0 && l_min == 0.0) continue;
    // l_min tau_min - l_max tau_max: the twin's exact second derivatives.
    const MultibodyTwin::StrengthCurvature c =
        twin_.strengthCurvature(free_[i], x[var(p, kQ, i)], x[var(p, kU, i)]);
    const Eigen::Matrix2d h = l_min * c.tau_min - l_max * c.tau_max;
    const double h_qq = h(0, 0), h_uu = h(1, 1), h_qu = h(0, 1);
    w.hessian.qu(i, i) += h_qq;
    w.hessian.qu(nf_ + i, nf_ + i) += h_uu;
    w.hessian.qu(nf_ + i, i) += h_qu;
    w.hessian.qu(i, nf_ + i) += h_qu;
  }
}

}  // namespace dhsim::engine
