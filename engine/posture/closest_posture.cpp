#include "engine/posture/closest_posture.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dhsim::engine {
namespace {

/// Iteration limit of each damped least-squares pass.
constexpr int kLmIterations = 300;

}  // namespace

Eigen::VectorXd closestPostureLm(const AvatarSystem& avatar, SimTK::State& state,
                                 const ResolvedPostureProblem& r, const Eigen::VectorXd& start,
                                 double regularization, int& iterations) {
  const models::AvatarModel& m = avatar.model();
  const int nf = static_cast<int>(r.free.size());
  const int nt = static_cast<int>(r.targets.size());
  std::vector<bool> regularized(m.numDofs(), false);
  for (int k : r.measured) regularized[k] = true;
  const double w = std::sqrt(regularization);
  Eigen::VectorXd q = start;
  for (int k : r.free) q[k] = std::clamp(q[k], m.dof(k).lower, m.dof(k).upper);
  Eigen::VectorXd res(3 * nt + nf);
  Eigen::MatrixXd jac(3 * nt + nf, nf);
  auto residual = [&](const Eigen::VectorXd& qq, bool with_jacobian) {
    avatar.setQ(state, qq);
    for (int t = 0; t < nt; ++t) {
      res.segment<3>(3 * t) =
          avatar.pointPosition(state, r.targets[t].point) - r.targets[t].position;
      if (with_jacobian) {
        const Eigen::MatrixXd j = avatar.pointJacobian(state, r.targets[t].point);
        for (int i = 0; i < nf; ++i) jac.block<3, 1>(3 * t, i) = j.col(r.free[i]);
      }
    }
    for (int i = 0; i < nf; ++i) {
      const int k = r.free[i];
      res[3 * nt + i] = regularized[k] ? w * (qq[k] - r.neutral[k]) : 0.0;
      if (with_jacobian) {
        jac.row(3 * nt + i).setZero();
        jac(3 * nt + i, i) = regularized[k] ? w : 0.0;
      }
    }
    return 0.5 * res.squaredNorm();
  };
  double cost = residual(q, true);
  double lambda = 1e-3;
  bool done = false;
  for (iterations = 0; iterations < kLmIterations && !done; ++iterations) {
    const Eigen::VectorXd g = jac.transpose() * res;
    // Variables held at a bound by the gradient stay there this step.
    std::vector<int> moving;
    double projected = 0.0;
    for (int i = 0; i < nf; ++i) {
      const models::DhFrame& f = m.dof(r.free[i]);
      const double qi = q[r.free[i]];
      const bool held = (qi <= f.lower && g[i] > 0.0) || (qi >= f.upper && g[i] < 0.0);
      if (!held) {
        moving.push_back(i);
        projected = std::max(projected, std::abs(g[i]));
      }
    }
    if (projected < 1e-14) break;
    const int nm = static_cast<int>(moving.size());
    Eigen::MatrixXd jm(jac.rows(), nm);
    for (int a = 0; a < nm; ++a) jm.col(a) = jac.col(moving[a]);
    const Eigen::MatrixXd h = jm.transpose() * jm;
    Eigen::VectorXd gm(nm);
    for (int a = 0; a < nm; ++a) gm[a] = g[moving[a]];
    bool improved = false;
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      Eigen::MatrixXd damped = h;
      damped.diagonal().array() += lambda * (h.diagonal().maxCoeff() + 1e-12);
      const Eigen::VectorXd step = damped.ldlt().solve(-gm);
      Eigen::VectorXd trial = q;
      for (int a = 0; a < nm; ++a) {
        const int k = r.free[moving[a]];
        trial[k] = std::clamp(q[k] + step[a], m.dof(k).lower, m.dof(k).upper);
      }
      const Eigen::VectorXd res_saved = res;
      const double trial_cost = residual(trial, false);
      if (trial_cost < cost) {
        const bool converged = cost - trial_cost < 1e-16 * std::max(1.0, cost) &&
                               (trial - q).cwiseAbs().maxCoeff() < 1e-12;
        q = trial;
        cost = residual(q, true);
        lambda = std::max(lambda / 3.0, 1e-12);
        improved = true;
        done = converged;
      } else {
        res = res_saved;
        lambda *= 4.0;
      }
    }
    if (!improved) break;
  }
  return q;
}

}  // namespace dhsim::engine
