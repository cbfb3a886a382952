#include "studies/common/input_ranges.h"

#include "models/avatar_description.h"
#include "physiology/scenario_ranges.h"
#include "studies/fitness_test/fitness_test_scenario.h"

namespace dhsim::studies {

const models::FieldRanges& avatarSectionRanges() {
  static const models::FieldRanges ranges(
      "avatar section of the simulate, posture, reach and grasp scenarios",
      {
          {"avatar.stature", "m", 1.0, 2.3, "stature (with mass)"},
          {"avatar.mass", "kg", 20.0, 250.0, "body mass (with stature)"},
          {"avatar.percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
      });
  return ranges;
}

const models::FieldRanges& simulationScenarioRanges() {
  static const models::FieldRanges ranges(
      "forward-simulation scenario (dhsim simulate --scenario)",
      {
          {"equipment[].mass", "kg", 0.01, 200.0, "mass of a rigid item"},
          {"equipment[].offset", "m", -2.0, 2.0, "item's centre of mass from its point"},
          {"equipment[].size", "m", 0.0, 2.0, "edges of the item's uniform box"},
          {"loads[].time", "s", 0.0, 86400.0, "sample times of a time-varying load"},
          {"loads[].force", "N", -1e5, 1e5, "force at the point, ground axes"},
          {"loads[].moment", "N m", -1e4, 1e4, "moment on the point's segment, ground axes"},
          {"contact.sphere_radius", "m", 1e-3, 0.2, "radius of each contact sphere"},
          {"contact.stiffness", "N/m^2", 1e3, 1e10, "plane-strain modulus of the contact"},
          {"contact.dissipation", "s/m", 0.0, 100.0, "Hunt-Crossley dissipation"},
          {"contact.static_friction", "1", 0.0, 5.0, "static friction coefficient"},
          {"contact.dynamic_friction", "1", 0.0, 5.0, "dynamic friction coefficient"},
          {"contact.viscous_friction", "s/m", 0.0, 100.0, "viscous friction coefficient"},
          {"contact.transition_velocity", "m/s", 1e-5, 1.0,
           "slip speed at which friction is fully developed"},
          {"passive.stop_frequency", "Hz", 0.1, 1000.0, "natural frequency of the joint stops"},
          {"passive.stop_width", "rad", 1e-4, 1.0,
           "width of the stops' rise (m for prismatic joints)"},
          {"passive.damping_frequency", "Hz", 0.01, 1000.0, "frequency of the passive damping"},
          {"passive.damping_ratio", "1", 0.0, 100.0, "damping ratio of the passive joints"},
          {"initial.height_offset", "m", -1.0, 2.0, "pelvis raised above the standing posture"},
          {"initial.posture.*", "deg (revolute), m (prismatic)", -1000.0, 1000.0,
           "initial joint value added to the neutral (also within the joint's limits unless "
           "initial.beyond_limits)"},
          {"initial.speeds.*", "deg/s (revolute), m/s (prismatic)", -1e4, 1e4,
           "initial joint speed"},
          {"controller.frequency", "Hz", 0.01, 100.0, "closed-loop natural frequency of the PD"},
          {"controller.damping_ratio", "1", 0.01, 100.0, "closed-loop damping ratio of the PD"},
          {"controller.support_gain", "1", 0.0, 100.0,
           "gain multiplier of the joints that carry the body"},
          {"simulation.duration", "s", 1e-3, 86400.0, "simulated time"},
          {"simulation.accuracy", "1", 1e-10, 0.1, "relative accuracy of the integrator"},
          {"simulation.fixed_step", "s", 1e-7, 0.1,
           "step of semi-explicit-euler (at most 1e8 steps in all)"},
          {"simulation.max_step", "s", 1e-7, 10.0, "largest step of the error-controlled ones"},
          {"simulation.report_interval", "s", 1e-5, 60.0,
           "time between reported states (at most 1e6 reports in all)"},
          {"simulation.fall_height", "m", -10.0, 3.0,
           "the run ends when the hip point falls below this height"},
          {"simulation.saturation_limit", "s", 1e-3, 1e6,
           "the run ends when an actuator has been saturated this long"},
      });
  return ranges;
}

const models::FieldRanges& ergonomicsScenarioRanges() {
  static const models::FieldRanges ranges(
      "ergonomics scenario (dhsim posture / reach / grasp --scenario)",
      {
          {"seat.hip_point", "m", -5.0, 5.0, "hip point of the seated operator, ground"},
          {"seat.pelvis_tilt", "deg", -90.0, 90.0, "seated pelvis tilt"},
          {"seat.hip_flexion", "deg", -90.0, 180.0, "seated hip flexion"},
          {"seat.knee_flexion", "deg", -30.0, 180.0, "seated knee flexion"},
          {"seat.ankle_dorsiflexion", "deg", -90.0, 90.0, "seated ankle dorsiflexion"},
          {"locked.*", "deg (revolute), m (prismatic)", -1000.0, 1000.0,
           "value of a held DOF added to the neutral"},
          {"targets[].position", "m", -10.0, 10.0, "target of a point, ground"},
          {"directions[].axis", "1", -10.0, 10.0, "axis of the point's frame (normalized)"},
          {"directions[].direction", "1", -10.0, 10.0,
           "direction the axis must take, ground (normalized)"},
          {"directions[].tolerance", "deg", 1e-3, 180.0, "largest angle from the direction"},
          {"weights.*", "1", 0.0, 1e6, "weight of one measure in the objective"},
          {"floor.z", "m", -10.0, 10.0, "height of the floor, ground"},
          {"obstacles[].lower", "m", -100.0, 100.0, "lower corner of an obstacle box, ground"},
          {"obstacles[].upper", "m", -100.0, 100.0, "upper corner of an obstacle box, ground"},
          {"reach.lower", "m", -10.0, 10.0, "lower corner of the reach grid, ground"},
          {"reach.upper", "m", -10.0, 10.0, "upper corner of the reach grid, ground"},
          {"reach.resolution", "1", 1, 200,
           "grid points along each axis (at most 1e6 points in all)"},
          {"reach.threads", "1", 1, 64, "worker processes"},
          {"grasp.contacts[].force", "N", -1e4, 1e4, "force of the object on the hand, ground"},
          {"grasp.threshold", "%", 0.1, 1000.0, "share of strength above which a joint is flagged"},
      });
  return ranges;
}

namespace {

/// `rows` and the rows of the `solver:` section the optimal-control scenarios share
/// (ScenarioSolver, studies/common/scenario_fields.h).
std::vector<models::FieldRange> withSolverSection(std::vector<models::FieldRange> rows) {
  rows.insert(rows.end(),
              {
                  {"solver.max_iterations", "1", 1, 100000, "Ipopt's iteration limit"},
                  {"solver.tolerance", "1", 1e-14, 1.0, "Ipopt's convergence tolerance"},
                  {"solver.constraint_tolerance", "1", 1e-14, 1.0, "Ipopt's constraint tolerance"},
                  {"solver.max_wall_s", "s", 0.0, 1e6, "wall-clock limit of the solve (0: none)"},
                  {"solver.threads", "1", 0, 256, "collocation threads (0: one per core)"},
                  {"solver.ipopt.*", "1", -1e19, 1e19,
                   "a numeric Ipopt option, passed by name (Ipopt checks its own range when the "
                   "solve starts)"},
              });
  return rows;
}

}  // namespace

const models::FieldRanges& leverScenarioRanges() {
  static const models::FieldRanges ranges(
      "lever scenario (dhsim lever --scenario)",
      withSolverSection({
          {"avatar.percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"seat.posture.*", "deg (revolute), m (prismatic)", -1000.0, 1000.0,
           "seated posture of a DOF added to the neutral"},
          {"motion.duration", "s", 0.05, 60.0, "duration of the pull"},
          {"motion.intervals", "1", 1, 500, "collocation intervals"},
          {"handle.start", "m", -5.0, 5.0, "handle at the start, from the hip point, ground"},
          {"handle.end", "m", -5.0, 5.0, "handle at the end, from the hip point, ground"},
          {"handle.tolerance", "m", 0.0, 0.5, "allowed distance of the hand from the handle"},
          {"handle.resistance", "N", 0.0, 2000.0, "force the handle resists with"},
          {"wheel.position", "m", -5.0, 5.0, "steering-wheel grip, from the hip point, ground"},
          {"wheel.tolerance", "m", 0.0, 0.5, "allowed distance of the hand from the wheel"},
          {"goal.metabolic_weight", "1/J", 0.0, 1e6, "weight of the metabolic energy"},
          {"goal.effort_weight", "1", 0.0, 1e6, "weight of the squared-torque effort"},
          {"goal.displacement_weight", "1", 0.0, 1e6, "weight of the joint displacement"},
          {"goal.torque_rate_weight", "1", 0.0, 1e6, "weight of the torque-rate smoothness"},
          {"goal.maintenance_heat", "W/(N m)", 0.0, 100.0, "maintenance heat per joint torque"},
          {"goal.basal_rate", "W", 0.0, 500.0, "basal metabolic rate"},
          {"goal.age", "years", 10.0, 100.0, "age, for the basal rate"},
          {"goal.smooth_abs_epsilon", "W or N m", 1e-8, 10.0, "smoothing of the absolute values"},
      }));
  return ranges;
}

const models::FieldRanges& gaitScenarioRanges() {
  static const models::FieldRanges ranges(
      "gait scenario (dhsim gait --scenario)",
      withSolverSection({
          {"speed", "m/s", 0.0, 6.0, "average forward speed, walking or running"},
          {"grade", "%", -45.0, 45.0, "ground grade, uphill positive"},
          {"terrain.stiffness", "N/m^2", 1e3, 1e9, "plane-strain modulus of the ground"},
          {"terrain.dissipation", "s/m", 0.0, 50.0, "Hunt-Crossley dissipation"},
          {"terrain.static_friction", "1", 0.0, 3.0, "static friction coefficient"},
          {"terrain.dynamic_friction", "1", 0.0, 3.0, "dynamic friction coefficient"},
          {"terrain.viscous_friction", "s/m", 0.0, 10.0, "viscous friction coefficient"},
          {"terrain.transition_velocity", "m/s", 1e-4, 10.0, "Stribeck transition velocity"},
          {"load.mass", "kg", 0.0, 100.0, "carried load"},
          {"strength_scale.*", "1", 0.01, 3.0,
           "strength of a joint group, x the person's unfatigued dynamic strength"},
          {"mesh.intervals", "1", 1, 200, "collocation intervals of the simulated stride part"},
          {"stride.min_duration", "s", 0.2, 5.0, "shortest stride"},
          {"stride.max_duration", "s", 0.2, 5.0, "longest stride"},
          {"goal.metabolic_weight", "kg m/J", 0.0, 1e6,
           "weight of the metabolic cost of transport"},
          {"goal.torque_rate_weight", "1", 0.0, 1e6, "weight of the torque-rate smoothness"},
          {"goal.maintenance_heat", "W/(N m)", 0.0, 100.0, "maintenance heat per joint torque"},
          {"goal.positive_work_efficiency", "1", 0.05, 1.0,
           "muscle efficiency of positive joint work"},
          {"goal.negative_work_efficiency", "1", 0.1, 5.0,
           "muscle efficiency of negative joint work (its magnitude)"},
          {"goal.age", "years", 10.0, 100.0, "age, for the basal rate"},
          {"goal.smooth_abs_epsilon", "W or N m", 1e-8, 10.0, "smoothing of the absolute values"},
          {"goal.residual_weight", "1/(N^2 s)", 1e-12, 1e12, "weight of the residual forces"},
          {"goal.max_joint_speed", "rad/s or m/s", 0.1, 100.0, "bound on every free DOF's speed"},
          {"goal.max_joint_acceleration", "rad/s^2 or m/s^2", 1.0, 1e5,
           "bound on every free DOF's acceleration"},
          {"verification.strides", "1", 1, 20, "strides replayed in the forward simulator"},
          {"verification.feedback_frequency", "Hz", 0.1, 20.0, "PD bandwidth of the replay"},
          {"verification.damping_ratio", "1", 0.05, 5.0, "PD damping ratio of the replay"},
      }));
  return ranges;
}

const models::FieldRanges& marchScenarioRanges() {
  static const models::FieldRanges ranges(
      "march scenario (dhsim march --scenario; person and environment as in the physiology "
      "scenario)",
      {
          {"load.mass", "kg", 0.0, 100.0, "carried load"},
          {"route[].distance_km", "km", 0.01, 500.0, "length of a segment"},
          {"route[].duration_min", "min", 0.1, 4320.0, "walking time of a segment"},
          {"route[].grade_pct", "%", -30.0, 30.0, "grade of a segment, uphill positive"},
          {"pace.speed_m_s", "m/s", 0.3, 2.5, "fixed walking speed"},
          {"pace.vo2max_pct", "%", 10.0, 100.0,
           "self-paced: the fastest speed costing at most this share of VO2max"},
          {"pace.heart_rate_bpm", "bpm", 60.0, 220.0,
           "self-paced: the fastest speed at most at this heart rate (Swain et al. 1998)"},
          {"pace.finish_in_min", "min", 1.0, 4320.0, "walking time to cover a segment in"},
          {"rests.every_min", "min", 1.0, 1440.0, "walking time between rests"},
          {"rests.duration_min", "min", 0.5, 1440.0, "length of each rest"},
          {"rests[].at_min", "min", 0.0, 4320.0, "march time at which a rest starts"},
          {"rests[].duration_min", "min", 0.5, 1440.0, "length of a rest"},
          {"drinking.every_min", "min", 1.0, 1440.0, "time between drinks"},
          {"drinking.volume_L", "L", 0.0, 2.0, "volume of each drink"},
          {"drinking.at[].at_min", "min", 0.0, 4320.0, "march time of a drink"},
          {"drinking.at[].volume_L", "L", 0.0, 2.0, "volume of a drink"},
          {"drinking.replace_losses.every_min", "min", 1.0, 1440.0,
           "time between drinks that replace losses"},
          {"drinking.replace_losses.tolerated_deficit_L", "L", 0.0, 5.0,
           "water deficit left unreplaced"},
          {"drinking.replace_losses.max_volume_L", "L", 0.0, 2.0, "largest drink"},
          {"environment_changes[].at_min", "min", 0.0, 4320.0, "march time of a change"},
          {"limits.core_temp_C", "C", 37.5, 42.0, "core temperature that ends the march"},
          {"limits.body_mass_loss_pct", "%", 0.5, 10.0, "dehydration that ends the march"},
          {"limits.heart_rate_margin_bpm", "bpm", 0.0, 30.0,
           "heart rate this close to its maximum ..."},
          {"limits.heart_rate_hold_min", "min", 0.0, 60.0, "... for this long ends the march"},
          {"limits.min_speed_m_s", "m/s", 0.2, 2.0, "slowest self-paced speed before giving up"},
          {"gait.intervals", "1", 4, 60, "collocation intervals of each gait"},
          {"gait.resolve_capacity_drop", "1", 0.005, 0.5,
           "fall of a residual capacity that re-solves the gait"},
          {"gait.speed_step_m_s", "m/s", 0.01, 0.5, "self-paced speeds are multiples of this"},
          {"gait.max_iterations", "1", 10, 100000, "Ipopt's iteration limit of each gait solve"},
          {"person.percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"person.strength_scale", "1", 0.2, 3.0,
           "unfatigued strength, x the built-in dynamic strength"},
      });
  return ranges;
}

const models::FieldRanges& commandLineRanges() {
  static const models::FieldRanges ranges(
      "command-line flags",
      {
          {"avatar --percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"avatar --stature", "m", 1.0, 2.3, "stature (with --mass)"},
          {"avatar --mass", "kg", 20.0, 250.0, "body mass (with --stature)"},
          {"endurance --load", "1", 1e-6, 1.0, "target load, fraction of strength"},
          {"endurance --rest work", "s", 0.1, 86400.0, "hold time of an intermittent task"},
          {"endurance --rest rest", "s", 0.0, 86400.0, "rest time of an intermittent task"},
          {"lever --percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"march --percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"march --stature", "m", 1.0, 2.3, "stature (with --mass)"},
          {"march --mass", "kg", 20.0, 250.0, "body mass (with --stature)"},
          {"lever --intervals", "1", 1, 500, "collocation intervals"},
          {"fitness-test --percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"fitness-test --stature", "m", 1.0, 2.3, "stature (with --mass)"},
          {"fitness-test --mass", "kg", 20.0, 250.0, "body mass (with --stature)"},
          {"fitness-test --age", "years", 17.0, 100.0,
           "age on the test day (the tables begin at 17)"},
          {"fitness-test --vo2max", "ml/(kg min)", 15.0, 95.0, "maximal oxygen uptake"},
          {"fitness-test --strength-scale", "1", 0.2, 3.0,
           "x the built-in dynamic strength of every joint"},
          {"posture --percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"posture --target", "m", -10.0, 10.0, "each coordinate of a target, ground"},
          {"sweep --jobs", "1", 1, 1024, "cases run at once"},
      });
  return ranges;
}

std::vector<const models::FieldRanges*> allInputRanges() {
  return {&models::avatarFileRanges(),
          &avatarSectionRanges(),
          &simulationScenarioRanges(),
          &ergonomicsScenarioRanges(),
          &leverScenarioRanges(),
          &gaitScenarioRanges(),
          &marchScenarioRanges(),
          &fitnessTestScenarioRanges(),
          &physiology::physiologyScenarioRanges(),
          &commandLineRanges()};
}

std::string inputRangesMarkdown() {
  std::string out =
      "# dhsim input ranges\n\nEvery number dhsim reads, with the range it must lie in (both ends "
      "included). A number outside its range is refused with a message naming the file, the "
      "field and the value, and the command exits with status 2 before any work. `[]` stands "
      "for every element of a list, `*` for every key of a mapping. This file is the output of "
      "`dhsim ranges --markdown`.\n";
  for (const models::FieldRanges* r : allInputRanges()) out += "\n" + r->markdown();
  return out;
}

}  // namespace dhsim::studies
