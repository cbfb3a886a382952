#pragma once
// A forward-simulation scenario file (YAML) for `dhsim simulate`:
//   name: stand
//   avatar: {sex: male, percentile: 50} | {sex, stature, mass} | {model: FILE} [, hands: false]
//   equipment:                                  # rigid items on segments
//     - {name: backpack, segment: thorax_upper, mass: 30, point: suprasternale,
//        offset: [-0.2, 0, -0.15], size: [0.3, 0.35, 0.5]}   # CoM = point + offset, ground axes,
//                                                            # standing neutral; uniform box
//   loads:                                     # ground axes; N and N m
//     - {point: grip_r, force: [0, 0, -50], moment: [0, 0, 0]}             # constant
//     - {point: hip_point, time: [0, 1, 2], force: [[0,0,0], [-80,0,0], [-80,0,0]]}
//                                               # piecewise linear in time, held outside
//   contact: {feet: true, hands: false, knees: false, elbows: false, stiffness: 1e6, ...}
//   passive: {enabled: true, stop_frequency: 8, damping_frequency: 2, damping_ratio: 0.5}
//   initial: {height_offset: 0.02, posture: {knee_flexion_r: 10}, speeds: {pelvis_tx: 1.0},
//             beyond_limits: false}            # deg, deg/s for revolute DOFs; m, m/s otherwise;
//                                               # a posture outside the joint limits is refused
//                                               # unless beyond_limits is true
//   controller: {type: none | posture_hold | torque_playback | tracking, file: motion.sto,
//                frequency: 2, damping_ratio: 1, support_gain: 1}
//   simulation: {duration: 5, integrator: rkm | cpodes | semi-explicit-euler, accuracy: 1e-3,
//                fixed_step: 1e-3, max_step: 0, report_interval: 0.01, fall_height: 0.5,
//                saturation_limit: 1.0}
// Every number has a documented range (simulationScenarioRanges(), docs/input-ranges.md), and
// duration / report_interval (and / fixed_step) is bounded before the run.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "engine/multibody/system_options.h"
#include "engine/simulation/simulator.h"
#include "models/field_range.h"
#include "studies/common/avatar_choice.h"
#include "studies/common/equipment_spec.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {

/// Most rows a forward simulation reports (duration / report_interval), before it starts.
constexpr double kMaxReportedStates = 1e6;

/// Most integration steps of the fixed-step integrator (duration / fixed_step).
constexpr double kMaxFixedSteps = 1e8;

/// A load at a named point: constant (one sample, no times) or piecewise linear in time.
struct LoadSpec {
  std::string point;
  std::vector<double> time_s;                ///< increasing; empty for a constant load
  std::vector<Eigen::Vector3d> force_G_N;    ///< one per time (one if constant)
  std::vector<Eigen::Vector3d> moment_G_Nm;  ///< same length as force_G_N
  /// The force or moment at time t: linear between samples, held outside.
  static Eigen::Vector3d at(const std::vector<double>& time_s,
                            const std::vector<Eigen::Vector3d>& values, double t);
};

struct ControllerSpec {
  std::string type = "none";
  std::string file;
  double frequency_hz = 2.0;
  double damping_ratio = 1.0;
  double support_gain = 1.0;
};

struct SimulationScenario {
  std::string source;
  std::string name;
  AvatarChoice avatar;
  std::vector<EquipmentSpec> equipment;
  std::vector<LoadSpec> loads;
  engine::ContactOptions contact;
  engine::PassiveJointOptions passive;
  double height_offset_m = 0.0;
  std::map<std::string, double> posture;  ///< DOF -> value in file units (deg or m)
  bool beyond_limits = false;             ///< the initial posture may lie outside joint limits
  std::map<std::string, double> speeds;   ///< DOF -> deg/s or m/s
  ControllerSpec controller;
  engine::SimulationOptions simulation;
};

/// The documented ranges of the scenario's numbers.
const models::FieldRanges& simulationScenarioRanges();

/// Reads a scenario file, or a built-in scenario by name ("stand", "drop"). Throws ScenarioError.
SimulationScenario loadScenario(const std::string& path_or_name);

}  // namespace dhsim::studies
