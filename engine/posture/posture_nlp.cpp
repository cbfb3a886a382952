#include "engine/posture/posture_nlp.h"

#include <algorithm>
#include <cmath>

#include "engine/posture/human_performance_measures.h"
#include "engine/posture/obstacle_box_norm.h"
#include "models/joint_strength.h"

namespace dhsim::engine {

double torqueStrength(const models::JointStrength& strength, int dof, double q, double tau) {
  return tau >= 0.0 ? strength.maxTorque(dof, q, 0.0) : -strength.minTorque(dof, q, 0.0);
}

PostureNlp::PostureNlp(const AvatarSystem& avatar, const models::JointStrength* strength,
                       ResolvedPostureProblem r, const Eigen::VectorXd& start_q, bool closest,
                       SimTK::State& state, InverseDynamicsDerivatives& derivatives)
    : avatar_(avatar),
      strength_(strength),
      r_(std::move(r)),
      closest_(closest),
      state_(state),
      derivatives_(derivatives) {
  const models::AvatarModel& m = avatar.model();
  const int nf = static_cast<int>(r_.free.size());
  if (closest_) r_.scale.setOnes();  // the distance's geometry, not the measure's weights
  start_.resize(nf);
  for (int i = 0; i < nf; ++i) {
    const models::DhFrame& f = m.dof(r_.free[i]);
    start_[i] = r_.scale[i] * std::clamp(start_q[r_.free[i]], f.lower, f.upper);
  }
  // Constraint rows: point targets (3 each, not in the closest problem), directions, floors,
  // boxes; each depends on the free DOFs that move its point.
  auto addRows = [&](int point, int count, const bool* moves = nullptr) {
    const int frame = m.points()[point].frame;
    for (int c = 0; c < count; ++c) {
      if (moves && !moves[c]) continue;
      for (int i = 0; i < nf; ++i) {
        if (m.isAncestorOrSelf(m.dofFrame(r_.free[i]), frame)) {
          rows_.push_back(m_);
          cols_.push_back(i);
        }
      }
      ++m_;
    }
  };
  if (!closest_)
    for (const auto& t : r_.targets) addRows(t.point, 3, t.moves);
  for (const auto& d : r_.directions) addRows(d.point, 1);
  for (int p : r_.floors) addRows(p, 1);
  for (const auto& b : r_.boxes) addRows(b.point, 1);
  q_ = r_.q_base;
  before_.resize(static_cast<size_t>(nf) * nf);
  for (int a = 0; a < nf; ++a) {
    for (int b = 0; b < nf; ++b)
      before_[a * nf + b] = m.isAncestorOrSelf(m.dofFrame(r_.free[a]), m.dofFrame(r_.free[b]));
  }
}

void PostureNlp::bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
                        Eigen::VectorXd& gu) const {
  const models::AvatarModel& m = avatar_.model();
  for (int i = 0; i < numVariables(); ++i) {
    const models::DhFrame& f = m.dof(r_.free[i]);
    xl[i] = r_.scale[i] * f.lower;
    xu[i] = r_.scale[i] * f.upper;
  }
  int row = 0;
  if (!closest_) {
    for (const auto& t : r_.targets) {
      for (int c = 0; c < 3; ++c)
        if (t.moves[c]) gl[row] = gu[row] = t.position[c], ++row;
    }
  }
  for (const auto& d : r_.directions) {
    gl[row] = d.min_cos;
    gu[row++] = INFINITY;
  }
  for (size_t i = 0; i < r_.floors.size(); ++i) {
    gl[row] = r_.floor_z;
    gu[row++] = INFINITY;
  }
  for (size_t i = 0; i < r_.boxes.size(); ++i) {
    gl[row] = 1.0;
    gu[row++] = INFINITY;
  }
}

double PostureNlp::objective(const double* x) {
  update(x);
  if (closest_) {
    double f = kClosestRegularization * measures_.displacement;
    for (const auto& t : r_.targets)
      f += (avatar_.pointPosition(state_, t.point) - t.position).squaredNorm();
    return f;
  }
  return weightedMeasure(measures_);
}

void PostureNlp::objectiveGradient(const double* x, double* gradient) {
  update(x);
  Eigen::VectorXd g;
  if (closest_) {
    g = Eigen::VectorXd::Zero(q_.size());
    for (int k : r_.measured) g[k] = 2.0 * kClosestRegularization * (q_[k] - r_.neutral[k]);
    for (const auto& t : r_.targets) {
      const Eigen::Vector3d e = avatar_.pointPosition(state_, t.point) - t.position;
      g += 2.0 * avatar_.pointJacobian(state_, t.point).transpose() * e;
    }
  } else {
    g = measureGradient();
  }
  for (int i = 0; i < numVariables(); ++i) gradient[i] = g[r_.free[i]] / r_.scale[i];
}

void PostureNlp::constraints(const double* x, double* g) {
  update(x);
  int row = 0;
  if (!closest_) {
    for (const auto& t : r_.targets) {
      const Eigen::Vector3d p = avatar_.pointPosition(state_, t.point);
      for (int c = 0; c < 3; ++c)
        if (t.moves[c]) g[row++] = p[c];
    }
  }
  for (const auto& d : r_.directions) g[row++] = axisG(d).dot(d.direction_G);
  for (int p : r_.floors) g[row++] = avatar_.pointPosition(state_, p).z();
  for (const auto& b : r_.boxes)
    g[row++] = boxNorm(avatar_.pointPosition(state_, b.point), b, nullptr);
}

void PostureNlp::jacobianValues(const double* x, double* values) {
  update(x);
  const models::AvatarModel& m = avatar_.model();
  size_t v = 0;
  // Fills the entries of one constraint row from a gradient with respect to q.
  auto emit = [&](int point, const Eigen::Ref<const Eigen::RowVectorXd>& dq) {
    const int frame = m.points()[point].frame;
    for (int i = 0; i < numVariables(); ++i) {
      if (m.isAncestorOrSelf(m.dofFrame(r_.free[i]), frame))
        values[v++] = dq[r_.free[i]] / r_.scale[i];
    }
  };
  if (!closest_) {
    for (const auto& t : r_.targets) {
      const Eigen::MatrixXd j = avatar_.pointJacobian(state_, t.point);
      for (int c = 0; c < 3; ++c)
        if (t.moves[c]) emit(t.point, j.row(c));
    }
  }
  for (const auto& d : r_.directions) {
    const Eigen::Vector3d a = axisG(d);
    const Eigen::MatrixXd jw = avatar_.pointAngularJacobian(state_, d.point);
    emit(d.point, a.cross(d.direction_G).transpose() * jw);
  }
  for (int p : r_.floors) emit(p, avatar_.pointJacobian(state_, p).row(2));
  for (const auto& b : r_.boxes) {
    Eigen::Vector3d dp;
    boxNorm(avatar_.pointPosition(state_, b.point), b, &dp);
    emit(b.point, dp.transpose() * avatar_.pointJacobian(state_, b.point));
  }
}

Eigen::VectorXd PostureNlp::postureOf(const Eigen::VectorXd& x) const {
  Eigen::VectorXd q = r_.q_base;
  for (int i = 0; i < numVariables(); ++i) q[r_.free[i]] = x[i] / r_.scale[i];
  return q;
}

void PostureNlp::update(const double* x) {
  bool changed = !valid_;
  for (int i = 0; i < numVariables() && !changed; ++i)
    changed = q_[r_.free[i]] != x[i] / r_.scale[i];
  if (!changed) return;
  for (int i = 0; i < numVariables(); ++i) q_[r_.free[i]] = x[i] / r_.scale[i];
  avatar_.setQ(state_, q_);
  measures_ = evaluateMeasures(state_, q_, needGravity() && !closest_);
  valid_ = true;
  gradient_valid_ = false;
  gravity_derivatives_valid_ = false;
}

double PostureNlp::weightedMeasure(const MeasureValues& v) const {
  const MeasureWeights& w = r_.weights;
  double f = w.displacement * v.displacement + w.discomfort * v.discomfort;
  if (w.effort > 0.0) f += w.effort * v.effort;
  if (w.potential > 0.0) f += w.potential * v.potential;
  return r_.objective_scale * f;
}

MeasureValues PostureNlp::evaluateMeasures(const SimTK::State& state, const Eigen::VectorXd& q,
                                           bool gravity) {
  const models::AvatarModel& m = avatar_.model();
  MeasureValues v;
  for (int k : r_.measured) {
    const models::DhFrame& f = m.dof(k);
    v.displacement += jointDisplacementTerm(q[k], r_.neutral[k], 1.0, nullptr);
    v.discomfort += discomfortTerm(q[k], {f.lower, f.upper, r_.neutral[k]}, r_.gamma[k], nullptr);
  }
  if (gravity) {
    v.potential = avatar_.potentialEnergy(state);
    if (r_.weights.effort > 0.0) {
      ratios_ = strengthRatios(state, q, tau_);
      v.effort = ratios_.squaredNorm();
    }
  }
  return v;
}

Eigen::VectorXd PostureNlp::measureGradient() {
  if (gradient_valid_) return gradient_;
  const models::AvatarModel& m = avatar_.model();
  const MeasureWeights& w = r_.weights;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(q_.size());
  for (int k : r_.measured) {
    const models::DhFrame& f = m.dof(k);
    double d_disp = 0.0, d_disc = 0.0;
    jointDisplacementTerm(q_[k], r_.neutral[k], 1.0, &d_disp);
    discomfortTerm(q_[k], {f.lower, f.upper, r_.neutral[k]}, r_.gamma[k], &d_disc);
    g[k] = w.displacement * d_disp + w.discomfort * d_disc;
  }
  if (w.potential > 0.0) {
    // dV/dq: the joint forces that hold the posture against gravity (u = udot = 0).
    g += w.potential * avatar_.inverseDynamics(state_, Eigen::VectorXd::Zero(q_.size()));
  }
  if (w.effort > 0.0) {
    gravityDerivatives();
    const Eigen::VectorXd d_effort = 2.0 * ratio_jacobian_.transpose() * ratios_;
    for (int i = 0; i < numVariables(); ++i) g[r_.free[i]] += w.effort * d_effort[i];
  }
  gradient_ = r_.objective_scale * g;
  gradient_valid_ = true;
  return gradient_;
}

Eigen::Vector3d PostureNlp::axisG(const ResolvedPostureProblem::Direction& d) const {
  const int frame = avatar_.model().points()[d.point].frame;
  return avatar_.framePose(state_, frame).linear() * d.axis_F;
}

Eigen::VectorXd PostureNlp::strengthRatios(const SimTK::State& state, const Eigen::VectorXd& q,
                                           Eigen::VectorXd& gravity_torque) const {
  gravity_torque = avatar_.inverseDynamics(state, Eigen::VectorXd::Zero(q.size()));
  Eigen::VectorXd ratio(r_.actuated.size());
  for (size_t a = 0; a < r_.actuated.size(); ++a) {
    const int k = r_.actuated[a];
    ratio[a] = gravity_torque[k] / torqueStrength(*strength_, k, q[k], gravity_torque[k]);
  }
  return ratio;
}

}  // namespace dhsim::engine
