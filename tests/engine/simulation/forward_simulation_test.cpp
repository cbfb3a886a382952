// Forward simulation physics: energy conservation, quiet standing, strength limits, friction,
// equipment.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <algorithm>
#include <random>

#include "controllers/posture_hold.h"
#include "controllers/torque_playback.h"
#include "controllers/tracking_controller.h"
#include "engine/multibody/avatar_system.h"
#include "engine/multibody/passive_joint_force.h"
#include "engine/simulation/simulator.h"
#include "models/avatar_scaling.h"
#include "models/joint_strength.h"
#include "tests/engine/builtin_avatars.h"

namespace dhsim::engine {
namespace {

constexpr double kG = 9.80665;

std::shared_ptr<const models::AvatarModel> male50() {
  return test::builtinAvatar(false);
}

AvatarSystemOptions standingOptions() {
  AvatarSystemOptions o;
  o.actuators = true;
  o.passive.enabled = true;
  o.contact.feet = true;
  return o;
}

double column(const Trajectory& t, int row, const std::string& name) {
  const int c = t.findColumn(name);
  EXPECT_GE(c, 0) << name;
  return c < 0 ? NAN : t.value(row, c);
}

TEST(ForwardSimulation, PassiveAvatarConservesEnergy) {
  const AvatarSystem avatar(male50());  // gravity only: no damping, stops, contact or actuators
  SimTK::State state = avatar.makeState();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const models::AvatarModel& m = avatar.model();
  Eigen::VectorXd q = m.neutralPosture(), u(m.numDofs());
  for (int k = 0; k < m.numDofs(); ++k) {
    if (!avatar.isGlobalDof(k))
      q[k] = 0.5 * (m.dof(k).lower + m.dof(k).upper) +
             0.2 * (m.dof(k).upper - m.dof(k).lower) * unit(rng);
    u[k] = unit(rng);
  }
  avatar.setQ(state, q);
  avatar.setU(state, u);
  SimulationOptions o;
  o.accuracy = 1e-8;
  o.duration_s = 1.0;
  o.report_interval_s = 0.05;
  const SimulationResult r = simulate(avatar, state, o);
  EXPECT_EQ(r.end_reason, "duration");
  const double e0 = column(r.forces, 0, "energy/kinetic") + column(r.forces, 0, "energy/potential");
  const double ke0 = column(r.forces, 0, "energy/kinetic");
  double worst = 0.0;
  for (int i = 0; i < r.forces.numRows(); ++i) {
    const double e =
        column(r.forces, i, "energy/kinetic") + column(r.forces, i, "energy/potential");
    worst = std::max(worst, std::abs(e - e0));
  }
  // Relative to the initial kinetic energy (the falling body trades potential for kinetic energy).
  EXPECT_LT(worst / ke0, 1e-6) << "max |dE| = " << worst << " J, KE0 = " << ke0 << " J";
  EXPECT_GT(ke0, 1.0);
}

TEST(ForwardSimulation, QuietStandingCarriesBodyWeight) {
  AvatarSystem avatar(male50(), Conversion::Merged, standingOptions());
  ASSERT_EQ(avatar.numContactSpheres(), 12);
  avatar.setController(std::make_shared<controllers::PostureHold>(avatar));
  SimTK::State state = avatar.makeState();
  Eigen::VectorXd q = controllers::quietStandingPosture(avatar.model());
  q[avatar.model().dofIndex("pelvis_tz")] += 0.02;  // dropped 2 cm
  avatar.setQ(state, q);
  SimulationOptions o;
  o.integrator = IntegratorKind::CPodes;
  o.duration_s = 2.0;
  o.fall_height_m = 0.5;
  const SimulationResult r = simulate(avatar, state, o);
  std::cout << "[measure] standing 2 s: " << r.steps << " steps, wall " << r.wall_s << " s\n";
  ASSERT_EQ(r.end_reason, "duration");
  const int last = r.forces.numRows() - 1;
  const double weight = avatar.bodyWeight_N();
  const double fz = column(r.forces, last, "grf/foot_r/z") + column(r.forces, last, "grf/foot_l/z");
  EXPECT_NEAR(fz, weight, 0.01 * weight);
  // CoP of each foot inside that foot's sole (heel to toe tip, between the metatarsal heads).
  SimTK::State final_state = avatar.makeState();
  avatar.setQ(final_state, r.states.row(r.states.numRows() - 1).head(avatar.numDofs()));
  for (const char* s : {"r", "l"}) {
    const std::string side(s);
    const Eigen::Vector3d heel = avatar.pointPosition(final_state, "heel_" + side);
    const Eigen::Vector3d toe = avatar.pointPosition(final_state, "toe_tip_" + side);
    const Eigen::Vector3d m1 = avatar.pointPosition(final_state, "mtp1_" + side);
    const Eigen::Vector3d m5 = avatar.pointPosition(final_state, "mtp5_" + side);
    const double cx = column(r.forces, last, "cop/foot_" + side + "/x"),
                 cy = column(r.forces, last, "cop/foot_" + side + "/y");
    EXPECT_GT(cx, heel.x());
    EXPECT_LT(cx, toe.x());
    EXPECT_GT(cy, std::min(m1.y(), m5.y()));
    EXPECT_LT(cy, std::max(m1.y(), m5.y()));
  }
  // The pelvis is steady: the hip point moves less than 1 mm over the last 0.5 s.
  const int tz = r.states.findColumn("q/pelvis_tz");
  const int half_s = static_cast<int>(0.5 / o.report_interval_s);
  EXPECT_NEAR(r.states.value(last, tz), r.states.value(last - half_s, tz), 1e-3);
  EXPECT_LE(r.max_limit_violation_Nm, 1e-9);
}

TEST(ForwardSimulation, BarAtArmsLengthSaturatesTheShoulders) {
  AvatarSystemOptions o = standingOptions();
  const models::AvatarModel& m = *male50();
  // A 60 kg bar held in both hands with the arms straight forward (shoulder flexion 90 deg).
  Eigen::VectorXd q = controllers::quietStandingPosture(m);
  q[m.dofIndex("shoulder_flexion_r")] = q[m.dofIndex("shoulder_flexion_l")] = M_PI / 2;
  for (const char* s : {"r", "l"}) {
    EquipmentItem half;
    half.name = std::string("bar_") + s;
    half.segment = std::string("hand_") + s;
    half.mass_kg = 30.0;
    const int grip = m.findPoint(std::string("grip_") + s);
    const Eigen::Isometry3d X_GP = m.framePose(q, m.points()[grip].frame);
    const Eigen::Isometry3d X_GH = m.framePose(q, m.segments()[m.findSegment(half.segment)].frame);
    half.com_m = X_GH.inverse() * (X_GP * m.points()[grip].position_m);
    o.equipment.push_back(half);
  }
  AvatarSystem avatar(male50(), Conversion::Merged, o);
  avatar.setController(std::make_shared<controllers::PostureHold>(
      avatar, q, controllers::inertiaScaledGains(avatar)));
  SimTK::State state = avatar.makeState();
  avatar.setQ(state, q);
  SimulationOptions so;
  so.integrator = IntegratorKind::CPodes;
  so.duration_s = 0.5;
  const SimulationResult r = simulate(avatar, state, so);
  const auto& sat = r.saturated_dofs;
  EXPECT_NE(std::find(sat.begin(), sat.end(), "shoulder_flexion_r"), sat.end());
  EXPECT_NE(std::find(sat.begin(), sat.end(), "shoulder_flexion_l"), sat.end());
  EXPECT_LE(r.max_limit_violation_Nm, 1e-9);  // clamped, never beyond the limit
  // The arms drop: the shoulders cannot hold 60 kg at arm's length.
  const int col = r.states.findColumn("q/shoulder_flexion_r");
  EXPECT_LT(r.states.value(r.states.numRows() - 1, col), M_PI / 2 - 0.1);
  // Four times stronger shoulders (changed between simulations, same system) hold the bar.
  for (const char* dof : {"shoulder_flexion_r", "shoulder_flexion_l"})
    avatar.updStrength().setScale(m.dofIndex(dof), 4.0);
  const SimulationResult strong = simulate(avatar, state, so);
  EXPECT_EQ(
      std::find(strong.saturated_dofs.begin(), strong.saturated_dofs.end(), "shoulder_flexion_r"),
      strong.saturated_dofs.end());
  EXPECT_NEAR(strong.states.value(strong.states.numRows() - 1, col), M_PI / 2, 0.1);
  for (const char* dof : {"shoulder_flexion_r", "shoulder_flexion_l"})
    avatar.updStrength().setScale(m.dofIndex(dof), 1.0);
  // With a limit on how long a joint may stay saturated, the run ends with that reason.
  so.saturation_limit_s = 0.1;
  const SimulationResult limited = simulate(avatar, state, so);
  EXPECT_EQ(limited.end_reason.rfind("torque limit: ", 0), 0u) << limited.end_reason;
  EXPECT_LT(limited.simulated_s, so.duration_s - 1e-9);  // ended early
  EXPECT_GE(limited.simulated_s, so.saturation_limit_s);
}

TEST(PassiveJointForce, StopsOpposeMotionBeyondTheLimitsAndStoreEnergy) {
  PassiveJointParameters p;
  p.lower = -0.5;
  p.upper = 1.0;
  p.stop_gain = 200.0;
  p.stop_width = 0.05;
  EXPECT_EQ(PassiveJointForce::moment(p, 0.3, 0.0), 0.0);   // free inside the range
  EXPECT_LT(PassiveJointForce::moment(p, 1.1, 0.0), 0.0);   // pushed back from the upper
  EXPECT_GT(PassiveJointForce::moment(p, -0.6, 0.0), 0.0);  // and from the lower limit
  EXPECT_NEAR(PassiveJointForce::moment(p, 1.0 + 1e-7, 0.0), 0.0, 1e-9);  // C1 at the limit
  p.stiffness = 3.0;
  p.neutral = 0.1;
  p.damping = 0.7;
  EXPECT_NEAR(PassiveJointForce::moment(p, 0.3, 2.0), -3.0 * 0.2 - 0.7 * 2.0, 1e-15);
  // The moment (without damping) is minus the derivative of the stored energy.
  p.damping = 0.0;
  for (double q : {-0.7, -0.2, 0.4, 1.03, 1.2}) {
    const double h = 1e-6;
    const double de =
        (PassiveJointForce::energy(p, q + h) - PassiveJointForce::energy(p, q - h)) / (2 * h);
    EXPECT_NEAR(-de, PassiveJointForce::moment(p, q, 0.0), 1e-6 * (1.0 + std::abs(de))) << q;
  }
}

TEST(ForwardSimulation, BackpackAddsItsWeightAndMovesTheCentreOfMass) {
  const auto model = male50();
  AvatarSystemOptions o = standingOptions();
  const AvatarSystem plain(model, Conversion::Merged, o);
  EquipmentItem pack;
  pack.name = "backpack";
  pack.segment = "thorax_upper";
  pack.mass_kg = 30.0;
  const Eigen::VectorXd q0 = model->neutralPosture();
  const int seg_frame = model->segments()[model->findSegment("thorax_upper")].frame;
  const Eigen::Vector3d pack_G(-0.20, 0.0, 1.25);
  pack.com_m = model->framePose(q0, seg_frame).inverse() * pack_G;
  o.equipment.push_back(pack);
  AvatarSystem loaded(model, Conversion::Merged, o);
  EXPECT_NEAR(loaded.bodyWeight_N() - plain.bodyWeight_N(), 30.0 * kG, 1e-9);
  const SimTK::State s0 = plain.makeState(), s1 = loaded.makeState();
  const double M = plain.totalMass_kg();
  const Eigen::Vector3d expected = (M * plain.centerOfMass(s0) + 30.0 * pack_G) / (M + 30.0);
  EXPECT_LT((loaded.centerOfMass(s1) - expected).norm(), 1e-12);

  // Carrying 30 kg 20 cm behind the back, a person leans further forward to keep the centre of
  // mass over the feet: about 6.5 deg instead of 3.
  const Eigen::VectorXd lean = controllers::quietStandingPosture(*model, 0.11);
  loaded.setController(std::make_shared<controllers::PostureHold>(
      loaded, lean, controllers::inertiaScaledGains(loaded)));
  SimTK::State state = loaded.makeState();
  loaded.setQ(state, lean);
  SimulationOptions so;
  so.integrator = IntegratorKind::CPodes;
  so.duration_s = 2.0;
  so.fall_height_m = 0.5;
  const SimulationResult r = simulate(loaded, state, so);
  ASSERT_EQ(r.end_reason, "duration");
  const int last = r.forces.numRows() - 1;
  const double fz = column(r.forces, last, "grf/foot_r/z") + column(r.forces, last, "grf/foot_l/z");
  EXPECT_NEAR(fz, loaded.bodyWeight_N(), 0.01 * loaded.bodyWeight_N());
}

/// A rigid block that slides on the ground: global x and z translations, six foot spheres.
std::shared_ptr<const models::AvatarModel> slidingBlock(double mass_kg) {
  using models::DhFrame;
  using models::JointType;
  std::vector<DhFrame> frames(2);
  // tz slides along ground z; theta 90 deg turns x onto ground y, alpha 90 deg turns z onto
  // ground x, along which tx slides.
  frames[0] = {
      "pelvis_tz", JointType::Prismatic, -1, 0, 0, M_PI / 2, 0.0, 0.0, M_PI / 2, -1e3, 1e3, 0.0,
      0.0};
  frames[1] = {"pelvis_tx", JointType::Prismatic, 0, 0, 1, 0.0, 0.0, 0.0, 0.0, -1e3, 1e3, 0.0, 0.0};
  const Eigen::Isometry3d X = frames[0].transform(0.0) * frames[1].transform(0.0);
  auto local = [&](double x, double y, double z) {
    return Eigen::Vector3d(X.inverse() * Eigen::Vector3d(x, y, z));
  };
  models::Segment block;
  block.name = "block";
  block.frame = 1;
  block.mass_kg = mass_kg;
  block.com_m = local(0.1, 0.0, 0.05);
  block.inertia_kg_m2 = 0.01 * Eigen::Matrix3d::Identity();
  block.proximal_m = local(0.0, 0.0, 0.05);
  block.distal_m = local(0.26, 0.0, 0.05);
  block.radius_m = 0.05;
  std::vector<models::Point> points = {
      {"heel_r", 1, local(0.0, 0.0, 0.0)},     {"mtp1_r", 1, local(0.19, 0.045, 0.0)},
      {"mtp5_r", 1, local(0.17, -0.045, 0.0)}, {"toe_tip_r", 1, local(0.26, 0.0, 0.0)},
      {"heel_l", 1, local(0.0, 0.3, 0.0)},     {"mtp1_l", 1, local(0.19, 0.255, 0.0)},
      {"mtp5_l", 1, local(0.17, 0.345, 0.0)},  {"toe_tip_l", 1, local(0.26, 0.3, 0.0)},
      {"hip_point", 1, local(0.1, 0.15, 0.05)}};
  models::Branch global{"global", -1, {0, 1}, 2};
  return std::make_shared<const models::AvatarModel>(
      "sliding block", models::BodyDimensions{models::Sex::Male, 1.715, 20.0}, frames,
      std::vector<models::Segment>{block}, points, std::vector<models::Branch>{global});
}

TEST(ForwardSimulation, FrictionHoldsBelowMuNAndSlidesAbove) {
  const double mass = 20.0, mu = 0.8;
  AvatarSystemOptions o;
  o.contact.feet = true;
  o.contact.transition_velocity_m_s = 1e-3;  // near-stiction: creep speed = vt F / (mu N)
  o.contact.viscous_friction = 0.0;          // pure Coulomb above the transition
  const auto model = slidingBlock(mass);
  for (double ratio : {0.5, 1.5}) {
    AvatarSystem block(model, Conversion::PerDof, o);
    const double push = ratio * mu * mass * kG;
    block.setExternalLoads(
        {{"hip_point", [push](double) { return Eigen::Vector3d(push, 0, 0); }, {}}});
    SimTK::State state = block.makeState();
    SimulationOptions so;
    so.duration_s = 0.5;
    so.accuracy = 1e-5;
    const SimulationResult r = simulate(block, state, so);
    const int last = r.states.numRows() - 1;
    const double x = r.states.value(last, r.states.findColumn("q/pelvis_tx"));
    const double v = r.states.value(last, r.states.findColumn("u/pelvis_tx"));
    if (ratio < 1.0) {
      EXPECT_LT(std::abs(v), 2e-3) << "creep above the transition velocity";
      EXPECT_LT(std::abs(x), 2e-3);
    } else {
      // Net force (ratio - 1) mu m g accelerates it: x = a t^2 / 2, v = a t.
      const double a = (ratio - 1.0) * mu * kG, t = so.duration_s;
      EXPECT_NEAR(x, 0.5 * a * t * t, 0.05 * 0.5 * a * t * t);
      EXPECT_NEAR(v, a * t, 0.05 * a * t);
    }
  }
}

/// Quiet standing under PostureHold, recorded; the reference motion for the controller tests.
SimulationResult recordStanding(const AvatarSystem& avatar, const SimTK::State& start,
                                double duration) {
  SimulationOptions o;
  o.integrator = IntegratorKind::CPodes;
  o.accuracy = 1e-6;
  o.duration_s = duration;
  o.report_interval_s = 0.002;
  return simulate(avatar, start, o);
}

/// The reference's q and u columns with its applied torques as feedforward.
Trajectory referenceWithTorques(const SimulationResult& r) {
  std::vector<std::string> cols = r.states.columns();
  for (const std::string& c : r.forces.columns()) {
    if (c.rfind("tau/", 0) == 0) cols.push_back(c);
  }
  Trajectory out(cols);
  for (int i = 0; i < r.states.numRows(); ++i) {
    std::vector<double> row;
    for (int c = 0; c < r.states.numColumns(); ++c) row.push_back(r.states.value(i, c));
    for (int c = 0; c < r.forces.numColumns(); ++c) {
      if (r.forces.columns()[c].rfind("tau/", 0) == 0) row.push_back(r.forces.value(i, c));
    }
    out.append(r.states.time_s()[i], Eigen::Map<const Eigen::VectorXd>(
                                         row.data(), static_cast<Eigen::Index>(row.size())));
  }
  return out;
}

double maxJointError(const SimulationResult& a, const SimulationResult& b, double until_s) {
  double worst = 0.0;
  for (int i = 0; i < std::min(a.states.numRows(), b.states.numRows()); ++i) {
    if (a.states.time_s()[i] > until_s + 1e-9) break;
    for (int c = 0; c < a.states.numColumns(); ++c) {
      if (a.states.columns()[c].rfind("q/", 0) != 0) continue;
      worst =
          std::max(worst, std::abs(a.states.value(i, c) -
                                   b.states.value(i, b.states.findColumn(a.states.columns()[c]))));
    }
  }
  return worst;
}

TEST(Controllers, TorquePlaybackReproducesTheRecordedMotion) {
  AvatarSystem avatar(male50(), Conversion::Merged, standingOptions());
  avatar.setController(std::make_shared<controllers::PostureHold>(avatar));
  SimTK::State start = avatar.makeState();
  avatar.setQ(start, controllers::quietStandingPosture(avatar.model()));
  const SimulationResult recorded = recordStanding(avatar, start, 0.3);
  ASSERT_EQ(recorded.end_reason, "duration");
  // Open loop, the same torques (linear between 2 ms samples) give the same motion.
  avatar.setController(
      std::make_shared<controllers::TorquePlayback>(avatar, referenceWithTorques(recorded)));
  const SimulationResult played = recordStanding(avatar, start, 0.3);
  const double error = maxJointError(recorded, played, 0.3);
  std::cout << "[measure] torque playback: max joint error over 0.3 s " << error << " rad\n";
  EXPECT_LT(error, 2e-3);
  // Zero torques instead: the avatar does not keep the posture (the test can fail).
  avatar.setController(nullptr);
  const SimulationResult limp = recordStanding(avatar, start, 0.3);
  EXPECT_GT(maxJointError(recorded, limp, 0.3), 10 * error);
}

TEST(Controllers, TrackingControllerFollowsTheReferenceFromAPerturbedStart) {
  AvatarSystem avatar(male50(), Conversion::Merged, standingOptions());
  avatar.setController(std::make_shared<controllers::PostureHold>(avatar));
  SimTK::State start = avatar.makeState();
  avatar.setQ(start, controllers::quietStandingPosture(avatar.model()));
  const SimulationResult recorded = recordStanding(avatar, start, 1.0);
  ASSERT_EQ(recorded.end_reason, "duration");
  const Trajectory reference = referenceWithTorques(recorded);
  avatar.setController(std::make_shared<controllers::TrackingController>(
      avatar, reference, controllers::inertiaScaledGains(avatar)));
  SimTK::State perturbed = start;
  avatar.setQ(perturbed, "elbow_flexion_r", 0.3);
  avatar.setQ(perturbed, "knee_flexion_l", 0.05);
  const SimulationResult tracked = recordStanding(avatar, perturbed, 1.0);
  ASSERT_EQ(tracked.end_reason, "duration");
  const int last = tracked.states.numRows() - 1;
  const int elbow = tracked.states.findColumn("q/elbow_flexion_r");
  EXPECT_LT(std::abs(tracked.states.value(last, elbow) - recorded.states.value(last, elbow)), 0.03);
  EXPECT_GT(std::abs(tracked.states.value(0, elbow) - recorded.states.value(0, elbow)), 0.29);
  EXPECT_THROW(controllers::TrackingController(avatar, Trajectory({"q/nothing"}),
                                               controllers::inertiaScaledGains(avatar)),
               std::invalid_argument);
}

}  // namespace
}  // namespace dhsim::engine
