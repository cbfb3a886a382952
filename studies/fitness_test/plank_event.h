#pragma once
// The plank of the Army fitness tests: the predicted forearm plank (forearms and toes on the
// floor, the body straight from shoulders to heels, as the standard asks) and how long the person
// holds it. The posture is an optimal control problem over the sagittal event model
// (fitness_person.h) with the elbow, palm and foot contact spheres: held still for the replayed
// hold, the hips and spine straight, the knees locked straight at their extension limit, the
// pelvis height and tilt, ankles, shoulders and elbows free, the forearms and toes kept on the
// floor, minimizing the squared torques over isometric strength within dynamic strength.
// Each joint group's load fraction (fitness_person.h: groupLoads) then drives its
// three-compartment fatigue (Xia & Frey-Law 2008, Frey-Law et al. 2012 parameters) as a sustained
// hold; the plank ends when the first group's residual capacity 1 - MF falls below its load.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>

#include "engine/multibody/avatar_system.h"
#include "engine/optimal_control/ocp_problem.h"
#include "studies/common/solution_verification.h"
#include "studies/fitness_test/fitness_person.h"

namespace dhsim::studies {

struct PlankOptions {
  /// Per start; the solves that succeed take 30-230 iterations.
  int max_iterations = 400;
  /// Duration of the predicted (and replayed) stretch of the hold, s.
  double replay_s = 2.0;
  /// A hold that lasts this long is reported as this long, s.
  double max_hold_s = 3600.0;
};

struct PlankPrediction {
  std::unique_ptr<engine::AvatarSystem> avatar;
  engine::OcpProblem problem;
  engine::OcpSolution solution;
  /// Solves from different guesses (ankle and elbow angles), and how many succeeded; the solution
  /// is the best of them.
  int starts = 0, starts_solved = 0;
  Eigen::VectorXd posture;  ///< DH order, rad or m
  std::map<physiology::JointGroup, GroupLoad> loads;
  /// Time to failure of each loaded group, s (max_hold_s when it does not fail).
  std::map<physiology::JointGroup, double> group_hold_s;
  double hold_s = 0.0;
  physiology::JointGroup limiting_group = physiology::JointGroup::Trunk;
  /// Vertical floor reaction at the forearms (elbow and palm spheres) and the feet, N.
  double forearm_force_N = 0.0, feet_force_N = 0.0;
  VerificationReport verification;
};

/// Solves the plank of `person`. A failed solve is returned with solution.success = false (and
/// no hold time).
PlankPrediction predictPlank(const FitnessPerson& person, const PlankOptions& options = {});

/// The hold time of a posture loading each group by its fraction, s: the first group's
/// three-compartment failure of a sustained hold (CVODE), at most max_s; the group that fails.
double sustainedHoldTime_s(const std::map<physiology::JointGroup, GroupLoad>& loads, double max_s,
                           physiology::JointGroup* limiting = nullptr,
                           std::map<physiology::JointGroup, double>* per_group = nullptr);

}  // namespace dhsim::studies
