#include "engine/optimal_control/collocation.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "engine/multibody/inverse_dynamics_derivatives.h"
#include "engine/multibody/multibody_twin.h"
#include "engine/multibody/twin_algorithms.h"
#include "engine/optimal_control/collocation_layout.h"
#include "engine/optimal_control/goals/collocation_goal.h"
#include "engine/optimal_control/goals/discomfort_goal.h"
#include "engine/optimal_control/goals/effort_goal.h"
#include "engine/optimal_control/goals/final_time_goal.h"
#include "engine/optimal_control/goals/joint_displacement_goal.h"
#include "engine/optimal_control/goals/joint_tracking_goal.h"
#include "engine/optimal_control/goals/metabolic_goal.h"
#include "engine/optimal_control/goals/point_tracking_goal.h"
#include "engine/optimal_control/goals/residual_goal.h"
#include "engine/optimal_control/goals/torque_rate_goal.h"
#include "engine/optimal_control/transcription.h"
#include "engine/posture/human_performance_measures.h"
#include "models/joint_strength.h"

namespace dhsim::engine {
namespace {

constexpr int kQ = CollocationLayout::kQ, kU = CollocationLayout::kU,
              kUDot = CollocationLayout::kUDot, kTau = CollocationLayout::kTau;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
using L = CollocationLayout;

int kindOf(PointQuantity q) {
  return q == PointQuantity::Q ? kQ : (q == PointQuantity::U ? kU : kUDot);
}

/// One worker's evaluation data: its own Simbody state (actuators off), twin workspace and
/// derivatives, and scratch.
struct Workspace {
  SimTK::State state;
  std::unique_ptr<TwinWorkspace<double>> twin;
  std::unique_ptr<InverseDynamicsDerivatives> derivatives;
  std::vector<TwinPointLoad> loads;
  Eigen::VectorXd q_full, u_full, udot_full, tau_full;
  double t_s = 0.0;  ///< the loaded point's time
  std::vector<double> base, plus, minus, d_dT;
  Eigen::MatrixXd block_q, block_u, mass;
  PointHessian hessian;  ///< one point's block of the Hessian of the Lagrangian
};

/// The collocation NLP. Variables: q, u, udot, tau of the free DOFs at every collocation point (4
/// nf per point), then the duration T when the final time is free. Constraint rows, in order:
/// dynamics (nf per point), transcription defects (nf per defect per interval), point targets,
/// strength, point bounds, periodicity (2 per entry), average speeds.
class CollocationNlp : public NlpProblem {
 public:
  CollocationNlp(const AvatarSystem& avatar, OcpProblem problem, const CollocationOptions& options)
      : avatar_(avatar), twin_(avatar), p_(std::move(problem)), options_(options) {
    const models::AvatarModel& model = avatar.model();
    if (!(p_.duration_s > 0.0) || !std::isfinite(p_.duration_s)) {
      throw std::invalid_argument("OcpProblem.duration_s = " + std::to_string(p_.duration_s) +
                                  ": must be positive");
    }
    free_time_ = p_.max_duration_s > 0.0;
    if (free_time_ && !(p_.min_duration_s > 0.0 && p_.min_duration_s <= p_.duration_s &&
                        p_.duration_s <= p_.max_duration_s && std::isfinite(p_.max_duration_s))) {
      throw std::invalid_argument("OcpProblem: free final time needs 0 < min_duration_s (" +
                                  std::to_string(p_.min_duration_s) + ") <= duration_s (" +
                                  std::to_string(p_.duration_s) + ") <= max_duration_s (" +
                                  std::to_string(p_.max_duration_s) + ")");
    }
    if (free_time_ && options_.exact_hessian) {
      throw std::invalid_argument(
          "CollocationOptions.exact_hessian: the exact Hessian is not available with a free final "
          "time (OcpProblem.max_duration_s = " +
          std::to_string(p_.max_duration_s) + "); use the limited-memory approximation");
    }
    if (p_.intervals < 1) throw std::invalid_argument("OcpProblem.intervals must be at least 1");
    if (p_.free_dofs.empty()) throw std::invalid_argument("OcpProblem.free_dofs is empty");
    transcription_ = makeTranscription(p_.transcription);
    for (const std::string& name : p_.free_dofs) free_.push_back(model.dofIndex(name));
    nf_ = static_cast<int>(free_.size());
    held_ = p_.held_posture.size() == 0 ? model.neutralPosture() : p_.held_posture;
    if (held_.size() != model.numDofs())
      throw std::invalid_argument("OcpProblem.held_posture has the wrong size");
    checkNames(p_.initial_q, "initial_q");
    checkNames(p_.initial_u, "initial_u");
    checkNames(p_.final_q, "final_q");
    checkNames(p_.final_u, "final_u");
    checkNames(p_.torque_scale, "torque_scale");
    checkNames(p_.maintenance_heat, "maintenance_heat");
    for (const auto& [name, b] : p_.torque_bounds) {
      if (freeIndex(name) < 0)
        throw std::invalid_argument("OcpProblem.torque_bounds: '" + name + "' is not a free DOF");
      if (!(b.first <= b.second))
        throw std::invalid_argument("OcpProblem.torque_bounds." + name + ": min above max");
    }
    if (!(p_.smooth_abs_epsilon > 0.0))
      throw std::invalid_argument("OcpProblem.smooth_abs_epsilon must be positive");

    ppi_ = transcription_->pointsPerInterval();
    points_ = p_.intervals * ppi_ + 1;
    const double unit_h = 1.0 / p_.intervals;  // the mesh of a motion of unit duration
    const std::vector<double> unit_weights = transcription_->quadratureWeights(unit_h);
    layout_.unit_weight.assign(points_, 0.0);
    for (int k = 0; k < p_.intervals; ++k) {
      for (int j = 0; j <= ppi_; ++j) layout_.unit_weight[k * ppi_ + j] += unit_weights[j];
    }
    const std::vector<double> offsets = transcription_->pointOffsets(unit_h);
    for (int q = 0; q < points_; ++q) {
      layout_.fraction.push_back(q == points_ - 1 ? 1.0 : (q / ppi_) * unit_h + offsets[q % ppi_]);
    }
    layout_.num_free = nf_;
    layout_.num_points = points_;
    layout_.free_time = free_time_;
    layout_.fixed_duration_s = p_.duration_s;

    is_global_.resize(nf_);
    for (int i = 0; i < nf_; ++i) is_global_[i] = avatar.isGlobalDof(free_[i]);
    heat_.resize(nf_);
    scale_.resize(nf_);
    for (int i = 0; i < nf_; ++i) {
      const std::string& name = p_.free_dofs[i];
      auto heat = p_.maintenance_heat.find(name);
      heat_[i] = heat == p_.maintenance_heat.end() ? p_.default_maintenance_heat : heat->second;
      auto scale = p_.torque_scale.find(name);
      scale_[i] = scale != p_.torque_scale.end() ? scale->second : defaultTorqueScale(i);
      if (!(scale_[i] > 0.0))
        throw std::invalid_argument("OcpProblem.torque_scale." + name + " must be positive");
    }
    setUpRelations(model);
    setUpTargets(model);
    setUpBounds(model);
    setUpPeriodicity();
    if (p_.strength_limits) {
      if (!avatar.hasActuators() || !avatar.hasStrengthLimits()) {
        throw std::invalid_argument(
            "OcpProblem.strength_limits needs an AvatarSystem built with strength-limited "
            "actuators");
      }
      for (int i = 0; i < nf_; ++i) {
        if (avatar.strength().isActuated(free_[i])) strength_dofs_.push_back(i);
      }
    }
    for (int c = 0; c < static_cast<int>(p_.point_tracking.size()); ++c) {
      const PointTracking& t = p_.point_tracking[c];
      const int point = model.findPoint(t.point);
      if (point < 0)
        throw std::invalid_argument("OcpProblem.point_tracking[" + std::to_string(c) +
                                    "].point: unknown point '" + t.point + "'");
      if (!t.target_G_m)
        throw std::invalid_argument("OcpProblem.point_tracking[" + std::to_string(c) +
                                    "].target_G_m is empty");
      tracked_points_.push_back(point);
    }
    for (int i = 0; i < nf_; ++i) {
      reference_column_.push_back(p_.joint_reference.numRows() > 0
                                      ? p_.joint_reference.findColumn("q/" + p_.free_dofs[i])
                                      : -1);
    }
    if (p_.joint_tracking_weight != 0.0 &&
        std::none_of(reference_column_.begin(), reference_column_.end(),
                     [](int c) { return c >= 0; })) {
      throw std::invalid_argument(
          "OcpProblem.joint_reference has no q/<dof> column of a free DOF to track");
    }
    makeGoals();
    dynamics_time_column_ = free_time_ && avatar.hasExternalLoads();

    const int threads = options.threads > 0
                            ? options.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    workspaces_.resize(std::min(threads, points_));
    for (Workspace& w : workspaces_) {
      w.state = avatar.makeState();
      avatar.setActuatorsEnabled(w.state, false);
      w.twin = std::make_unique<TwinWorkspace<double>>(twin_);
      if (options_.dynamics_jacobian == DynamicsJacobian::Exact)
        w.derivatives = std::make_unique<InverseDynamicsDerivatives>(twin_);
      twin_.externalLoadsAt(0.0, w.loads);
      w.q_full = held_;
      w.u_full.setZero(model.numDofs());
      w.udot_full.setZero(model.numDofs());
      w.tau_full.setZero(model.numDofs());
      w.base.resize(nf_);
      w.plus.resize(nf_);
      w.minus.resize(nf_);
      w.d_dT.resize(nf_);
      w.block_q.resize(nf_, nf_);
      w.block_u.resize(nf_, nf_);
      w.hessian.resize(nf_);
    }
    cached_residual_.resize(static_cast<size_t>(points_) * nf_);
    buildPattern();
  }

  int numVariables() const override { return points_ * 4 * nf_ + (free_time_ ? 1 : 0); }
  int numConstraints() const override { return num_rows_; }

  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override {
    const models::AvatarModel& model = avatar_.model();
    for (int p = 0; p < points_; ++p) {
      for (int i = 0; i < nf_; ++i) {
        const models::DhFrame& dof = model.dof(free_[i]);
        xl[var(p, kQ, i)] = dof.lower;
        xu[var(p, kQ, i)] = dof.upper;
        xl[var(p, kU, i)] = -p_.max_speed;
        xu[var(p, kU, i)] = p_.max_speed;
        xl[var(p, kUDot, i)] = -p_.max_acceleration;
        xu[var(p, kUDot, i)] = p_.max_acceleration;
        auto it = p_.torque_bounds.find(p_.free_dofs[i]);
        if (it != p_.torque_bounds.end()) {
          xl[var(p, kTau, i)] = it->second.first;
          xu[var(p, kTau, i)] = it->second.second;
        } else if (is_global_[i] && !p_.residual_actuators) {
          xl[var(p, kTau, i)] = xu[var(p, kTau, i)] = 0.0;  // unactuated
        } else {
          xl[var(p, kTau, i)] = -p_.default_torque_bound;
          xu[var(p, kTau, i)] = p_.default_torque_bound;
        }
      }
    }
    auto fix = [&](const std::map<std::string, double>& values, int point, int kind) {
      for (const auto& [name, value] : values) {
        const int i = freeIndex(name);
        xl[var(point, kind, i)] = xu[var(point, kind, i)] = value;
      }
    };
    fix(p_.initial_q, 0, kQ);
    fix(p_.initial_u, 0, kU);
    fix(p_.final_q, points_ - 1, kQ);
    fix(p_.final_u, points_ - 1, kU);
    if (free_time_) {
      xl[timeVariable()] = p_.min_duration_s;
      xu[timeVariable()] = p_.max_duration_s;
    }
    gl.setZero();
    gu.setZero();
    int row = first_target_row_;
    for (const Target& t : targets_) {
      if (t.tolerance > 0.0) {  // |e|^2 / tol^2 <= 1: dimensionless, so tolerances are relative
        gl[row] = -kInfinity;
        gu[row++] = 1.0;
      } else {
        row += 3;
      }
    }
    for (row = first_strength_row_; row < first_bound_row_; ++row) {
      gl[row] = -kInfinity;  // tau - tau_max <= 0, tau_min - tau <= 0
      gu[row] = 0.0;
    }
    row = first_bound_row_;
    for (const Bound& b : bounds_) {
      gl[row] = b.lower;
      gu[row++] = b.upper;
    }
    for (int k = 0; k < static_cast<int>(p_.average_speeds.size()); ++k) {
      gl[first_speed_row_ + k] = gu[first_speed_row_ + k] = 0.0;
    }
  }

  void initialGuess(Eigen::VectorXd& x) const override {
    x.setZero();
    const double T = p_.duration_s;
    if (free_time_) x[timeVariable()] = T;
    const Trajectory& guess = p_.initial_guess;
    const bool has_guess = guess.numRows() > 0;
    for (int i = 0; i < nf_; ++i) {
      const std::string& name = p_.free_dofs[i];
      const double q0 = p_.initial_q.count(name) ? p_.initial_q.at(name) : held_[free_[i]];
      const double q1 = p_.final_q.count(name) ? p_.final_q.at(name) : q0;
      int column[4] = {-1, -1, -1, -1};
      if (has_guess) {
        const char* kinds[4] = {"q/", "u/", "udot/", "tau/"};
        for (int kind = 0; kind < 4; ++kind) column[kind] = guess.findColumn(kinds[kind] + name);
      }
      for (int p = 0; p < points_; ++p) {
        const double s = layout_.fraction[p];
        x[var(p, kQ, i)] = q0 + s * (q1 - q0);
        x[var(p, kU, i)] = (q1 - q0) / T;
        for (int kind = 0; kind < 4; ++kind) {
          if (column[kind] < 0) continue;
          const double t = guess.time_s().front() + s * guess.duration_s();
          x[var(p, kind, i)] = guess.valueAt(column[kind], t);
        }
      }
    }
  }

  double objective(const double* x) override {
    double f = 0.0;
    for (const auto& [name, value] : goals(x)) f += value;
    return f;
  }

  /// Each goal's value at x (weights included).
  std::map<std::string, double> goals(const double* x) {
    std::map<std::string, double> g;
    WorkspaceKinematics kinematics(*this, workspaces_[0], x);
    const KinematicsAt at = [&](int p) -> PointKinematics& { return kinematics.at(p); };
    for (const auto& goal : goals_)
      g[goal->name()] = goal->weight() != 0.0 ? goal->value(x, at) : 0.0;
    return g;
  }

  void objectiveGradient(const double* x, double* grad) override {
    std::fill(grad, grad + numVariables(), 0.0);
    WorkspaceKinematics kinematics(*this, workspaces_[0], x);
    const KinematicsAt at = [&](int p) -> PointKinematics& { return kinematics.at(p); };
    for (const auto& goal : goals_) {
      if (goal->weight() != 0.0) goal->addGradient(x, at, grad);
    }
    if (free_time_) {  // the duration enters every term: central differences
      const double T = duration(x);
      std::vector<double>& xp = x_perturbed_;
      xp.assign(x, x + numVariables());
      const double step = 1e-6 * (1.0 + T);
      xp[timeVariable()] = T + step;
      const double f_plus = objective(xp.data());
      xp[timeVariable()] = T - step;
      const double f_minus = objective(xp.data());
      grad[timeVariable()] = (f_plus - f_minus) / (2.0 * step);
    }
  }

  void constraints(const double* x, double* g) override {
    const double T = duration(x);
    forEachPoint([&](int p, Workspace& w) {
      loadVariables(w, x, p, T);
      residual(w, x, p, g + p * nf_);
    });
    cacheResidual(x, g);
    int row = first_defect_row_;
    const std::vector<std::vector<DefectTerm>> defects = transcription_->defects(T / p_.intervals);
    for (int k = 0; k < p_.intervals; ++k) {
      for (const auto& defect : defects) {
        for (int i = 0; i < nf_; ++i) {
          double v = 0.0;
          for (const DefectTerm& t : defect)
            v += t.coefficient * x[var(k * ppi_ + t.point, kindOf(t.quantity), i)];
          g[row++] = v;
        }
      }
    }
    Workspace& w = workspaces_[0];
    for (const Target& t : targets_) {
      loadPoint(w, x, t.collocation_point, T);
      const Eigen::Vector3d e = avatar_.pointPosition(w.state, t.point) -
                                targetPosition(t, layout_.fraction[t.collocation_point] * T);
      if (t.tolerance > 0.0) {
        g[row++] = e.squaredNorm() / (t.tolerance * t.tolerance);
      } else {
        for (int a = 0; a < 3; ++a) g[row++] = e[a];
      }
    }
    for (int p = 0; p < points_ && !strength_dofs_.empty(); ++p) {
      for (int i : strength_dofs_) {
        const double q = x[var(p, kQ, i)], u = x[var(p, kU, i)], tau = x[var(p, kTau, i)];
        const MultibodyTwin::StrengthLimits s = twin_.strengthLimits(free_[i], q, u);
        g[row++] = tau - s.tau_max;
        g[row++] = s.tau_min - tau;
      }
    }
    for (const Bound& b : bounds_) {
      loadPoint(w, x, b.collocation_point, T);
      g[row++] = avatar_.pointPosition(w.state, b.point)[b.axis];
    }
    for (const Periodic& c : periodic_) {
      g[row++] = x[var(points_ - 1, kQ, c.dof)] - c.sign * x[var(0, kQ, c.mirror)];
      g[row++] = x[var(points_ - 1, kU, c.dof)] - c.sign * x[var(0, kU, c.mirror)];
    }
    for (const AverageSpeed& s : p_.average_speeds) {
      const int i = freeIndex(s.dof);
      g[row++] = x[var(points_ - 1, kQ, i)] - x[var(0, kQ, i)] - s.speed * T;
    }
  }

  void jacobianPattern(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = pattern_rows_;
    cols = pattern_cols_;
  }

  void jacobianValues(const double* x, double* v) override {
    const double T = duration(x);
    const bool cached = isCached(x);
    forEachPoint(
        [&](int p, Workspace& w) { dynamicsBlock(w, x, p, T, cached, v + dynamics_offset_[p]); });
    double* out = v + dynamics_offset_[points_];
    const double h = T / p_.intervals;
    const std::vector<std::vector<DefectTerm>> defects = transcription_->defects(h);
    std::vector<std::vector<DefectTerm>> defects_dh;
    if (free_time_) {  // coefficients are polynomials of low degree in h: central differences
      const double dh = 1e-4 * h;
      const auto plus = transcription_->defects(h + dh), minus = transcription_->defects(h - dh);
      defects_dh = defects;
      for (size_t d = 0; d < defects.size(); ++d) {
        for (size_t j = 0; j < defects[d].size(); ++j) {
          defects_dh[d][j].coefficient =
              (plus[d][j].coefficient - minus[d][j].coefficient) / (2.0 * dh) / p_.intervals;
        }
      }
    }
    for (int k = 0; k < p_.intervals; ++k) {
      for (size_t d = 0; d < defects.size(); ++d) {
        for (int i = 0; i < nf_; ++i) {
          for (const DefectTerm& t : defects[d]) *out++ = t.coefficient;
          if (free_time_) {
            double dv = 0.0;
            for (const DefectTerm& t : defects_dh[d])
              dv += t.coefficient * x[var(k * ppi_ + t.point, kindOf(t.quantity), i)];
            *out++ = dv;
          }
        }
      }
    }
    Workspace& w = workspaces_[0];
    for (const Target& t : targets_) {
      loadPoint(w, x, t.collocation_point, T);
      const Eigen::MatrixXd jac = avatar_.pointJacobian(w.state, t.point)(Eigen::all, free_);
      const double time = layout_.fraction[t.collocation_point] * T;
      const Eigen::Vector3d e = avatar_.pointPosition(w.state, t.point) - targetPosition(t, time);
      Eigen::Vector3d de_dT = Eigen::Vector3d::Zero();
      if (free_time_) {
        const double dt = 1e-6 * (1.0 + time);
        de_dT = -(targetPosition(t, time + dt) - targetPosition(t, time - dt)) / (2.0 * dt) *
                layout_.fraction[t.collocation_point];
      }
      if (t.tolerance > 0.0) {
        const double s = 2.0 / (t.tolerance * t.tolerance);
        const Eigen::VectorXd row = s * jac.transpose() * e;
        for (int c = 0; c < nf_; ++c) *out++ = row[c];
        if (free_time_) *out++ = s * e.dot(de_dT);
      } else {
        for (int a = 0; a < 3; ++a) {
          for (int c = 0; c < nf_; ++c) *out++ = jac(a, c);
          if (free_time_) *out++ = de_dT[a];
        }
      }
    }
    for (int p = 0; p < points_ && !strength_dofs_.empty(); ++p) {
      for (int i : strength_dofs_) {
        const MultibodyTwin::StrengthLimits s =
            twin_.strengthLimits(free_[i], x[var(p, kQ, i)], x[var(p, kU, i)]);
        *out++ = -s.dmax_dq;
        *out++ = -s.dmax_du;
        *out++ = 1.0;
        *out++ = s.dmin_dq;
        *out++ = s.dmin_du;
        *out++ = -1.0;
      }
    }
    for (const Bound& b : bounds_) {
      loadPoint(w, x, b.collocation_point, T);
      const Eigen::MatrixXd jac = avatar_.pointJacobian(w.state, b.point);
      for (int c = 0; c < nf_; ++c) *out++ = jac(b.axis, free_[c]);
    }
    for (const Periodic& c : periodic_) {
      for (int kind = 0; kind < 2; ++kind) {
        *out++ = 1.0;
        *out++ = -c.sign;
      }
    }
    for (const AverageSpeed& s : p_.average_speeds) {
      *out++ = 1.0;
      *out++ = -1.0;
      if (free_time_) *out++ = -s.speed;
    }
  }

  bool hasHessian() const override { return options_.exact_hessian; }

  /// Per collocation point: the (q, u) lower triangle, udot x q, (tau_i, u_i) and (tau_i, tau_i);
  /// then (tau at p + 1, tau at p) of the same DOF when the torque rate is a goal.
  void hessianPattern(std::vector<int>& rows, std::vector<int>& cols) const override {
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
  }

  /// The Hessian of the Lagrangian. Dynamics rows: central differences of the twin's exact
  /// gradient of lambda^T ID(q, u, udot) along q and u (with finite-difference Jacobians: second
  /// differences of lambda^T ID, and differences of M(q) lambda for the udot x q block; ID is
  /// linear in udot); the goals' closed forms; kinematic rows from the point and
  /// angular Jacobians; the strength rows by central differences of the twin's exact strength
  /// derivatives. The defects, periodicity and average speeds are linear at a fixed duration.
  void hessianValues(const double* x, double sigma, const double* lambda, double* v) override {
    const double T = duration(x);
    const int block = hessianBlockSize();
    forEachPoint([&](int p, Workspace& w) {
      w.hessian.setZero();
      dynamicsCurvature(w, x, p, T, lambda + static_cast<size_t>(p) * nf_);
      WorkspaceKinematics kinematics(*this, w, x);
      for (const auto& goal : goals_) {
        if (goal->weight() != 0.0) goal->addPointHessian(x, p, sigma, kinematics.at(p), w.hessian);
      }
      kinematicCurvature(w, x, p, T, lambda);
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
  }

  /// Solution trajectory from the variables.
  Trajectory trajectory(const Eigen::VectorXd& x) const {
    std::vector<std::string> cols;
    for (const char* kind : {"q/", "u/", "udot/", "tau/"}) {
      for (const std::string& name : p_.free_dofs) cols.push_back(kind + name);
    }
    Trajectory t(cols);
    const double T = duration(x.data());
    for (int p = 0; p < points_; ++p)
      t.append(layout_.fraction[p] * T, x.segment(p * 4 * nf_, 4 * nf_));
    return t;
  }

  double duration(const double* x) const { return layout_.duration_s(x); }

  double maxDynamicsDefect(const Eigen::VectorXd& x, int& worst_point, int& worst_dof) {
    std::vector<double> r(nf_);
    double worst = 0.0;
    Workspace& w = workspaces_[0];
    for (int p = 0; p < points_; ++p) {
      loadVariables(w, x.data(), p, duration(x.data()));
      residual(w, x.data(), p, r.data());
      for (int i = 0; i < nf_; ++i) {
        if (std::abs(r[i]) > worst) {
          worst = std::abs(r[i]);
          worst_point = p;
          worst_dof = i;
        }
      }
    }
    return worst;
  }

  const std::string& freeDofName(int i) const { return p_.free_dofs[i]; }

  std::string variableName(int i) const override {
    if (free_time_ && i == numVariables() - 1) return "the duration T";
    static const char* const kKinds[] = {"q/", "u/", "udot/", "tau/"};
    const int point = i / (4 * nf_), kind = (i / nf_) % 4;
    return kKinds[kind] + freeDofName(i % nf_) + " at collocation point " + std::to_string(point);
  }

  std::string constraintName(int j) const override {
    auto at = [](const char* what, int index) { return what + std::to_string(index); };
    if (j < first_defect_row_) {
      return "the inverse-dynamics residual of " + freeDofName(j % nf_) + " at collocation point " +
             std::to_string(j / nf_);
    }
    if (j < first_target_row_) {
      const int per_interval = (first_target_row_ - first_defect_row_) / p_.intervals;
      const int k = (j - first_defect_row_) / per_interval;
      return "a defect of " + freeDofName((j - first_defect_row_) % nf_) + " in interval " +
             std::to_string(k);
    }
    if (j < first_strength_row_) return at("point-target row ", j - first_target_row_);
    if (j < first_bound_row_) return at("strength-limit row ", j - first_strength_row_);
    if (j < first_speed_row_) return at("point-bound or periodicity row ", j - first_bound_row_);
    return at("average-speed row ", j - first_speed_row_);
  }

  /// Largest distance beyond tolerance of a point target, with the point's name and time.
  double maxTargetMiss(const Eigen::VectorXd& x, std::string& point, double& time) {
    double worst = 0.0;
    Workspace& w = workspaces_[0];
    const double T = duration(x.data());
    for (const Target& t : targets_) {
      loadPoint(w, x.data(), t.collocation_point, T);
      const double at = layout_.fraction[t.collocation_point] * T;
      const double miss =
          (avatar_.pointPosition(w.state, t.point) - targetPosition(t, at)).norm() - t.tolerance;
      if (miss > worst) {
        worst = miss;
        point = avatar_.model().points()[t.point].name;
        time = at;
      }
    }
    return worst;
  }

 private:
  /// One point target at one collocation point.
  struct Target {
    int point = -1;
    int source = 0;  ///< index into OcpProblem::point_targets
    int collocation_point = 0;
    double tolerance = 0.0;
  };
  /// One axis of a point bound at one collocation point.
  struct Bound {
    int point = -1;
    int collocation_point = 0;
    int axis = 0;
    double lower = 0.0, upper = 0.0;
  };
  struct Periodic {
    int dof = 0, mirror = 0;
    double sign = 1.0;
  };

  /// Simbody's kinematics at one point of x, the state realized on first use (for the goals and
  /// rows on named points).
  class WorkspaceKinematics : public PointKinematics {
   public:
    WorkspaceKinematics(const CollocationNlp& nlp, Workspace& w, const double* x)
        : nlp_(nlp), w_(w), x_(x), T_(nlp.duration(x)) {}
    /// This object, moved to point p.
    PointKinematics& at(int p) {
      if (p != p_) loaded_ = false;
      p_ = p;
      return *this;
    }
    Eigen::Vector3d position(int point) override {
      return nlp_.avatar_.pointPosition(state(), point);
    }
    Eigen::MatrixXd jacobian(int point) override {
      return nlp_.avatar_.pointJacobian(state(), point)(Eigen::all, nlp_.free_);
    }
    Eigen::MatrixXd curvature(int point, const Eigen::Vector3d& f) override {
      return nlp_.avatar_.pointPositionCurvature(state(), point, f)(nlp_.free_, nlp_.free_);
    }

   private:
    const SimTK::State& state() {
      if (!loaded_) nlp_.loadPoint(w_, x_, p_, T_);
      loaded_ = true;
      return w_.state;
    }
    const CollocationNlp& nlp_;
    Workspace& w_;
    const double* x_;
    double T_;
    int p_ = -1;
    bool loaded_ = false;
  };

  /// The objective's terms, one per goal of the problem.
  void makeGoals() {
    const L& l = layout_;
    const std::vector<double> scale(scale_.data(), scale_.data() + nf_);
    const std::vector<double> heat(heat_.data(), heat_.data() + nf_);
    goals_.push_back(std::make_unique<EffortGoal>(p_.effort_weight, l, is_global_, scale));
    goals_.push_back(std::make_unique<ResidualGoal>(p_.residual_weight, l, is_global_));
    goals_.push_back(std::make_unique<MetabolicGoal>(p_.metabolic_weight, l, is_global_, heat,
                                                     p_.basal_rate_W, p_.smooth_abs_epsilon));
    goals_.push_back(
        std::make_unique<JointDisplacementGoal>(p_.displacement_weight, l, is_global_, neutral_));
    goals_.push_back(std::make_unique<DiscomfortGoal>(p_.discomfort_weight, l, is_global_, range_,
                                                      gamma_, has_range_));
    goals_.push_back(std::make_unique<JointTrackingGoal>(p_.joint_tracking_weight, l, is_global_,
                                                         p_.joint_reference, reference_column_));
    goals_.push_back(std::make_unique<TorqueRateGoal>(p_.torque_rate_weight, l, scale));
    goals_.push_back(std::make_unique<FinalTimeGoal>(p_.final_time_weight, l));
    goals_.push_back(std::make_unique<PointTrackingGoal>(l, p_.point_tracking, tracked_points_));
    for (const auto& goal : goals_) {
      if (goal->weight() != 0.0 && goal->couplesNeighbourTorques()) neighbour_goal_ = goal.get();
    }
  }

  int var(int point, int kind, int dof) const { return layout_.var(point, kind, dof); }

  int hessianBlockSize() const { return nf_ * (2 * nf_ + 1) + nf_ * nf_ + 2 * nf_; }

  /// lambda^T (ID - tau) at the state loaded in w.
  double weightedResidual(Workspace& w, const double* x, int p, const double* lambda) const {
    residual(w, x, p, w.plus.data());
    double s = 0.0;
    for (int i = 0; i < nf_; ++i) s += lambda[i] * w.plus[i];
    return s;
  }

  /// The free rows and columns of M(q) lambda at the state loaded in w.
  Eigen::VectorXd massTimes(Workspace& w, const double* lambda) const {
    const Eigen::MatrixXd m = avatar_.massMatrix(w.state);
    Eigen::VectorXd out = Eigen::VectorXd::Zero(nf_);
    for (int j = 0; j < nf_; ++j)
      for (int r = 0; r < nf_; ++r) out[j] += m(free_[j], free_[r]) * lambda[r];
    return out;
  }

  /// Second forward differences of phi = lambda^T ID (the twin's) over (q, u) pairs (step
  /// 1e-5 (1 + |v|): the truncation error O(h) and the rounding error O(eps / h^2) balance); the
  /// Simbody state follows q for the mass matrix.
  void dynamicsCurvature(Workspace& w, const double* x, int p, double T, const double* lambda) {
    if (std::all_of(lambda, lambda + nf_, [](double l) { return l == 0.0; })) return;
    if (w.derivatives) {
      differencedExactCurvature(w, x, p, T, lambda);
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

  /// With the twin's exact first derivatives: central differences (step 1e-5 (1 + |v|), error
  /// O(h^2) of an exact gradient) of the gradient of phi = lambda^T ID by the free q, u and udot,
  /// along each free q and u.
  void differencedExactCurvature(Workspace& w, const double* x, int p, double T,
                                 const double* lambda) const {
    loadVariables(w, x, p, T);
    twin_.externalLoadsAt(w.t_s, w.loads);
    const int n2 = 2 * nf_;
    auto gradient = [&](Eigen::VectorXd& out) {
      w.derivatives->compute(w.q_full, w.u_full, w.udot_full, w.loads);
      const Eigen::MatrixXd& by_q = w.derivatives->tauByQ();
      const Eigen::MatrixXd& by_u = w.derivatives->tauByU();
      const Eigen::MatrixXd& mass = w.derivatives->massMatrix();
      out.setZero(3 * nf_);
      for (int c = 0; c < nf_; ++c) {
        for (int r = 0; r < nf_; ++r) {
          out[c] += lambda[r] * by_q(free_[r], free_[c]);
          out[nf_ + c] += lambda[r] * by_u(free_[r], free_[c]);
          out[n2 + c] += lambda[r] * mass(free_[r], free_[c]);
        }
      }
    };
    Eigen::VectorXd plus, minus;
    Eigen::MatrixXd h(n2, n2);
    for (int a = 0; a < n2; ++a) {
      double& v = a < nf_ ? w.q_full[free_[a]] : w.u_full[free_[a - nf_]];
      const double v0 = v, step = 1e-5 * (1.0 + std::abs(v0));
      v = v0 + step;
      gradient(plus);
      v = v0 - step;
      gradient(minus);
      v = v0;
      const Eigen::VectorXd column = (plus - minus) / (2.0 * step);
      h.col(a) = column.head(n2);
      if (a < nf_) w.hessian.udot_q.col(a) = column.tail(nf_);
    }
    w.hessian.qu += 0.5 * (h + h.transpose());
  }

  /// Point targets and point bounds at point p: their Jacobians' products and the position
  /// curvature of AvatarSystem::pointPositionCurvature.
  void kinematicCurvature(Workspace& w, const double* x, int p, double T, const double* lambda) {
    WorkspaceKinematics kinematics(*this, w, x);
    PointKinematics& k = kinematics.at(p);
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

  /// The strength rows tau - tau_max(q, u) <= 0 and tau_min(q, u) - tau <= 0 at point p.
  void strengthCurvature(Workspace& w, const double* x, int p, const double* lambda) const {
    const int ns = static_cast<int>(strength_dofs_.size());
    for (int s = 0; s < ns; ++s) {
      const int i = strength_dofs_[s];
      const int row = first_strength_row_ + 2 * (p * ns + s);
      const double l_max = lambda[row], l_min = lambda[row + 1];
      if (l_max == 0.0 && l_min == 0.0) continue;
      const double q = x[var(p, kQ, i)], u = x[var(p, kU, i)];
      const double hq = 1e-6 * (1.0 + std::abs(q)), hu = 1e-6 * (1.0 + std::abs(u));
      // Second derivatives of l_min tau_min - l_max tau_max by central differences.
      auto gradient = [&](double qq, double uu, double& g_q, double& g_u) {
        const MultibodyTwin::StrengthLimits limits = twin_.strengthLimits(free_[i], qq, uu);
        g_q = l_min * limits.dmin_dq - l_max * limits.dmax_dq;
        g_u = l_min * limits.dmin_du - l_max * limits.dmax_du;
      };
      double gq_p, gu_p, gq_m, gu_m, gq_up, gu_up, gq_um, gu_um;
      gradient(q + hq, u, gq_p, gu_p);
      gradient(q - hq, u, gq_m, gu_m);
      gradient(q, u + hu, gq_up, gu_up);
      gradient(q, u - hu, gq_um, gu_um);
      const double h_qq = (gq_p - gq_m) / (2.0 * hq);
      const double h_uu = (gu_up - gu_um) / (2.0 * hu);
      const double h_qu = 0.5 * ((gu_p - gu_m) / (2.0 * hq) + (gq_up - gq_um) / (2.0 * hu));
      w.hessian.qu(i, i) += h_qq;
      w.hessian.qu(nf_ + i, nf_ + i) += h_uu;
      w.hessian.qu(nf_ + i, i) += h_qu;
      w.hessian.qu(i, nf_ + i) += h_qu;
    }
  }

  int timeVariable() const { return layout_.timeVariable(); }

  int freeIndex(const std::string& name) const {
    for (size_t i = 0; i < p_.free_dofs.size(); ++i) {
      if (p_.free_dofs[i] == name) return static_cast<int>(i);
    }
    return -1;
  }

  void checkNames(const std::map<std::string, double>& values, const char* field) const {
    for (const auto& [name, value] : values) {
      if (freeIndex(name) < 0)
        throw std::invalid_argument(std::string("OcpProblem.") + field + ": '" + name +
                                    "' is not a free DOF");
      if (!std::isfinite(value))
        throw std::invalid_argument(std::string("OcpProblem.") + field + "." + name +
                                    " is not finite");
    }
  }

  double defaultTorqueScale(int i) const {
    if (!p_.normalize_effort_by_strength || is_global_[i]) return 1.0;
    if (!avatar_.hasStrengthLimits() || !avatar_.strength().isActuated(free_[i])) {
      throw std::invalid_argument(
          "OcpProblem.normalize_effort_by_strength: DOF '" + p_.free_dofs[i] +
          "' has no strength model (build the AvatarSystem with strength-limited actuators)");
    }
    const double q_neutral = avatar_.model().dof(free_[i]).neutral;
    return std::max(std::abs(avatar_.strength().maxTorque(free_[i], q_neutral, 0.0)),
                    std::abs(avatar_.strength().minTorque(free_[i], q_neutral, 0.0)));
  }

  /// Neutral values, ranges and discomfort weights; which free DOFs couple in the dynamics (in a
  /// tree only ancestor-descendant pairs do: a joint's residual sums the forces on the bodies it
  /// carries, which move with their own ancestors).
  void setUpRelations(const models::AvatarModel& model) {
    neutral_.resize(nf_);
    range_.resize(nf_);
    gamma_.resize(nf_);
    has_range_.resize(nf_);
    related_.resize(nf_);
    for (int i = 0; i < nf_; ++i) {
      const models::DhFrame& dof = model.dof(free_[i]);
      neutral_[i] = dof.neutral;
      range_[i] = {dof.lower, dof.upper, dof.neutral};
      gamma_[i] = discomfortWeight(p_.free_dofs[i]);
      has_range_[i] = std::isfinite(dof.lower) && std::isfinite(dof.upper) && dof.upper > dof.lower;
      for (int c = 0; c < nf_; ++c) {
        const int fi = model.dofFrame(free_[i]), fc = model.dofFrame(free_[c]);
        if (model.isAncestorOrSelf(fi, fc) || model.isAncestorOrSelf(fc, fi))
          related_[i].push_back(c);
      }
    }
  }

  /// The collocation point nearest `time_s` (s) at the initial duration.
  int nearestPoint(double time_s) const {
    int nearest = 0;
    for (int q = 1; q < points_; ++q) {
      if (std::abs(layout_.fraction[q] * p_.duration_s - time_s) <
          std::abs(layout_.fraction[nearest] * p_.duration_s - time_s))
        nearest = q;
    }
    return nearest;
  }

  void setUpTargets(const models::AvatarModel& model) {
    for (size_t c = 0; c < p_.point_targets.size(); ++c) {
      const PointTarget& t = p_.point_targets[c];
      const std::string field = "OcpProblem.point_targets[" + std::to_string(c) + "]";
      const int point = model.findPoint(t.point);
      if (point < 0) throw std::invalid_argument(field + ".point: unknown point '" + t.point + "'");
      if (!t.target_G_m) throw std::invalid_argument(field + ".target_G_m is empty");
      if (!(t.tolerance_m >= 0.0)) throw std::invalid_argument(field + ".tolerance_m must be >= 0");
      if (t.whole_motion) {
        for (int q = 0; q < points_; ++q)
          targets_.push_back({point, static_cast<int>(c), q, t.tolerance_m});
      } else {
        if (!(t.time_s >= 0.0 && t.time_s <= p_.duration_s))
          throw std::invalid_argument(field + ".time_s = " + std::to_string(t.time_s) +
                                      " lies outside the motion");
        targets_.push_back({point, static_cast<int>(c), nearestPoint(t.time_s), t.tolerance_m});
      }
    }
  }

  void setUpBounds(const models::AvatarModel& model) {
    for (size_t c = 0; c < p_.point_bounds.size(); ++c) {
      const PointBound& b = p_.point_bounds[c];
      const std::string field = "OcpProblem.point_bounds[" + std::to_string(c) + "]";
      const int point = model.findPoint(b.point);
      if (point < 0) throw std::invalid_argument(field + ".point: unknown point '" + b.point + "'");
      for (int a = 0; a < 3; ++a) {
        if (std::isnan(b.lower_G_m[a]) || std::isnan(b.upper_G_m[a]) ||
            !(b.lower_G_m[a] <= b.upper_G_m[a]))
          throw std::invalid_argument(field + ": lower_G_m above upper_G_m (or NaN) on axis " +
                                      std::to_string(a));
      }
      if (!b.whole_motion && !(b.time_s >= 0.0 && b.time_s <= p_.duration_s))
        throw std::invalid_argument(field + ".time_s lies outside the motion");
      for (int q = 0; q < points_; ++q) {
        if (!b.whole_motion && q != nearestPoint(b.time_s)) continue;
        for (int a = 0; a < 3; ++a) {
          if (std::isinf(b.lower_G_m[a]) && std::isinf(b.upper_G_m[a])) continue;
          bounds_.push_back({point, q, a, b.lower_G_m[a], b.upper_G_m[a]});
        }
      }
    }
  }

  void setUpPeriodicity() {
    for (size_t c = 0; c < p_.periodicity.size(); ++c) {
      const Periodicity& e = p_.periodicity[c];
      const std::string field = "OcpProblem.periodicity[" + std::to_string(c) + "]";
      const int dof = freeIndex(e.dof);
      const int mirror = e.mirror_dof.empty() ? dof : freeIndex(e.mirror_dof);
      if (dof < 0) throw std::invalid_argument(field + ".dof: '" + e.dof + "' is not a free DOF");
      if (mirror < 0)
        throw std::invalid_argument(field + ".mirror_dof: '" + e.mirror_dof +
                                    "' is not a free DOF");
      if (!(e.sign == 1.0 || e.sign == -1.0))
        throw std::invalid_argument(field + ".sign must be +1 or -1");
      periodic_.push_back({dof, mirror, e.sign});
    }
    for (size_t c = 0; c < p_.average_speeds.size(); ++c) {
      const AverageSpeed& s = p_.average_speeds[c];
      if (freeIndex(s.dof) < 0)
        throw std::invalid_argument("OcpProblem.average_speeds[" + std::to_string(c) + "].dof: '" +
                                    s.dof + "' is not a free DOF");
      if (!std::isfinite(s.speed))
        throw std::invalid_argument("OcpProblem.average_speeds[" + std::to_string(c) +
                                    "].speed is not finite");
    }
  }

  /// The fixed Jacobian pattern, in the order jacobianValues writes it.
  void buildPattern() {
    std::vector<int>& rows = pattern_rows_;
    std::vector<int>& cols = pattern_cols_;
    auto add = [&](int r, int c) {
      rows.push_back(r);
      cols.push_back(c);
    };
    for (int p = 0; p < points_; ++p) {
      dynamics_offset_.push_back(static_cast<int>(rows.size()));
      for (int r = 0; r < nf_; ++r) {
        for (int kind = kQ; kind <= kUDot; ++kind) {
          for (int c : related_[r]) add(p * nf_ + r, var(p, kind, c));
        }
        add(p * nf_ + r, var(p, kTau, r));
        if (dynamics_time_column_) add(p * nf_ + r, timeVariable());
      }
    }
    dynamics_offset_.push_back(static_cast<int>(rows.size()));
    int row = first_defect_row_ = points_ * nf_;
    const std::vector<std::vector<DefectTerm>> defects =
        transcription_->defects(p_.duration_s / p_.intervals);
    for (int k = 0; k < p_.intervals; ++k) {
      for (const auto& defect : defects) {
        for (int i = 0; i < nf_; ++i) {
          for (const DefectTerm& t : defect)
            add(row, var(k * ppi_ + t.point, kindOf(t.quantity), i));
          if (free_time_) add(row, timeVariable());
          ++row;
        }
      }
    }
    first_target_row_ = row;
    for (const Target& t : targets_) {
      target_rows_.push_back(row);
      for (int a = 0; a < (t.tolerance > 0.0 ? 1 : 3); ++a) {
        for (int c = 0; c < nf_; ++c) add(row, var(t.collocation_point, kQ, c));
        if (free_time_) add(row, timeVariable());
        ++row;
      }
    }
    first_strength_row_ = row;
    for (int p = 0; p < points_; ++p) {
      for (int i : strength_dofs_) {
        for (int side = 0; side < 2; ++side) {
          for (int kind : {kQ, kU, kTau}) add(row, var(p, kind, i));
          ++row;
        }
      }
    }
    first_bound_row_ = row;
    for (const Bound& b : bounds_) {
      for (int c = 0; c < nf_; ++c) add(row, var(b.collocation_point, kQ, c));
      ++row;
    }
    for (const Periodic& c : periodic_) {
      for (int kind : {kQ, kU}) {
        add(row, var(points_ - 1, kind, c.dof));
        add(row, var(0, kind, c.mirror));
        ++row;
      }
    }
    first_speed_row_ = row;
    for (const AverageSpeed& s : p_.average_speeds) {
      const int i = freeIndex(s.dof);
      add(row, var(points_ - 1, kQ, i));
      add(row, var(0, kQ, i));
      if (free_time_) add(row, timeVariable());
      ++row;
    }
    num_rows_ = row;
  }

  Eigen::Vector3d targetPosition(const Target& t, double time_s) const {
    return p_.point_targets[t.source].target_G_m(time_s);
  }

  /// Runs f(point, workspace) for every collocation point, spread over the workspaces' threads.
  template <class F>
  void forEachPoint(F&& f) {
    const int n = static_cast<int>(workspaces_.size());
    if (n == 1) {
      for (int p = 0; p < points_; ++p) f(p, workspaces_[0]);
      return;
    }
    std::vector<std::exception_ptr> errors(n);
    auto work = [&](int t) {
      try {
        for (int p = t; p < points_; p += n) f(p, workspaces_[t]);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    };
    std::vector<std::thread> threads;
    for (int t = 1; t < n; ++t) threads.emplace_back(work, t);
    work(0);
    for (std::thread& t : threads) t.join();
    for (const std::exception_ptr& e : errors) {
      if (e) std::rethrow_exception(e);
    }
  }

  /// Point p's q, u, udot (held DOFs at their values) and time into w, for the twin.
  void loadVariables(Workspace& w, const double* x, int p, double T) const {
    for (int i = 0; i < nf_; ++i) {
      w.q_full[free_[i]] = x[var(p, kQ, i)];
      w.u_full[free_[i]] = x[var(p, kU, i)];
      w.udot_full[free_[i]] = x[var(p, kUDot, i)];
    }
    w.t_s = layout_.fraction[p] * T;
  }

  /// loadVariables, and the Simbody state realized there (for kinematics and the mass matrix).
  void loadPoint(Workspace& w, const double* x, int p, double T) const {
    loadVariables(w, x, p, T);
    w.state.setTime(w.t_s);
    avatar_.setQ(w.state, w.q_full);
    avatar_.setU(w.state, w.u_full);
  }

  /// ID(q, u, udot) - tau at point p (loaded in w, at w.t_s), free DOFs.
  void residual(Workspace& w, const double* x, int p, double* out) const {
    twin_.externalLoadsAt(w.t_s, w.loads);
    twinInverseDynamics(twin_, w.q_full.data(), w.u_full.data(), w.udot_full.data(), w.loads,
                        *w.twin, w.tau_full.data());
    for (int i = 0; i < nf_; ++i) out[i] = w.tau_full[free_[i]] - x[var(p, kTau, i)];
  }

  void cacheResidual(const double* x, const double* g) {
    cached_x_.assign(x, x + numVariables());
    std::copy(g, g + cached_residual_.size(), cached_residual_.begin());
  }

  bool isCached(const double* x) const {
    return cached_x_.size() == static_cast<size_t>(numVariables()) &&
           std::memcmp(cached_x_.data(), x, cached_x_.size() * sizeof(double)) == 0;
  }

  /// The dynamics rows' Jacobian values of point p: the twin's exact derivatives (or finite
  /// differences) in q and u, the mass matrix for udot, -1 for tau, the duration's column by a
  /// difference in time.
  void dynamicsBlock(Workspace& w, const double* x, int p, double T, bool cached,
                     double* out) const {
    if (w.derivatives) {
      loadVariables(w, x, p, T);
      twin_.externalLoadsAt(w.t_s, w.loads);
      w.derivatives->compute(w.q_full, w.u_full, w.udot_full, w.loads);
      for (int r = 0; r < nf_; ++r) {
        for (int c = 0; c < nf_; ++c) {
          w.block_q(r, c) = w.derivatives->tauByQ()(free_[r], free_[c]);
          w.block_u(r, c) = w.derivatives->tauByU()(free_[r], free_[c]);
        }
      }
      w.mass = w.derivatives->massMatrix();
      timeColumn(w, x, p, T);
      writeDynamicsBlock(w, out);
      return;
    }
    loadPoint(w, x, p, T);
    if (cached) {
      std::copy_n(cached_residual_.begin() + static_cast<size_t>(p) * nf_, nf_, w.base.begin());
    } else {
      residual(w, x, p, w.base.data());
    }
    const bool central = options_.dynamics_jacobian == DynamicsJacobian::CentralDifferences;
    // d residual / d values[free DOF c] into block's column c; `load` puts values into the state.
    auto differentiate = [&](Eigen::VectorXd& values, Eigen::MatrixXd& block, auto&& load) {
      for (int c = 0; c < nf_; ++c) {
        double& v = values[free_[c]];
        const double v0 = v, step = 1e-7 * (1.0 + std::abs(v0)) * (central ? 100.0 : 1.0);
        v = v0 + step;
        load();
        residual(w, x, p, w.plus.data());
        if (central) {
          v = v0 - step;
          load();
          residual(w, x, p, w.minus.data());
        }
        v = v0;
        for (int r = 0; r < nf_; ++r) {
          block(r, c) =
              central ? (w.plus[r] - w.minus[r]) / (2 * step) : (w.plus[r] - w.base[r]) / step;
        }
      }
      load();
    };
    differentiate(w.q_full, w.block_q, [] {});
    differentiate(w.u_full, w.block_u, [] {});
    w.mass = avatar_.massMatrix(w.state);
    timeColumn(w, x, p, T);
    writeDynamicsBlock(w, out);
  }

  /// d residual / d T at point p (its time is layout_.fraction[p] T) by central differences, when
  /// time-dependent loads make it nonzero.
  void timeColumn(Workspace& w, const double* x, int p, double T) const {
    if (!dynamics_time_column_) return;
    const double t0 = layout_.fraction[p] * T, step = 1e-6 * (1.0 + T);
    w.t_s = t0 + step * layout_.fraction[p];
    residual(w, x, p, w.plus.data());
    w.t_s = t0 - step * layout_.fraction[p];
    residual(w, x, p, w.minus.data());
    w.t_s = t0;
    for (int r = 0; r < nf_; ++r) w.d_dT[r] = (w.plus[r] - w.minus[r]) / (2.0 * step);
  }

  /// The dynamics block of w in the Jacobian's order for its point.
  void writeDynamicsBlock(const Workspace& w, double* out) const {
    for (int r = 0; r < nf_; ++r) {
      for (int c : related_[r]) *out++ = w.block_q(r, c);
      for (int c : related_[r]) *out++ = w.block_u(r, c);
      for (int c : related_[r]) *out++ = w.mass(free_[r], free_[c]);
      *out++ = -1.0;
      if (dynamics_time_column_) *out++ = w.d_dT[r];
    }
  }

  const AvatarSystem& avatar_;
  const MultibodyTwin twin_;
  const OcpProblem p_;
  const CollocationOptions options_;
  std::unique_ptr<Transcription> transcription_;
  bool free_time_ = false;
  bool dynamics_time_column_ = false;
  std::vector<int> free_;
  std::vector<bool> is_global_, has_range_;
  int nf_ = 0, ppi_ = 1, points_ = 0;
  CollocationLayout layout_;
  std::vector<std::unique_ptr<CollocationGoal>> goals_;
  const CollocationGoal* neighbour_goal_ = nullptr;  ///< the goal coupling neighbouring torques
  std::vector<Target> targets_;
  std::vector<Bound> bounds_;
  std::vector<Periodic> periodic_;
  std::vector<int> strength_dofs_;  ///< free-DOF indices with a strength limit
  std::vector<int> tracked_points_, reference_column_;
  std::vector<std::vector<int>> related_;  ///< free DOFs coupled with each free DOF
  std::vector<double> neutral_, gamma_;
  std::vector<JointRange> range_;
  Eigen::VectorXd scale_, heat_, held_;
  std::vector<Workspace> workspaces_;
  std::vector<int> pattern_rows_, pattern_cols_, dynamics_offset_;
  int first_defect_row_ = 0, first_target_row_ = 0, first_strength_row_ = 0, first_bound_row_ = 0;
  int first_speed_row_ = 0, num_rows_ = 0;
  std::vector<double> cached_x_, cached_residual_, x_perturbed_;
  std::vector<int> target_rows_;  ///< first constraint row of each target
};

}  // namespace

std::unique_ptr<NlpProblem> makeCollocationNlp(const AvatarSystem& avatar,
                                               const OcpProblem& problem,
                                               const CollocationOptions& options) {
  return std::make_unique<CollocationNlp>(avatar, problem, options);
}

OcpSolution solveCollocation(const AvatarSystem& avatar, const OcpProblem& problem,
                             const CollocationOptions& options) {
  CollocationNlp nlp(avatar, problem, options);
  const IpoptResult r = solveWithIpopt(nlp, options.ipopt);
  OcpSolution s;
  s.success = r.success;
  s.status = r.status;
  s.iterations = r.iterations;
  s.objective = r.objective;
  s.max_constraint_violation = r.constraint_violation;
  s.wall_s = r.wall_s;
  if (r.x.size() == nlp.numVariables()) {
    s.duration_s = nlp.duration(r.x.data());
    s.trajectory = nlp.trajectory(r.x);
    s.goals = nlp.goals(r.x.data());
    int point = 0, dof = 0;
    const double defect = nlp.maxDynamicsDefect(r.x, point, dof);
    if (!s.success) {
      std::ostringstream os;
      os << "the solver stopped with " << r.status << "; largest constraint violation "
         << r.constraint_violation << "; largest dynamics defect " << defect << " (N m) at "
         << nlp.freeDofName(dof) << ", t = " << s.trajectory.time_s()[point] << " s";
      std::string target_point;
      double target_time = 0.0;
      const double miss = nlp.maxTargetMiss(r.x, target_point, target_time);
      if (miss > options.ipopt.constraint_tolerance) {
        os << "; point '" << target_point << "' misses its target by " << miss
           << " m at t = " << target_time << " s";
      }
      s.message = os.str();
    }
  } else {
    s.message = "the solver stopped with " + r.status + " before a first iterate";
  }
  if (!s.success) {
    for (const std::string* cause : {&r.invalid_number, &r.callback_error})
      if (!cause->empty()) s.message += "; " + *cause;
  }
  return s;
}

}  // namespace dhsim::engine
