#pragma once
// The direct-collocation NLP of an OcpProblem (internal to engine/optimal_control; collocation.h
// is the public face). Its member functions live in four files: collocation_nlp_setup.cpp (the
// problem checked, the layout, the goals, the constraint rows' set-up), collocation_nlp.cpp
// (bounds, initial guess, objective from the goals, constraints, scaling), collocation_jacobian.cpp
// (the constraint Jacobian's pattern and values) and collocation_hessian.cpp (the Hessian of the
// Lagrangian).

#include <Simbody.h>

#include <Eigen/Core>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/multibody_twin.h"
#include "engine/optimal_control/collocation.h"
#include "engine/optimal_control/collocation_layout.h"
#include "engine/optimal_control/collocation_workspace.h"
#include "engine/optimal_control/goals/collocation_goal.h"
#include "engine/optimal_control/nlp_problem.h"
#include "engine/optimal_control/ocp_problem.h"
#include "engine/optimal_control/transcription.h"
#include "engine/posture/human_performance_measures.h"

namespace dhsim::engine {

/// The collocation NLP. Variables: q, u, udot, tau of the free DOFs at every collocation point (4
/// nf per point), then the duration T when the final time is free. Constraint rows, in order:
/// dynamics (nf per point), transcription defects (nf per defect per interval), point targets,
/// strength, point bounds, periodicity (2 per entry), average speeds.
class CollocationNlp : public NlpProblem {
 public:
  CollocationNlp(const AvatarSystem& avatar, OcpProblem problem, const CollocationOptions& options);

  int numVariables() const override { return layout_.numVariables(); }

  int numConstraints() const override { return num_rows_; }

  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override;

  void initialGuess(Eigen::VectorXd& x) const override;

  double objective(const double* x) override;

  /// Each goal's value at x (weights included).
  std::map<std::string, double> goals(const double* x);

  void objectiveGradient(const double* x, double* grad) override;

  void constraints(const double* x, double* g) override;

  void jacobianPattern(std::vector<int>& rows, std::vector<int>& cols) const override;

  void jacobianValues(const double* x, double* v) override;

  bool hasHessian() const override { return options_.exact_hessian; }
  /// With CollocationOptions::physical_scaling (collocation.h).
  bool scaling(double& objective, Eigen::VectorXd& x, Eigen::VectorXd& g) const override;

  /// Per collocation point: the (q, u) lower triangle, udot x q, (tau_i, u_i) and (tau_i, tau_i);
  /// then (tau at p + 1, tau at p) of the same DOF when the torque rate is a goal; then, with a
  /// free final time, the duration's whole row (T, j), j <= T.
  void hessianPattern(std::vector<int>& rows, std::vector<int>& cols) const override;

  /// The Hessian of the Lagrangian. Dynamics rows: the twin's analytic Hessian of
  /// lambda^T ID(q, u, udot) by q and u and d(M(q)^T lambda) / d q for the udot x q block (ID is
  /// linear in udot; with finite-difference Jacobians: second differences of lambda^T ID, and
  /// differences of M(q) lambda); the goals' closed forms; kinematic rows from the point and
  /// angular Jacobians; the strength rows from the twin's exact second derivatives of the
  /// strength surfaces. The defects, periodicity and average speeds are linear at a fixed duration;
  /// a free duration's row comes from durationCurvature.
  void hessianValues(const double* x, double sigma, const double* lambda, double* v) override;

  /// Solution trajectory from the variables.
  Trajectory trajectory(const Eigen::VectorXd& x) const;

  double duration(const double* x) const { return layout_.duration_s(x); }

  double maxDynamicsDefect(const Eigen::VectorXd& x, int& worst_point, int& worst_dof);

  const std::string& freeDofName(int i) const { return p_.free_dofs[i]; }

  std::string variableName(int i) const override;

  /// What binds at x with constraint multipliers `multipliers`: the strength limit x holds at or
  /// beyond (within 1 % of the DOF's strength) with the largest multiplier per unit of strength,
  /// else the row x meets least (largest violation on the problem as Ipopt scales it); described.
  BindingConstraint bindingConstraint(const Eigen::VectorXd& x,
                                      const Eigen::VectorXd& multipliers);
  std::string constraintName(int j) const override;

  /// Largest distance beyond tolerance of a point target, with the point's name and time.
  double maxTargetMiss(const Eigen::VectorXd& x, std::string& point, double& time);

 private:
  using Workspace = CollocationWorkspace;
  static constexpr int kQ = CollocationLayout::kQ, kU = CollocationLayout::kU,
                       kUDot = CollocationLayout::kUDot, kTau = CollocationLayout::kTau;
  static int kindOf(PointQuantity q) {
    switch (q) {
      case PointQuantity::Q:
        return kQ;
      case PointQuantity::U:
        return kU;
      case PointQuantity::UDot:
        return kUDot;
      case PointQuantity::Tau:
        return kTau;
    }
    return kQ;
  }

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
    bool speed_only = false;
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

  /// Checks the duration (fixed, or free within its bounds: free_time_), the intervals and that
  /// there are free DOFs.
  void checkDurationAndMesh();

  /// The names of the per-DOF maps (initial and final values, torque scales and bounds, heat), the
  /// torque bounds' order and the metabolic goal's smoothing and work efficiencies.
  void checkNamedValues() const;

  /// The collocation points' quadrature weights and time fractions for a motion of unit duration.
  void setUpLayout();

  /// Per free DOF: whether it is global, its maintenance heat and its torque scale.
  void setUpTorqueScales();

  /// Effort normalized by capacity needs strength-limited actuators and the limited-memory Hessian.
  void checkCapacityEffort() const;

  /// The projectile range goal's point and the gravity of its flight.
  void setUpProjectileRange(const models::AvatarModel& model);

  /// The free DOFs that get strength-limit rows.
  void setUpStrengthRows();

  /// The point tracking goal's points and the joint reference's column of each free DOF.
  void setUpTracking(const models::AvatarModel& model);

  /// One workspace per thread (CollocationOptions::threads; at most one per collocation point).
  void setUpWorkspaces();

  /// The objective's terms, one per goal of the problem.
  void makeGoals();

  int var(int point, int kind, int dof) const { return layout_.var(point, kind, dof); }

  int hessianBlockSize() const { return nf_ * (2 * nf_ + 1) + nf_ * nf_ + 2 * nf_; }

  /// lambda^T (ID - tau) at the state loaded in w.
  double weightedResidual(Workspace& w, const double* x, int p, const double* lambda) const;

  /// The free rows and columns of M(q) lambda at the state loaded in w.
  Eigen::VectorXd massTimes(Workspace& w, const double* lambda) const;

  /// The dynamics rows' curvature at point p: exactCurvature with the twin's exact derivatives;
  /// otherwise second forward differences of phi = lambda^T ID (the twin's) over (q, u) pairs (step
  /// 1e-5 (1 + |v|): the truncation error O(h) and the rounding error O(eps / h^2) balance); the
  /// Simbody state follows q for the mass matrix.
  void dynamicsCurvature(Workspace& w, const double* x, int p, double T, const double* lambda);

  /// With the twin's exact derivatives: the analytic Hessian of phi = lambda^T ID by the free q
  /// and u and d(M^T lambda) / d q (InverseDynamicsCurvature), lambda zero on the held DOFs.
  void exactCurvature(Workspace& w, const double* x, int p, double T, const double* lambda) const;

  /// sigma grad f + J^T lambda at x, leaving out the objective's derivative by the duration.
  void lagrangianGradient(const double* x, double sigma, const double* lambda, double* out);

  /// With a free final time, the Hessian's duration row (T, j), j <= T: central differences in T
  /// (step 1e-4 (1 + T)) of the Lagrangian's gradient, and for (T, T) of the Jacobian's duration
  /// column plus the objective's second difference. T enters the defects' and quadrature weights'
  /// coefficients, polynomials of low degree in T, and the times of time-dependent loads and
  /// targets.
  void durationCurvature(const double* x, double sigma, const double* lambda, double* out);

  /// Point targets and point bounds at point p: their Jacobians' products and the position
  /// curvature of AvatarSystem::pointPositionCurvature.
  void kinematicCurvature(Workspace& w, PointKinematics& k, int p, double T, const double* lambda);

  /// The strength rows tau - tau_max(q, u) <= 0 and tau_min(q, u) - tau <= 0 at point p.
  void strengthCurvature(Workspace& w, const double* x, int p, const double* lambda) const;

  int timeVariable() const { return layout_.timeVariable(); }

  int freeIndex(const std::string& name) const;

  void checkNames(const std::map<std::string, double>& values, const char* field) const;

  double defaultTorqueScale(int i) const;

  /// Neutral values, ranges and discomfort weights; which free DOFs couple in the dynamics (in a
  /// tree only ancestor-descendant pairs do: a joint's residual sums the forces on the bodies it
  /// carries, which move with their own ancestors).
  void setUpRelations(const models::AvatarModel& model);

  /// The collocation point nearest `time_s` (s) at the initial duration.
  int nearestPoint(double time_s) const;

  void setUpTargets(const models::AvatarModel& model);

  void setUpBounds(const models::AvatarModel& model);

  void setUpPeriodicity();

  /// The fixed Jacobian pattern, in the order jacobianValues writes it.
  void buildPattern();

  Eigen::Vector3d targetPosition(const Target& t, double time_s) const;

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
  void loadVariables(Workspace& w, const double* x, int p, double T) const;

  /// loadVariables, and the Simbody state realized there (for kinematics and the mass matrix).
  void loadPoint(Workspace& w, const double* x, int p, double T) const;

  /// ID(q, u, udot) - tau at point p (loaded in w, at w.t_s), free DOFs.
  void residual(Workspace& w, const double* x, int p, double* out) const;

  void cacheResidual(const double* x, const double* g);

  bool isCached(const double* x) const;

  /// The dynamics rows' Jacobian values of point p: the twin's exact derivatives (or finite
  /// differences) in q and u, the mass matrix for udot, -1 for tau, the duration's column by a
  /// difference in time.
  void dynamicsBlock(Workspace& w, const double* x, int p, double T, bool cached,
                     double* out) const;

  /// d residual / d T at point p (its time is layout_.fraction[p] T) by central differences, when
  /// time-dependent loads make it nonzero.
  void timeColumn(Workspace& w, const double* x, int p, double T) const;

  /// The dynamics block of w in the Jacobian's order for its point.
  void writeDynamicsBlock(const Workspace& w, double* out) const;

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

  const CollocationGoal* neighbour_goal_ = nullptr;
  ///< the goal coupling neighbouring torques
  std::vector<Target> targets_;

  std::vector<Bound> bounds_;

  std::vector<Periodic> periodic_;
  struct Coupled {
    int dof = 0, other = 0;
    double sign = 1.0;
  };
  std::vector<Coupled> coupled_;

  std::vector<int> strength_dofs_;
  ///< free-DOF indices with a strength limit
  std::vector<int> tracked_points_, reference_column_;
  /// The projectile's point (-1: no range goal) and the gravity of its flight, m/s^2.
  int range_point_ = -1;
  double range_gravity_ = 0.0;

  std::vector<std::vector<int>> related_;
  ///< free DOFs coupled with each free DOF
  std::vector<double> neutral_, gamma_;

  std::vector<JointRange> range_;

  Eigen::VectorXd scale_, heat_, held_;

  std::vector<Workspace> workspaces_;

  std::vector<int> pattern_rows_, pattern_cols_, dynamics_offset_;

  int first_defect_row_ = 0, first_target_row_ = 0, first_strength_row_ = 0, first_bound_row_ = 0;

  int first_speed_row_ = 0, num_rows_ = 0;

  std::vector<double> cached_x_, cached_residual_, x_perturbed_, x_duration_, jacobian_scratch_;

  std::vector<int> target_rows_;  ///< first constraint row of each target
};

}  // namespace dhsim::engine
