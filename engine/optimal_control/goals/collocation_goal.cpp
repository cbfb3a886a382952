#include "engine/optimal_control/goals/collocation_goal.h"

namespace dhsim::engine {

void PointHessian::resize(int nf) {
  qu.resize(2 * nf, 2 * nf);
  udot_q.resize(nf, nf);
  tau_u.resize(nf);
  tau_tau.resize(nf);
}

void PointHessian::setZero() {
  qu.setZero();
  udot_q.setZero();
  tau_u.setZero();
  tau_tau.setZero();
}

}  // namespace dhsim::engine
