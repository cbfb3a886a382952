// CollocationNlp's set-up: the problem checked, the collocation layout, the goals and the
// constraint rows' targets, bounds and periodicity (collocation_nlp.h).

#include "engine/optimal_control/collocation_nlp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "engine/optimal_control/goals/capacity_effort_goal.h"
#include "engine/optimal_control/goals/discomfort_goal.h"
#include "engine/optimal_control/goals/effort_goal.h"
#include "engine/optimal_control/goals/final_time_goal.h"
#include "engine/optimal_control/goals/joint_displacement_goal.h"
#include "engine/optimal_control/goals/joint_tracking_goal.h"
#include "engine/optimal_control/goals/metabolic_goal.h"
#include "engine/optimal_control/goals/point_tracking_goal.h"
#include "engine/optimal_control/goals/projectile_range_goal.h"
#include "engine/optimal_control/goals/residual_goal.h"
#include "engine/optimal_control/goals/torque_rate_goal.h"
#include "models/joint_strength.h"

namespace dhsim::engine {

namespace {
/// The capacity effort goal's floor on a joint's capacity, x its isometric strength at neutral.
constexpr double kCapacityFloor = 1e-3;
}  // namespace

CollocationNlp::CollocationNlp(const AvatarSystem& avatar, OcpProblem problem,
                               const CollocationOptions& options)
    : avatar_(avatar), twin_(avatar), p_(std::move(problem)), options_(options) {
  const models::AvatarModel& model = avatar.model();
  checkDurationAndMesh();
  transcription_ = makeTranscription(p_.transcription, p_.interpolate_torque_midpoints);
  for (const std::string& name : p_.free_dofs) free_.push_back(model.dofIndex(name));
  nf_ = static_cast<int>(free_.size());
  held_ = p_.held_posture.size() == 0 ? model.neutralPosture() : p_.held_posture;
  if (held_.size() != model.numDofs())
    throw std::invalid_argument("OcpProblem.held_posture has the wrong size");
  checkNamedValues();
  setUpLayout();
  setUpTorqueScales();
  checkCapacityEffort();
  setUpProjectileRange(model);
  setUpRelations(model);
  setUpTargets(model);
  setUpBounds(model);
  setUpPeriodicity();
  setUpStrengthRows();
  setUpTracking(model);
  makeGoals();
  dynamics_time_column_ = free_time_ && avatar.hasExternalLoads();
  setUpWorkspaces();
  cached_residual_.resize(static_cast<size_t>(points_) * nf_);
  buildPattern();
}

void CollocationNlp::checkDurationAndMesh() {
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
  if (p_.intervals < 1) throw std::invalid_argument("OcpProblem.intervals must be at least 1");
  if (p_.free_dofs.empty()) throw std::invalid_argument("OcpProblem.free_dofs is empty");
}

void CollocationNlp::checkNamedValues() const {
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
  if (!(p_.positive_work_efficiency > 0.0) || !(p_.negative_work_efficiency > 0.0))
    throw std::invalid_argument(
        "OcpProblem.positive_work_efficiency and negative_work_efficiency "
        "must be positive");
}

void CollocationNlp::setUpLayout() {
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
}

void CollocationNlp::setUpTorqueScales() {
  is_global_.resize(nf_);
  for (int i = 0; i < nf_; ++i) is_global_[i] = avatar_.isGlobalDof(free_[i]);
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
}

void CollocationNlp::checkCapacityEffort() const {
  if (p_.normalize_effort_by_capacity) {
    if (!avatar_.hasActuators() || !avatar_.hasStrengthLimits())
      throw std::invalid_argument(
          "OcpProblem.normalize_effort_by_capacity needs an AvatarSystem built with "
          "strength-limited actuators");
    if (options_.exact_hessian)
      throw std::invalid_argument(
          "OcpProblem.normalize_effort_by_capacity has no exact Hessian: use the limited-memory "
          "Hessian (CollocationOptions::exact_hessian = false)");
  }
}

void CollocationNlp::setUpProjectileRange(const models::AvatarModel& model) {
  if (p_.projectile_range.weight != 0.0) {
    const ProjectileRange& r = p_.projectile_range;
    const std::string field = "OcpProblem.projectile_range";
    range_point_ = model.findPoint(r.point);
    if (range_point_ < 0)
      throw std::invalid_argument(field + ".point: unknown point '" + r.point + "'");
    if (!(r.weight > 0.0) || !std::isfinite(r.weight) || !std::isfinite(r.line_m))
      throw std::invalid_argument(field + ": the weight must be positive and the line finite");
    const Eigen::Vector3d g = gravityVector_G_m_s2(avatar_.options());
    if (std::abs(g.x()) > 0.0 || std::abs(g.y()) > 0.0)
      throw std::invalid_argument(field + ": the flight needs level ground");
    range_gravity_ = -g.z();
    if (!(range_gravity_ > 0.0)) throw std::invalid_argument(field + ": the flight needs gravity");
    if (options_.exact_hessian)
      throw std::invalid_argument(field +
                                  " has no exact Hessian: use the limited-memory Hessian "
                                  "(CollocationOptions::exact_hessian = false)");
  }
}

void CollocationNlp::setUpStrengthRows() {
  if (p_.strength_limits) {
    if (!avatar_.hasActuators() || !avatar_.hasStrengthLimits()) {
      throw std::invalid_argument(
          "OcpProblem.strength_limits needs an AvatarSystem built with strength-limited "
          "actuators");
    }
    for (int i = 0; i < nf_; ++i) {
      if (avatar_.strength().isActuated(free_[i])) strength_dofs_.push_back(i);
    }
  }
}

void CollocationNlp::setUpTracking(const models::AvatarModel& model) {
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
}

void CollocationNlp::setUpWorkspaces() {
  const models::AvatarModel& model = avatar_.model();
  const int threads = options_.threads > 0
                          ? options_.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  workspaces_.resize(std::min(threads, points_));
  for (Workspace& w : workspaces_) {
    w.state = avatar_.makeState();
    avatar_.setActuatorsEnabled(w.state, false);
    w.twin = std::make_unique<TwinWorkspace<double>>(twin_);
    if (options_.dynamics_jacobian == DynamicsJacobian::Exact) {
      w.derivatives = std::make_unique<InverseDynamicsDerivatives>(twin_);
      w.curvature = std::make_unique<InverseDynamicsCurvature>(twin_);
    }
    twin_.externalLoadsAt(0.0, w.loads);
    w.q_full = held_;
    w.u_full.setZero(model.numDofs());
    w.udot_full.setZero(model.numDofs());
    w.tau_full.setZero(model.numDofs());
    w.lambda_full.setZero(model.numDofs());
    w.base.resize(nf_);
    w.plus.resize(nf_);
    w.minus.resize(nf_);
    w.d_dT.resize(nf_);
    w.block_q.resize(nf_, nf_);
    w.block_u.resize(nf_, nf_);
    w.hessian.resize(nf_);
  }
}

void CollocationNlp::makeGoals() {
  const CollocationLayout& l = layout_;
  const std::vector<double> scale(scale_.data(), scale_.data() + nf_);
  const std::vector<double> heat(heat_.data(), heat_.data() + nf_);
  if (p_.normalize_effort_by_capacity) {
    const models::JointStrength& strength = avatar_.strength();
    std::vector<double> floor(nf_, 0.0);
    for (int i = 0; i < nf_; ++i) {
      if (is_global_[i]) continue;
      const double q_neutral = avatar_.model().dof(free_[i]).neutral;
      floor[i] = kCapacityFloor * std::max(strength.maxTorque(free_[i], q_neutral, 0.0),
                                           -strength.minTorque(free_[i], q_neutral, 0.0));
    }
    auto capacity = [this, &strength](int i, double q, double u, bool positive, double& c,
                                      double& dc_dq, double& dc_du) {
      if (positive) {
        c = strength.maxTorque(free_[i], q, u);
        strength.maxTorqueDerivatives(free_[i], q, u, dc_dq, dc_du);
      } else {
        c = -strength.minTorque(free_[i], q, u);
        strength.minTorqueDerivatives(free_[i], q, u, dc_dq, dc_du);
        dc_dq = -dc_dq;
        dc_du = -dc_du;
      }
    };
    goals_.push_back(std::make_unique<CapacityEffortGoal>(p_.effort_weight, l, is_global_, capacity,
                                                          floor, p_.capacity_effort_exponent));
  } else {
    goals_.push_back(std::make_unique<EffortGoal>(p_.effort_weight, l, is_global_, scale));
  }
  goals_.push_back(std::make_unique<ResidualGoal>(p_.residual_weight, l, is_global_));
  goals_.push_back(std::make_unique<MetabolicGoal>(
      p_.metabolic_weight, l, is_global_, heat, p_.basal_rate_W, p_.smooth_abs_epsilon,
      p_.positive_work_efficiency, p_.negative_work_efficiency));
  goals_.push_back(
      std::make_unique<JointDisplacementGoal>(p_.displacement_weight, l, is_global_, neutral_));
  goals_.push_back(std::make_unique<DiscomfortGoal>(p_.discomfort_weight, l, is_global_, range_,
                                                    gamma_, has_range_));
  goals_.push_back(std::make_unique<JointTrackingGoal>(p_.joint_tracking_weight, l, is_global_,
                                                       p_.joint_reference, reference_column_));
  goals_.push_back(std::make_unique<TorqueRateGoal>(p_.torque_rate_weight, l, scale));
  goals_.push_back(std::make_unique<FinalTimeGoal>(p_.final_time_weight, l));
  goals_.push_back(std::make_unique<PointTrackingGoal>(l, p_.point_tracking, tracked_points_));
  if (range_point_ >= 0) {
    const ProjectileRange& r = p_.projectile_range;
    goals_.push_back(std::make_unique<ProjectileRangeGoal>(r.weight, l, range_point_, r.direction_G,
                                                           r.line_m, range_gravity_));
  }
  for (const auto& goal : goals_) {
    if (goal->weight() != 0.0 && goal->couplesNeighbourTorques()) neighbour_goal_ = goal.get();
    if (auto* integral = dynamic_cast<IntegralGoal*>(goal.get()))
      integral->setPerDuration(p_.integral_goals_per_duration);
  }
}

int CollocationNlp::freeIndex(const std::string& name) const {
  for (size_t i = 0; i < p_.free_dofs.size(); ++i) {
    if (p_.free_dofs[i] == name) return static_cast<int>(i);
  }
  return -1;
}

void CollocationNlp::checkNames(const std::map<std::string, double>& values,
                                const char* field) const {
  for (const auto& [name, value] : values) {
    if (freeIndex(name) < 0)
      throw std::invalid_argument(std::string("OcpProblem.") + field + ": '" + name +
                                  "' is not a free DOF");
    if (!std::isfinite(value))
      throw std::invalid_argument(std::string("OcpProblem.") + field + "." + name +
                                  " is not finite");
  }
}

double CollocationNlp::defaultTorqueScale(int i) const {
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

void CollocationNlp::setUpRelations(const models::AvatarModel& model) {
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

int CollocationNlp::nearestPoint(double time_s) const {
  int nearest = 0;
  for (int q = 1; q < points_; ++q) {
    if (std::abs(layout_.fraction[q] * p_.duration_s - time_s) <
        std::abs(layout_.fraction[nearest] * p_.duration_s - time_s))
      nearest = q;
  }
  return nearest;
}

void CollocationNlp::setUpTargets(const models::AvatarModel& model) {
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

void CollocationNlp::setUpBounds(const models::AvatarModel& model) {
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

void CollocationNlp::setUpPeriodicity() {
  for (size_t c = 0; c < p_.periodicity.size(); ++c) {
    const Periodicity& e = p_.periodicity[c];
    const std::string field = "OcpProblem.periodicity[" + std::to_string(c) + "]";
    const int dof = freeIndex(e.dof);
    const int mirror = e.mirror_dof.empty() ? dof : freeIndex(e.mirror_dof);
    if (dof < 0) throw std::invalid_argument(field + ".dof: '" + e.dof + "' is not a free DOF");
    if (mirror < 0)
      throw std::invalid_argument(field + ".mirror_dof: '" + e.mirror_dof + "' is not a free DOF");
    if (!(e.sign == 1.0 || e.sign == -1.0))
      throw std::invalid_argument(field + ".sign must be +1 or -1");
    periodic_.push_back({dof, mirror, e.sign, e.speed_only});
  }
  for (size_t c = 0; c < p_.couplings.size(); ++c) {
    const DofCoupling& e = p_.couplings[c];
    const std::string field = "OcpProblem.couplings[" + std::to_string(c) + "]";
    const int dof = freeIndex(e.dof), other = freeIndex(e.other);
    if (dof < 0) throw std::invalid_argument(field + ".dof: '" + e.dof + "' is not a free DOF");
    if (other < 0 || other == dof)
      throw std::invalid_argument(field + ".other: '" + e.other + "' is not another free DOF");
    if (!(e.sign == 1.0 || e.sign == -1.0))
      throw std::invalid_argument(field + ".sign must be +1 or -1");
    coupled_.push_back({dof, other, e.sign});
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

}  // namespace dhsim::engine
