#include "engine/optimal_control/collocation_nlp.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/multibody/twin_algorithms.h"
#include "models/joint_strength.h"

namespace dhsim::engine {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

void CollocationNlp::bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
                            Eigen::VectorXd& gu) const {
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

void CollocationNlp::initialGuess(Eigen::VectorXd& x) const {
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

double CollocationNlp::objective(const double* x) {
  double f = 0.0;
  for (const auto& [name, value] : goals(x)) f += value;
  return f;
}

std::map<std::string, double> CollocationNlp::goals(const double* x) {
  std::map<std::string, double> g;
  WorkspaceKinematics kinematics(*this, workspaces_[0], x);
  const KinematicsAt at = [&](int p) -> PointKinematics& { return kinematics.at(p); };
  for (const auto& goal : goals_)
    g[goal->name()] = goal->weight() != 0.0 ? goal->value(x, at) : 0.0;
  return g;
}

void CollocationNlp::objectiveGradient(const double* x, double* grad) {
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

void CollocationNlp::constraints(const double* x, double* g) {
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
      double tau_min = 0.0, tau_max = 0.0;  // the values alone: no derivatives here
      twin_.strength().limitsAt(free_[i], q, u, tau_min, tau_max);
      g[row++] = tau - tau_max;
      g[row++] = tau_min - tau;
    }
  }
  for (const Bound& b : bounds_) {
    loadPoint(w, x, b.collocation_point, T);
    g[row++] = avatar_.pointPosition(w.state, b.point)[b.axis];
  }
  for (const Periodic& c : periodic_) {
    if (!c.speed_only) g[row++] = x[var(points_ - 1, kQ, c.dof)] - c.sign * x[var(0, kQ, c.mirror)];
    g[row++] = x[var(points_ - 1, kU, c.dof)] - c.sign * x[var(0, kU, c.mirror)];
  }
  // q at every point and u at the first: the transcription's defects carry the speeds along.
  for (const Coupled& c : coupled_) {
    for (int p = 0; p < points_; ++p)
      g[row++] = x[var(p, kQ, c.dof)] - c.sign * x[var(p, kQ, c.other)];
    g[row++] = x[var(0, kU, c.dof)] - c.sign * x[var(0, kU, c.other)];
  }
  for (const AverageSpeed& s : p_.average_speeds) {
    const int i = freeIndex(s.dof);
    g[row++] = x[var(points_ - 1, kQ, i)] - x[var(0, kQ, i)] - s.speed * T;
  }
}

Trajectory CollocationNlp::trajectory(const Eigen::VectorXd& x) const {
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

double CollocationNlp::maxDynamicsDefect(const Eigen::VectorXd& x, int& worst_point,
                                         int& worst_dof) {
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

std::string CollocationNlp::variableName(int i) const {
  if (free_time_ && i == numVariables() - 1) return "the duration T";
  static const char* const kKinds[] = {"q/", "u/", "udot/", "tau/"};
  const int point = i / (4 * nf_), kind = (i / nf_) % 4;
  return kKinds[kind] + freeDofName(i % nf_) + " at collocation point " + std::to_string(point);
}

BindingConstraint CollocationNlp::bindingConstraint(const Eigen::VectorXd& x,
                                                    const Eigen::VectorXd& multipliers) {
  const int m = numConstraints(), n = numVariables();
  Eigen::VectorXd g(m), xl(n), xu(n), gl(m), gu(m), sx(n), sg(m);
  constraints(x.data(), g.data());
  bounds(xl, xu, gl, gu);
  double f_scale = 1.0;
  if (!scaling(f_scale, sx, sg)) sg.setOnes();
  int worst = -1;
  double worst_scaled = 0.0, violation = 0.0;
  bool above = false;
  for (int j = 0; j < m; ++j) {
    const double over = g[j] - gu[j], under = gl[j] - g[j];
    const double v = std::max(over, under);
    if (v * sg[j] > worst_scaled) {
      worst_scaled = v * sg[j];
      worst = j;
      violation = v;
      above = over >= under;
    }
  }
  // A strength limit the iterate holds at (within 1 % of the DOF's strength) or beyond, with the
  // largest multiplier per unit of strength, binds before any other row: the other rows' misses
  // are where the infeasibility was put, the strength is why.
  const int ns = static_cast<int>(strength_dofs_.size());
  auto strengthAt = [&](int j, double& tau_min, double& tau_max) {
    const int r = j - first_strength_row_, p = r / (2 * ns), i = strength_dofs_[(r / 2) % ns];
    twin_.strength().limitsAt(free_[i], x[var(p, kQ, i)], x[var(p, kU, i)], tau_min, tau_max);
    return std::max({std::abs(tau_min), std::abs(tau_max), 1e-3});
  };
  double strongest_pull = 0.0;
  for (int j = first_strength_row_; j < first_bound_row_ && multipliers.size() == m; ++j) {
    double tau_min = 0.0, tau_max = 0.0;
    const double strength = strengthAt(j, tau_min, tau_max);
    const double pull = std::abs(multipliers[j]) * strength;
    if (g[j] >= -0.01 * strength && pull > strongest_pull) {
      strongest_pull = pull;
      worst = j;
      violation = std::max(0.0, g[j]);
      above = true;
    }
  }
  BindingConstraint b;
  if (worst < 0) return b;
  const double T = duration(x.data());
  b.violation = violation;
  std::ostringstream os;
  os.precision(4);
  if (worst < first_defect_row_) {
    const int p = worst / nf_;
    b.kind = "dynamics";
    b.dof = freeDofName(worst % nf_);
    b.time_s = layout_.fraction[p] * T;
    os << "the inverse dynamics of " << b.dof << " at t = " << b.time_s << " s, off by "
       << violation;
  } else if (worst < first_target_row_) {
    const int per_interval = (first_target_row_ - first_defect_row_) / p_.intervals;
    const int k = (worst - first_defect_row_) / per_interval;
    b.kind = "defect";
    b.dof = freeDofName((worst - first_defect_row_) % nf_);
    b.time_s = layout_.fraction[k * (points_ - 1) / p_.intervals] * T;
    os << "the transcription of " << b.dof << " in the interval from t = " << b.time_s
       << " s, off by " << violation;
  } else if (worst >= first_strength_row_ && worst < first_bound_row_) {
    const int r = worst - first_strength_row_, p = r / (2 * ns), s = (r / 2) % ns;
    double tau_min = 0.0, tau_max = 0.0;
    strengthAt(worst, tau_min, tau_max);
    b.kind = "strength";
    b.dof = freeDofName(strength_dofs_[s]);
    b.sense = r % 2 == 0 ? "positive" : "negative";
    b.time_s = layout_.fraction[p] * T;
    os << "the strength of " << b.dof << " in its " << b.sense << " sense at t = " << b.time_s
       << " s (" << layout_.fraction[p] * 100.0 << " % of the motion): the motion needs "
       << x[var(p, kTau, strength_dofs_[s])] << " N m against a limit of "
       << (r % 2 == 0 ? tau_max : tau_min) << " N m";
  } else {
    b.kind = worst < first_strength_row_ ? "target"
             : worst >= first_speed_row_ ? "average_speed"
                                         : "other";
    os << constraintName(worst) << ", " << (above ? "above" : "below") << " its bound by "
       << violation;
  }
  b.description = os.str();
  return b;
}

std::string CollocationNlp::constraintName(int j) const {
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
  if (j < first_speed_row_)
    return at("point-bound, periodicity or coupling row ", j - first_bound_row_);
  return at("average-speed row ", j - first_speed_row_);
}

double CollocationNlp::maxTargetMiss(const Eigen::VectorXd& x, std::string& point, double& time) {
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

bool CollocationNlp::scaling(double& objective, Eigen::VectorXd& x, Eigen::VectorXd& g) const {
  if (!options_.physical_scaling) return false;
  constexpr double kSpeed = 10.0, kAcceleration = 100.0;  // rad/s (m/s), rad/s^2 (m/s^2)
  const double weight = avatar_.bodyWeight_N();
  std::vector<double> torque(nf_);
  for (int i = 0; i < nf_; ++i) {
    const int k = free_[i];
    const bool prismatic = avatar_.model().dof(k).type == models::JointType::Prismatic;
    if (is_global_[i]) {
      torque[i] = weight;  // N, or N m for a lever of 1 m
    } else if (avatar_.hasStrengthLimits() && avatar_.strength().isActuated(k)) {
      const double q = avatar_.model().dof(k).neutral;
      torque[i] = std::max(std::abs(avatar_.strength().maxTorque(k, q, 0.0)),
                           std::abs(avatar_.strength().minTorque(k, q, 0.0)));
    } else {
      torque[i] = prismatic ? weight : 0.1 * weight;
    }
    torque[i] = std::max(torque[i], 1e-3);
  }
  objective = 1.0;
  x.setOnes();
  for (int p = 0; p < points_; ++p) {
    for (int i = 0; i < nf_; ++i) {
      x[var(p, kU, i)] = 1.0 / kSpeed;
      x[var(p, kUDot, i)] = 1.0 / kAcceleration;
      x[var(p, kTau, i)] = 1.0 / torque[i];
    }
  }
  g.setOnes();
  for (int p = 0; p < points_; ++p)
    for (int i = 0; i < nf_; ++i) g[p * nf_ + i] = 1.0 / torque[i];
  const std::vector<std::vector<DefectTerm>> defects = transcription_->defects(1.0);
  int row = first_defect_row_;
  for (int k = 0; k < p_.intervals; ++k) {
    for (const std::vector<DefectTerm>& d : defects) {
      for (int i = 0; i < nf_; ++i, ++row) {
        const PointQuantity unit = d.front().quantity;
        g[row] = unit == PointQuantity::U      ? 1.0 / kSpeed
                 : unit == PointQuantity::UDot ? 1.0 / kAcceleration
                 : unit == PointQuantity::Tau  ? 1.0 / torque[i]
                                               : 1.0;
      }
    }
  }
  const int ns = static_cast<int>(strength_dofs_.size());
  for (int p = 0; p < points_; ++p) {
    for (int s = 0; s < ns; ++s) {
      const int r = first_strength_row_ + 2 * (p * ns + s);
      g[r] = g[r + 1] = 1.0 / torque[strength_dofs_[s]];
    }
  }
  row = first_bound_row_ + static_cast<int>(bounds_.size());
  for (const Periodic& c : periodic_) {
    if (!c.speed_only) g[row++] = 1.0;
    g[row++] = 1.0 / kSpeed;
  }
  for (size_t c = 0; c < coupled_.size(); ++c) {
    for (int p = 0; p < points_; ++p) g[row++] = 1.0;
    g[row++] = 1.0 / kSpeed;
  }

  return true;
}

Eigen::Vector3d CollocationNlp::targetPosition(const Target& t, double time_s) const {
  return p_.point_targets[t.source].target_G_m(time_s);
}

void CollocationNlp::loadVariables(Workspace& w, const double* x, int p, double T) const {
  for (int i = 0; i < nf_; ++i) {
    w.q_full[free_[i]] = x[var(p, kQ, i)];
    w.u_full[free_[i]] = x[var(p, kU, i)];
    w.udot_full[free_[i]] = x[var(p, kUDot, i)];
  }
  w.t_s = layout_.fraction[p] * T;
}

void CollocationNlp::loadPoint(Workspace& w, const double* x, int p, double T) const {
  loadVariables(w, x, p, T);
  w.state.setTime(w.t_s);
  avatar_.setQ(w.state, w.q_full);
  avatar_.setU(w.state, w.u_full);
}

void CollocationNlp::residual(Workspace& w, const double* x, int p, double* out) const {
  twin_.externalLoadsAt(w.t_s, w.loads);
  twinInverseDynamics(twin_, w.q_full.data(), w.u_full.data(), w.udot_full.data(), w.loads, *w.twin,
                      w.tau_full.data());
  for (int i = 0; i < nf_; ++i) out[i] = w.tau_full[free_[i]] - x[var(p, kTau, i)];
}

void CollocationNlp::cacheResidual(const double* x, const double* g) {
  cached_x_.assign(x, x + numVariables());
  std::copy(g, g + cached_residual_.size(), cached_residual_.begin());
}

bool CollocationNlp::isCached(const double* x) const {
  return cached_x_.size() == static_cast<size_t>(numVariables()) &&
         std::memcmp(cached_x_.data(), x, cached_x_.size() * sizeof(double)) == 0;
}

}  // namespace dhsim::engine
