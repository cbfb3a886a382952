#pragma once
// An ergonomics scenario file (YAML) for `dhsim posture` and `dhsim reach`: an operator, seated or
// standing, and what the hands must touch. Ground: x forward, y left, z up, m; angles in deg.
// Every number has a documented range (ergonomicsScenarioRanges(), docs/input-ranges.md).
//   name: cab
//   avatar: {sex: male, percentile: 95, hands: true}   # as in simulation scenarios
//   seated: true                     # global DOFs and legs held at the seat pose (else standing:
//                                    # global DOFs and legs held at the neutral standing posture)
//   seat: {hip_point: [0, 0, 0.5], pelvis_tilt: 0, hip_flexion: 90, knee_flexion: 90,
//          ankle_dorsiflexion: 0}
//   locked: {neck_lower_flexion: 0}  # further held DOFs, deg (m for prismatic DOFs)
//   targets: [{point: grip_l, position: [0.45, 0.2, 1.0]}, ...]
//   directions: [{point: palm_l, axis: [0, 1, 0], direction: [1, 0, 0], tolerance: 30}]
//                                    # axis in the point's DH frame, direction in ground
//   measure: discomfort | displacement | effort | potential
//   weights: {discomfort: 1, displacement: 0, effort: 0, potential: 0}   # instead of measure
//   floor: {z: 0, points: [fingertip_r]}
//   obstacles: [{name: dash, lower: [..], upper: [..], points: [elbow_r, wrist_r]}]
//   reach:                           # `dhsim reach`: zone differentiation
//     point: index_tip_r
//     lower: [0.2, -0.6, 0.6]        # box corners, m
//     upper: [0.8, 0.2, 1.3]
//     resolution: [7, 9, 8]          # grid points per axis (>= 1; 1: the lower corner)
//     measures: [discomfort, displacement, effort]   # graded per voxel
//     threads: 2
//   grasp:                           # `dhsim grasp`: static finger and arm torques
//     contacts: [{point: index_distal_pad_r, force: [0.4, 0, 0]}, ...]   # on the hand, N, ground
//     threshold: 50                  # % of strength above which a joint is flagged

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/posture/posture_problem.h"
#include "models/avatar_model.h"
#include "studies/common/avatar_choice.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {

/// Most grid points of a reach zone.
constexpr long kMaxZonePoints = 1'000'000;

/// The seat pose of a seated operator (deg; hip point in ground, m).
struct SeatSpec {
  Eigen::Vector3d hip_point_G_m = Eigen::Vector3d(0.0, 0.0, 0.5);
  double pelvis_tilt_deg = 0.0;
  double hip_flexion_deg = 90.0;
  double knee_flexion_deg = 90.0;
  double ankle_dorsiflexion_deg = 0.0;
};

struct ReachSpec {
  std::string point;
  Eigen::Vector3d lower_G_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper_G_m = Eigen::Vector3d::Zero();
  int resolution[3] = {1, 1, 1};
  std::vector<std::string> measures{"discomfort", "displacement", "effort"};
  int threads = 2;
};

/// `dhsim grasp`: contact forces on the hand in the predicted posture (the finger posture held by
/// `locked`).
struct GraspSpec {
  std::vector<std::pair<std::string, Eigen::Vector3d>> contacts;  ///< point, force on the hand (N)
  double threshold_pct = 50.0;  ///< warning above this share of strength
};

struct ErgonomicsScenario {
  std::string source;
  std::string name;
  AvatarChoice avatar;
  bool seated = false;
  SeatSpec seat;
  std::map<std::string, double> locked;  ///< DOF -> deg (m)
  std::vector<engine::PostureTarget> targets;
  std::vector<engine::DirectionTarget> directions;
  std::vector<std::string> above_floor;
  double floor_z_m = 0.0;
  std::vector<engine::ObstacleBox> obstacles;
  engine::MeasureWeights weights;
  std::optional<ReachSpec> reach;
  std::optional<GraspSpec> grasp;
};

/// Reads a scenario file or a built-in one by name (cab, cab-reach, lever-grasp). Throws
/// ScenarioError naming the file, the field and the value.
ErgonomicsScenario loadErgonomicsScenario(const std::string& path_or_name);

/// The weights of one named measure: discomfort, displacement, effort or potential; throws
/// std::invalid_argument naming `field` otherwise.
engine::MeasureWeights measureWeights(const std::string& measure, const std::string& field);

/// The posture problem of an operator: global and leg DOFs held at the seat pose (seated) or at
/// the standing neutral, plus `locked` (deg or m). Throws std::invalid_argument for an unknown DOF
/// or a seat value outside the joint's limits.
engine::PostureProblem operatorProblem(const models::AvatarModel& model, bool seated,
                                       const SeatSpec& seat,
                                       const std::map<std::string, double>& locked);

/// The full problem of a scenario for `model`.
engine::PostureProblem scenarioProblem(const models::AvatarModel& model,
                                       const ErgonomicsScenario& scenario);

/// The documented ranges of the scenario's numbers.
const models::FieldRanges& ergonomicsScenarioRanges();

}  // namespace dhsim::studies
