#include "engine/posture/posture_prediction.h"

#include <Simbody.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "engine/multibody/inverse_dynamics_derivatives.h"
#include "engine/multibody/multibody_twin.h"
#include "engine/optimal_control/ipopt_solver.h"
#include "engine/posture/closest_posture.h"
#include "engine/posture/human_performance_measures.h"
#include "engine/posture/obstacle_box_norm.h"
#include "engine/posture/posture_nlp.h"
#include "engine/posture/resolved_posture_problem.h"
#include "models/joint_strength.h"

namespace dhsim::engine {
namespace {

/// Iteration limit of the direct solve from a warm start before the closest-posture search.
constexpr int kWarmStartIterations = 30;
/// Fraction of a range within which a joint is reported near its limit.
constexpr double kNearLimitFraction = 0.05;
/// Violation of an inequality constraint still counted as satisfied.
constexpr double kInequalityTolerance = 1e-6;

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

/// An NLP that owns its states (for makePostureNlp).
class OwningPostureNlp : public NlpProblem {
 public:
  OwningPostureNlp(const AvatarSystem& avatar, const models::JointStrength* strength,
                   ResolvedPostureProblem r, const Eigen::VectorXd& start, bool closest)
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

bool touchesAllTargets(const PostureSolution& p) {
  return std::all_of(p.targets.begin(), p.targets.end(),
                     [](const PostureTargetResult& t) { return t.reached; });
}

/// Sum of the targets' squared residuals, m^2.
double squaredTargetDistance(const PostureSolution& p) {
  double d = 0.0;
  for (const auto& t : p.targets) d += t.residual_m * t.residual_m;
  return d;
}

/// One prediction of a problem with free DOFs: the Ipopt solves and closest-posture searches in
/// the order posture_prediction.h describes, their iterations counted and their time measured
/// from t0.
class PostureSolver {
 public:
  PostureSolver(PosturePredictor& predictor, const models::JointStrength* strength,
                SimTK::State& state, SimTK::State& lm_state,
                InverseDynamicsDerivatives& derivatives, const PostureProblem& problem,
                const ResolvedPostureProblem& r, std::chrono::steady_clock::time_point t0)
      : predictor_(predictor),
        strength_(strength),
        state_(state),
        lm_state_(lm_state),
        derivatives_(derivatives),
        problem_(problem),
        r_(r),
        t0_(t0) {
    options_.max_iterations = r_.max_iterations;
    options_.tolerance = 1e-8;
    options_.constraint_tolerance = 1e-9;
    // The variables and the objective are scaled by the measure's curvature
    // (resolvePostureProblem()); Ipopt's own gradient-based scaling on top of it would shrink the
    // objective by the clavicles' 1e8 discomfort weight far from neutral and stop short of the
    // minimum (1e-5 rad off).
    options_.extra["nlp_scaling_method"] = "none";
  }

  /// The prediction from `start` (dim numDofs); `warm` if it is the caller's warm start.
  PostureSolution solve(const Eigen::VectorXd& start, bool warm) {
    if (r_.targets.empty()) return withoutTargets(start);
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
    if (warm) {
      // From a nearby posture (the last one, a neighbour in a zone) Newton steps with the exact
      // Hessian land on the targets in a few iterations; the closest-posture search below is kept
      // for targets that this does not reach.
      std::string status;
      std::optional<PostureSolution> s1 =
          minimizeMeasure(start, std::min(kWarmStartIterations, r_.max_iterations), status);
      if (s1) return finish(*s1);
    }
    bool touches = false;
    PostureSolution s = closestOfStarts(start, touches);
    const Eigen::VectorXd q_close = s.q;
    if (touches) {
      std::string status;
      std::optional<PostureSolution> s1 = minimizeMeasure(start, r_.max_iterations, status);
      if (s1) return finish(*s1);
      if (s.status == PostureStatus::Reached) {
        s.solver_status = "the measure is not minimized (" + status + ")";
        return finish(s);
      }
    }
    const bool inequalities = !r_.directions.empty() || !r_.floors.empty() || !r_.boxes.empty();
    if (!inequalities) {
      s.solver_status = "closest posture (damped least squares)";
      return finish(s);
    }
    return polishClosest(q_close);
  }

 private:
  /// Ipopt from q0 (dim numDofs) with at most max_iterations; q_out gets its posture, or q0 when
  /// Ipopt returned no finite point.
  IpoptResult runIpopt(const Eigen::VectorXd& q0, bool closest, Eigen::VectorXd& q_out,
                       int max_iterations) {
    options_.max_iterations = max_iterations;
    PostureNlp nlp(predictor_.avatar(), strength_, r_, q0, closest, state_, derivatives_);
    const IpoptResult result = solveWithIpopt(nlp, options_);
    iterations_ += result.iterations;
    q_out = result.x.size() == nlp.numVariables() && result.x.allFinite() ? nlp.postureOf(result.x)
                                                                          : q0;
    return result;
  }

  PostureSolution finish(PostureSolution s) const {
    s.iterations = iterations_;
    s.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    return s;
  }

  /// Without point targets Ipopt minimizes the measure under the other constraints; anything but
  /// success is Failed.
  PostureSolution withoutTargets(const Eigen::VectorXd& start) {
    Eigen::VectorXd q1;
    const IpoptResult r1 = runIpopt(start, false, q1, r_.max_iterations);
    PostureSolution s = predictor_.evaluate(problem_, q1);
    s.solver_status = r1.status;
    if (!r1.success || s.status != PostureStatus::Reached) s.status = PostureStatus::Failed;
    return finish(s);
  }

  /// Ipopt on the measure under the target constraints from `start`: the solution when Ipopt
  /// succeeds and every target is reached, else none. `status` gets Ipopt's status.
  std::optional<PostureSolution> minimizeMeasure(const Eigen::VectorXd& start, int max_iterations,
                                                 std::string& status) {
    Eigen::VectorXd q1;
    const IpoptResult r1 = runIpopt(start, false, q1, max_iterations);
    status = r1.status;
    PostureSolution s1 = predictor_.evaluate(problem_, q1);
    if (r1.success && s1.status == PostureStatus::Reached) {
      s1.solver_status = r1.status;
      return s1;
    }
    return std::nullopt;
  }

  /// The closest posture by damped least squares, regularized and then not, from the start
  /// posture, the neutral and two pseudo-random postures in turn until one touches every target
  /// (`touches`); the closest result.
  PostureSolution closestOfStarts(const Eigen::VectorXd& start, bool& touches) {
    PostureSolution s;
    touches = false;
    unsigned seed = 2654435761u;
    for (int attempt = 0; attempt < 4 && !touches; ++attempt) {
      Eigen::VectorXd q0 = attempt == 0 ? start : r_.q_base;
      if (attempt >= 2) {
        for (int k : r_.free) {
          const models::DhFrame& f = predictor_.avatar().model().dof(k);
          seed = seed * 1664525u + 1013904223u;
          const double u = 0.15 + 0.7 * (seed >> 8) / double(1u << 24);
          if (std::isfinite(f.lower) && std::isfinite(f.upper))
            q0[k] = f.lower + u * (f.upper - f.lower);
        }
      }
      int lm_iterations = 0;
      Eigen::VectorXd q_close = closestPostureLm(predictor_.avatar(), lm_state_, r_, q0,
                                                 kClosestRegularization, lm_iterations);
      iterations_ += lm_iterations;
      q_close = closestPostureLm(predictor_.avatar(), lm_state_, r_, q_close, 0.0, lm_iterations);
      iterations_ += lm_iterations;
      PostureSolution candidate = predictor_.evaluate(problem_, q_close);
      if (attempt == 0 || squaredTargetDistance(candidate) < squaredTargetDistance(s))
        s = candidate;
      touches = touchesAllTargets(s);
    }
    return s;
  }

  /// Ipopt on the distance to the targets from the closest posture, under the direction, floor
  /// and obstacle constraints.
  PostureSolution polishClosest(const Eigen::VectorXd& q_close) {
    Eigen::VectorXd q2;
    const IpoptResult r2 = runIpopt(q_close, true, q2, r_.max_iterations);
    PostureSolution s = predictor_.evaluate(problem_, q2);
    s.solver_status = "closest posture: " + r2.status;
    if (!r2.success) s.status = PostureStatus::Failed;
    return finish(s);
  }

  PosturePredictor& predictor_;
  const models::JointStrength* strength_;
  SimTK::State& state_;
  SimTK::State& lm_state_;  ///< the damped least squares' scratch
  InverseDynamicsDerivatives& derivatives_;
  const PostureProblem& problem_;
  const ResolvedPostureProblem& r_;
  std::chrono::steady_clock::time_point t0_;
  IpoptOptions options_;
  int iterations_ = 0;
};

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
  const ResolvedPostureProblem r = resolvePostureProblem(avatar_, strength_.get(), problem);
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
  ResolvedPostureProblem r = resolvePostureProblem(avatar_, strength_.get(), problem);
  const Eigen::VectorXd start = startPosture(avatar_, r, warm_start);
  findMovingAxes(avatar_, scratch_->state, r, start);
  if (r.free.empty()) {
    PostureSolution s = evaluate(problem, start);
    s.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
  }
  PostureSolver solver(*this, strength_.get(), scratch_->state, scratch_->fd_state,
                       *scratch_->derivatives, problem, r, t0);
  return solver.solve(start, warm_start.size() > 0);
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
  ResolvedPostureProblem r = resolvePostureProblem(avatar, strength, problem);
  const Eigen::VectorXd q0 = startPosture(avatar, r, start);
  SimTK::State state = avatar.makeState();
  findMovingAxes(avatar, state, r, q0);
  return std::make_unique<OwningPostureNlp>(avatar, strength, std::move(r), q0, closest);
}

}  // namespace dhsim::engine
