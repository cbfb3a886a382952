#include "engine/posture/posture_prediction.h"

#include <Simbody.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/multibody/inverse_dynamics_derivatives.h"
#include "engine/multibody/multibody_twin.h"
#include "engine/optimal_control/ipopt_solver.h"
#include "engine/posture/human_performance_measures.h"
#include "models/joint_strength.h"

namespace dhsim::engine {
namespace {

/// Weight of the joint displacement (rad^2) that regularizes the closest-posture objective,
/// relative to the squared distance (m^2): it picks one of the equally close postures and moves the
/// distance only at second order.
constexpr double kClosestRegularization = 1e-4;
/// Exponent of the superquadric that stands for an obstacle box, and its circumscribing scale.
constexpr double kBoxExponent = 16.0;
const double kBoxScale = std::pow(3.0, 1.0 / kBoxExponent);
/// Iteration limit of the direct solve from a warm start before the closest-posture search.
constexpr int kWarmStartIterations = 30;
/// Iteration limit of each damped least-squares pass.
constexpr int kLmIterations = 300;
/// Fraction of a range within which a joint is reported near its limit.
constexpr double kNearLimitFraction = 0.05;
/// Violation of an inequality constraint still counted as satisfied.
constexpr double kInequalityTolerance = 1e-6;

std::string vecText(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

double torqueStrength(const models::JointStrength& strength, int dof, double q, double tau) {
  return tau >= 0.0 ? strength.maxTorque(dof, q, 0.0) : -strength.minTorque(dof, q, 0.0);
}

}  // namespace

const char* toString(PostureStatus status) {
  switch (status) {
    case PostureStatus::Reached:
      return "reached";
    case PostureStatus::Unreachable:
      return "unreachable";
    default:
      return "failed";
  }
}

Eigen::VectorXd comfortableNeutral(const models::AvatarModel& model) {
  Eigen::VectorXd q = model.neutralPosture();
  for (int k = 0; k < model.numDofs(); ++k) {
    const models::DhFrame& f = model.dof(k);
    if (model.branches()[f.branch].name == "global") continue;
    if (!std::isfinite(f.lower) || !std::isfinite(f.upper) || !(f.upper > f.lower)) continue;
    const double margin = kComfortMargin * (f.upper - f.lower);
    q[k] = std::clamp(q[k], f.lower + margin, f.upper - margin);
  }
  return q;
}

namespace {

/// A problem checked against the avatar, with names resolved to indices.
struct Resolved {
  struct Target {
    int point;
    Eigen::Vector3d position;
    /// Ground axes the free DOFs can move the point along (a planar arm cannot move off its
    /// plane); the others get no constraint row, which would be identically zero.
    bool moves[3] = {true, true, true};
  };
  struct Direction {
    int point;
    Eigen::Vector3d axis_F, direction_G;
    double min_cos;
  };
  struct Box {
    Eigen::Vector3d centre, half;  ///< half: scaled half-widths of the superquadric
    int point;
  };
  std::vector<Target> targets;
  std::vector<Direction> directions;
  std::vector<int> floors;
  double floor_z = 0.0;
  std::vector<Box> boxes;
  MeasureWeights weights;
  Eigen::VectorXd neutral;
  Eigen::VectorXd q_base;     ///< locked values; free entries overwritten from x
  std::vector<int> free;      ///< DOF indices of the variables
  std::vector<int> measured;  ///< non-global DOFs with a finite range
  std::vector<double> gamma;  ///< discomfort weight per DOF
  std::vector<int> actuated;  ///< DOFs with strength
  Eigen::VectorXd scale;      ///< x_i = scale_i q_free(i)
  double objective_scale = 1.0;
  double reach_tolerance = 1e-5;
  int max_iterations = 500;
};

Resolved resolve(const AvatarSystem& avatar, const models::JointStrength* strength,
                 const PostureProblem& p) {
  const models::AvatarModel& m = avatar.model();
  const int n = m.numDofs();
  auto pointIndex = [&](const std::string& name, const std::string& field) {
    const int i = m.findPoint(name);
    if (i < 0) {
      throw std::invalid_argument("posture problem: " + field + " = '" + name +
                                  "': unknown point of avatar " + m.source());
    }
    return i;
  };
  auto finiteVec = [&](const Eigen::Vector3d& v, const std::string& field) {
    if (!v.allFinite())
      throw std::invalid_argument("posture problem: " + field + " = " + vecText(v) +
                                  " must be finite");
  };
  Resolved r;
  for (size_t i = 0; i < p.targets.size(); ++i) {
    const std::string f = "targets[" + std::to_string(i) + "]";
    const int point = pointIndex(p.targets[i].point, f + ".point");
    finiteVec(p.targets[i].position_G_m, f + ".position_G_m (" + p.targets[i].point + ")");
    r.targets.push_back({point, p.targets[i].position_G_m, {true, true, true}});
  }
  for (size_t i = 0; i < p.directions.size(); ++i) {
    const DirectionTarget& d = p.directions[i];
    const std::string f = "directions[" + std::to_string(i) + "]";
    const int point = pointIndex(d.point, f + ".point");
    finiteVec(d.axis_F, f + ".axis_F");
    finiteVec(d.direction_G, f + ".direction_G");
    if (d.axis_F.norm() < 1e-12 || d.direction_G.norm() < 1e-12)
      throw std::invalid_argument("posture problem: " + f +
                                  ": axis_F and direction_G must be non-zero");
    if (!(d.tolerance_rad > 0.0 && d.tolerance_rad < M_PI)) {
      throw std::invalid_argument("posture problem: " + f + ".tolerance_rad = " +
                                  std::to_string(d.tolerance_rad) + " must lie in (0, pi)");
    }
    r.directions.push_back(
        {point, d.axis_F.normalized(), d.direction_G.normalized(), std::cos(d.tolerance_rad)});
  }
  for (size_t i = 0; i < p.above_floor.size(); ++i)
    r.floors.push_back(pointIndex(p.above_floor[i], "above_floor[" + std::to_string(i) + "]"));
  if (!std::isfinite(p.floor_z_m))
    throw std::invalid_argument("posture problem: floor_z_m = " + std::to_string(p.floor_z_m) +
                                " must be finite");
  r.floor_z = p.floor_z_m;
  for (size_t i = 0; i < p.obstacles.size(); ++i) {
    const ObstacleBox& b = p.obstacles[i];
    const std::string f = "obstacles[" + std::to_string(i) + "] (" + b.name + ")";
    finiteVec(b.lower_G_m, f + ".lower_G_m");
    finiteVec(b.upper_G_m, f + ".upper_G_m");
    if (!((b.upper_G_m - b.lower_G_m).array() > 0.0).all()) {
      throw std::invalid_argument("posture problem: " + f + ": empty or inverted box, lower " +
                                  vecText(b.lower_G_m) + " upper " + vecText(b.upper_G_m));
    }
    for (size_t j = 0; j < b.points.size(); ++j) {
      const int point = pointIndex(b.points[j], f + ".points[" + std::to_string(j) + "]");
      r.boxes.push_back({0.5 * (b.lower_G_m + b.upper_G_m),
                         0.5 * kBoxScale * (b.upper_G_m - b.lower_G_m), point});
    }
  }
  const MeasureWeights& w = p.weights;
  for (const auto& [name, value] : {std::pair<const char*, double>{"displacement", w.displacement},
                                    {"discomfort", w.discomfort},
                                    {"effort", w.effort},
                                    {"potential", w.potential}}) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      throw std::invalid_argument("posture problem: weights." + std::string(name) + " = " +
                                  std::to_string(value) + " must be finite and >= 0");
    }
  }
  if (w.displacement + w.discomfort + w.effort + w.potential <= 0.0)
    throw std::invalid_argument("posture problem: weights: at least one measure must be weighted");
  if (w.effort > 0.0 && !strength) {
    throw std::invalid_argument("posture problem: weights.effort = " + std::to_string(w.effort) +
                                ": avatar " + m.source() + " has no strength data");
  }
  r.weights = w;
  if (p.neutral.size() == 0) {
    r.neutral = comfortableNeutral(m);
  } else {
    if (p.neutral.size() != n || !p.neutral.allFinite()) {
      throw std::invalid_argument("posture problem: neutral has " +
                                  std::to_string(p.neutral.size()) + " entries (the avatar " +
                                  std::to_string(n) + " DOFs) or a non-finite value");
    }
    r.neutral = p.neutral;
  }
  if (!(p.reach_tolerance_m > 0.0))
    throw std::invalid_argument("posture problem: reach_tolerance_m = " +
                                std::to_string(p.reach_tolerance_m) + " must be positive");
  if (p.max_iterations < 1)
    throw std::invalid_argument("posture problem: max_iterations = " +
                                std::to_string(p.max_iterations) + " must be positive");
  r.reach_tolerance = p.reach_tolerance_m;
  r.max_iterations = p.max_iterations;

  r.q_base = r.neutral;
  std::vector<bool> locked(n, false);
  for (const auto& [name, value] : p.locked_dofs) {
    const int f = m.findFrame(name);
    if (f < 0 || m.frames()[f].dof < 0)
      throw std::invalid_argument("posture problem: locked_dofs." + name + ": unknown DOF of " +
                                  m.source());
    const models::DhFrame& frame = m.frames()[f];
    if (!std::isfinite(value) || value < frame.lower || value > frame.upper) {
      throw std::invalid_argument("posture problem: locked_dofs." + name + " = " +
                                  std::to_string(value) + " lies outside its limits [" +
                                  std::to_string(frame.lower) + ", " + std::to_string(frame.upper) +
                                  "]");
    }
    locked[frame.dof] = true;
    r.q_base[frame.dof] = value;
  }
  r.gamma.assign(n, 0.0);
  for (int k = 0; k < n; ++k) {
    if (!locked[k]) r.free.push_back(k);
    const models::DhFrame& f = m.dof(k);
    if (!locked[k] && !avatar.isGlobalDof(k) && std::isfinite(f.lower) && std::isfinite(f.upper) &&
        f.upper > f.lower) {
      r.measured.push_back(k);
      r.gamma[k] = discomfortWeight(f.name);
    }
    if (!locked[k] && strength && strength->isActuated(k)) r.actuated.push_back(k);
  }

  // Diagonal scaling of the variables by the quadratic part of the measure at neutral, so that
  // Marler's weights (arm 1, spine 1e4, clavicle 1e8) do not make the problem ill-conditioned.
  const int nf = static_cast<int>(r.free.size());
  r.scale = Eigen::VectorXd::Ones(nf);
  std::vector<double> h(nf, 0.0);
  std::vector<double> positive;
  for (int i = 0; i < nf; ++i) {
    const int k = r.free[i];
    const models::DhFrame& f = m.dof(k);
    if (r.gamma[k] == 0.0) continue;
    const double span = f.upper - f.lower;
    h[i] = w.displacement + w.discomfort * r.gamma[k] / (kDiscomfortScale * span * span);
    positive.push_back(h[i]);
  }
  if (!positive.empty()) {
    std::nth_element(positive.begin(), positive.begin() + positive.size() / 2, positive.end());
    const double h_ref = positive[positive.size() / 2];
    for (int i = 0; i < nf; ++i)
      r.scale[i] = h[i] > 0.0 ? std::sqrt(std::max(h[i] / h_ref, 1e-4)) : 1.0;
    if (w.effort == 0.0 && w.potential == 0.0) r.objective_scale = 1.0 / h_ref;
  }
  return r;
}

/// Measures and their gradients with respect to q (dim numDofs) at one posture.
struct MeasureValues {
  double displacement = 0.0, discomfort = 0.0, effort = 0.0, potential = 0.0;
};

/// The box's superquadric norm (sum u_i^16)^(1/16), u = (p - c)/h, of a point at p_G; `d_dp`
/// gets its gradient with respect to p_G.
double boxNorm(const Eigen::Vector3d& p_G, const Resolved::Box& b, Eigen::Vector3d* d_dp) {
  const Eigen::Vector3d u = (p_G - b.centre).cwiseQuotient(b.half);
  const double umax = u.cwiseAbs().maxCoeff();
  if (umax == 0.0) {
    if (d_dp) d_dp->setZero();
    return 0.0;
  }
  const Eigen::Vector3d s = u / umax;  // scaled to avoid overflow
  double sum = 0.0;
  for (int c = 0; c < 3; ++c) sum += std::pow(s[c], kBoxExponent);
  const double norm_s = std::pow(sum, 1.0 / kBoxExponent);
  if (d_dp) {
    for (int c = 0; c < 3; ++c)
      (*d_dp)[c] = std::pow(s[c] / norm_s, kBoxExponent - 1.0) / b.half[c];
  }
  return umax * norm_s;
}

/// Second derivatives of boxNorm with respect to p_G (3 x 3).
Eigen::Matrix3d boxNormHessian(const Eigen::Vector3d& p_G, const Resolved::Box& b) {
  const Eigen::Vector3d u = (p_G - b.centre).cwiseQuotient(b.half);
  Eigen::Vector3d d_dp;
  const double norm = boxNorm(p_G, b, &d_dp);
  if (norm == 0.0) return Eigen::Matrix3d::Zero();
  // d_dp_c = (u_c / N)^15 / h_c, so d/dp_d = 15 (u_c / N)^14 / h_c (delta_cd / (h_d N) -
  // u_c d_dp_d / N^2).
  Eigen::Matrix3d h;
  for (int c = 0; c < 3; ++c) {
    const double ratio = u[c] / norm;
    const double factor = (kBoxExponent - 1.0) * std::pow(ratio, kBoxExponent - 2.0) / b.half[c];
    for (int d = 0; d < 3; ++d)
      h(c, d) = factor * ((c == d ? 1.0 / (b.half[d] * norm) : 0.0) - ratio * d_dp[d] / norm);
  }
  return 0.5 * (h + h.transpose());
}

/// The posture NLP. Variables x_i = scale_i q_free(i).
class PostureNlp : public NlpProblem {
 public:
  PostureNlp(const AvatarSystem& avatar, const models::JointStrength* strength, Resolved r,
             const Eigen::VectorXd& start_q, bool closest, SimTK::State& state,
             InverseDynamicsDerivatives& derivatives)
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

  int numVariables() const override { return static_cast<int>(r_.free.size()); }
  int numConstraints() const override { return m_; }

  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override {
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

  void initialGuess(Eigen::VectorXd& x) const override { x = start_; }

  double objective(const double* x) override {
    update(x);
    if (closest_) {
      double f = kClosestRegularization * measures_.displacement;
      for (const auto& t : r_.targets)
        f += (avatar_.pointPosition(state_, t.point) - t.position).squaredNorm();
      return f;
    }
    return weightedMeasure(measures_);
  }

  void objectiveGradient(const double* x, double* gradient) override {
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

  void constraints(const double* x, double* g) override {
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

  void jacobianPattern(std::vector<int>& rows, std::vector<int>& columns) const override {
    rows = rows_;
    columns = cols_;
  }

  void jacobianValues(const double* x, double* values) override {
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

  bool hasHessian() const override { return true; }

  /// Dense lower triangle: with the effort measure every pair of free DOFs couples (the arms both
  /// load the spine), and the problems are small.
  void hessianPattern(std::vector<int>& rows, std::vector<int>& columns) const override {
    rows.clear();
    columns.clear();
    for (int i = 0; i < numVariables(); ++i) {
      for (int j = 0; j <= i; ++j) {
        rows.push_back(i);
        columns.push_back(j);
      }
    }
  }

  /// Exact second derivatives of the kinematic terms (from the point and angular Jacobians) and of
  /// the joint measures; effortHessian() for effort, differences of the gravity torques for
  /// potential energy.
  void hessianValues(const double* x, double sigma, const double* lambda, double* values) override {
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

  /// q (dim numDofs) of variables x.
  Eigen::VectorXd postureOf(const Eigen::VectorXd& x) const {
    Eigen::VectorXd q = r_.q_base;
    for (int i = 0; i < numVariables(); ++i) q[r_.free[i]] = x[i] / r_.scale[i];
    return q;
  }

 private:
  void update(const double* x) {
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

  bool needGravity() const { return r_.weights.effort > 0.0 || r_.weights.potential > 0.0; }

  double weightedMeasure(const MeasureValues& v) const {
    const MeasureWeights& w = r_.weights;
    double f = w.displacement * v.displacement + w.discomfort * v.discomfort;
    if (w.effort > 0.0) f += w.effort * v.effort;
    if (w.potential > 0.0) f += w.potential * v.potential;
    return r_.objective_scale * f;
  }

  /// Measures at a state realized to Position at q.
  MeasureValues evaluateMeasures(const SimTK::State& state, const Eigen::VectorXd& q,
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

  /// Gradient of the weighted measure with respect to q (dim numDofs).
  Eigen::VectorXd measureGradient() {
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

  Eigen::Vector3d axisG(const Resolved::Direction& d) const {
    const int frame = avatar_.model().points()[d.point].frame;
    return avatar_.framePose(state_, frame).linear() * d.axis_F;
  }

  /// The free DOFs' columns of a 3 x numDofs Jacobian.
  Eigen::MatrixXd freeColumns(const Eigen::MatrixXd& jacobian) const {
    return jacobian(Eigen::all, r_.free);
  }

  /// Whether free DOF a lies on the chain from the root to free DOF b (or is b).
  bool before(int a, int b) const { return before_[a * numVariables() + b]; }

  /// Free DOFs that move a point.
  std::vector<int> movers(int point) const {
    const models::AvatarModel& m = avatar_.model();
    const int frame = m.points()[point].frame;
    std::vector<int> out;
    for (int i = 0; i < numVariables(); ++i) {
      if (m.isAncestorOrSelf(m.dofFrame(r_.free[i]), frame)) out.push_back(i);
    }
    return out;
  }

  /// Adds sum_c f_c d^2 p_c / dq_a dq_b of a point p(q) to h (free DOFs).
  void addPointCurvature(int point, const Eigen::Vector3d& f, Eigen::MatrixXd& h) const {
    if (f.isZero(0.0)) return;
    h += avatar_.pointPositionCurvature(state_, point, f)(r_.free, r_.free);
  }

  /// Adds l d^2 (a_G . d) / dq_a dq_b of a direction row: d (omega_b x a_G) / dq_a = omega_a x
  /// (omega_b x a_G) for a on the chain to b.
  void addDirectionCurvature(const Resolved::Direction& d, double l, Eigen::MatrixXd& h) const {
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

  /// Adds factor x the weighted measure's Hessian with respect to the free q.
  void addMeasureHessian(double factor, Eigen::MatrixXd& h) {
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

  /// d G_free / d q_free (free x free) at posture q, G the gravity torques: the twin's exact
  /// derivatives of inverse dynamics at u = udot = 0.
  Eigen::MatrixXd gravityJacobianAt(const Eigen::VectorXd& q) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    derivatives_.compute(q, zero, zero);
    return derivatives_.tauByQ()(r_.free, r_.free);
  }

  /// The effort's Hessian with respect to the free q: 2 (J_r^T J_r + sum_k r_k d2 r_k) for the
  /// strength ratios r_k = tau_k(q) s_k(q_k), s_k = 1 / S_k. With w_k = r_k s_k, sum_k r_k d2 r_k
  /// = d2 (w . G) + the s_k' and s_k'' terms, and d2 (w . G) = d3 V[w] (G is the gradient of the
  /// potential energy V), the derivative along w of the exact dG/dq, by central differences. (The
  /// Gauss-Newton part alone left Ipopt stalled at its iteration limit.)
  Eigen::MatrixXd effortHessian() {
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

  /// The strength ratios r_k = tau_g,k / S_k of the actuated DOFs at a posture realized in state.
  Eigen::VectorXd strengthRatios(const SimTK::State& state, const Eigen::VectorXd& q,
                                 Eigen::VectorXd& gravity_torque) const {
    gravity_torque = avatar_.inverseDynamics(state, Eigen::VectorXd::Zero(q.size()));
    Eigen::VectorXd ratio(r_.actuated.size());
    for (size_t a = 0; a < r_.actuated.size(); ++a) {
      const int k = r_.actuated[a];
      ratio[a] = gravity_torque[k] / torqueStrength(*strength_, k, q[k], gravity_torque[k]);
    }
    return ratio;
  }

  /// The gravity torques' Jacobian over the free DOFs (numDofs x free; the twin's exact
  /// derivatives) and, with effort weighted, the strength ratios' (actuated x free), at the
  /// current posture. r_k = G_k s_k(q_k) with s_k = 1 / S_k in G_k's direction:
  /// dr_k / dq = s_k dG_k / dq + G_k s_k' e_k, s_k' by central differences of the strength model.
  void gravityDerivatives() {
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

  const AvatarSystem& avatar_;
  const models::JointStrength* strength_;
  Resolved r_;
  bool closest_;
  SimTK::State& state_;
  InverseDynamicsDerivatives& derivatives_;
  Eigen::VectorXd start_;
  int m_ = 0;
  std::vector<int> rows_, cols_;
  Eigen::VectorXd q_;
  bool valid_ = false, gradient_valid_ = false, gravity_derivatives_valid_ = false;
  MeasureValues measures_;
  Eigen::VectorXd gradient_;
  Eigen::VectorXd tau_;       ///< gravity torques at q_, with effort weighted
  std::vector<char> before_;  ///< before(a, b) for free DOFs, row-major
  Eigen::VectorXd ratios_;    ///< strength ratios at q_, with effort weighted
  Eigen::MatrixXd gravity_jacobian_, ratio_jacobian_;
};

/// An NLP that owns its states (for makePostureNlp).
class OwningPostureNlp : public NlpProblem {
 public:
  OwningPostureNlp(const AvatarSystem& avatar, const models::JointStrength* strength, Resolved r,
                   const Eigen::VectorXd& start, bool closest)
      : state_(avatar.makeState()),
        twin_(avatar),
        derivatives_(twin_),
        nlp_(avatar, strength, std::move(r), start, closest, state_, derivatives_) {}
  int numVariables() const override { return nlp_.numVariables(); }
  int numConstraints() const override { return nlp_.numConstraints(); }
  void bounds(Eigen::VectorXd& a, Eigen::VectorXd& b, Eigen::VectorXd& c,
              Eigen::VectorXd& d) const override {
    nlp_.bounds(a, b, c, d);
  }
  void initialGuess(Eigen::VectorXd& x) const override { nlp_.initialGuess(x); }
  double objective(const double* x) override { return nlp_.objective(x); }
  void objectiveGradient(const double* x, double* g) override { nlp_.objectiveGradient(x, g); }
  void constraints(const double* x, double* g) override { nlp_.constraints(x, g); }
  void jacobianPattern(std::vector<int>& r, std::vector<int>& c) const override {
    nlp_.jacobianPattern(r, c);
  }
  void jacobianValues(const double* x, double* v) override { nlp_.jacobianValues(x, v); }
  bool hasHessian() const override { return nlp_.hasHessian(); }
  void hessianPattern(std::vector<int>& r, std::vector<int>& c) const override {
    nlp_.hessianPattern(r, c);
  }
  void hessianValues(const double* x, double sigma, const double* lambda, double* v) override {
    nlp_.hessianValues(x, sigma, lambda, v);
  }

 private:
  SimTK::State state_;
  MultibodyTwin twin_;
  InverseDynamicsDerivatives derivatives_;
  PostureNlp nlp_;
};

Eigen::VectorXd startPosture(const AvatarSystem& avatar, const Resolved& r,
                             const Eigen::VectorXd& warm_start) {
  if (warm_start.size() == 0) return r.q_base;
  if (warm_start.size() != avatar.numDofs() || !warm_start.allFinite()) {
    throw std::invalid_argument("posture prediction: warm_start has " +
                                std::to_string(warm_start.size()) + " entries (the avatar " +
                                std::to_string(avatar.numDofs()) + " DOFs) or a non-finite value");
  }
  Eigen::VectorXd q = r.q_base;
  for (int k : r.free) q[k] = warm_start[k];
  return q;
}

/// Marks the ground axes along which no free DOF can move each target's point: its Jacobian row
/// is zero at the start posture and at two fixed pseudo-random postures within the limits.
void findMovingAxes(const AvatarSystem& avatar, SimTK::State& state, Resolved& r,
                    const Eigen::VectorXd& start) {
  if (r.targets.empty()) return;
  const models::AvatarModel& m = avatar.model();
  std::vector<Eigen::VectorXd> postures{start, start, start};
  unsigned seed = 12345u;
  for (int trial = 1; trial < 3; ++trial) {
    for (int k : r.free) {
      const models::DhFrame& f = m.dof(k);
      seed = seed * 1664525u + 1013904223u;
      const double u = 0.1 + 0.8 * (seed >> 8) / double(1u << 24);
      if (std::isfinite(f.lower) && std::isfinite(f.upper))
        postures[trial][k] = f.lower + u * (f.upper - f.lower);
      else
        postures[trial][k] += u - 0.5;
    }
  }
  for (auto& t : r.targets) std::fill(t.moves, t.moves + 3, false);
  for (const Eigen::VectorXd& q : postures) {
    avatar.setQ(state, q);
    for (auto& t : r.targets) {
      const Eigen::MatrixXd j = avatar.pointJacobian(state, t.point);
      for (int c = 0; c < 3; ++c) {
        double norm = 0.0;
        for (int k : r.free) norm = std::max(norm, std::abs(j(c, k)));
        t.moves[c] = t.moves[c] || norm > 1e-12;
      }
    }
  }
}

/// The free DOFs that bring the targets' points closest to their targets within the joint limits:
/// projected Levenberg-Marquardt on sum |p_i - t_i|^2 + regularization * displacement.
Eigen::VectorXd closestPostureLm(const AvatarSystem& avatar, SimTK::State& state, const Resolved& r,
                                 const Eigen::VectorXd& start, double regularization,
                                 int& iterations) {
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

}  // namespace

struct PosturePredictor::Scratch {
  SimTK::State state, fd_state;
  std::unique_ptr<MultibodyTwin> twin;
  std::unique_ptr<InverseDynamicsDerivatives> derivatives;
};

PosturePredictor::PosturePredictor(const AvatarSystem& avatar)
    : avatar_(avatar), scratch_(std::make_unique<Scratch>()) {
  const AvatarSystemOptions& o = avatar.options();
  if (o.passive.enabled || o.contact.feet || o.contact.hands || o.contact.knees ||
      o.contact.elbows) {
    throw std::invalid_argument(
        "PosturePredictor: the avatar must be built with gravity only (passive forces and "
        "contact off)");
  }
  try {
    strength_ = std::make_unique<models::JointStrength>(avatar.model());
  } catch (const models::JointStrengthFileError&) {
    strength_.reset();  // a model the strength data does not describe
  }
  scratch_->state = avatar.makeState();
  scratch_->fd_state = avatar.makeState();
  scratch_->twin = std::make_unique<MultibodyTwin>(avatar);
  scratch_->derivatives = std::make_unique<InverseDynamicsDerivatives>(*scratch_->twin);
}

PosturePredictor::~PosturePredictor() = default;

PostureSolution PosturePredictor::evaluate(const PostureProblem& problem,
                                           const Eigen::VectorXd& q_in) {
  const Resolved r = resolve(avatar_, strength_.get(), problem);
  const models::AvatarModel& m = avatar_.model();
  const int n = m.numDofs();
  if (q_in.size() != n || !q_in.allFinite()) {
    throw std::invalid_argument("PosturePredictor::evaluate: q has " + std::to_string(q_in.size()) +
                                " entries (the avatar " + std::to_string(n) +
                                " DOFs) or a non-finite value");
  }
  SimTK::State& state = scratch_->state;
  avatar_.setQ(state, q_in);
  PostureSolution s;
  s.q = q_in;
  bool all = true;
  for (size_t i = 0; i < r.targets.size(); ++i) {
    PostureTargetResult t;
    t.point = problem.targets[i].point;
    t.position_G_m = avatar_.pointPosition(state, r.targets[i].point);
    t.residual_m = (t.position_G_m - r.targets[i].position).norm();
    t.reached = t.residual_m <= r.reach_tolerance;
    all = all && t.reached;
    s.targets.push_back(t);
  }
  for (size_t i = 0; i < r.directions.size(); ++i) {
    const auto& d = r.directions[i];
    DirectionTargetResult t;
    t.point = problem.directions[i].point;
    const Eigen::Vector3d a =
        avatar_.framePose(state, m.points()[d.point].frame).linear() * d.axis_F;
    t.angle_rad = std::acos(std::clamp(a.dot(d.direction_G), -1.0, 1.0));
    t.reached = a.dot(d.direction_G) >= d.min_cos - kInequalityTolerance;
    all = all && t.reached;
    s.directions.push_back(t);
  }
  for (int p : r.floors)
    all = all && avatar_.pointPosition(state, p).z() >= r.floor_z - kInequalityTolerance;
  for (const auto& b : r.boxes)
    all = all &&
          boxNorm(avatar_.pointPosition(state, b.point), b, nullptr) >= 1.0 - kInequalityTolerance;
  s.status = all ? PostureStatus::Reached : PostureStatus::Unreachable;
  s.solver_status = "evaluated";

  for (int k : r.measured) {
    const models::DhFrame& f = m.dof(k);
    s.joint_displacement += jointDisplacementTerm(q_in[k], r.neutral[k], 1.0, nullptr);
    s.discomfort += discomfortTerm(q_in[k], {f.lower, f.upper, r.neutral[k]}, r.gamma[k], nullptr);
  }
  for (int k = 0; k < n; ++k) {
    const models::DhFrame& f = m.dof(k);
    const double span = f.upper - f.lower;
    if (!avatar_.isGlobalDof(k) && std::isfinite(span) &&
        std::min(q_in[k] - f.lower, f.upper - q_in[k]) < kNearLimitFraction * span)
      s.near_limit.push_back(f.name);
  }
  s.potential_energy_J = avatar_.potentialEnergy(state);
  s.gravity_torque_Nm = avatar_.inverseDynamics(state, Eigen::VectorXd::Zero(n));
  s.gravity_torque_pct = Eigen::VectorXd::Constant(n, NAN);
  s.effort = strength_ ? 0.0 : NAN;
  if (strength_) {
    for (int k : r.actuated) {
      const double tau = s.gravity_torque_Nm[k];
      const double cap = torqueStrength(*strength_, k, q_in[k], tau);
      s.effort += (tau / cap) * (tau / cap);
      s.gravity_torque_pct[k] = 100.0 * std::abs(tau) / cap;
    }
  }
  const MeasureWeights& w = r.weights;
  s.objective = w.displacement * s.joint_displacement + w.discomfort * s.discomfort +
                (w.effort > 0.0 ? w.effort * s.effort : 0.0) + w.potential * s.potential_energy_J;
  return s;
}

PostureSolution PosturePredictor::solve(const PostureProblem& problem,
                                        const Eigen::VectorXd& warm_start) {
  const auto t0 = std::chrono::steady_clock::now();
  if (avatar_.hasExternalLoads()) {
    // The measures' gradients come from inverse dynamics, which would include the loads, while
    // the potential energy's value would not: refused rather than half counted.
    throw std::invalid_argument(
        "predictPosture: the AvatarSystem carries external loads; the potential-energy and effort "
        "measures count gravity, passive joints and contact only, so predict the posture on a "
        "system without them (hand loads are added after the prediction, as dhsim grasp does)");
  }
  Resolved r = resolve(avatar_, strength_.get(), problem);
  const Eigen::VectorXd start = startPosture(avatar_, r, warm_start);
  findMovingAxes(avatar_, scratch_->state, r, start);
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  if (r.free.empty()) {
    PostureSolution s = evaluate(problem, start);
    s.solve_time_s = elapsed();
    return s;
  }
  IpoptOptions options;
  options.max_iterations = r.max_iterations;
  options.tolerance = 1e-8;
  options.constraint_tolerance = 1e-9;
  // The variables and the objective are scaled by the measure's curvature (resolve()); Ipopt's
  // own gradient-based scaling on top of it would shrink the objective by the clavicles' 1e8
  // discomfort weight far from neutral and stop short of the minimum (1e-5 rad off).
  options.extra["nlp_scaling_method"] = "none";

  int iterations = 0;
  auto run = [&](const Eigen::VectorXd& q0, bool closest, Eigen::VectorXd& q_out,
                 int max_iterations) {
    options.max_iterations = max_iterations;
    PostureNlp nlp(avatar_, strength_.get(), r, q0, closest, scratch_->state,
                   *scratch_->derivatives);
    const IpoptResult result = solveWithIpopt(nlp, options);
    iterations += result.iterations;
    q_out = result.x.size() == nlp.numVariables() && result.x.allFinite() ? nlp.postureOf(result.x)
                                                                          : q0;
    return result;
  };

  auto finish = [&](PostureSolution s) {
    s.iterations = iterations;
    s.solve_time_s = elapsed();
    return s;
  };
  if (r.targets.empty()) {
    Eigen::VectorXd q1;
    const IpoptResult r1 = run(start, false, q1, r.max_iterations);
    PostureSolution s = evaluate(problem, q1);
    s.solver_status = r1.status;
    if (!r1.success || s.status != PostureStatus::Reached) s.status = PostureStatus::Failed;
    return finish(s);
  }
  // The closest posture first (damped least squares, fast whether or not the targets can be
  // touched); when it touches every target, Ipopt minimizes the measure from the start posture
  // (the warm start or the neutral: closer to the measure's optimum than the closest posture,
  // which serves as the answer if that solve fails). Ipopt alone is
  // slow to declare target constraints infeasible and slow on near-zero least-squares residuals.
  // Regularized first (it picks one of the equally close postures near the measure's neutral),
  // then pure least squares from there, which lands on the targets when they can be touched.
  // Least squares can stop at a singular posture (a straight elbow with the target along the
  // arm): when the warm start does not touch every target, the neutral and two fixed
  // pseudo-random postures within the limits are tried as well, and the closest result kept.
  auto touchesAll = [](const PostureSolution& p) {
    return std::all_of(p.targets.begin(), p.targets.end(),
                       [](const PostureTargetResult& t) { return t.reached; });
  };
  auto distance2 = [](const PostureSolution& p) {
    double d = 0.0;
    for (const auto& t : p.targets) d += t.residual_m * t.residual_m;
    return d;
  };
  if (warm_start.size() > 0) {
    // From a nearby posture (the last one, a neighbour in a zone) Newton steps with the exact
    // Hessian land on the targets in a few iterations; the closest-posture search below is kept
    // for targets that this does not reach.
    Eigen::VectorXd q1;
    const IpoptResult r1 = run(start, false, q1, std::min(kWarmStartIterations, r.max_iterations));
    PostureSolution s1 = evaluate(problem, q1);
    if (r1.success && s1.status == PostureStatus::Reached) {
      s1.solver_status = r1.status;
      return finish(s1);
    }
  }
  PostureSolution s;
  bool touches = false;
  unsigned seed = 2654435761u;
  for (int attempt = 0; attempt < 4 && !touches; ++attempt) {
    Eigen::VectorXd q0 = attempt == 0 ? start : r.q_base;
    if (attempt >= 2) {
      for (int k : r.free) {
        const models::DhFrame& f = avatar_.model().dof(k);
        seed = seed * 1664525u + 1013904223u;
        const double u = 0.15 + 0.7 * (seed >> 8) / double(1u << 24);
        if (std::isfinite(f.lower) && std::isfinite(f.upper))
          q0[k] = f.lower + u * (f.upper - f.lower);
      }
    }
    int lm_iterations = 0;
    Eigen::VectorXd q_close =
        closestPostureLm(avatar_, scratch_->fd_state, r, q0, kClosestRegularization, lm_iterations);
    iterations += lm_iterations;
    q_close = closestPostureLm(avatar_, scratch_->fd_state, r, q_close, 0.0, lm_iterations);
    iterations += lm_iterations;
    PostureSolution candidate = evaluate(problem, q_close);
    if (attempt == 0 || distance2(candidate) < distance2(s)) s = candidate;
    touches = touchesAll(s);
  }
  const Eigen::VectorXd q_close = s.q;
  if (touches) {
    Eigen::VectorXd q1;
    const IpoptResult r1 = run(start, false, q1, r.max_iterations);
    PostureSolution s1 = evaluate(problem, q1);
    if (r1.success && s1.status == PostureStatus::Reached) {
      s1.solver_status = r1.status;
      return finish(s1);
    }
    if (s.status == PostureStatus::Reached) {
      s.solver_status = "the measure is not minimized (" + r1.status + ")";
      return finish(s);
    }
  }
  const bool inequalities = !r.directions.empty() || !r.floors.empty() || !r.boxes.empty();
  if (!inequalities) {
    s.solver_status = "closest posture (damped least squares)";
    return finish(s);
  }
  Eigen::VectorXd q2;
  const IpoptResult r2 = run(q_close, true, q2, r.max_iterations);
  s = evaluate(problem, q2);
  s.solver_status = "closest posture: " + r2.status;
  if (!r2.success) s.status = PostureStatus::Failed;
  return finish(s);
}

PostureSolution predictPosture(const AvatarSystem& avatar, const PostureProblem& problem,
                               const Eigen::VectorXd& warm_start) {
  PosturePredictor predictor(avatar);
  return predictor.solve(problem, warm_start);
}

std::unique_ptr<NlpProblem> makePostureNlp(const AvatarSystem& avatar,
                                           const models::JointStrength* strength,
                                           const PostureProblem& problem,
                                           const Eigen::VectorXd& start, bool closest) {
  Resolved r = resolve(avatar, strength, problem);
  const Eigen::VectorXd q0 = startPosture(avatar, r, start);
  SimTK::State state = avatar.makeState();
  findMovingAxes(avatar, state, r, q0);
  return std::make_unique<OwningPostureNlp>(avatar, strength, std::move(r), q0, closest);
}

}  // namespace dhsim::engine
